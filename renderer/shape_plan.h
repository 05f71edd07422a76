#pragma once

#include <cstdint>

#include "geometry/mesh.h"
#include "nodes/fwd.h"
#include "scene/fwd.h"

namespace bumpview::renderer {

class Technique;

/// What the renderer draws a shape with, decided before any GL work: the colour
/// texture and its set, whether the normal map is used, and the geometry it asks for.
struct ShapeGeometryPlan {
    const nodes::Node* colorTexture = nullptr;  ///< Material.diffuseTexture, else Appearance.texture, else UnlitMaterial.emissiveTexture.
    std::uint8_t colorSet = 0;                  ///< Texture-coordinate set of colorTexture.
    bool lit = false;                           ///< Material or PhysicalMaterial.
    bool bumped = false;                        ///< Lit, with a normal map, and a technique to draw it.
    bool multiTextured = false;                 ///< Appearance.texture is a MultiTexture (and no diffuseTexture).
    /// The effective geometry when it is a Text: colorTexture is then the Text itself (its glyphs),
    /// and the appearance's textures and normal map are not used (spec/rendering.md "Text").
    const nodes::Node* text = nullptr;
    geometry::Requirements requirements;        ///< What buildMesh is asked for (spec/rendering.md).
};

/// The plan for `shape` drawn with `technique` (nullptr: the plain path, method none).
/// Pure CPU: `bumpview convert --bake` uses it to write exactly what the renderer builds.
ShapeGeometryPlan planShapeGeometry(const scene::ShapeInstance& shape, const Technique* technique);

}  // namespace bumpview::renderer
