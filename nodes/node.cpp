#include "nodes/node.h"

#include <algorithm>
#include <memory>
#include <new>

#include "nodes/scene.h"

namespace bumpview::nodes {

Node::Node(const NodeType& type, core::SourceLoc loc, std::pmr::memory_resource* memory)
    : type_{&type}, loc_{loc}, memoryOrRare_{reinterpret_cast<std::uintptr_t>(memory)} {
    BUMPVIEW_ASSERT((memoryOrRare_ & kHasRare) == 0, "nodes::Node: a memory resource at an odd address");
}

Node::~Node() {
    std::pmr::memory_resource* const memory = this->memory();
    std::destroy_n(stored_, storedCount_);
    if (stored_ != nullptr) memory->deallocate(stored_, storedCapacity_ * sizeof(StoredField), alignof(StoredField));
    if (Rare* const rare = rarePart()) {
        rare->~Rare();
        memory->deallocate(rare, sizeof(Rare), alignof(Rare));
    }
}

Node::Rare& Node::rare() {
    if (Rare* const rare = rarePart()) return *rare;
    std::pmr::memory_resource* const memory = this->memory();
    Rare* const rare = ::new (memory->allocate(sizeof(Rare), alignof(Rare))) Rare{memory};
    memoryOrRare_ = reinterpret_cast<std::uintptr_t>(rare) | kHasRare;
    return *rare;
}

const std::string& Node::defName() const {
    static const std::string none;
    return rarePart() != nullptr ? rarePart()->defName : none;
}

void Node::setDefName(std::string name) {
    if (name.empty() && rarePart() == nullptr) return;
    rare().defName = std::move(name);
}

void Node::setProto(const ProtoDeclaration* proto) {
    if (proto == nullptr && rarePart() == nullptr) return;
    rare().proto = proto;
}

const MFNode& Node::expansion() const {
    static const MFNode none;
    return rarePart() != nullptr ? rarePart()->expansion : none;
}

void Node::reserveFields(std::size_t count) {
    if (count > storedCapacity_) growStored(count);
}

void Node::growStored(std::size_t capacity) {
    std::pmr::memory_resource* const memory = this->memory();
    auto* grown = static_cast<StoredField*>(memory->allocate(capacity * sizeof(StoredField), alignof(StoredField)));
    std::uninitialized_move_n(stored_, storedCount_, grown);
    std::destroy_n(stored_, storedCount_);
    if (stored_ != nullptr) memory->deallocate(stored_, storedCapacity_ * sizeof(StoredField), alignof(StoredField));
    stored_ = grown;
    storedCapacity_ = static_cast<std::uint32_t>(capacity);
}

const Node::StoredField* Node::stored(std::size_t index) const {
    for (std::uint32_t i = 0; i < storedCount_; ++i) {
        if (stored_[i].index == index) return &stored_[i];
        if (stored_[i].index > index) break;
    }
    return nullptr;
}

const FieldValue& Node::value(std::size_t index) const {
    BUMPVIEW_ASSERT(index < type_->fields().size(), "nodes::Node::value(): field index out of range");
    const StoredField* f = stored(index);
    return f != nullptr ? f->value : type_->fields()[index].defaultValue;
}

Node::StoredField& Node::storedField(std::size_t index) {
    std::uint32_t at = 0;
    while (at < storedCount_ && stored_[at].index < index) ++at;
    if (at < storedCount_ && stored_[at].index == index) return stored_[at];
    // The copy first: what follows only moves, so a failed copy leaves the node as it was.
    StoredField inserted{static_cast<std::uint16_t>(index), false, defaultCopy(index)};
    if (storedCount_ == storedCapacity_) growStored(storedCapacity_ == 0 ? 1 : std::size_t{storedCapacity_} * 2);
    StoredField* const end = stored_ + storedCount_;
    if (at == storedCount_) {
        ::new (end) StoredField{std::move(inserted)};
    } else {
        ::new (end) StoredField{std::move(end[-1])};
        std::move_backward(stored_ + at, end - 1, end);
        stored_[at] = std::move(inserted);
    }
    ++storedCount_;
    return stored_[at];
}

FieldValue Node::defaultCopy(std::size_t index) const {
    const FieldValue& value = type_->fields()[index].defaultValue;
    if (const auto* nodes = std::get_if<MFNode>(&value)) return FieldValue{std::in_place_type<MFNode>, *nodes, memory()};
    return value;
}

FieldValue& Node::value(std::size_t index) {
    BUMPVIEW_ASSERT(index < type_->fields().size(), "nodes::Node::value(): field index out of range");
    return storedField(index).value;
}

bool Node::isSet(std::size_t index) const {
    const StoredField* f = stored(index);
    return f != nullptr && f->set;
}

void Node::markSet(std::size_t index, bool set) {
    BUMPVIEW_ASSERT(index < type_->fields().size(), "nodes::Node::markSet(): field index out of range");
    if (!set && stored(index) == nullptr) return;
    storedField(index).set = set;
}

void Node::setValue(std::size_t index, FieldValue value) {
    BUMPVIEW_ASSERT(index < type_->fields().size() && value.index() == static_cast<std::size_t>(type_->fields()[index].type),
                    "nodes::Node::setValue(): no such field, or a value of another type");
    StoredField& f = storedField(index);
    f.value = std::move(value);
    f.set = true;
}

static_assert(sizeof(Node) <= 40, "the Rare part keeps what few nodes have out of line");

const Node* Node::effective() const {
    const Node* n = this;
    // An expansion is acyclic by construction (the parser copies bodies), so this terminates.
    while (n != nullptr && n->proto() != nullptr) {
        const MFNode& expansion = n->rarePart()->expansion;
        n = expansion.empty() ? nullptr : expansion.front();
    }
    return n;
}

}  // namespace bumpview::nodes
