#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace bumpview::geometry {

/// The sweep axis of a triangle list: the axis (0 x, 1 y, 2 z) along which the centroids of
/// consecutive triangles move the most in total; the first on ties, 0 with fewer than two
/// triangles. For a grid listed row by row it is the row direction.
/// Expects: indices.size() % 3 == 0, every index below positions.size().
int sweepAxis(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& indices);

/// The triangles of `indices` in bands: the extent of `positions` along `axis` is cut into
/// `bandCount` equal slabs, and the triangles are listed slab by slab (the slab of their
/// centroid), in their original order within a slab. Each triangle keeps its vertices in the same order (same
/// winding, same provoking vertex). A grid listed row by row becomes columns of
/// rows, each a band of bandCount-th of a row wide, so a small vertex cache sees a
/// vertex again in the next row (spec/rendering.md "Triangle order"). Linear time.
/// Expects: indices.size() % 3 == 0, every index below positions.size(), 0 <= axis < 3,
/// bandCount >= 1.
std::vector<std::uint32_t> bandedTriangleOrder(const std::vector<glm::vec3>& positions,
                                               const std::vector<std::uint32_t>& indices, int axis,
                                               std::size_t bandCount);

}  // namespace bumpview::geometry
