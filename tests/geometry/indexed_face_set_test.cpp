#include <cmath>
#include <numbers>
#include <set>

#include <gtest/gtest.h>

#include "geometry/triangulate.h"
#include "geometry_test_util.h"

namespace bumpview::geometry {
namespace {

using testing::allFinite;
using testing::allOf;
using testing::coordinate;
using testing::describe;
using testing::NodeFactory;

// A unit cube as six quads, outward CCW.
const nodes::MFVec3f kCubePoints = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                    {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
const nodes::MFInt32 kCubeFaces = {0, 3, 2, 1, -1, 4, 5, 6, 7, -1, 0, 1, 5, 4, -1,
                                   2, 3, 7, 6, -1, 1, 2, 6, 5, -1, 0, 4, 7, 3, -1};

nodes::Node& cube(NodeFactory& f) {
    nodes::Node& ifs = f.make("IndexedFaceSet");
    ifs.set("coord", &coordinate(f, kCubePoints));
    ifs.set("coordIndex", kCubeFaces);
    return ifs;
}

TEST(IndexedFaceSet, CubeHasTwelveTrianglesFacingOut) {
    NodeFactory f;
    core::DiagnosticList diagnostics;
    const MeshData m = buildMesh(cube(f), allOf(), diagnostics);
    EXPECT_TRUE(diagnostics.all().empty());
    EXPECT_EQ(m.triangleCount(), 12u);
    EXPECT_EQ(testing::trianglesFacingAgainstNormals(m), 0u);
    EXPECT_DOUBLE_EQ(testing::area(m), 6.0);
}

TEST(IndexedFaceSet, CreaseAngleBelowNinetyDegreesSplitsEveryCorner) {
    NodeFactory f;
    core::DiagnosticList diagnostics;
    nodes::Node& ifs = cube(f);
    ifs.set("creaseAngle", 1.5f);  // < 90°: every cube edge is a crease
    const MeshData sharp = buildMesh(ifs, allOf(), diagnostics);
    EXPECT_EQ(sharp.vertexCount(), 24u);
    for (std::size_t v = 0; v < sharp.vertexCount(); ++v) {
        const glm::vec3 n = sharp.normals[v];
        EXPECT_EQ(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f) << "axis-aligned face normal";
    }
}

TEST(IndexedFaceSet, CreaseAngleAboveNinetyDegreesSmoothsCorners) {
    NodeFactory f;
    core::DiagnosticList diagnostics;
    nodes::Node& ifs = cube(f);
    ifs.set("creaseAngle", 1.6f);
    Requirements r = allOf();
    r.texCoordSets = 0;  // texture coordinates would split the corners again
    const MeshData smooth = buildMesh(ifs, r, diagnostics);
    EXPECT_EQ(smooth.vertexCount(), 8u);
    for (std::size_t v = 0; v < smooth.vertexCount(); ++v) {
        // Every corner sees three faces at 90°, equally weighted: the diagonal.
        const glm::vec3 expected = glm::normalize(smooth.positions[v] - glm::vec3(0.5f));
        EXPECT_NEAR(glm::length(smooth.normals[v] - expected), 0.0f, 1e-6f);
    }
}

TEST(IndexedFaceSet, CreaseSmoothingNeverMixesAcrossACrease) {
    // A strip of three quads folded by 30° and then 80°: with creaseAngle 0.7
    // (40°), the middle vertices on the first fold are smoothed, those on the
    // second fold are split, and no normal there mixes in the other side.
    NodeFactory f;
    const float a1 = 30.0f * std::numbers::pi_v<float> / 180.0f;
    const float a2 = 110.0f * std::numbers::pi_v<float> / 180.0f;
    const glm::vec3 p2{1 + std::cos(a1), std::sin(a1), 0};
    const glm::vec3 p3 = p2 + glm::vec3{std::cos(a2), std::sin(a2), 0};
    nodes::Node& ifs = f.make("IndexedFaceSet");
    ifs.set("coord", &coordinate(f, {{0, 0, 0}, {1, 0, 0}, p2, p3, {0, 0, -1}, {1, 0, -1}, p2 + glm::vec3(0, 0, -1),
                                     p3 + glm::vec3(0, 0, -1)}));
    ifs.set("coordIndex", nodes::MFInt32{0, 1, 5, 4, -1, 1, 2, 6, 5, -1, 2, 3, 7, 6, -1});
    ifs.set("creaseAngle", 0.7f);
    Requirements r = allOf();
    r.texCoordSets = 0;
    core::DiagnosticList diagnostics;
    const MeshData m = buildMesh(ifs, r, diagnostics);
    const glm::vec3 n1{0, 1, 0};
    const glm::vec3 n2{-std::sin(a1), std::cos(a1), 0};
    const glm::vec3 n3{-std::sin(a2), std::cos(a2), 0};
    std::size_t onSecondFold = 0;
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
        if (glm::length(glm::vec3(m.positions[v].x, m.positions[v].y, 0) - p2) > 1e-5f) continue;
        ++onSecondFold;
        const glm::vec3 n = m.normals[v];
        EXPECT_TRUE(glm::length(n - n2) < 1e-5f || glm::length(n - n3) < 1e-5f) << n.x << " " << n.y;
    }
    EXPECT_EQ(onSecondFold, 4u);  // two points, each split in two
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
        if (m.positions[v].x != 1.0f || m.positions[v].y != 0.0f) continue;
        EXPECT_NEAR(glm::length(m.normals[v] - glm::normalize(n1 + n2)), 0.0f, 1e-5f);
    }
}

TEST(IndexedFaceSet, ConcavePolygonKeepsItsAreaAndStaysInside) {
    // An L-shaped hexagon and a comb with several notches, convex FALSE.
    const std::vector<nodes::MFVec3f> shapes = {
        {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}},
        {{0, 0, 0}, {5, 0, 0}, {5, 3, 0}, {4, 3, 0}, {4, 1, 0}, {3, 1, 0}, {3, 3, 0}, {2, 3, 0}, {2, 1, 0},
         {1, 1, 0}, {1, 3, 0}, {0, 3, 0}},
    };
    const double areas[] = {3.0, 5.0 + 3 * 2.0};
    for (std::size_t s = 0; s < shapes.size(); ++s) {
        SCOPED_TRACE(s);
        NodeFactory f;
        nodes::Node& ifs = f.make("IndexedFaceSet");
        ifs.set("coord", &coordinate(f, shapes[s]));
        nodes::MFInt32 index;
        for (std::size_t i = 0; i < shapes[s].size(); ++i) index.push_back(static_cast<std::int32_t>(i));
        ifs.set("coordIndex", index);
        ifs.set("convex", false);
        core::DiagnosticList diagnostics;
        const MeshData m = buildMesh(ifs, allOf(), diagnostics);
        EXPECT_EQ(m.triangleCount(), shapes[s].size() - 2);
        EXPECT_NEAR(testing::area(m), areas[s], 1e-9);
        EXPECT_EQ(testing::trianglesFacingAgainstNormals(m), 0u);
        // Inside: every triangle's centroid lies in the polygon (even-odd test).
        for (std::size_t t = 0; t < m.indices.size(); t += 3) {
            const glm::vec3 c = (m.positions[m.indices[t]] + m.positions[m.indices[t + 1]] + m.positions[m.indices[t + 2]]) / 3.0f;
            bool inside = false;
            const nodes::MFVec3f& p = shapes[s];
            for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
                if ((p[i].y > c.y) != (p[j].y > c.y) && c.x < (p[j].x - p[i].x) * (c.y - p[i].y) / (p[j].y - p[i].y) + p[i].x)
                    inside = !inside;
            EXPECT_TRUE(inside) << c.x << "," << c.y;
        }
    }
}

TEST(IndexedFaceSet, NonPlanarPolygonIsTriangulatedInItsBestFitPlane) {
    // A concave "arrow" in a tilted plane with some out-of-plane noise, clockwise.
    const glm::vec3 u = glm::normalize(glm::vec3(1, 0, 1)), v = glm::vec3(0, 1, 0), n = glm::cross(u, v);
    const glm::vec2 outline[] = {{0, 0}, {0, 3}, {3, 3}, {1.5f, 1.2f}, {3, 0}};  // clockwise in (u, v)
    nodes::MFVec3f points;
    for (int i = 0; i < 5; ++i) points.push_back(outline[i].x * u + outline[i].y * v + (i % 2 ? 0.05f : -0.05f) * n);
    std::vector<std::uint32_t> polygon = {0, 1, 2, 3, 4};
    std::vector<std::uint32_t> triangles;
    PolygonTriangulator triangulator;
    triangulator.triangulateInto(points, polygon, false, triangles);
    ASSERT_EQ(triangles.size(), 9u);
    double projectedArea = 0.0;
    for (std::size_t t = 0; t < triangles.size(); t += 3) {
        const glm::vec3 a = points[triangles[t]], b = points[triangles[t + 1]], c = points[triangles[t + 2]];
        const float signedArea = 0.5f * glm::dot(glm::cross(b - a, c - a), -n);  // clockwise seen from n
        EXPECT_GT(signedArea, 0.0f) << "keeps the polygon's winding";
        projectedArea += signedArea;
    }
    EXPECT_NEAR(projectedArea, 9.0 - 0.5 * 3 * 1.5, 1e-4);
}

TEST(IndexedFaceSet, CcwFalseFlipsTheTrianglesAndTheComputedNormals) {
    NodeFactory f;
    core::DiagnosticList diagnostics;
    nodes::Node& ifs = f.make("IndexedFaceSet");
    ifs.set("coord", &coordinate(f, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
    ifs.set("coordIndex", nodes::MFInt32{0, 1, 2});
    ifs.set("ccw", false);
    ifs.set("solid", false);
    const MeshData m = buildMesh(ifs, allOf(), diagnostics);
    ASSERT_EQ(m.triangleCount(), 1u);
    EXPECT_FALSE(m.solid);
    const glm::vec3 g = glm::cross(m.positions[m.indices[1]] - m.positions[m.indices[0]],
                                   m.positions[m.indices[2]] - m.positions[m.indices[0]]);
    EXPECT_LT(g.z, 0.0f) << "front faces are output counter-clockwise";
    for (const glm::vec3& normal : m.normals) EXPECT_EQ(normal, glm::vec3(0, 0, -1));
}

TEST(IndexedFaceSet, DefaultTextureMappingFollowsTheBoundingBox) {
    // Box 4 (X) by 1 (Y) by 2 (Z): S along X, T along Z, both scaled by 1/4.
    NodeFactory f;
    core::DiagnosticList diagnostics;
    nodes::Node& ifs = f.make("IndexedFaceSet");
    ifs.set("coord", &coordinate(f, {{0, 0, 0}, {4, 0, 0}, {4, 1, 2}, {0, 1, 2}}));
    ifs.set("coordIndex", nodes::MFInt32{0, 1, 2, 3});
    const MeshData m = buildMesh(ifs, allOf(), diagnostics);
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
        EXPECT_FLOAT_EQ(m.texCoords[0][v].x, m.positions[v].x / 4.0f);
        EXPECT_FLOAT_EQ(m.texCoords[0][v].y, m.positions[v].z / 4.0f);
    }
}

TEST(IndexedFaceSet, IndexFieldsFollowTheSpecRules) {
    NodeFactory f;
    nodes::Node& ifs = f.make("IndexedFaceSet");
    ifs.set("coord", &coordinate(f, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}));
    ifs.set("coordIndex", nodes::MFInt32{0, 1, 2, -1, 0, 2, 3, -1});
    nodes::Node& color = f.make("Color");
    color.set("color", nodes::MFColor{{glm::vec3(1, 0, 0)}, {glm::vec3(0, 1, 0)}, {glm::vec3(0, 0, 1)}});
    ifs.set("color", &color);
    ifs.set("colorPerVertex", false);
    ifs.set("colorIndex", nodes::MFInt32{2, 0});
    nodes::Node& texCoord = f.make("TextureCoordinate");
    texCoord.set("point", nodes::MFVec2f{{0, 0}, {5, 5}});
    ifs.set("texCoord", &texCoord);
    ifs.set("texCoordIndex", nodes::MFInt32{1, 1, 1, -1, 0, 0, 0, -1});
    nodes::Node& normal = f.make("Normal");
    normal.set("vector", nodes::MFVec3f{{0, 0, 1}, {0, 1, 0}});
    ifs.set("normal", &normal);
    ifs.set("normalPerVertex", false);
    core::DiagnosticList diagnostics;
    const MeshData m = buildMesh(ifs, allOf(), diagnostics);
    EXPECT_TRUE(diagnostics.all().empty());
    ASSERT_EQ(m.triangleCount(), 2u);
    for (int face = 0; face < 2; ++face) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = m.indices[3 * face + k];
            EXPECT_EQ(m.colors[v], face == 0 ? glm::vec4(0, 0, 1, 1) : glm::vec4(1, 0, 0, 1));
            EXPECT_EQ(m.texCoords[0][v], face == 0 ? glm::vec2(5, 5) : glm::vec2(0, 0));
            EXPECT_EQ(m.normals[v], face == 0 ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0));
        }
    }
}

TEST(IndexedFaceSet, PerVertexAttributesWithoutIndexFieldsFollowThePointsWhenCornersSplit) {
    // Per-vertex Normal, Color and Tangent without their index fields are read by point
    // (no corner lists); the per-face texCoordIndex forces the per-corner merge path.
    NodeFactory f;
    nodes::Node& ifs = f.make("IndexedFaceSet");
    ifs.set("coord", &coordinate(f, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}));
    ifs.set("coordIndex", nodes::MFInt32{0, 1, 2, -1, 0, 2, 3, -1});
    nodes::Node& texCoord = f.make("TextureCoordinate");
    texCoord.set("point", nodes::MFVec2f{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {2, 2}});
    ifs.set("texCoord", &texCoord);
    ifs.set("texCoordIndex", nodes::MFInt32{0, 1, 2, -1, 4, 2, 3, -1});
    const nodes::MFVec3f normals = {{0, 0, 1}, {0, 0.6f, 0.8f}, {0.6f, 0, 0.8f}, {0, -0.6f, 0.8f}};
    nodes::Node& normal = f.make("Normal");
    normal.set("vector", normals);
    ifs.set("normal", &normal);
    const nodes::MFVec4f tangents = {{1, 0, 0, 1}, {1, 0, 0, -1}, {0, 1, 0, 1}, {1, 0, 0, 1}};
    nodes::Node& tangent = f.make("Tangent");
    tangent.set("vector", tangents);
    ifs.set("tangent", &tangent);
    nodes::Node& color = f.make("Color");
    color.set("color", nodes::MFColor{{glm::vec3(1, 0, 0)}, {glm::vec3(0, 1, 0)}, {glm::vec3(0, 0, 1)}, {glm::vec3(1)}});
    ifs.set("color", &color);
    core::DiagnosticList diagnostics;
    const MeshData m = buildMesh(ifs, allOf(true), diagnostics);
    EXPECT_TRUE(diagnostics.all().empty());
    ASSERT_EQ(m.vertexCount(), 5u);  // point 0 splits: texture coordinates 0 and 4
    const std::uint32_t cornerPoint[] = {0, 1, 2, 0, 2, 3};
    for (std::size_t i = 0; i < 6; ++i) {
        const std::uint32_t v = m.indices[i], p = cornerPoint[i];
        EXPECT_EQ(m.positions[v], glm::vec3(p == 1 || p == 2 ? 1 : 0, p >= 2 ? 1 : 0, 0)) << i;
        EXPECT_EQ(m.normals[v], normals[p]) << i;
        EXPECT_EQ(m.tangents[v], tangents[p]) << i;
        EXPECT_EQ(m.colors[v], glm::vec4(color.get<nodes::MFColor>("color")[p].rgb, 1.0f)) << i;
    }
}

TEST(IndexedFaceSet, BadIndicesWarnAtTheNodeAndSkipTheFace) {
    NodeFactory f;
    nodes::Node& ifs = f.make("IndexedFaceSet");
    ifs.set("coord", &coordinate(f, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}));
    ifs.set("coordIndex", nodes::MFInt32{0, 1, 2, -1, 0, 2, 9, -1, 1, 2, -1, 0, 2, 3});
    nodes::Node& color = f.make("Color");
    color.set("color", nodes::MFColor{{glm::vec3(1, 0, 0)}});
    ifs.set("color", &color);
    core::DiagnosticList diagnostics;
    const MeshData m = buildMesh(ifs, allOf(), diagnostics);
    EXPECT_EQ(m.triangleCount(), 2u);
    EXPECT_TRUE(allFinite(m));
    std::vector<std::string> text;
    for (const core::Diagnostic& d : diagnostics.all()) text.push_back(describe(d));
    const std::vector<std::string> expected = {
        "1:10: warning: 'IndexedFaceSet': 1 face has fewer than 3 vertices (the first has 2); skipped",
        "1:10: warning: 'IndexedFaceSet': 'coordIndex' value 9 at position 6 is out of range: the 'coord' node has 4 "
        "points; 1 face skipped",
        "1:10: warning: 'IndexedFaceSet': 4 corners have no valid 'color' value (1 given); white is used",
    };
    EXPECT_EQ(text, expected);
}

TEST(IndexedFaceSet, NonFiniteCoordinatesAreSkippedAndOutputStaysFinite) {
    NodeFactory f;
    nodes::Node& ifs = f.make("IndexedFaceSet");
    const float nan = std::numeric_limits<float>::quiet_NaN();
    ifs.set("coord", &coordinate(f, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {nan, 1, 0}, {0, INFINITY, 0}}));
    ifs.set("coordIndex", nodes::MFInt32{0, 1, 2, -1, 0, 2, 3, -1, 0, 2, 4});
    core::DiagnosticList diagnostics;
    const MeshData m = buildMesh(ifs, allOf(true), diagnostics);
    EXPECT_EQ(m.triangleCount(), 1u);
    EXPECT_TRUE(allFinite(m));
    ASSERT_EQ(diagnostics.all().size(), 2u);
    EXPECT_EQ(describe(diagnostics.all()[0]),
              "1:10: warning: 'IndexedFaceSet': 2 coordinate points are not finite (the first is point 3); whatever "
              "uses them is skipped");
    EXPECT_EQ(describe(diagnostics.all()[1]), "1:10: warning: 'IndexedFaceSet': 2 faces use non-finite points; skipped");
}

TEST(IndexedFaceSet, HugeCoordinatesStayFinite) {
    NodeFactory f;
    nodes::Node& ifs = f.make("IndexedFaceSet");
    ifs.set("coord", &coordinate(f, {{-3e38f, -3e38f, 0}, {3e38f, -3e38f, 0}, {3e38f, 3e38f, 1e38f}, {-3e38f, 3e38f, 0}}));
    ifs.set("coordIndex", nodes::MFInt32{0, 1, 2, 3});
    ifs.set("creaseAngle", 3.0f);
    ifs.set("convex", false);
    core::DiagnosticList diagnostics;
    const MeshData m = buildMesh(ifs, allOf(true), diagnostics);
    EXPECT_EQ(m.triangleCount(), 2u);
    EXPECT_TRUE(allFinite(m));
}

}  // namespace
}  // namespace bumpview::geometry
