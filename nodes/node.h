#pragma once

#include <cstdint>
#include <memory_resource>
#include <string>
#include <string_view>
#include <vector>

#include "core/assert.h"
#include "core/source_file.h"
#include "nodes/field_types.h"
#include "nodes/node_type.h"

namespace bumpview::nodes {

struct ProtoDeclaration;

/// A node instance: its type, its field values, and where it came from.
/// Nodes hold data only; they are created and owned by a Scene, and never copied or moved.
class Node {
public:
    /// `memory` holds the stored field values (a Scene passes its pool; it must outlive the node).
    Node(const NodeType& type, core::SourceLoc loc,
         std::pmr::memory_resource* memory = std::pmr::get_default_resource());
    Node(const Node&) = delete;
    Node& operator=(const Node&) = delete;
    ~Node();

    const NodeType& type() const { return *type_; }
    core::SourceLoc loc() const { return loc_; }
    /// The DEF name ("" when none).
    const std::string& defName() const;
    void setDefName(std::string name);

    /// The field's value: what the file gave, or the type's default. Expects: index < type().fields().size().
    const FieldValue& value(std::size_t index) const;
    /// Mutable access; stores a copy of the default first if the field holds none yet. The
    /// reference stays valid until the next call that stores another field of this node.
    FieldValue& value(std::size_t index);
    /// True when the file gave this field explicitly (writers keep exactly those).
    bool isSet(std::size_t index) const;
    void markSet(std::size_t index, bool set = true);
    /// Stores `value` as the field's value and marks it set, in one step. Expects:
    /// index < type().fields().size() and a value of the field's type.
    void setValue(std::size_t index, FieldValue value);
    /// Makes room for `count` stored fields, so a node whose fields arrive one by one allocates
    /// once (a parser passes what the last node of the same type stored).
    void reserveFields(std::size_t count);
    /// How many fields hold a value of their own (set, or written through value()).
    std::size_t storedFieldCount() const { return storedCount_; }

    /// Typed access by field name. Expects: the field exists with type T.
    template <class T>
    const T& get(std::string_view field) const {
        const FieldSpec* spec = type_->findField(field);
        BUMPVIEW_ASSERT(spec != nullptr, "nodes::Node::get(): no such field");
        const T* v = fieldIf<T>(value(spec->index));
        BUMPVIEW_ASSERT(v != nullptr, "nodes::Node::get(): field has another type");
        return *v;
    }
    /// Typed access that tolerates a missing field or another type: nullptr then.
    template <class T>
    const T* find(std::string_view field) const {
        const int i = type_->fieldIndex(field);
        return i < 0 ? nullptr : fieldIf<T>(value(static_cast<std::size_t>(i)));
    }
    /// Sets a field and marks it set. Expects: the field exists with type T.
    template <class T>
    void set(std::string_view field, T v) {
        const FieldSpec* spec = type_->findField(field);
        BUMPVIEW_ASSERT(spec != nullptr, "nodes::Node::set(): no such field");
        FieldValue stored{FieldStorageOf<T>(std::move(v))};
        BUMPVIEW_ASSERT(static_cast<std::size_t>(spec->type) == stored.index(),
                        "nodes::Node::set(): field has another type");
        value(spec->index) = std::move(stored);
        markSet(spec->index);
    }

    /// For a PROTO instance: its declaration (else nullptr).
    const ProtoDeclaration* proto() const { return rarePart() != nullptr ? rarePart()->proto : nullptr; }
    void setProto(const ProtoDeclaration* proto);
    /// For a PROTO instance, the expanded body (IS resolved); for an Inline, the
    /// root nodes of the loaded file. Empty otherwise.
    const MFNode& expansion() const;
    MFNode& expansion() { return rare().expansion; }
    /// The node that takes this one's place in the scene: for a PROTO instance, the
    /// effective node of its first body node (nullptr if the body is empty); else this.
    const Node* effective() const;

private:
    /// Only the fields that were given (or written through value()) are stored, sorted by
    /// index; the rest read the NodeType's default. Most nodes set a few of their many fields.
    struct StoredField {
        std::uint16_t index = 0;
        bool set = false;
        FieldValue value;
    };
    const StoredField* stored(std::size_t index) const;
    /// A copy of the field's default; an MFNode one in the node's memory.
    FieldValue defaultCopy(std::size_t index) const;
    /// The stored entry of the field, inserted with a copy of the default if there is none.
    StoredField& storedField(std::size_t index);
    /// Moves the stored fields into room for `capacity` of them.
    void growStored(std::size_t capacity);
    /// What few nodes have, out of line so that every other node is 40 bytes instead of 112: a
    /// 100k-node world spent most of its load clearing fresh pages (bench/RESULTS.md).
    struct Rare {
        explicit Rare(std::pmr::memory_resource* nodeMemory) : memory{nodeMemory} {}
        std::pmr::memory_resource* memory;  ///< The node's memory, which holds this part too.
        std::string defName;
        const ProtoDeclaration* proto = nullptr;
        MFNode expansion;
    };
    /// The node's Rare part, created on first use.
    Rare& rare();
    /// The Rare part, or nullptr while there is none.
    Rare* rarePart() const {
        return (memoryOrRare_ & kHasRare) != 0 ? reinterpret_cast<Rare*>(memoryOrRare_ & ~kHasRare) : nullptr;
    }
    /// Holds the stored fields and the Rare part.
    std::pmr::memory_resource* memory() const {
        const Rare* rare = rarePart();
        return rare != nullptr ? rare->memory : reinterpret_cast<std::pmr::memory_resource*>(memoryOrRare_);
    }

    const NodeType* type_;
    core::SourceLoc loc_;
    StoredField* stored_ = nullptr;
    std::uint32_t storedCount_ = 0;
    std::uint32_t storedCapacity_ = 0;
    /// The node's memory, or with kHasRare set its Rare part (which holds the memory): one word
    /// for what every node needs and what few nodes have. Both are at least 8-byte aligned.
    std::uintptr_t memoryOrRare_;
    static constexpr std::uintptr_t kHasRare = 1;
};

/// Field `field` of `node` as a T, or `fallback` when the node has no such field of type T.
template <class T>
T fieldOr(const Node& node, std::string_view field, T fallback) {
    const T* value = node.find<T>(field);
    return value != nullptr ? *value : fallback;
}

}  // namespace bumpview::nodes
