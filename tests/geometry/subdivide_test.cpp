#include <cmath>
#include <map>
#include <tuple>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "geometry/mesh.h"
#include "geometry/subdivide.h"

namespace bumpview::geometry {
namespace {

// A 4 × 2 quad as two triangles sharing the diagonal 0–2, texture coordinates 0..2 × 0..1
// (two object units per texture unit), normals +Z, tangents +X.
MeshData quad() {
    MeshData mesh;
    mesh.positions = {{0, 0, 0}, {4, 0, 0}, {4, 2, 0}, {0, 2, 0}};
    mesh.normals.assign(4, glm::vec3{0, 0, 1});
    mesh.tangents.assign(4, glm::vec4{1, 0, 0, 1});
    mesh.colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 1, 1}};
    mesh.texCoords = {{{0, 0}, {2, 0}, {2, 1}, {0, 1}}};
    mesh.indices = {0, 1, 2, 0, 2, 3};
    return mesh;
}

float longestTexCoordEdge(const MeshData& mesh) {
    float longest = 0.0f;
    const auto& uv = mesh.texCoords[0];
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3)
        for (int e = 0; e < 3; ++e)
            longest = std::max(longest, glm::length(uv[mesh.indices[t + e]] - uv[mesh.indices[t + (e + 1) % 3]]));
    return longest;
}

TEST(Subdivide, SplitsUntilNoEdgeIsLongerThanTheLimitAndKeepsTheWinding) {
    MeshData mesh = quad();
    subdivideForTexCoordLengthInto(mesh, 0, 0.25f, 1u << 20);
    // The diagonal is sqrt(5) ≈ 2.236 long: n = 9, 2 · 81 triangles.
    EXPECT_EQ(mesh.triangleCount(), 2u * 81u);
    EXPECT_LE(longestTexCoordEdge(mesh), 0.25f);
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const glm::vec3 a = mesh.positions[mesh.indices[t]], b = mesh.positions[mesh.indices[t + 1]],
                        c = mesh.positions[mesh.indices[t + 2]];
        EXPECT_GT(glm::cross(b - a, c - a).z, 0.0f) << "triangle " << t / 3 << " flipped or degenerate";
    }
}

TEST(Subdivide, InterpolatesEveryAttributeLinearly) {
    MeshData mesh = quad();
    subdivideForTexCoordLengthInto(mesh, 0, 0.5f, 1u << 20);
    ASSERT_GT(mesh.triangleCount(), 2u);
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        const glm::vec3 p = mesh.positions[v];
        // Texture coordinates are positions / 2 on this quad; colours blend the corners.
        EXPECT_NEAR(mesh.texCoords[0][v].x, p.x / 2.0f, 1e-5f);
        EXPECT_NEAR(mesh.texCoords[0][v].y, p.y / 2.0f, 1e-5f);
        EXPECT_NEAR(glm::length(mesh.normals[v] - glm::vec3{0, 0, 1}), 0.0f, 1e-6f);
        EXPECT_NEAR(glm::length(mesh.tangents[v] - glm::vec4{1, 0, 0, 1}), 0.0f, 1e-6f);
        EXPECT_NEAR(mesh.colors[v].a, 1.0f, 1e-6f);
        EXPECT_GE(glm::min(glm::min(mesh.colors[v].r, mesh.colors[v].g), mesh.colors[v].b), -1e-6f);
    }
}

TEST(Subdivide, SharedEdgeVerticesAreBitIdenticalInBothTriangles) {
    MeshData mesh = quad();
    subdivideForTexCoordLengthInto(mesh, 0, 0.3f, 1u << 20);
    // Points on the diagonal x = 2y appear once per triangle: the same bits both times.
    std::map<std::tuple<float, float, float>, int> onDiagonal;
    for (const glm::vec3& p : mesh.positions)
        if (std::abs(p.x - 2.0f * p.y) < 1e-4f) ++onDiagonal[{p.x, p.y, p.z}];
    ASSERT_FALSE(onDiagonal.empty());
    for (const auto& [point, count] : onDiagonal) {
        const auto [x, y, z] = point;
        EXPECT_EQ(count, 2) << x << " " << y << " " << z;
    }
}

TEST(Subdivide, StaysWithinTheTriangleBudget) {
    MeshData mesh = quad();
    subdivideForTexCoordLengthInto(mesh, 0, 0.001f, 200);
    // 2 triangles, at most 200: n = floor(sqrt(100)) = 10.
    EXPECT_EQ(mesh.triangleCount(), 200u);
}

TEST(Subdivide, LeavesShortMeshesLinesAndMissingSetsAlone) {
    MeshData mesh = quad();
    subdivideForTexCoordLengthInto(mesh, 0, 3.0f, 1u << 20);
    EXPECT_EQ(mesh.triangleCount(), 2u);
    subdivideForTexCoordLengthInto(mesh, 1, 0.1f, 1u << 20);
    EXPECT_EQ(mesh.triangleCount(), 2u);
    MeshData lines = quad();
    lines.primitive = Primitive::Lines;
    subdivideForTexCoordLengthInto(lines, 0, 0.1f, 1u << 20);
    EXPECT_EQ(lines.indices.size(), 6u);
}

TEST(Subdivide, TangentLengthIsTheObjectUnitsPerTextureUnitAtEachVertex) {
    MeshData mesh = quad();
    // Stretch the second triangle's texture coordinates: its own vertex 3 moves to (0, 2).
    mesh.texCoords[0][3] = {0, 2};
    scaleTangentsByTexCoordDensityInto(mesh, 0);
    EXPECT_NEAR(glm::length(glm::vec3{mesh.tangents[1]}), 2.0f, 1e-5f);  // first triangle only
    // Vertex 3 is used only by triangle (0, 2, 3): object area 4, texture area 2.
    EXPECT_NEAR(glm::length(glm::vec3{mesh.tangents[3]}), std::sqrt(2.0f), 1e-5f);
    // Vertices 0 and 2 are shared: the object-area-weighted mean (equal areas) of 2 and sqrt(2).
    EXPECT_NEAR(glm::length(glm::vec3{mesh.tangents[0]}), 0.5f * (2.0f + std::sqrt(2.0f)), 1e-5f);
    for (const glm::vec4& t : mesh.tangents) {
        EXPECT_EQ(t.w, 1.0f);
        EXPECT_NEAR(glm::normalize(glm::vec3{t}).x, 1.0f, 1e-6f);
    }
}

}  // namespace
}  // namespace bumpview::geometry
