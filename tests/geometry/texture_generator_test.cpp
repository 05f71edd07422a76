// TextureCoordinateGenerator modes (spec/geometry.md "Texture mapping").
#include <cmath>

#include <gtest/gtest.h>

#include "geometry_test_util.h"

namespace bumpview::geometry {
namespace {

using testing::coordinate;
using testing::describe;
using testing::NodeFactory;

// A unit quad tilted so that its flat normal is (0, -1, 1)/√2, and a second quad in z = 0.
nodes::Node& tiltedAndFlat(NodeFactory& f, const char* mode) {
    nodes::Node& faces = f.make("IndexedFaceSet");
    faces.set("coord", &coordinate(f, {{0, 0, 0}, {1, 0, 0}, {1, 1, 1}, {0, 1, 1}, {2, 0, 0}, {3, 0, 0}, {3, 1, 0}, {2, 1, 0}}));
    faces.set("coordIndex", nodes::MFInt32{0, 1, 2, 3, -1, 4, 5, 6, 7, -1});
    nodes::Node& generator = f.make("TextureCoordinateGenerator");
    generator.set("mode", nodes::SFString{mode});
    faces.set("texCoord", &generator);
    return faces;
}

TEST(TextureCoordinateGenerator, SphereLocalMapsTheLocalNormalEvenWithoutNormalsAsked) {
    for (const bool normals : {true, false}) {
        SCOPED_TRACE(normals);
        NodeFactory f;
        const nodes::Node& faces = tiltedAndFlat(f, "SPHERE-LOCAL");
        Requirements r;
        r.normals = normals;
        r.texCoordSets = 1;
        core::DiagnosticList diagnostics;
        const MeshData m = buildMesh(faces, r, diagnostics);
        EXPECT_TRUE(diagnostics.all().empty());
        EXPECT_EQ(m.normals.empty(), !normals);
        ASSERT_EQ(m.texCoords.size(), 1u);
        ASSERT_EQ(m.vertexCount(), 8u);
        const float half = 0.5f * std::sqrt(0.5f);
        for (std::size_t v = 0; v < m.vertexCount(); ++v) {
            const bool tilted = m.positions[v].x < 1.5f;
            const glm::vec2 expected = tilted ? glm::vec2{0.5f, 0.5f - half} : glm::vec2{0.5f, 0.5f};
            EXPECT_NEAR(m.texCoords[0][v].x, expected.x, 1e-6f) << v;
            EXPECT_NEAR(m.texCoords[0][v].y, expected.y, 1e-6f) << v;
        }
    }
}

TEST(TextureCoordinateGenerator, SphereLocalSplitsVerticesAtCreasesLikeTheNormals) {
    NodeFactory f;
    nodes::Node& faces = f.make("IndexedFaceSet");
    // Two faces sharing the edge 1-2, folded by 90 degrees; creaseAngle 0 keeps them flat.
    faces.set("coord", &coordinate(f, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 0, -1}}));
    faces.set("coordIndex", nodes::MFInt32{0, 1, 2, -1, 1, 3, 2, -1});
    nodes::Node& generator = f.make("TextureCoordinateGenerator");
    generator.set("mode", nodes::SFString{"SPHERE-LOCAL"});
    faces.set("texCoord", &generator);
    Requirements r;
    r.normals = true;
    r.texCoordSets = 1;
    core::DiagnosticList diagnostics;
    const MeshData m = buildMesh(faces, r, diagnostics);
    ASSERT_EQ(m.vertexCount(), 6u);
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
        EXPECT_NEAR(m.texCoords[0][v].x, 0.5f + 0.5f * m.normals[v].x, 1e-6f);
        EXPECT_NEAR(m.texCoords[0][v].y, 0.5f + 0.5f * m.normals[v].y, 1e-6f);
    }
}

TEST(TextureCoordinateGenerator, OtherModesWarnAtTheGeneratorAndUseTheDefaultMapping) {
    struct Case {
        const char* mode;
        const char* message;
    };
    const Case kCases[] = {
        {"SPHERE", "1:12: warning: 'TextureCoordinateGenerator' mode 'SPHERE' depends on the viewer and is not "
                   "supported; the default texture mapping is used"},
        {"CAMERASPACENORMAL", "1:12: warning: 'TextureCoordinateGenerator' mode 'CAMERASPACENORMAL' depends on the "
                              "viewer and is not supported; the default texture mapping is used"},
        {"COORD-EYE", "1:12: warning: 'TextureCoordinateGenerator' mode 'COORD-EYE' depends on the viewer and is not "
                      "supported; the default texture mapping is used"},
        {"NOISE", "1:12: warning: 'TextureCoordinateGenerator' mode 'NOISE' is not supported; the default texture "
                  "mapping is used"},
        {"SPHERE-REFLECT-LOCAL", "1:12: warning: 'TextureCoordinateGenerator' mode 'SPHERE-REFLECT-LOCAL' is not "
                                 "supported; the default texture mapping is used"},
        {"SPHERICAL", "1:12: warning: 'TextureCoordinateGenerator' mode 'SPHERICAL' is not a generator mode "
                      "(ISO/IEC 19775-1 Table 18.6); the default texture mapping is used"},
    };
    for (const Case& c : kCases) {
        SCOPED_TRACE(c.mode);
        NodeFactory f;
        const nodes::Node& faces = tiltedAndFlat(f, c.mode);
        Requirements r;
        r.texCoordSets = 1;
        core::DiagnosticList diagnostics;
        const MeshData m = buildMesh(faces, r, diagnostics);
        ASSERT_EQ(diagnostics.all().size(), 1u);
        EXPECT_EQ(describe(diagnostics.all()[0]), c.message);
        // Default mapping: S along X (longest, 3), T along Y, both divided by 3.
        for (std::size_t v = 0; v < m.vertexCount(); ++v) {
            EXPECT_FLOAT_EQ(m.texCoords[0][v].x, m.positions[v].x / 3.0f);
            EXPECT_FLOAT_EQ(m.texCoords[0][v].y, m.positions[v].y / 3.0f);
        }
    }
}

TEST(TextureCoordinateGenerator, CoordUsesLocalXAndY) {
    NodeFactory f;
    const nodes::Node& faces = tiltedAndFlat(f, "COORD");
    Requirements r;
    r.texCoordSets = 1;
    core::DiagnosticList diagnostics;
    const MeshData m = buildMesh(faces, r, diagnostics);
    EXPECT_TRUE(diagnostics.all().empty());
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
        EXPECT_EQ(m.texCoords[0][v].x, m.positions[v].x);
        EXPECT_EQ(m.texCoords[0][v].y, m.positions[v].y);
    }
}

}  // namespace
}  // namespace bumpview::geometry
