#pragma once

#include <cstdint>
#include <string_view>

#include "core/fwd.h"
#include "geometry/mesh.h"
#include "nodes/fwd.h"

namespace bumpview::geometry {

/// How finely curved primitives are cut into triangles (spec/geometry.md).
/// Values are clamped to [3, kMaxSlices] (stacks to [2, kMaxSlices]).
struct Tessellation {
    std::uint32_t sphereSlices = 48;  ///< Sphere: segments around the Y axis.
    std::uint32_t sphereStacks = 24;  ///< Sphere: segments from pole to pole.
    std::uint32_t circleSlices = 48;  ///< Cylinder and Cone: segments around the Y axis.
    std::uint32_t coneStacks = 8;     ///< Cone side: rings from base to apex (clamped to [1, kMaxSlices]).
    bool operator==(const Tessellation&) const = default;
};

/// The mesh of one geometry node (Box, Sphere, Cone, Cylinder, IndexedFaceSet,
/// ElevationGrid, Extrusion, the (Indexed)Triangle(Fan|Strip)Set family,
/// (Indexed)QuadSet, (Indexed)LineSet, PointSet, Castle's Teapot). A PROTO instance stands for its
/// effective node. Only what `requirements` asks for is computed. Bad input is
/// reported to `sink` at the node's location and the result is always finite
/// (possibly empty). Conventions: spec/geometry.md; ISO/IEC 19775-1 §11, §13.
MeshData buildMesh(const nodes::Node& geometry, const Requirements& requirements, core::DiagnosticSink& sink,
                   const Tessellation& tessellation = {});

/// True when buildMesh knows the node type called `typeName`.
bool isSupportedGeometry(std::string_view typeName);

}  // namespace bumpview::geometry
