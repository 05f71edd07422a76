#pragma once

#include <cstdint>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace bumpview::geometry {

enum class Primitive : std::uint8_t { Triangles, Lines, Points };

/// What a shape needs from its geometry. Decided by the shape's appearance and
/// the chosen technique; nothing beyond it is computed.
struct Requirements {
    bool normals = true;
    /// Per-vertex tangents (xyz, handedness w) for texture-coordinate set `tangentSet`.
    bool tangents = false;
    std::uint8_t tangentSet = 0;
    /// How many texture-coordinate sets the appearance samples (0 = none).
    std::uint8_t texCoordSets = 1;
    /// Per-set 2D texture transforms (TextureTransform as a 3x3 matrix), applied to
    /// the coordinates before tangents are built. Missing entries are identity.
    std::vector<glm::mat3> texCoordTransforms;
    bool colors = true;
    /// > 0: triangles are split (geometry/subdivide.h) until no edge spans more than this
    /// length in set `tangentSet`, within kMaxSubdividedTriangles (the displace technique's
    /// tessellation patches; spec/techniques.md "displace"), and each tangent's length
    /// becomes the object units per texture unit at its vertex. 0: as built.
    float maxPatchTexCoordLength = 0.0f;
    bool operator==(const Requirements&) const = default;
};

/// A triangle (or line/point) mesh ready for upload: flat arrays of the same
/// length, indexed by `indices`. Front faces are counter-clockwise.
struct MeshData {
    Primitive primitive = Primitive::Triangles;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;                  ///< Empty when not required.
    std::vector<std::vector<glm::vec2>> texCoords;   ///< One array per coordinate set.
    std::vector<glm::vec4> colors;                   ///< RGBA; empty when the geometry has none.
    std::vector<glm::vec4> tangents;                 ///< xyz (unit, but see maxPatchTexCoordLength) + w = ±1 (B = w·cross(N, T)); empty unless required.
    std::vector<std::uint32_t> indices;
    bool solid = true;                               ///< False: render both sides (two-sided lighting).
    glm::vec3 boundsMin{0.0f};
    glm::vec3 boundsMax{0.0f};
    std::size_t vertexCount() const { return positions.size(); }
    std::size_t triangleCount() const { return primitive == Primitive::Triangles ? indices.size() / 3 : 0; }
};

}  // namespace bumpview::geometry
