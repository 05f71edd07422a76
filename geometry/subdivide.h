#pragma once

#include <cstddef>

#include "geometry/mesh.h"

namespace bumpview::geometry {

/// Sets every tangent's length (xyz; w stays the handedness) to the object units per
/// texture unit around its vertex in set `set`: the object-area-weighted mean of
/// sqrt(object area / texture area) over the triangles that use the vertex; 1 where none
/// has texture area. A per-vertex value, so every triangle sharing the vertex agrees
/// (the displace technique's depth scale). No tangents or no such set: unchanged.
void scaleTangentsByTexCoordDensityInto(MeshData& mesh, std::size_t set);

/// Splits every triangle of `mesh` into n² smaller ones (a regular lattice, the same n
/// for the whole mesh, so neighbours split their shared edge alike and no T-junction
/// appears) with the smallest n for which no edge spans more than `maxLength` in
/// texture-coordinate set `set`, but never so many that the mesh exceeds `maxTriangles`.
/// Every attribute is interpolated linearly (normals renormalised, tangent directions
/// renormalised to their interpolated length). Vertices on a shared edge are computed from that edge's two ends only,
/// with the same weights, so both triangles get bit-identical values.
/// Line, point and empty meshes, a missing set and maxLength <= 0 leave `mesh` as it is.
/// Used for the tessellation patches of the displace technique (spec/techniques.md).
void subdivideForTexCoordLengthInto(MeshData& mesh, std::size_t set, float maxLength, std::size_t maxTriangles);

}  // namespace bumpview::geometry
