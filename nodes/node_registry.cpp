#include <memory>
#include <utility>

#include "core/assert.h"
#include "nodes/node_type.h"

namespace bumpview::nodes {

namespace {

// The access spellings used in nodes/spec/*.def.
namespace access {
constexpr AccessType initializeOnly = AccessType::InitializeOnly;
constexpr AccessType inputOnly = AccessType::InputOnly;
constexpr AccessType outputOnly = AccessType::OutputOnly;
constexpr AccessType inputOutput = AccessType::InputOutput;
}  // namespace access

NodeRegistry buildStandard() {
    NodeRegistry registry;
    NodeType* current = nullptr;
    const auto begin = [&](const char* name, const char* parent, const char* interfaces, const char* container,
                           bool isAbstract) {
        const NodeType* parentType = *parent != '\0' ? registry.find(parent) : nullptr;
        BUMPVIEW_ASSERT(*parent == '\0' || parentType != nullptr, "nodes: parent type must be declared first");
        current = &registry.add(std::make_unique<NodeType>(name, parentType, interfaces, container, isAbstract));
    };
    // Each type's fields are added by a lambda of its own. As one function of 647 fields this
    // file took GCC 36 CPU-seconds at -O2 -g (variable tracking exceeded its size limit and
    // started over), the longest compile of the project; as 190 small ones, 13-16.
#define BUMPVIEW_ABSTRACT(name, parent, interfaces) \
    begin(#name, #parent, interfaces, "", true);    \
    [&] {
#define BUMPVIEW_NODE(name, parent, interfaces, container) \
    begin(#name, #parent, interfaces, container, false);   \
    [&] {
#define BUMPVIEW_FIELD(type, accessType, name, defaultValue, allowed)                                        \
    current->addField(FieldSpec{#name, FieldType::type, access::accessType,                                \
                                FieldValue(std::in_place_index<static_cast<std::size_t>(FieldType::type)>, \
                                           type(defaultValue)),                                            \
                                allowed, 0});
#define BUMPVIEW_URL_FIELD(accessType, name)                                                              \
    current->addField(FieldSpec{#name, FieldType::MFString, access::accessType,                          \
                                FieldValue(std::in_place_index<static_cast<std::size_t>(FieldType::MFString)>), \
                                "", 0, true});
#define BUMPVIEW_END() \
    }();                   \
    current = nullptr;
#include "nodes/spec/all.def"
#undef BUMPVIEW_ABSTRACT
#undef BUMPVIEW_NODE
#undef BUMPVIEW_FIELD
#undef BUMPVIEW_URL_FIELD
#undef BUMPVIEW_END
    return registry;
}

}  // namespace

const NodeRegistry& NodeRegistry::standard() {
    static const NodeRegistry registry = buildStandard();
    return registry;
}

}  // namespace bumpview::nodes
