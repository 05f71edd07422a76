#pragma once

#include <span>

#include <glm/vec2.hpp>

#include "geometry/mesh.h"

namespace bumpview::geometry {

/// An axis-aligned rectangle in the z = 0 plane showing part of a texture.
struct TexturedQuad {
    glm::vec2 min{0.0f};  ///< Local coordinates.
    glm::vec2 max{0.0f};
    glm::vec2 uvMin{0.0f};  ///< Texture coordinates at `min` and at `max`.
    glm::vec2 uvMax{0.0f};
};

/// Two counter-clockwise triangles per quad facing +z: normals (0, 0, 1), tangents (1, 0, 0, 1),
/// every texture-coordinate set from the quads; only what `requirements` asks for. Quads with
/// no area or non-finite values are left out. Used for Text lines (spec/rendering.md "Text").
MeshData texturedQuadMesh(std::span<const TexturedQuad> quads, const Requirements& requirements, bool solid);

}  // namespace bumpview::geometry
