#pragma once

#include <cstddef>

#include "core/fwd.h"
#include "geometry/build_mesh.h"
#include "nodes/fwd.h"
#include "renderer/shader_key.h"

namespace bumpview::renderer {

struct BakeOptions {
    /// The technique whose requirements decide what is baked (tangents only for shapes
    /// whose normal map it uses). `bumpview render` defaults to None, so does bake.
    BumpMethod method = BumpMethod::None;
    geometry::Tessellation tessellation;  ///< As the renderer's (the default).
};

struct BakeStatistics {
    std::size_t shapes = 0;      ///< Shape nodes whose geometry was replaced.
    std::size_t geometries = 0;  ///< Baked geometry nodes written (one per geometry and requirement set).
    std::size_t triangles = 0;   ///< In the baked geometry nodes.
    std::size_t tangentSets = 0; ///< Baked nodes that carry a Tangent node.
};

/// Replaces the geometry of every Shape the renderer would draw by the mesh it would
/// build for it with `options.method` (planShapeGeometry): triangles become an
/// IndexedTriangleSet with Coordinate, Normal, TextureCoordinate (MultiTextureCoordinate
/// when several sets), Tangent and Color/ColorRGBA nodes as the renderer uses them, lines an
/// IndexedLineSet, points a PointSet. The rest of the scene is kept, so the result renders
/// the same; rules and limits in spec/geometry.md ("Baking"). Problems go to `sink`.
BakeStatistics bakeGeometryInto(nodes::Scene& scene, const BakeOptions& options, core::DiagnosticSink& sink);

}  // namespace bumpview::renderer
