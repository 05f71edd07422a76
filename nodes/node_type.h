#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "nodes/field_types.h"
#include "nodes/name_index.h"

namespace bumpview::nodes {

/// One field of a node type: name, type, access, default and, for SFNode/MFNode,
/// which node types it accepts.
struct FieldSpec {
    std::string name;
    FieldType type = FieldType::SFBool;
    AccessType access = AccessType::InputOutput;
    FieldValue defaultValue;
    /// Space-separated node or abstract type names accepted by an SFNode/MFNode
    /// field ("X3DMaterialNode"); empty accepts any node.
    std::string allowedTypes;
    std::uint16_t index = 0;  ///< Position in NodeType::fields().
    /// An MFString of URLs ([URI] in ISO/IEC 19775-1), resolved relative to the file that
    /// holds the node (texture, Inline, Anchor, Background *Url, Script, shader part …).
    bool isUrl = false;
};

/// A node type: a standard X3D type, an extension (KambiAppearance), an abstract
/// type (X3DTextureNode) or a PROTO's interface.
class NodeType {
public:
    NodeType(std::string name, const NodeType* parent, std::string interfaces, std::string containerField,
             bool isAbstract);
    /// Not copied: the name index views the field names in place.
    NodeType(const NodeType&) = delete;
    NodeType& operator=(const NodeType&) = delete;

    const std::string& name() const { return name_; }
    /// Inherited fields come first, in declaration order.
    std::span<const FieldSpec> fields() const { return fields_; }
    const FieldSpec* findField(std::string_view name) const;
    /// -1 when there is no such field.
    int fieldIndex(std::string_view name) const;
    std::vector<std::string_view> fieldNames() const;
    /// The X3D XML default containerField ("children", "appearance", …).
    const std::string& containerField() const { return containerField_; }
    const NodeType* parent() const { return parent_; }
    bool isAbstract() const { return isAbstract_; }
    /// True when this type is typeName, derives from it, or implements it.
    bool isA(std::string_view typeName) const;
    /// True when a node of this type may be put into a field that accepts `allowedTypes`
    /// (a FieldSpec::allowedTypes list; empty accepts everything).
    bool fitsInto(std::string_view allowedTypes) const;

    /// The most fields a type holds: FieldSpec::index is 16-bit (a PROTO interface that declares
    /// more is cut there, spec/limits.md).
    static constexpr std::size_t kMaxFields = 0xffff;
    /// Adds a field; its index is set here. Used by the registry and for PROTO interfaces.
    /// Expects: no field of that name yet, fewer than kMaxFields fields.
    const FieldSpec& addField(FieldSpec spec);

private:
    std::string name_;
    const NodeType* parent_;
    std::vector<std::string> interfaces_;
    std::string containerField_;
    bool isAbstract_;
    std::vector<FieldSpec> fields_;
    NameIndex<std::uint16_t> byName_;  ///< Views of the names in fields_.
};

/// The built-in node types, declared once in nodes/spec/*.def.
class NodeRegistry {
public:
    /// The standard X3D types plus bumpview's extensions. Built once, thread-safe.
    static const NodeRegistry& standard();

    /// Concrete or abstract type by exact name; nullptr when unknown.
    const NodeType* find(std::string_view name) const;
    /// All types in declaration order.
    const std::vector<std::unique_ptr<NodeType>>& types() const { return types_; }
    /// Names of the concrete types (for "did you mean").
    std::vector<std::string_view> concreteNames() const;

    NodeType& add(std::unique_ptr<NodeType> type);

private:
    std::vector<std::unique_ptr<NodeType>> types_;
    NameIndex<const NodeType*> byName_;  ///< Views of the names of types_.
};

}  // namespace bumpview::nodes
