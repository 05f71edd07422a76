// Upload-once and model-only-what-is-needed, observed through Renderer::statistics().
#include <cstddef>
#include <string>

#include <gtest/gtest.h>

#include "gl_test_context.h"
#include "renderer/camera.h"

namespace bumpview::testing {
namespace {

constexpr const char* kUsedBoxes =
    "#X3D V3.3 utf8\nPROFILE Interchange\n"
    "Transform { translation -2 0 0 children DEF S Shape { appearance Appearance { material Material { } }"
    " geometry DEF B Box { } } }\n"
    "Transform { translation 0 0 0 children Shape { appearance Appearance { material Material { diffuseColor 1 0 0 } }"
    " geometry USE B } }\n"
    "Transform { translation 2 0 0 children USE S }\n";

TEST(RendererStatistics, LaterFramesUploadNoBuffers) {
    if (!ensureGlContext()) return;
    auto world = loadWorldString(kUsedBoxes);
    renderer::Renderer renderer(world->diagnostics);
    renderer.setWorld(world->world, world->sources);
    const std::size_t uploadsAfterSetWorld = renderer.statistics().bufferUploads;
    EXPECT_GT(uploadsAfterSetWorld, 0u);
    renderer::OffscreenTarget target(64, 64);
    const renderer::Camera camera = renderer::initialCamera(world->world, -1, 64, 64);
    for (int frame = 0; frame < 3; ++frame) {
        target.bind();
        renderer.drawFrame(camera);
        EXPECT_EQ(renderer.statistics().bufferUploadsLastFrame, 0u) << "frame " << frame;
        EXPECT_EQ(renderer.statistics().drawCallsLastFrame, 3u);
    }
    EXPECT_EQ(renderer.statistics().bufferUploads, uploadsAfterSetWorld);
    EXPECT_EQ(renderer.statistics().framesDrawn, 3u);
}

TEST(RendererStatistics, UsedGeometryIsBuiltAndUploadedOnce) {
    if (!ensureGlContext()) return;
    auto world = loadWorldString(kUsedBoxes);
    ASSERT_EQ(world->world.shapes.size(), 3u) << world->messages();
    const RenderResult result = renderWorld(*world, 64, 64);
    EXPECT_EQ(result.statistics.meshesBuilt, 1u);
    EXPECT_EQ(result.statistics.meshesUploaded, 1u);
    // One lit, untextured, uncoloured variant serves all three shapes.
    EXPECT_EQ(result.statistics.programsCompiled, 1u);
    // Box: 24 vertices (4 per face), 36 indices; positions + normals + one texture-coordinate set.
    EXPECT_EQ(result.statistics.gpuBytes.positions, 24u * 12u);
    EXPECT_EQ(result.statistics.gpuBytes.normals, 24u * 12u);
    EXPECT_EQ(result.statistics.gpuBytes.indices, 36u * 4u);
}

// A geometry with nothing to draw (its one face has two vertices), reached by three shapes.
constexpr const char* kEmptyFaceUsedThrice =
    "#X3D V3.3 utf8\nPROFILE Interchange\n"
    "Transform { children DEF S Shape { geometry DEF G IndexedFaceSet { coord Coordinate { point [0 0 0, 1 0 0] }"
    " coordIndex [0 1 -1] } } }\n"
    "Transform { translation 2 0 0 children USE S }\n"
    "Shape { geometry USE G }\n";

TEST(RendererStatistics, GeometryWithNothingToDrawIsBuiltAndReportedOnce) {
    if (!ensureGlContext()) return;
    auto world = loadWorldString(kEmptyFaceUsedThrice);
    ASSERT_EQ(world->world.shapes.size(), 3u) << world->messages();
    ASSERT_EQ(world->diagnostics.warningCount(), 0u) << world->messages();
    renderer::Renderer renderer(world->diagnostics);
    renderer.setWorld(world->world, world->sources);
    EXPECT_EQ(renderer.statistics().meshesBuilt, 1u);
    EXPECT_EQ(renderer.statistics().meshesUploaded, 0u);
    EXPECT_EQ(world->diagnostics.warningCount(), 1u) << world->messages();
    renderer.setMethod(renderer::BumpMethod::Emboss);  // prepares every shape again
    EXPECT_EQ(renderer.statistics().meshesBuilt, 1u);
    EXPECT_EQ(world->diagnostics.warningCount(), 1u) << world->messages();
}

// Two different geometries of one vertex layout (positions + normals): the Box is behind
// the camera, the Sphere is drawn from the second range of the shared buffers.
constexpr const char* kBoxBehindAndSphere =
    "#X3D V3.3 utf8\nPROFILE Interchange\nViewpoint { position 0 0 5 }\n"
    "Transform { translation 0 0 20 children Shape { appearance Appearance { material Material { } }"
    " geometry Box { } } }\n"
    "Shape { appearance Appearance { material Material { diffuseColor 0 1 0 } } geometry Sphere { } }\n";
constexpr const char* kSphereAlone =
    "#X3D V3.3 utf8\nPROFILE Interchange\nViewpoint { position 0 0 5 }\n"
    "Shape { appearance Appearance { material Material { diffuseColor 0 1 0 } } geometry Sphere { } }\n";

TEST(RendererStatistics, MeshesOfOneLayoutShareBuffersAndDrawTheirOwnRange) {
    if (!ensureGlContext()) return;
    auto shared = loadWorldString(kBoxBehindAndSphere);
    auto alone = loadWorldString(kSphereAlone);
    const RenderResult both = renderWorld(*shared, 64, 64);
    const RenderResult single = renderWorld(*alone, 64, 64);
    EXPECT_EQ(both.statistics.meshesUploaded, 2u);
    // One block: a vertex array over positions, normals and indices.
    EXPECT_EQ(both.statistics.vertexArrays, 1u);
    EXPECT_EQ(both.statistics.bufferObjects, 3u);
    EXPECT_EQ(both.statistics.bufferUploads, 6u);
    EXPECT_EQ(both.glErrors, "");
    ASSERT_EQ(both.rgba8.size(), single.rgba8.size());
    EXPECT_TRUE(both.rgba8 == single.rgba8) << "the sphere drawn from a shared block differs from the sphere alone";
    // The comparison means something only if the sphere is there: lit green pixels.
    int green = 0;
    for (std::size_t i = 0; i + 3 < single.rgba8.size(); i += 4)
        if (single.rgba8[i + 1] > 100 && single.rgba8[i] < 50) ++green;
    EXPECT_GT(green, 100);
}

TEST(RendererStatistics, SceneWithoutNormalMapsHasNoTangentsOrTexCoords) {
    if (!ensureGlContext()) return;
    auto world = loadWorldString(kUsedBoxes);
    const RenderResult result = renderWorld(*world, 64, 64, renderer::BumpMethod::Normal);
    EXPECT_EQ(result.statistics.tangentBuffers, 0u);
    EXPECT_EQ(result.statistics.gpuBytes.tangents, 0u);
    EXPECT_EQ(result.statistics.gpuBytes.texCoords, 0u);
    EXPECT_EQ(result.statistics.gpuBytes.colors, 0u);
}

TEST(RendererStatistics, NormalMapGetsTangentsOnlyWithATechniqueThatUsesThem) {
    if (!ensureGlContext()) return;
    auto world = loadWorldFile(std::string(BUMPVIEW_CORPUS_DIR) + "/cge-demo-models/bump_mapping/rough_cube.x3d");
    ASSERT_FALSE(world->world.shapes.empty()) << world->messages();
    const RenderResult plain = renderWorld(*world, 64, 64, renderer::BumpMethod::None);
    EXPECT_EQ(plain.statistics.tangentBuffers, 0u);
    const RenderResult normal = renderWorld(*world, 64, 64, renderer::BumpMethod::Normal);
    EXPECT_GT(normal.statistics.tangentBuffers, 0u);
    EXPECT_GT(normal.statistics.gpuBytes.tangents, 0u);
    EXPECT_EQ(normal.glErrors, "");
}

TEST(RendererStatistics, ProgramsAreCompiledPerVariantUsed) {
    if (!ensureGlContext()) return;
    auto world = loadWorldFile(std::string(BUMPVIEW_SOURCE_DIR) + "/tests/data/render/texture_modes.x3dv");
    const RenderResult result = renderWorld(*world, 64, 64);
    // Three lit textured quads share one variant; the unlit textured quad and the background are two more.
    EXPECT_EQ(result.statistics.programsCompiled, 3u);
    // Four PixelTextures, one USEd quad geometry plus one other.
    EXPECT_EQ(result.statistics.texturesUploaded, 4u);
    EXPECT_EQ(result.statistics.meshesUploaded, 2u);
}

// ImageTexture nodes that read the same file the same way share one texture and one horizon
// map (the demo world's two stone shapes); another wrap mode is another texture.
TEST(RendererStatistics, ImageTexturesOfOneFileAreUploadedOnce) {
    if (!ensureGlContext()) return;
    const std::string textures = std::string(BUMPVIEW_SOURCE_DIR) + "/worlds/textures/";
    const auto shape = [&](float x, const std::string& colorUrl, const std::string& colorFields, bool normalMap) {
        return "Transform { translation " + std::to_string(x) +
               " 0 0 children Shape { appearance Appearance { material Material { }"
               " texture ImageTexture { url \"" + colorUrl + "\" " + colorFields + " }" +
               (normalMap ? " normalMap ImageTexture { url \"" + textures + "stones_normal_height.png\" }" : "") +
               " } geometry Box { } } }\n";
    };
    auto world = loadWorldString("#X3D V3.3 utf8\nPROFILE Interchange\n" +
                                 shape(-3, textures + "stones_color.png", "", true) +
                                 shape(0, textures + "./stones_color.png", "", true) +
                                 shape(3, textures + "stones_color.png", "repeatS FALSE", false));
    ASSERT_EQ(world->world.shapes.size(), 3u) << world->messages();
    const RenderResult result = renderWorld(*world, 64, 64, renderer::BumpMethod::SteepShadow);
    EXPECT_EQ(result.glErrors, "");
    // The repeating colour map, the clamped one, the normal map and its horizon map.
    EXPECT_EQ(result.statistics.texturesUploaded, 4u) << world->messages();
}

// spec/rendering.md "Eye position": Material defaults under directional lights get a variant
// without it; a specular colour needs another one.
TEST(RendererStatistics, EyePositionIsAVariantOnlyWhereSomethingReadsIt) {
    if (!ensureGlContext()) return;
    auto plain = loadWorldString(kUsedBoxes);
    // Three boxes of two diffuse colours: one variant (no Background node, so no other program).
    EXPECT_EQ(renderWorld(*plain, 64, 64).statistics.programsCompiled, 1u);
    auto specular = loadWorldString(
        "#X3D V3.3 utf8\nPROFILE Interchange\n"
        "Shape { appearance Appearance { material Material { } } geometry Box { } }\n"
        "Transform { translation 3 0 0 children Shape { appearance Appearance {"
        " material Material { specularColor 1 1 1 } } geometry Box { } } }\n");
    EXPECT_EQ(renderWorld(*specular, 64, 64).statistics.programsCompiled, 2u);
}

// A point light's distance and direction vary over a flat face: the program must interpolate
// the eye position for it (a uniform face would mean it was left out).
TEST(RendererStatistics, PointLightShadesAFlatFaceByPosition) {
    if (!ensureGlContext()) return;
    auto world = loadWorldString(
        "#X3D V3.3 utf8\nPROFILE Interchange\n"
        "NavigationInfo { headlight FALSE }\n"
        "Viewpoint { position 0 0 4 }\n"
        "PointLight { location 0.8 0.8 0.3 }\n"
        "Shape { appearance Appearance { material Material { } } geometry Box { size 3 3 0.1 } }\n");
    const RenderResult result = renderWorld(*world, 64, 64);
    ASSERT_EQ(result.glErrors, "");
    const auto red = [&result](int x, int y) { return result.rgba8[(static_cast<std::size_t>(y) * 64 + x) * 4]; };
    // Near the light (upper right) against the far corner (lower left), both on the face.
    EXPECT_GT(red(40, 24), red(16, 48) + 20);
}

}  // namespace
}  // namespace bumpview::testing
