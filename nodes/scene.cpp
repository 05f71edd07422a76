#include "nodes/scene.h"

#include <algorithm>
#include <new>

#include "core/huge_pages.h"

namespace bumpview::nodes {

Scene::~Scene() {
    for (auto block = blocks_.rbegin(); block != blocks_.rend(); ++block) {
        Node* nodes = std::launder(reinterpret_cast<Node*>(block->bytes.get()));
        for (std::size_t i = block->used; i > 0; --i) nodes[i - 1].~Node();
    }
}

Node& Scene::createNode(const NodeType& type, core::SourceLoc loc) {
    if (blocks_.empty() || blocks_.back().used == blocks_.back().capacity) {
        const std::size_t capacity = blocks_.empty() ? 16 : std::min<std::size_t>(blocks_.back().capacity * 2, 65536);
        // operator new[] aligns to __STDCPP_DEFAULT_NEW_ALIGNMENT__, enough for Node.
        static_assert(alignof(Node) <= __STDCPP_DEFAULT_NEW_ALIGNMENT__);
        blocks_.push_back({std::make_unique_for_overwrite<std::byte[]>(capacity * sizeof(Node)), capacity, 0});
        // Faulting fresh node memory in 4 KiB pages was most of the time of a 100k-node world.
        core::adviseHugePages(blocks_.back().bytes.get(), capacity * sizeof(Node));
    }
    NodeBlock& block = blocks_.back();
    Node* node = ::new (block.bytes.get() + block.used * sizeof(Node)) Node{type, loc, &fieldMemory_};
    ++block.used;
    ++nodeCount_;
    return *node;
}

void* Scene::HugePageMemory::do_allocate(std::size_t bytes, std::size_t alignment) {
    void* p = ::operator new(bytes, std::align_val_t{alignment});
    core::adviseHugePages(p, bytes);
    return p;
}

// Unsized: clang does not declare sized deallocation unless -fsized-deallocation is given.
void Scene::HugePageMemory::do_deallocate(void* p, std::size_t /*bytes*/, std::size_t alignment) {
    ::operator delete(p, std::align_val_t{alignment});
}

Node* Scene::findDef(std::string_view name) const {
    const auto it = defs_.find(std::string{name});
    return it == defs_.end() ? nullptr : it->second;
}

Scene& Scene::addInlineScene(std::unique_ptr<Scene> scene) {
    inlines_.push_back(std::move(scene));
    return *inlines_.back();
}

}  // namespace bumpview::nodes
