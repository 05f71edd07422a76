#include "nodes/node.h"

#include "nodes/scene.h"

namespace bumpview::nodes {

Node::Node(const NodeType& type, core::SourceLoc loc, std::pmr::memory_resource* memory)
    : type_{&type}, loc_{loc}, stored_{memory} {}

const Node::StoredField* Node::stored(std::size_t index) const {
    for (const StoredField& f : stored_) {
        if (f.index == index) return &f;
        if (f.index > index) break;
    }
    return nullptr;
}

const FieldValue& Node::value(std::size_t index) const {
    BUMPVIEW_ASSERT(index < type_->fields().size(), "nodes::Node::value(): field index out of range");
    const StoredField* f = stored(index);
    return f != nullptr ? f->value : type_->fields()[index].defaultValue;
}

Node::StoredField& Node::storedField(std::size_t index) {
    auto it = stored_.begin();
    while (it != stored_.end() && it->index < index) ++it;
    if (it == stored_.end() || it->index != index)
        it = stored_.insert(it, StoredField{static_cast<std::uint16_t>(index), false, type_->fields()[index].defaultValue});
    return *it;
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

const Node* Node::effective() const {
    const Node* n = this;
    // An expansion is acyclic by construction (the parser copies bodies), so this terminates.
    while (n != nullptr && n->proto_ != nullptr) n = n->expansion_.empty() ? nullptr : n->expansion_.front();
    return n;
}

}  // namespace bumpview::nodes
