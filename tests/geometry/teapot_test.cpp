#include <cmath>
#include <cstdint>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "geometry_test_util.h"
#include "scene/world_view.h"

namespace bumpview::geometry {
namespace {

using testing::allFinite;
using testing::allOf;
using testing::NodeFactory;

/// The vertex with the largest dot(position, direction).
std::size_t extremeVertex(const MeshData& m, glm::vec3 direction) {
    std::size_t best = 0;
    for (std::size_t v = 1; v < m.vertexCount(); ++v)
        if (glm::dot(m.positions[v], direction) > glm::dot(m.positions[best], direction)) best = v;
    return best;
}

TEST(Teapot, HasTheSpecifiedTriangleCountAndFiniteUnitNormals) {
    NodeFactory f;
    core::DiagnosticList diagnostics;
    const MeshData m = buildMesh(f.make("Teapot"), allOf(true), diagnostics);
    EXPECT_TRUE(diagnostics.all().empty());
    EXPECT_EQ(m.triangleCount(), 4032u);  // spec/geometry.md: 32 · 128 − 8 · 8
    // Points merge only where position, normal and texture coordinate agree (the poles, some
    // seams); tangents split vertices where the default mapping mirrors.
    const MeshData withoutTangents = buildMesh(f.make("Teapot"), allOf(), diagnostics);
    EXPECT_LE(withoutTangents.vertexCount(), 2592u);
    EXPECT_GE(m.vertexCount(), withoutTangents.vertexCount());
    EXPECT_TRUE(m.solid);
    EXPECT_TRUE(allFinite(m));
    ASSERT_EQ(m.normals.size(), m.vertexCount());
    ASSERT_EQ(m.tangents.size(), m.vertexCount());
    for (const glm::vec3& n : m.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
    // No triangle has two equal corners (the collapsed patch edges are left out).
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
        EXPECT_FALSE(a == b || b == c || a == c) << "triangle " << t / 3;
    }
}

TEST(Teapot, BoundsAreSizeTimesTheTeapotsProportionsAndMatchTheScenesBounds) {
    NodeFactory f;
    for (const glm::vec3 size : {glm::vec3{3.0f}, glm::vec3{1.0f, 2.0f, 0.5f}}) {
        SCOPED_TRACE(size.y);
        nodes::Node& teapot = f.make("Teapot");
        if (size != glm::vec3{3.0f}) teapot.set("size", size);
        core::DiagnosticList diagnostics;
        const MeshData m = buildMesh(teapot, allOf(), diagnostics);
        EXPECT_TRUE(diagnostics.all().empty());
        // Castle: the longest side (X) is size.x; Y (height 3.15) and Z (depth 4) are smaller.
        const glm::vec3 extent = m.boundsMax - m.boundsMin;
        EXPECT_NEAR(extent.x, size.x, 1e-5f * size.x);
        EXPECT_NEAR(extent.y, size.y * 3.15f / 6.43315f, 1e-4f * size.x);
        EXPECT_NEAR(extent.z, size.z * 4.0f / 6.43315f, 1e-4f * size.x);
        for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(m.boundsMin[axis] + m.boundsMax[axis], 0.0f, 1e-5f);
        const scene::Bounds fromFields = scene::geometryBounds(teapot);
        for (int axis = 0; axis < 3; ++axis) {
            EXPECT_NEAR(fromFields.min[axis], m.boundsMin[axis], 1e-4f * size.x) << axis;
            EXPECT_NEAR(fromFields.max[axis], m.boundsMax[axis], 1e-4f * size.x) << axis;
        }
    }
}

TEST(Teapot, NormalsPointOutwardAndTrianglesFaceThem) {
    NodeFactory f;
    core::DiagnosticList diagnostics;
    const MeshData m = buildMesh(f.make("Teapot"), allOf(), diagnostics);
    EXPECT_EQ(testing::trianglesFacingAgainstNormals(m), 0u);
    // Knob top and bottom centre (the collapsed edges): straight up and down, no NaN.
    const std::size_t top = extremeVertex(m, {0, 1, 0}), bottom = extremeVertex(m, {0, -1, 0});
    EXPECT_GT(m.normals[top].y, 0.999f);
    EXPECT_LT(m.normals[bottom].y, -0.99f);
    // The handle's outer side (−X), the body's front (+Z) and back (−Z).
    EXPECT_LT(m.normals[extremeVertex(m, {-1, 0, 0})].x, -0.9f);
    EXPECT_GT(m.normals[extremeVertex(m, {0, 0, 1})].z, 0.9f);
    EXPECT_LT(m.normals[extremeVertex(m, {0, 0, -1})].z, -0.9f);
    // Body points (away from the spout and handle, |x| and |z| within the body) point away
    // from the Y axis.
    std::size_t body = 0;
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
        const glm::vec3 p = m.positions[v];
        const float radius = std::hypot(p.x, p.z);
        if (std::abs(p.y) > 0.2f || radius < 0.8f || std::abs(p.z) < 0.3f) continue;
        ++body;
        EXPECT_GT(glm::dot(glm::vec2(m.normals[v].x, m.normals[v].z), glm::vec2(p.x, p.z)), 0.0f) << v;
    }
    EXPECT_GT(body, 50u);
}

TEST(Teapot, PatchSeamsMeetWithoutGapsExceptWhereNewellsSurfaceIsOpen) {
    // Edges used by one triangle only are the surface's boundary: the lid's rim and the body's
    // rim (the lid rests in the body with a gap), the spout's mouth and the three ends where
    // spout and handle pass into the body. Everything else is shared by two triangles once
    // points are welded.
    NodeFactory f;
    core::DiagnosticList diagnostics;
    const MeshData m = buildMesh(f.make("Teapot"), allOf(), diagnostics);
    // Patches evaluate a shared edge in their own parameter direction, so seam points may differ
    // in the last bit: weld on a 1e-5 grid.
    std::map<std::tuple<long, long, long>, std::uint32_t> welded;
    std::vector<std::uint32_t> point(m.vertexCount());
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
        const glm::vec3 q = m.positions[v] * 1e5f;
        const auto key = std::make_tuple(std::lround(q.x), std::lround(q.y), std::lround(q.z));
        point[v] = welded.emplace(key, static_cast<std::uint32_t>(welded.size())).first->second;
    }
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
    for (std::size_t t = 0; t < m.indices.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = point[m.indices[t + k]], b = point[m.indices[t + (k + 1) % 3]];
            ++uses[{std::min(a, b), std::max(a, b)}];
        }
    std::size_t boundary = 0, overused = 0;
    for (const auto& [edge, count] : uses) {
        boundary += count == 1;
        overused += count > 2;
    }
    EXPECT_EQ(overused, 0u);
    // 8 segments per patch edge: lid rim 4 patches, body rim 4 (the inner lip), spout mouth 2,
    // spout base 2, the handle's two ends 2 each.
    EXPECT_EQ(boundary, std::size_t{8} * (4 + 4 + 2 + 2 + 4));
}

TEST(Teapot, TextureCoordinatesAreTheIndexedFaceSetDefault) {
    NodeFactory f;
    core::DiagnosticList diagnostics;
    const MeshData m = buildMesh(f.make("Teapot"), allOf(), diagnostics);
    ASSERT_EQ(m.texCoords.size(), 1u);
    // S along X (the longest side) from 0 to 1, T along Z (the second longest) over 4 / 6.433.
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
        const glm::vec3 p = m.positions[v];
        EXPECT_NEAR(m.texCoords[0][v].s, (p.x - m.boundsMin.x) / 3.0f, 1e-5f);
        EXPECT_NEAR(m.texCoords[0][v].t, (p.z - m.boundsMin.z) / 3.0f, 1e-5f);
    }
}

TEST(Teapot, BadSizeOrManifoldWarnsAtTheNode) {
    NodeFactory f;
    nodes::Node& flat = f.make("Teapot");
    flat.set("size", glm::vec3{3.0f, 0.0f, 3.0f});
    core::DiagnosticList diagnostics;
    EXPECT_EQ(buildMesh(flat, allOf(), diagnostics).triangleCount(), 0u);
    nodes::Node& closed = f.make("Teapot");
    closed.set("manifold", true);
    EXPECT_EQ(buildMesh(closed, allOf(), diagnostics).triangleCount(), 4032u);
    ASSERT_EQ(diagnostics.all().size(), 2u);
    EXPECT_EQ(testing::describe(diagnostics.all()[0]),
              "1:" + std::to_string(flat.loc().offset) +
                  ": warning: 'Teapot': 'size.y' must be positive and finite, found 0; nothing is drawn");
    EXPECT_EQ(testing::describe(diagnostics.all()[1]),
              "1:" + std::to_string(closed.loc().offset) +
                  ": warning: 'Teapot': 'manifold' TRUE is not supported; the open patch surface is drawn");
}

}  // namespace
}  // namespace bumpview::geometry
