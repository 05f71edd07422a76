#pragma once

#include <cstdint>
#include <memory>
#include <memory_resource>
#include <string>
#include <type_traits>
#include <string_view>
#include <variant>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace bumpview::nodes {

class Node;

/// Every X3D field type (ISO/IEC 19775-1 §5). The order is fixed: FieldValue's
/// alternatives follow it, so index(FieldValue) == FieldType.
enum class FieldType : std::uint8_t {
    SFBool, MFBool, SFInt32, MFInt32, SFFloat, MFFloat, SFDouble, MFDouble, SFTime, MFTime,
    SFString, MFString, SFVec2f, MFVec2f, SFVec3f, MFVec3f, SFVec4f, MFVec4f,
    SFVec2d, MFVec2d, SFVec3d, MFVec3d, SFVec4d, MFVec4d, SFRotation, MFRotation,
    SFColor, MFColor, SFColorRGBA, MFColorRGBA, SFImage, MFImage, SFNode, MFNode,
    SFMatrix3f, MFMatrix3f, SFMatrix4f, MFMatrix4f, SFMatrix3d, MFMatrix3d, SFMatrix4d, MFMatrix4d,
};
inline constexpr int kFieldTypeCount = 42;

/// A value kept on the heap so that FieldValue stays small (40 bytes, was 136): the large, rarely
/// used alternatives (matrices, SFImage, and MFBool, a 40-byte vector<bool>) are stored boxed. Copies are deep. A moved-from
/// box holds nothing and may only be assigned to or destroyed.
template <class T>
class Boxed {
public:
    Boxed() : value_{std::make_unique<T>()} {}
    /// Implicit, so that a FieldValue can be built from the plain value.
    Boxed(T value) : value_{std::make_unique<T>(std::move(value))} {}
    Boxed(const Boxed& other) : value_{std::make_unique<T>(*other.value_)} {}
    Boxed(Boxed&&) noexcept = default;
    Boxed& operator=(const Boxed& other) {
        if (this != &other) value_ = std::make_unique<T>(*other.value_);
        return *this;
    }
    Boxed& operator=(Boxed&&) noexcept = default;
    ~Boxed() = default;

    const T& get() const { return *value_; }
    T& get() { return *value_; }
    bool operator==(const Boxed& other) const { return *value_ == *other.value_; }

private:
    std::unique_ptr<T> value_;
};

/// SFImage: width, height, components (0..4), then width*height pixels, each
/// packed into one integer as in the encodings (0xRRGGBBAA for 4 components).
struct Image {
    std::int32_t width = 0;
    std::int32_t height = 0;
    std::int32_t components = 0;
    std::vector<std::uint32_t> pixels;
    bool operator==(const Image&) const = default;
};

/// Axis (x, y, z) and angle in radians (w).
struct Rotation {
    glm::vec3 axis{0.0f, 0.0f, 1.0f};
    float angle = 0.0f;
    bool operator==(const Rotation&) const = default;
};

using SFBool = bool;
using MFBool = std::vector<bool>;
using SFInt32 = std::int32_t;
using MFInt32 = std::vector<std::int32_t>;
using SFFloat = float;
using MFFloat = std::vector<float>;
using SFDouble = double;
using MFDouble = std::vector<double>;
/// SFTime is a double (seconds); it is a separate alternative so that the type survives a round trip.
struct SFTime {
    double seconds = 0.0;
    bool operator==(const SFTime&) const = default;
};
using MFTime = std::vector<SFTime>;
using SFString = std::string;
using MFString = std::vector<std::string>;
using SFVec2f = glm::vec2;
using MFVec2f = std::vector<glm::vec2>;
using SFVec3f = glm::vec3;
using MFVec3f = std::vector<glm::vec3>;
using SFVec4f = glm::vec4;
using MFVec4f = std::vector<glm::vec4>;
using SFVec2d = glm::dvec2;
using MFVec2d = std::vector<glm::dvec2>;
using SFVec3d = glm::dvec3;
using MFVec3d = std::vector<glm::dvec3>;
using SFVec4d = glm::dvec4;
using MFVec4d = std::vector<glm::dvec4>;
using SFRotation = Rotation;
using MFRotation = std::vector<Rotation>;
/// SFColor is a distinct alternative from SFVec3f (same storage, different field type).
struct SFColor {
    glm::vec3 rgb{0.0f};
    bool operator==(const SFColor&) const = default;
};
using MFColor = std::vector<SFColor>;
struct SFColorRGBA {
    glm::vec4 rgba{0.0f};
    bool operator==(const SFColorRGBA&) const = default;
};
using MFColorRGBA = std::vector<SFColorRGBA>;
using SFImage = Image;
using MFImage = std::vector<Image>;
using SFNode = Node*;  ///< Non-owning; the Scene owns every node. nullptr is NULL.
/// A node's MFNode fields live in its scene's memory (Node::value() makes them so), so that a
/// world of many small groups costs no heap allocation per children list; a list made elsewhere
/// uses the default resource, and copies of one do too.
using MFNode = std::pmr::vector<Node*>;
using SFMatrix3f = glm::mat3;
using MFMatrix3f = std::vector<glm::mat3>;
using SFMatrix4f = glm::mat4;
using MFMatrix4f = std::vector<glm::mat4>;
using SFMatrix3d = glm::dmat3;
using MFMatrix3d = std::vector<glm::dmat3>;
using SFMatrix4d = glm::dmat4;
using MFMatrix4d = std::vector<glm::dmat4>;

/// How a field type is stored in FieldValue: the type itself, or Boxed<T> for the large ones.
template <class T>
struct FieldStorage {
    using type = T;
};
template <> struct FieldStorage<MFBool> { using type = Boxed<MFBool>; };
template <> struct FieldStorage<SFImage> { using type = Boxed<SFImage>; };
template <> struct FieldStorage<SFMatrix3f> { using type = Boxed<SFMatrix3f>; };
template <> struct FieldStorage<SFMatrix4f> { using type = Boxed<SFMatrix4f>; };
template <> struct FieldStorage<SFMatrix3d> { using type = Boxed<SFMatrix3d>; };
template <> struct FieldStorage<SFMatrix4d> { using type = Boxed<SFMatrix4d>; };
template <class T>
using FieldStorageOf = typename FieldStorage<T>::type;

/// A field's value. index() equals the FieldType enumerator. Read it with fieldIf<SFMatrix4f>(v)
/// (which unboxes), or std::get_if on the storage type.
using FieldValue = std::variant<
    SFBool, FieldStorageOf<MFBool>, SFInt32, MFInt32, SFFloat, MFFloat, SFDouble, MFDouble, SFTime, MFTime,
    SFString, MFString, SFVec2f, MFVec2f, SFVec3f, MFVec3f, SFVec4f, MFVec4f,
    SFVec2d, MFVec2d, SFVec3d, MFVec3d, SFVec4d, MFVec4d, SFRotation, MFRotation,
    SFColor, MFColor, SFColorRGBA, MFColorRGBA, FieldStorageOf<SFImage>, MFImage, SFNode, MFNode,
    FieldStorageOf<SFMatrix3f>, MFMatrix3f, FieldStorageOf<SFMatrix4f>, MFMatrix4f, FieldStorageOf<SFMatrix3d>,
    MFMatrix3d, FieldStorageOf<SFMatrix4d>, MFMatrix4d>;
static_assert(std::variant_size_v<FieldValue> == kFieldTypeCount);
static_assert(sizeof(FieldValue) <= 40, "box the large alternatives so nodes stay small (strings, MFNode and SFVec4d are the largest, 32 bytes)");

/// The value as a T (unboxed), or nullptr when the value holds another type.
template <class T>
const T* fieldIf(const FieldValue& value) {
    const auto* stored = std::get_if<FieldStorageOf<T>>(&value);
    if constexpr (std::is_same_v<FieldStorageOf<T>, T>) return stored;
    else return stored != nullptr ? &stored->get() : nullptr;
}
template <class T>
T* fieldIf(FieldValue& value) {
    return const_cast<T*>(fieldIf<T>(static_cast<const FieldValue&>(value)));
}

inline FieldType fieldTypeOf(const FieldValue& value) { return static_cast<FieldType>(value.index()); }

/// The spec spelling, e.g. "SFVec3f".
std::string_view fieldTypeName(FieldType type);
/// Parses a spec spelling; returns false when unknown.
bool fieldTypeFromName(std::string_view name, FieldType& out);
/// True for MF* types.
inline bool isMultiField(FieldType type) { return static_cast<int>(type) % 2 == 1; }
/// The SF type of an MF type, or the type itself.
inline FieldType singleFieldType(FieldType type) {
    return static_cast<FieldType>(static_cast<int>(type) & ~1);
}
/// A default-constructed value of the given type (zeros, empty lists, NULL).
FieldValue defaultFieldValue(FieldType type);

/// X3D access types (§4.4.2.2). VRML 2.0 spellings map onto these.
enum class AccessType : std::uint8_t { InitializeOnly, InputOnly, OutputOnly, InputOutput };
std::string_view accessTypeName(AccessType access);  ///< X3D spelling, e.g. "inputOutput".
/// Accepts the X3D and the VRML 2.0 spellings (field, eventIn, eventOut, exposedField).
bool accessTypeFromName(std::string_view name, AccessType& out);

}  // namespace bumpview::nodes
