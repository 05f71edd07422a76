#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "geometry_test_util.h"

namespace bumpview::geometry {
namespace {

using testing::allFinite;
using testing::allOf;
using testing::NodeFactory;

TEST(Box, HasTwelveTrianglesWithOutwardNormals) {
    NodeFactory f;
    nodes::Node& box = f.make("Box");
    box.set("size", glm::vec3{2.0f, 4.0f, 6.0f});
    core::DiagnosticList diagnostics;
    const MeshData m = buildMesh(box, allOf(), diagnostics);
    EXPECT_TRUE(diagnostics.all().empty());
    EXPECT_EQ(m.triangleCount(), 12u);
    EXPECT_EQ(m.vertexCount(), 24u);
    EXPECT_EQ(testing::trianglesFacingAgainstNormals(m), 0u);
    EXPECT_EQ(m.boundsMin, glm::vec3(-1.0f, -2.0f, -3.0f));
    EXPECT_EQ(m.boundsMax, glm::vec3(1.0f, 2.0f, 3.0f));
    EXPECT_TRUE(m.solid);
    EXPECT_DOUBLE_EQ(testing::area(m), 2.0 * (2 * 4 + 4 * 6 + 2 * 6));
}

TEST(Box, MapsTheTextureUprightOnEachFace) {
    NodeFactory f;
    core::DiagnosticList diagnostics;
    const MeshData m = buildMesh(f.make("Box"), allOf(), diagnostics);
    ASSERT_EQ(m.texCoords.size(), 1u);
    // Per face: where (0,0) and (1,1) land (ISO/IEC 19775-1 §13.3.1).
    struct Expect {
        glm::vec3 normal, at00, at11;
    };
    const Expect kFaces[] = {
        {{0, 0, 1}, {-1, -1, 1}, {1, 1, 1}},     // front: S → +X
        {{0, 0, -1}, {1, -1, -1}, {-1, 1, -1}},  // back: S → −X
        {{1, 0, 0}, {1, -1, 1}, {1, 1, -1}},     // right: S → −Z
        {{-1, 0, 0}, {-1, -1, -1}, {-1, 1, 1}},  // left: S → +Z
        {{0, 1, 0}, {-1, 1, 1}, {1, 1, -1}},     // top: T → −Z
        {{0, -1, 0}, {-1, -1, -1}, {1, -1, 1}},  // bottom: T → +Z
    };
    for (const Expect& e : kFaces) {
        SCOPED_TRACE(e.normal.x + 2 * e.normal.y + 3 * e.normal.z);
        int found = 0;
        for (std::size_t v = 0; v < m.vertexCount(); ++v) {
            if (m.normals[v] != e.normal) continue;
            const glm::vec2 uv = m.texCoords[0][v];
            if (uv == glm::vec2(0, 0)) {
                EXPECT_EQ(m.positions[v], e.at00);
                ++found;
            }
            if (uv == glm::vec2(1, 1)) {
                EXPECT_EQ(m.positions[v], e.at11);
                ++found;
            }
        }
        EXPECT_EQ(found, 2);
    }
}

TEST(Sphere, NormalsArePositionOverRadius) {
    NodeFactory f;
    nodes::Node& sphere = f.make("Sphere");
    sphere.set("radius", 2.5f);
    core::DiagnosticList diagnostics;
    Tessellation t;
    t.sphereSlices = 32;
    t.sphereStacks = 16;
    const MeshData m = buildMesh(sphere, allOf(), diagnostics, t);
    EXPECT_EQ(m.triangleCount(), 2u * 32u * 15u);
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
        const glm::vec3 expected = m.positions[v] / 2.5f;
        EXPECT_NEAR(glm::length(m.normals[v] - expected), 0.0f, 1e-5f) << v;
        EXPECT_NEAR(glm::length(m.positions[v]), 2.5f, 1e-5f);
    }
    EXPECT_EQ(testing::trianglesFacingAgainstNormals(m), 0u);
}

TEST(Sphere, TextureSeamIsAtTheBackAndSGrowsCounterClockwiseFromAbove) {
    NodeFactory f;
    core::DiagnosticList diagnostics;
    const MeshData m = buildMesh(f.make("Sphere"), allOf(), diagnostics);
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
        const glm::vec2 uv = m.texCoords[0][v];
        const glm::vec3 p = m.positions[v];
        EXPECT_NEAR(uv.y, (std::asin(std::clamp(p.y, -1.0f, 1.0f)) / std::numbers::pi_v<float>) + 0.5f, 1e-5f);
        if (std::abs(p.y) > 0.999f) continue;
        // s = 0 at −Z, 0.25 at −X, 0.5 at +Z, 0.75 at +X.
        const float r = std::sqrt(p.x * p.x + p.z * p.z);
        EXPECT_NEAR(p.x / r, -std::sin(2.0f * std::numbers::pi_v<float> * uv.x), 1e-4f);
        EXPECT_NEAR(p.z / r, -std::cos(2.0f * std::numbers::pi_v<float> * uv.x), 1e-4f);
    }
}

TEST(Cylinder, PartsFollowTheirFlags) {
    NodeFactory f;
    core::DiagnosticList diagnostics;
    Tessellation t;
    t.circleSlices = 20;
    nodes::Node& c = f.make("Cylinder");
    EXPECT_EQ(buildMesh(c, allOf(), diagnostics, t).triangleCount(), 4u * 20u);
    c.set("top", false);
    EXPECT_EQ(buildMesh(c, allOf(), diagnostics, t).triangleCount(), 3u * 20u);
    c.set("side", false);
    const MeshData bottomOnly = buildMesh(c, allOf(), diagnostics, t);
    EXPECT_EQ(bottomOnly.triangleCount(), 20u);
    for (const glm::vec3& n : bottomOnly.normals) EXPECT_EQ(n, glm::vec3(0, -1, 0));
    EXPECT_TRUE(diagnostics.all().empty());
}

TEST(Cylinder, CapsAreUprightWhenTiltedTowardTheViewer) {
    NodeFactory f;
    core::DiagnosticList diagnostics;
    nodes::Node& c = f.make("Cylinder");
    c.set("side", false);
    const MeshData m = buildMesh(c, allOf(), diagnostics);
    EXPECT_EQ(testing::trianglesFacingAgainstNormals(m), 0u);
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
        const glm::vec3 p = m.positions[v];
        const glm::vec2 uv = m.texCoords[0][v];
        EXPECT_NEAR(uv.x, 0.5f + 0.5f * p.x, 1e-6f);
        // Top: T grows toward −Z; bottom: toward +Z.
        EXPECT_NEAR(uv.y, p.y > 0.0f ? 0.5f - 0.5f * p.z : 0.5f + 0.5f * p.z, 1e-6f);
    }
}

TEST(Cone, HasSideAndBottomWithOutwardNormals) {
    NodeFactory f;
    core::DiagnosticList diagnostics;
    Tessellation t;
    t.circleSlices = 16;
    t.coneStacks = 4;
    nodes::Node& cone = f.make("Cone");
    const MeshData m = buildMesh(cone, allOf(), diagnostics, t);
    EXPECT_EQ(m.triangleCount(), 16u * (2u * 4u - 1u) + 16u);
    EXPECT_EQ(testing::trianglesFacingAgainstNormals(m), 0u);
    // Side normal of a cone of radius 1, height 2: (2·radial + 1·Y) / √5.
    for (std::size_t v = 0; v < m.vertexCount(); ++v)
        if (m.normals[v].y > 0.0f) {
            EXPECT_NEAR(m.normals[v].y, 1.0f / std::sqrt(5.0f), 1e-5f);
        }
    cone.set("bottom", false);
    EXPECT_EQ(buildMesh(cone, allOf(), diagnostics, t).triangleCount(), 16u * 7u);
    cone.set("side", false);
    EXPECT_EQ(buildMesh(cone, allOf(), diagnostics, t).triangleCount(), 0u);
}

TEST(Primitives, NonPositiveSizesWarnAtTheNodeAndDrawNothing) {
    NodeFactory f;
    core::DiagnosticList diagnostics;
    nodes::Node& sphere = f.make("Sphere");
    sphere.set("radius", -1.0f);
    const MeshData m = buildMesh(sphere, allOf(), diagnostics);
    EXPECT_EQ(m.vertexCount(), 0u);
    ASSERT_EQ(diagnostics.all().size(), 1u);
    EXPECT_EQ(testing::describe(diagnostics.all()[0]),
              "1:10: warning: 'Sphere': 'radius' must be positive and finite, found -1; nothing is drawn");
}

TEST(Primitives, ComputeOnlyWhatIsRequired) {
    NodeFactory f;
    core::DiagnosticList diagnostics;
    Requirements r;
    r.normals = false;
    r.texCoordSets = 0;
    const MeshData m = buildMesh(f.make("Sphere"), r, diagnostics);
    EXPECT_GT(m.vertexCount(), 0u);
    EXPECT_TRUE(m.normals.empty());
    EXPECT_TRUE(m.texCoords.empty());
    EXPECT_TRUE(m.tangents.empty());
    EXPECT_TRUE(m.colors.empty());
    r.tangents = true;
    const MeshData withTangents = buildMesh(f.make("Sphere"), r, diagnostics);
    EXPECT_EQ(withTangents.tangents.size(), withTangents.vertexCount());
    EXPECT_TRUE(withTangents.normals.empty());
    EXPECT_TRUE(withTangents.texCoords.empty());
    EXPECT_TRUE(allFinite(withTangents));
}

}  // namespace
}  // namespace bumpview::geometry
