// `bumpview convert --bake` (renderer::bakeGeometryInto): the written world, read back,
// gives the renderer the same meshes as the original (spec/geometry.md "Baking").
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bake_test_util.h"
#include "geometry/build_mesh.h"
#include "renderer/shape_plan.h"
#include "renderer/technique.h"
#include "tests/corpus_manifest.h"

namespace bumpview::testing {
namespace {

constexpr const char* kWorld = R"(#X3D V4.0 utf8
PROFILE Full
Transform {
  translation 1 0 0
  children DEF Bumpy Shape {
    appearance Appearance {
      material Material {}
      texture ImageTexture { url "color.png" }
      normalMap ImageTexture { url "normal.png" }
      textureTransform TextureTransform { scale 2 3 rotation 0.5 translation 0.25 0 }
    }
    geometry DEF Block Box { size 2 1 1 }
  }
}
Shape {
  appearance Appearance { material Material {} texture ImageTexture { url "color.png" } }
  geometry USE Block
}
USE Bumpy
Shape {
  appearance Appearance { material Material {} normalMap ImageTexture { url "normal.png" } }
  geometry IndexedFaceSet {
    solid FALSE
    creaseAngle 1
    coord Coordinate { point [0 0 0, 1 0 0, 1 1 0.2, 0 1 0, 2 0 1, 2 1 1] }
    coordIndex [0 1 2 3 -1 1 4 5 2 -1]
    texCoord TextureCoordinate { point [0 0, 1 0, 1 1, 0 1, 0 0, 0 1] }
    texCoordIndex [0 1 2 3 -1 1 4 5 2 -1]
  }
}
Shape {
  geometry IndexedLineSet {
    coord Coordinate { point [0 0 0, 1 1 1, 2 0 0] }
    coordIndex [0 1 2]
    color ColorRGBA { color [1 0 0 1, 0 1 0 0.5, 0 0 1 1] }
  }
}
Shape { appearance Appearance { material Material {} } geometry Sphere {} }
)";

/// Per corner of each primitive, the attributes the two meshes give it: vertex numbering
/// may differ (the reloaded mesh numbers vertices in triangle order), nothing else may.
void expectSameMesh(const geometry::MeshData& a, const geometry::MeshData& b) {
    ASSERT_EQ(a.primitive, b.primitive);
    ASSERT_EQ(a.indices.size(), b.indices.size());
    EXPECT_EQ(a.vertexCount(), b.vertexCount());
    EXPECT_EQ(a.solid, b.solid);
    ASSERT_EQ(a.normals.empty(), b.normals.empty());
    ASSERT_EQ(a.tangents.empty(), b.tangents.empty());
    ASSERT_EQ(a.colors.empty(), b.colors.empty());
    ASSERT_EQ(a.texCoords.size(), b.texCoords.size());
    for (std::size_t i = 0; i < a.indices.size(); ++i) {
        const std::uint32_t u = a.indices[i], v = b.indices[i];
        ASSERT_EQ(a.positions[u], b.positions[v]) << i;
        if (!a.normals.empty()) {
            EXPECT_LE(glm::length(a.normals[u] - b.normals[v]), 1e-6f) << i;
        }
        if (!a.tangents.empty()) {
            EXPECT_LE(glm::length(glm::vec3{a.tangents[u]} - glm::vec3{b.tangents[v]}), 1e-6f) << i;
            EXPECT_EQ(a.tangents[u].w, b.tangents[v].w) << i;
        }
        if (!a.colors.empty()) {
            EXPECT_EQ(a.colors[u], b.colors[v]) << i;
        }
        for (std::size_t s = 0; s < a.texCoords.size(); ++s) {
            const glm::vec2 x = a.texCoords[s][u], y = b.texCoords[s][v];
            // The reloaded set is the written one (before its transform) transformed again.
            EXPECT_LE(glm::length(x - y), 1e-5f * (1.0f + glm::length(x))) << "set " << s << " corner " << i;
        }
    }
}

/// Every shape of the reloaded world against the same shape of the original, each built
/// with the requirements the renderer asks for under `method`. Returns the shapes compared.
std::size_t expectSameMeshes(const BakedWorld& baked, renderer::BumpMethod method) {
    core::DiagnosticList scratch;
    const scene::WorldView before = scene::buildWorldView(*baked.original, scratch);
    const scene::WorldView after = scene::buildWorldView(*baked.reloaded, scratch);
    EXPECT_EQ(before.shapes.size(), after.shapes.size());
    const auto technique = renderer::makeTechnique(method);
    std::size_t compared = 0;
    for (std::size_t i = 0; i < before.shapes.size() && i < after.shapes.size(); ++i) {
        SCOPED_TRACE("shape " + std::to_string(i) + " '" + before.shapes[i].geometry->type().name() + "'");
        const renderer::ShapeGeometryPlan planBefore = renderer::planShapeGeometry(before.shapes[i], technique.get());
        const renderer::ShapeGeometryPlan planAfter = renderer::planShapeGeometry(after.shapes[i], technique.get());
        EXPECT_EQ(planBefore.requirements.tangents, planAfter.requirements.tangents);
        EXPECT_EQ(planBefore.requirements.texCoordSets, planAfter.requirements.texCoordSets);
        if (!geometry::isSupportedGeometry(before.shapes[i].geometry->type().name())) continue;
        const geometry::MeshData a = geometry::buildMesh(*before.shapes[i].geometry, planBefore.requirements, scratch);
        const geometry::MeshData b = geometry::buildMesh(*after.shapes[i].geometry, planAfter.requirements, scratch);
        expectSameMesh(a, b);
        ++compared;
    }
    return compared;
}

TEST(Bake, ReloadedWorldGivesTheRendererTheSameMeshes) {
    const auto baked = bakeWorld("bake.x3dv", kWorld, renderer::BumpMethod::Normal);
    ASSERT_FALSE(baked->originalDiagnostics.hasErrors());
    EXPECT_TRUE(baked->bakeDiagnostics.all().empty());
    EXPECT_TRUE(baked->reloadDiagnostics.all().empty()) << baked->text;
    // Box (two requirement sets), IndexedFaceSet, IndexedLineSet, Sphere; USE Bumpy is one Shape node.
    EXPECT_EQ(baked->statistics.shapes, 5u);
    EXPECT_EQ(baked->statistics.geometries, 5u);
    EXPECT_EQ(baked->statistics.tangentSets, 2u);
    EXPECT_EQ(baked->statistics.triangles, 12u + 12u + 4u + 2u * 48u * 23u);
    EXPECT_EQ(expectSameMeshes(*baked, renderer::BumpMethod::Normal), 6u);

    const std::string& text = baked->text;
    EXPECT_NE(text.find("#X3D V4.1 utf8"), std::string::npos);  // Tangent is X3D 4.1
    EXPECT_NE(text.find("DEF Block IndexedTriangleSet"), std::string::npos) << text;
    EXPECT_NE(text.find("USE Bumpy"), std::string::npos);
    EXPECT_NE(text.find("IndexedLineSet"), std::string::npos);
    EXPECT_NE(text.find("ColorRGBA"), std::string::npos);
    EXPECT_NE(text.find("TextureTransform"), std::string::npos);  // kept: the coordinates are written before it
    EXPECT_EQ(text.find("Box"), std::string::npos);
    EXPECT_EQ(text.find("IndexedFaceSet"), std::string::npos);
}

TEST(Bake, MethodNoneBakesNoTangents) {
    const auto baked = bakeWorld("bake.x3dv", kWorld, renderer::BumpMethod::None);
    EXPECT_TRUE(baked->reloadDiagnostics.all().empty());
    EXPECT_EQ(baked->statistics.tangentSets, 0u);
    EXPECT_EQ(baked->text.find("Tangent"), std::string::npos);
    // The Box's two shapes still differ in their texture transform: two variants again.
    EXPECT_EQ(baked->statistics.geometries, 5u);
    EXPECT_EQ(expectSameMeshes(*baked, renderer::BumpMethod::None), 6u);
}

TEST(Bake, AnimatedGeometryIsKeptWithAWarning) {
    const auto baked = bakeWorld("bake.x3dv", R"(#X3D V3.3 utf8
PROFILE Full
Shape { geometry IndexedFaceSet { coord DEF Points Coordinate { point [0 0 0, 1 0 0, 0 1 0] } coordIndex [0 1 2] } }
DEF Mover CoordinateInterpolator { key [0 1] keyValue [0 0 0, 1 0 0, 0 1 0, 0 0 1, 1 0 1, 0 1 1] }
ROUTE Mover.value_changed TO Points.set_point
)",
                                 renderer::BumpMethod::None);
    EXPECT_EQ(baked->statistics.shapes, 0u);
    ASSERT_EQ(baked->bakeDiagnostics.all().size(), 1u);
    EXPECT_EQ(baked->bakeDiagnostics.all()[0].message,
              "'IndexedFaceSet' or one of its property nodes is the target or source of a ROUTE; it is written as it "
              "is, not baked");
    EXPECT_TRUE(baked->reloadDiagnostics.all().empty());
    EXPECT_NE(baked->text.find("ROUTE Mover.value_changed TO Points.set_point"), std::string::npos) << baked->text;
}

TEST(Bake, ShapesInsidePrototypeInstancesAreKeptWithAWarning) {
    const auto baked = bakeWorld("bake.x3dv", R"(#X3D V3.3 utf8
PROFILE Full
PROTO Thing [] { Shape { geometry Box {} } }
Thing {}
Shape { geometry Sphere {} }
)",
                                 renderer::BumpMethod::None);
    EXPECT_EQ(baked->statistics.shapes, 1u);
    ASSERT_EQ(baked->bakeDiagnostics.all().size(), 1u);
    EXPECT_EQ(baked->bakeDiagnostics.all()[0].message,
              "1 shape is inside a PROTO instance; its geometry is written as it is, not baked");
    EXPECT_TRUE(baked->reloadDiagnostics.all().empty());
    EXPECT_NE(baked->text.find("Box"), std::string::npos);
}

TEST(Bake, EveryCorpusWorldBakesFiniteAndReloadsWithoutErrors) {
    const std::vector<std::string> worlds = bumpview::testing::corpusManifestPaths();
    ASSERT_FALSE(worlds.empty());
    std::size_t shapes = 0;
    for (const std::string& path : worlds) {
        SCOPED_TRACE(path);
        const auto baked = bakeWorld(std::string{BUMPVIEW_CORPUS_DIR} + "/" + path, "", renderer::BumpMethod::Normal);
        if (baked->originalDiagnostics.hasErrors()) continue;  // convert refuses these too
        EXPECT_FALSE(baked->bakeDiagnostics.hasErrors());
        EXPECT_FALSE(baked->reloadDiagnostics.hasErrors());
        std::istringstream tokens{baked->text};
        for (std::string token; tokens >> token;)
            EXPECT_TRUE(token != "nan" && token != "-nan" && token != "inf" && token != "-inf") << token;
        shapes += expectSameMeshes(*baked, renderer::BumpMethod::Normal);
    }
    EXPECT_GT(shapes, 100u);
}

}  // namespace
}  // namespace bumpview::testing
