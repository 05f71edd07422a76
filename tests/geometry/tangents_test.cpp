#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "geometry/tangents.h"
#include "geometry/vector_math.h"
#include "geometry_test_util.h"

namespace bumpview::geometry {
namespace {

using testing::allFinite;
using testing::allOf;
using testing::coordinate;
using testing::describe;
using testing::NodeFactory;

void expectOrthonormalFrames(const MeshData& m) {
    ASSERT_EQ(m.tangents.size(), m.vertexCount());
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
        const glm::vec3 t{m.tangents[v]};
        EXPECT_NEAR(glm::length(t), 1.0f, 1e-5f) << v;
        EXPECT_NEAR(glm::dot(t, m.normals[v]), 0.0f, 1e-5f) << v;
        EXPECT_TRUE(m.tangents[v].w == 1.0f || m.tangents[v].w == -1.0f) << v;
    }
}

/// One quad in the z = 0 plane (normal +Z) with the given texture coordinates at (0,0), (1,0), (1,1), (0,1).
MeshData quad(const glm::vec2 (&uv)[4], glm::vec3 scale = glm::vec3(1.0f)) {
    NodeFactory f;
    nodes::Node& ifs = f.make("IndexedFaceSet");
    ifs.set("coord", &coordinate(f, {glm::vec3(0, 0, 0) * scale, glm::vec3(1, 0, 0) * scale,
                                     glm::vec3(1, 1, 0) * scale, glm::vec3(0, 1, 0) * scale}));
    ifs.set("coordIndex", nodes::MFInt32{0, 1, 2, 3});
    nodes::Node& texCoord = f.make("TextureCoordinate");
    texCoord.set("point", nodes::MFVec2f{uv[0], uv[1], uv[2], uv[3]});
    ifs.set("texCoord", &texCoord);
    core::DiagnosticList diagnostics;
    return buildMesh(ifs, allOf(true), diagnostics);
}

TEST(Tangents, FollowPlusSWithRightHandedness) {
    const glm::vec2 uv[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const MeshData m = quad(uv);
    expectOrthonormalFrames(m);
    for (const glm::vec4& t : m.tangents) EXPECT_EQ(t, glm::vec4(1, 0, 0, 1));
}

TEST(Tangents, MirroredUvsGiveMinusOne) {
    // S runs along −X: T = −X and B = +Y = w·cross(+Z, −X) needs w = −1.
    const glm::vec2 uv[4] = {{1, 0}, {0, 0}, {0, 1}, {1, 1}};
    const MeshData m = quad(uv);
    expectOrthonormalFrames(m);
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
        EXPECT_EQ(m.tangents[v], glm::vec4(-1, 0, 0, -1));
        const glm::vec3 b = m.tangents[v].w * glm::cross(m.normals[v], glm::vec3(m.tangents[v]));
        EXPECT_EQ(b, glm::vec3(0, 1, 0)) << "B follows +T";
    }
}

TEST(Tangents, SkewedQuadGivesTheSameFramesAtAnyScale) {
    // The per-triangle arithmetic is single precision on edges scaled to unit size, so tiny and
    // huge coordinates (whose squared lengths would underflow or overflow a float) give the frames
    // of the unit quad.
    const glm::vec2 uv[4] = {{0.1f, 0.2f}, {0.9f, 0.3f}, {0.8f, 0.7f}, {0.0f, 1.0f}};
    const MeshData unit = quad(uv);
    for (const float scale : {1e-15f, 1e-8f, 1e8f, 1e15f}) {
        SCOPED_TRACE(scale);
        const MeshData m = quad(uv, glm::vec3(scale));
        ASSERT_EQ(m.tangents.size(), unit.tangents.size());
        for (std::size_t v = 0; v < m.vertexCount(); ++v) {
            EXPECT_NEAR(glm::length(glm::vec3(m.tangents[v]) - glm::vec3(unit.tangents[v])), 0.0f, 1e-6f) << v;
            EXPECT_EQ(m.tangents[v].w, unit.tangents[v].w) << v;
        }
    }
}

/// The largest error (radians) of detail::angleFromSineCosine<T> against std::atan2 in double
/// over angles in [0, π] and lengths from 1e-30 to 1e30.
template <class T>
double largestAngleError() {
    double largest = 0.0;
    for (int i = 0; i <= 20000; ++i) {
        const double angle = M_PI * i / 20000.0;
        for (const double length : {1e-30, 1e-3, 1.0, 7.0, 1e30}) {
            const T sine = T(length * std::sin(angle)), cosine = T(length * std::cos(angle));
            const double exact = std::atan2(double(sine), double(cosine));
            largest = std::max(largest, std::abs(double(detail::angleFromSineCosine(sine, cosine)) - exact));
        }
    }
    return largest;
}

TEST(Tangents, AngleWeightsKeepTheirStatedErrorBounds) {
    // spec/geometry.md "Tangent frames": < 3e-8 rad in double, < 1e-6 rad in float.
    EXPECT_LT(largestAngleError<double>(), 3e-8);
    EXPECT_LT(largestAngleError<float>(), 1e-6);
    EXPECT_EQ(detail::angleFromSineCosine(0.0f, 0.0f), 0.0f);
    EXPECT_EQ(detail::angleFromSineCosine(std::numeric_limits<float>::infinity(), 1.0f), 0.0f);
    EXPECT_EQ(detail::angleFromSineCosine(1.0f, std::numeric_limits<float>::quiet_NaN()), 0.0f);
}

TEST(Tangents, RotatedAndSkewedUvsMatchAHandComputedReference) {
    // Triangle P0 = (0,0,0), P1 = (2,0,0), P2 = (0,1,0) with UVs (0,0), (0,1), (-1,0.5):
    // d1 = (0,1), d2 = (-1,0.5), det = 1; ∂P/∂s = (e1·d2.y − e2·d1.y)/det = (2·0.5 − 0, −1, 0) = (1, −1, 0).
    NodeFactory f;
    nodes::Node& set = f.make("IndexedTriangleSet");
    set.set("coord", &coordinate(f, {{0, 0, 0}, {2, 0, 0}, {0, 1, 0}}));
    set.set("index", nodes::MFInt32{0, 1, 2});
    nodes::Node& texCoord = f.make("TextureCoordinate");
    texCoord.set("point", nodes::MFVec2f{{0, 0}, {0, 1}, {-1, 0.5f}});
    set.set("texCoord", &texCoord);
    core::DiagnosticList diagnostics;
    const MeshData m = buildMesh(set, allOf(true), diagnostics);
    expectOrthonormalFrames(m);
    const glm::vec3 expected = glm::normalize(glm::vec3(1, -1, 0));
    for (const glm::vec4& t : m.tangents) {
        EXPECT_NEAR(glm::length(glm::vec3(t) - expected), 0.0f, 1e-6f);
        EXPECT_EQ(t.w, 1.0f);
    }
}

TEST(Tangents, AreAngleWeightedAtSharedVertices) {
    // Vertex 0 is shared by triangle A (90° there, ∂P/∂s = +X) and triangle B
    // (45° there, ∂P/∂s = +Y; its other corners have their own UVs).
    MeshData m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 1, 0}, {0, 1, 0}};
    m.normals.assign(5, glm::vec3(0, 0, 1));
    m.texCoords = {{{0, 0}, {1, 0}, {0, 1}, {1, 1}, {1, 0}}};
    m.indices = {0, 1, 2, 0, 4, 3};
    generateTangentsInto(m, 0);
    const glm::vec3 expected = glm::normalize(glm::vec3(2, 1, 0));  // (π/2)·X + (π/4)·Y
    EXPECT_NEAR(glm::length(glm::vec3(m.tangents[0]) - expected), 0.0f, 1e-6f);
    EXPECT_EQ(m.tangents[0].w, 1.0f);
    EXPECT_EQ(m.tangents[1], glm::vec4(1, 0, 0, 1));
    EXPECT_NEAR(glm::length(glm::vec3(m.tangents[3]) - glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
}

TEST(Tangents, DegenerateUvTrianglesDoNotPoisonSharedVertices) {
    MeshData m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}};
    m.normals.assign(4, glm::vec3(0, 0, 1));
    // Triangle (0,2,3) has d1 = (0,1), d2 = (0,−1): collinear UVs, det = 0.
    m.texCoords = {{{0, 0}, {1, 0}, {0, 1}, {0, -1}}};
    m.indices = {0, 1, 2, 0, 2, 3};
    generateTangentsInto(m, 0);
    EXPECT_EQ(m.tangents[0], glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(m.tangents[3], glm::vec4(1, 0, 0, 1)) << "fallback: the axis least aligned with N";
    EXPECT_EQ(perpendicularTangent(glm::vec3(1, 0, 0)), glm::vec3(0, 1, 0));
    EXPECT_NEAR(glm::dot(perpendicularTangent(glm::normalize(glm::vec3(1, 1, 1))), glm::normalize(glm::vec3(1, 1, 1))),
                0.0f, 1e-6f);
}

TEST(Tangents, SplitVerticesWhereHandednessDiffers) {
    // Two quads sharing an edge; the right one is mirrored in S (a mirrored UV island).
    NodeFactory f;
    nodes::Node& ifs = f.make("IndexedFaceSet");
    ifs.set("coord", &coordinate(f, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}}));
    ifs.set("coordIndex", nodes::MFInt32{0, 1, 4, 3, -1, 1, 2, 5, 4, -1});
    nodes::Node& texCoord = f.make("TextureCoordinate");
    texCoord.set("point", nodes::MFVec2f{{0, 0}, {1, 0}, {0, 0}, {0, 1}, {1, 1}, {0, 1}});
    ifs.set("texCoord", &texCoord);
    ifs.set("creaseAngle", 1.0f);
    core::DiagnosticList diagnostics;
    const MeshData m = buildMesh(ifs, allOf(true), diagnostics);
    expectOrthonormalFrames(m);
    EXPECT_EQ(m.vertexCount(), 8u) << "the shared edge's two vertices are split by handedness";
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const bool right = m.positions[m.indices[t]].x + m.positions[m.indices[t + 1]].x + m.positions[m.indices[t + 2]].x > 3.0f;
        for (int k = 0; k < 3; ++k) {
            const glm::vec4 tangent = m.tangents[m.indices[t + k]];
            EXPECT_EQ(tangent, right ? glm::vec4(-1, 0, 0, -1) : glm::vec4(1, 0, 0, 1));
        }
    }
}

TEST(Tangents, DegenerateInputsGiveFiniteOrthonormalFrames) {
    // Zero-area triangle, collinear UVs, repeated vertices, all in one mesh.
    NodeFactory f;
    nodes::Node& set = f.make("IndexedTriangleSet");
    set.set("coord", &coordinate(f, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}, {0, 0, 5}, {0, 1, 5}, {1, 0, 5}}));
    // 0 1 2: fine; 0 1 3: zero area (collinear points); 0 0 2: repeated vertex; 4 5 6: collinear UVs.
    set.set("index", nodes::MFInt32{0, 1, 2, 0, 1, 3, 0, 0, 2, 4, 5, 6});
    nodes::Node& texCoord = f.make("TextureCoordinate");
    texCoord.set("point", nodes::MFVec2f{{0, 0}, {1, 0}, {0, 1}, {2, 0}, {0, 0}, {0.5f, 0.5f}, {1, 1}});
    set.set("texCoord", &texCoord);
    set.set("normalPerVertex", true);
    core::DiagnosticList diagnostics;
    const MeshData m = buildMesh(set, allOf(true), diagnostics);
    EXPECT_TRUE(allFinite(m));
    expectOrthonormalFrames(m);
    // Vertex 0's frame comes from the good triangle only.
    for (std::size_t v = 0; v < m.vertexCount(); ++v)
        if (m.positions[v] == glm::vec3(0, 0, 0)) {
            EXPECT_NEAR(glm::length(glm::vec3(m.tangents[v]) - glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
        }
}

TEST(Tangents, ExplicitTangentNodeIsUsedAsGiven) {
    NodeFactory f;
    nodes::Node& set = f.make("IndexedTriangleSet");
    set.set("coord", &coordinate(f, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
    set.set("index", nodes::MFInt32{0, 1, 2});
    nodes::Node& tangent = f.make("Tangent");
    tangent.set("vector", nodes::MFVec4f{{0, 1, 0, -1}, {0, 1, 0, -1}, {0, 1, 0, -1}});
    set.set("tangent", &tangent);
    core::DiagnosticList diagnostics;
    const MeshData m = buildMesh(set, allOf(true), diagnostics);
    EXPECT_TRUE(diagnostics.all().empty());
    for (const glm::vec4& t : m.tangents) EXPECT_EQ(t, glm::vec4(0, 1, 0, -1));

    tangent.set("vector", nodes::MFVec4f{{0, 1, 0, -1}});
    const MeshData fallback = buildMesh(set, allOf(true), diagnostics);
    for (const glm::vec4& t : fallback.tangents) EXPECT_EQ(t, glm::vec4(1, 0, 0, 1));
    ASSERT_EQ(diagnostics.all().size(), 1u);
    EXPECT_EQ(describe(diagnostics.all()[0]),
              "1:10: warning: 'IndexedTriangleSet': 2 corners have no valid 'tangent' vector (1 given); the "
              "'Tangent' node is ignored and tangents are generated");
}

TEST(Tangents, UseTheRequestedSetAfterItsTransform) {
    NodeFactory f;
    nodes::Node& set = f.make("IndexedTriangleSet");
    set.set("coord", &coordinate(f, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
    set.set("index", nodes::MFInt32{0, 1, 2});
    nodes::Node& first = f.make("TextureCoordinate");
    first.set("point", nodes::MFVec2f{{0, 0}, {1, 0}, {0, 1}});
    nodes::Node& second = f.make("TextureCoordinate");
    second.set("point", nodes::MFVec2f{{0, 0}, {0, 1}, {1, 0}});  // swapped: S along +Y, mirrored
    nodes::Node& multi = f.make("MultiTextureCoordinate");
    multi.set("texCoord", nodes::MFNode{&first, &second});
    set.set("texCoord", &multi);
    Requirements r = allOf(true);
    r.texCoordSets = 2;
    r.tangentSet = 1;
    core::DiagnosticList diagnostics;
    const MeshData m = buildMesh(set, r, diagnostics);
    ASSERT_EQ(m.texCoords.size(), 2u);
    for (const glm::vec4& t : m.tangents) EXPECT_EQ(t, glm::vec4(0, 1, 0, -1));
    // A 90° rotation of set 1 (S' = T, T' = −S... as a matrix on (s, t, 1)): S' along +X again.
    r.texCoordTransforms = {glm::mat3(1.0f), glm::mat3(glm::vec3(0, 1, 0), glm::vec3(1, 0, 0), glm::vec3(0, 0, 1))};
    const MeshData transformed = buildMesh(set, r, diagnostics);
    for (const glm::vec4& t : transformed.tangents) EXPECT_EQ(t, glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(transformed.texCoords[1][0], glm::vec2(0, 0));
    EXPECT_TRUE(diagnostics.all().empty());
}

// buildMesh's last guard runs inside the tangents' final pass when tangents are made, else
// on its own: both replace the same values, report the same count and find the same bounds.
TEST(Tangents, OverflowingTexCoordsAreReplacedWithOrWithoutTangents) {
    NodeFactory f;
    nodes::Node& set = f.make("IndexedTriangleSet");
    set.set("coord", &coordinate(f, {{0, 0, 0}, {1, 0, 0}, {0, 1, -2}}));
    set.set("index", nodes::MFInt32{0, 1, 2});
    nodes::Node& texCoord = f.make("TextureCoordinate");
    texCoord.set("point", nodes::MFVec2f{{0, 0}, {10, 0}, {0, 10}});
    set.set("texCoord", &texCoord);
    for (const bool tangents : {true, false}) {
        SCOPED_TRACE(tangents);
        Requirements r = allOf(tangents);
        r.texCoordTransforms = {glm::mat3(glm::vec3(1e38f, 0, 0), glm::vec3(0, 1e38f, 0), glm::vec3(0, 0, 1))};
        core::DiagnosticList diagnostics;
        const MeshData m = buildMesh(set, r, diagnostics);
        EXPECT_TRUE(allFinite(m));
        EXPECT_EQ(m.tangents.size(), tangents ? 3u : 0u);
        ASSERT_EQ(m.texCoords.size(), 1u);
        EXPECT_EQ(m.texCoords[0][1], glm::vec2(0, 0));  // (1e39, 0): both replaced as one value
        EXPECT_EQ(m.boundsMin, glm::vec3(0, 0, -2));
        EXPECT_EQ(m.boundsMax, glm::vec3(1, 1, 0));
        ASSERT_EQ(diagnostics.all().size(), 1u);
        EXPECT_NE(describe(diagnostics.all()[0]).find("2 vertex values overflowed to non-finite numbers and were replaced"),
                  std::string::npos)
            << describe(diagnostics.all()[0]);
    }
}

TEST(Tangents, SphereFramesAreOrthonormalEverywhere) {
    NodeFactory f;
    core::DiagnosticList diagnostics;
    const MeshData m = buildMesh(f.make("Sphere"), allOf(true), diagnostics);
    expectOrthonormalFrames(m);
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
        EXPECT_EQ(m.tangents[v].w, 1.0f);
        const glm::vec3 p = m.positions[v];
        if (std::abs(p.y) > 0.99f) continue;
        // ∂P/∂s runs around the Y axis, counter-clockwise from above: (−cos φ, 0, sin φ) ∝ (−z, 0, x)·(−1).
        const glm::vec3 around = glm::normalize(glm::vec3(-p.z, 0, p.x)) * -1.0f;
        EXPECT_GT(glm::dot(glm::vec3(m.tangents[v]), around), 0.99f) << v;
    }
}

}  // namespace
}  // namespace bumpview::geometry
