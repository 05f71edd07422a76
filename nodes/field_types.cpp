#include "nodes/field_types.h"

#include <array>
#include <cstring>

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
    // The eight spellings have eight different lengths, so one comparison of a known length
    // decides (inlined, not a memcmp call): the parser asks this of every field name it reads.
    const auto is = [&]<std::size_t N>(const char (&spelling)[N], AccessType access) {
        if (std::memcmp(name.data(), spelling, N - 1) != 0) return false;
        out = access;
        return true;
    };
    switch (name.size()) {
        case 14: return is("initializeOnly", AccessType::InitializeOnly);
        case 5: return is("field", AccessType::InitializeOnly);
        case 9: return is("inputOnly", AccessType::InputOnly);
        case 7: return is("eventIn", AccessType::InputOnly);
        case 10: return is("outputOnly", AccessType::OutputOnly);
        case 8: return is("eventOut", AccessType::OutputOnly);
        case 11: return is("inputOutput", AccessType::InputOutput);
        case 12: return is("exposedField", AccessType::InputOutput);
        default: return false;
    }
}

}  // namespace bumpview::nodes
