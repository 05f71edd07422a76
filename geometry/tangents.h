#pragma once

#include <cstddef>
#include <functional>

#include <glm/vec3.hpp>

#include "geometry/mesh.h"

namespace bumpview::geometry {

/// Fills mesh.tangents (xyz unit and perpendicular to the normal, w = ±1 with
/// B = w·cross(N, T)) from texture-coordinate set `set`, MikkTSpace-style:
/// per-triangle ∂P/∂s projected onto each corner's normal plane, angle-weighted
/// per vertex, vertices split where triangles disagree on handedness.
/// Degenerate triangles or UVs contribute nothing; a vertex left without a
/// direction gets perpendicularTangent(N). See spec/geometry.md.
/// Expects: triangles, normals.size() == positions.size(), set < texCoords.size().
void generateTangentsInto(MeshData& mesh, std::size_t set);

/// Called on each thread for a range [begin, end) of vertices whose tangents are final,
/// while they are still in cache; `part` numbers the range (0 ≤ part <
/// detail::partCount(mesh.positions.size())).
using FinishedVertices = std::function<void(std::size_t part, std::size_t begin, std::size_t end)>;
/// As above, and then `finished` for every vertex range: buildMesh's last guard rides on
/// the tangents' final pass instead of reading the arrays once more.
void generateTangentsInto(MeshData& mesh, std::size_t set, const FinishedVertices& finished);

/// A unit vector perpendicular to the unit vector n: the world axis least
/// aligned with n (ties: X, then Y, then Z), made orthogonal to n.
glm::vec3 perpendicularTangent(glm::vec3 n);

}  // namespace bumpview::geometry
