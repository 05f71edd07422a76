#include "nodes/scene.h"

#include <algorithm>
#include <iterator>
#include <memory>
#include <new>

#include "core/assert.h"
#include "core/huge_pages.h"

namespace bumpview::nodes {

const Node* urlFieldOwner(const Node& node, std::size_t index) {
    if (node.proto() != nullptr) return urlFieldOwner(*node.proto(), index);
    return node.type().fields()[index].isUrl ? &node : nullptr;
}

const Node* urlFieldOwner(const ProtoDeclaration& proto, std::size_t index) {
    const ProtoDeclaration* source = proto.external ? proto.resolved : &proto;
    if (source == nullptr) return nullptr;
    // An EXTERNPROTO's fields match the resolved PROTO's by name, as in expansion.
    const int sourceIndex = source->type->fieldIndex(proto.type->fields()[index].name);
    // Nested declarations are finite and acyclic (a body can only use PROTOs declared before
    // it), so this recursion ends.
    for (const ProtoDeclaration::IsLink& link : source->links)
        if (static_cast<int>(link.protoField) == sourceIndex)
            if (const Node* owner = urlFieldOwner(*link.node, link.nodeField)) return owner;
    return nullptr;
}

Scene::~Scene() {
    for (auto block = blocks_.rbegin(); block != blocks_.rend(); ++block) {
        Node* nodes = std::launder(reinterpret_cast<Node*>(block->bytes.get()));
        for (std::size_t i = block->used; i > 0; --i) nodes[i - 1].~Node();
    }
}

Node& Scene::createNode(const NodeType& type, core::SourceLoc loc) {
    if (blocks_.empty() || blocks_.back().used == blocks_.back().capacity) {
        // Blocks double from 16 nodes up to 1024, and the next is the largest: the blocks in
        // between are under a huge page and faulted in 4 KiB pages, about 10 us each on this
        // project's VMs, so a world past a thousand nodes goes straight to huge pages
        // (bench/RESULTS.md, "Straight to huge pages"). Whole huge pages: faulting fresh node
        // memory in 4 KiB pages was most of the time of a 100k-node world, and unaligned blocks
        // still faulted their partial 2 MiB ends that way.
        constexpr std::size_t kSmallBlocks = 1024, kLargestBlock = 65536;
        const std::size_t last = blocks_.empty() ? 0 : blocks_.back().capacity;
        const std::size_t wanted = last == 0 ? 16 : last < kSmallBlocks ? last * 2 : kLargestBlock;
        const std::size_t bytes = core::hugePageRoundUp(wanted * sizeof(Node));
        static_assert(alignof(Node) <= __STDCPP_DEFAULT_NEW_ALIGNMENT__);
        auto* memory = static_cast<std::byte*>(core::allocateHugePageBlock(bytes));
        blocks_.push_back({std::unique_ptr<std::byte[], core::HugePageBlockDeleter>{memory, {bytes}},
                           bytes / sizeof(Node), 0});
    }
    NodeBlock& block = blocks_.back();
    Node* node = ::new (block.bytes.get() + block.used * sizeof(Node)) Node{type, loc, &fieldMemory_};
    ++block.used;
    ++nodeCount_;
    return *node;
}

Scene::FieldArena::~FieldArena() {
    for (const Chunk& chunk : chunks_) core::freeHugePageBlock(chunk.bytes, chunk.size);
}

void* Scene::FieldArena::do_allocate(std::size_t bytes, std::size_t alignment) {
    if (next_ == nullptr || std::align(alignment, bytes, next_, left_) == nullptr) {
        constexpr std::size_t kFirstChunk = std::size_t{4} << 10;
        constexpr std::size_t kLastChunk = std::size_t{32} << 20;
        // As for node blocks: past 64 KiB the next chunk is at least a huge page.
        constexpr std::size_t kSmallChunks = std::size_t{64} << 10;
        const std::size_t last = chunks_.empty() ? 0 : chunks_.back().size;
        const std::size_t grown = last == 0             ? kFirstChunk
                                  : last < kSmallChunks ? last * 2
                                                        : std::min(std::max(last * 2, core::kHugePageBytes), kLastChunk);
        const std::size_t size = core::hugePageRoundUp(std::max(grown, bytes + alignment));
        chunks_.reserve(chunks_.size() + 1);  // so that recording the chunk cannot throw and leak it
        auto* chunk = static_cast<std::byte*>(core::allocateHugePageBlock(size));
        chunks_.push_back({chunk, size});
        next_ = chunk;
        left_ = size;
        std::align(alignment, bytes, next_, left_);  // fits: the chunk has room for any padding
    }
    void* const p = next_;
    next_ = static_cast<std::byte*>(next_) + bytes;
    left_ -= bytes;
    return p;
}

Node* Scene::findDef(std::string_view name) const {
    const auto it = defs_.find(std::string{name});
    return it == defs_.end() ? nullptr : it->second;
}

void Scene::absorb(std::unique_ptr<Scene> part) {
    BUMPVIEW_ASSERT(part->protos_.empty() && part->imports_.empty() && part->exports_.empty() && part->inlines_.empty(),
                    "nodes::Scene::absorb(): the part declares more than nodes, routes and DEF names");
    roots_.insert(roots_.end(), part->roots_.begin(), part->roots_.end());
    part->roots_.clear();
    routes_.insert(routes_.end(), std::make_move_iterator(part->routes_.begin()),
                   std::make_move_iterator(part->routes_.end()));
    part->routes_.clear();
    for (auto& [name, node] : part->defs_) defs_[name] = node;
    part->defs_.clear();
    nodeCount_ += part->nodeCount_;
    parts_.push_back(std::move(part));
}

Scene& Scene::addInlineScene(std::unique_ptr<Scene> scene) {
    inlines_.push_back(std::move(scene));
    return *inlines_.back();
}

}  // namespace bumpview::nodes
