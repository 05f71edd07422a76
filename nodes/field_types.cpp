#include "nodes/field_types.h"

#include <array>

namespace bumpview::nodes {

namespace {
constexpr std::array<std::string_view, kFieldTypeCount> kNames = {
    "SFBool", "MFBool", "SFInt32", "MFInt32", "SFFloat", "MFFloat", "SFDouble", "MFDouble", "SFTime", "MFTime",
    "SFString", "MFString", "SFVec2f", "MFVec2f", "SFVec3f", "MFVec3f", "SFVec4f", "MFVec4f",
    "SFVec2d", "MFVec2d", "SFVec3d", "MFVec3d", "SFVec4d", "MFVec4d", "SFRotation", "MFRotation",
    "SFColor", "MFColor", "SFColorRGBA", "MFColorRGBA", "SFImage", "MFImage", "SFNode", "MFNode",
    "SFMatrix3f", "MFMatrix3f", "SFMatrix4f", "MFMatrix4f", "SFMatrix3d", "MFMatrix3d", "SFMatrix4d", "MFMatrix4d",
};

template <std::size_t... I>
FieldValue defaultFor(std::size_t index, std::index_sequence<I...>) {
    FieldValue result;
    (void)((index == I ? (result.emplace<I>(), true) : false) || ...);
    return result;
}
}  // namespace

std::string_view fieldTypeName(FieldType type) { return kNames[static_cast<std::size_t>(type)]; }

bool fieldTypeFromName(std::string_view name, FieldType& out) {
    for (std::size_t i = 0; i < kNames.size(); ++i) {
        if (kNames[i] == name) {
            out = static_cast<FieldType>(i);
            return true;
        }
    }
    return false;
}

FieldValue defaultFieldValue(FieldType type) {
    return defaultFor(static_cast<std::size_t>(type), std::make_index_sequence<kFieldTypeCount>{});
}

std::string_view accessTypeName(AccessType access) {
    static constexpr std::string_view kAccessNames[] = {"initializeOnly", "inputOnly", "outputOnly", "inputOutput"};
    return kAccessNames[static_cast<int>(access)];
}

bool accessTypeFromName(std::string_view name, AccessType& out) {
    // The eight spellings have eight different lengths, so one comparison decides: the parser
    // asks this of every field name it reads.
    std::string_view spelling;
    AccessType access{};
    switch (name.size()) {
        case 14: spelling = "initializeOnly", access = AccessType::InitializeOnly; break;
        case 5: spelling = "field", access = AccessType::InitializeOnly; break;
        case 9: spelling = "inputOnly", access = AccessType::InputOnly; break;
        case 7: spelling = "eventIn", access = AccessType::InputOnly; break;
        case 10: spelling = "outputOnly", access = AccessType::OutputOnly; break;
        case 8: spelling = "eventOut", access = AccessType::OutputOnly; break;
        case 11: spelling = "inputOutput", access = AccessType::InputOutput; break;
        case 12: spelling = "exposedField", access = AccessType::InputOutput; break;
        default: return false;
    }
    if (name != spelling) return false;
    out = access;
    return true;
}

}  // namespace bumpview::nodes
