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
        const std::size_t wanted = blocks_.empty() ? 16 : std::min<std::size_t>(blocks_.back().capacity * 2, 65536);
        // Whole huge pages: faulting fresh node memory in 4 KiB pages was most of the time of a
        // 100k-node world, and unaligned blocks still faulted their partial 2 MiB ends that way.
        const std::size_t bytes = core::hugePageRoundUp(wanted * sizeof(Node));
        static_assert(alignof(Node) <= __STDCPP_DEFAULT_NEW_ALIGNMENT__);
        auto* memory = static_cast<std::byte*>(core::allocateHugePageBlock(bytes));
        blocks_.push_back({std::unique_ptr<std::byte[], BlockDeleter>{memory, BlockDeleter{bytes}},
                           bytes / sizeof(Node), 0});
    }
    NodeBlock& block = blocks_.back();
    Node* node = ::new (block.bytes.get() + block.used * sizeof(Node)) Node{type, loc, &fieldMemory_};
    ++block.used;
    ++nodeCount_;
    return *node;
}

void Scene::BlockDeleter::operator()(std::byte* p) const noexcept { core::freeHugePageBlock(p, bytes); }

// Chunks are rounded up to whole huge pages: the pool's 3.7 MB chunks otherwise faulted their
// last 1.7 MB in 4 KiB pages. The pool does not use the slack.
void* Scene::HugePageMemory::do_allocate(std::size_t bytes, std::size_t alignment) {
    return core::allocateHugePageBlock(core::hugePageRoundUp(bytes), alignment);
}

void Scene::HugePageMemory::do_deallocate(void* p, std::size_t bytes, std::size_t alignment) {
    core::freeHugePageBlock(p, core::hugePageRoundUp(bytes), alignment);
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
