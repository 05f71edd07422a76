// "dot3" and "dot3-cubemap" (renderer/technique_dot3*.cpp): goldens, a flat normal map
// giving the plain diffuse N·L (with ambient and emissive), the light's side deciding
// which slope is lit, the cube map renormalising the light vector per pixel, and light
// vectors recomputed only when a light moves.
#include <filesystem>
#include <string>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "fixed_technique_test_util.h"

namespace bumpview::testing {
namespace {

using renderer::BumpMethod;


class Dot3 : public ::testing::TestWithParam<BumpMethod> {};

TEST_P(Dot3, MatchesGolden) {
    if (!ensureGlContext()) return;
    auto world = loadWorldFile(kQuads);
    ASSERT_FALSE(world->diagnostics.hasErrors()) << world->messages();
    const RenderResult result = renderWithOptions(*world, withMethod(GetParam()));
    EXPECT_EQ(result.glErrors, "");
    EXPECT_EQ(world->diagnostics.warningCount(), 0u) << world->messages();
    std::string name(renderer::bumpMethodName(GetParam()));
    for (char& c : name)
        if (c == '-') c = '_';
    expectMatchesGolden(name, toImage(result.rgba8));
}

TEST_P(Dot3, FlatMapGivesPlainDiffuseLighting) {
    if (!ensureGlContext()) return;
    // No specular in the material: dot3 is diffuse only. The reference is the per-pixel
    // "none" path: emissive + ambient·diffuse + diffuse·N·L.
    auto world = loadWorldString(quadWorld(kFlatMap, {0.5f, -0.4f, -0.77f}));
    ASSERT_FALSE(world->diagnostics.hasErrors()) << world->messages();
    const RenderResult reference = renderWithOptions(*world, withMethod(BumpMethod::None));
    const RenderResult result = renderWithOptions(*world, withMethod(GetParam()));
    EXPECT_EQ(result.glErrors, "");
    // The texel 128 decodes to 0.0039 instead of 0 in x and y, L is quantised to 8 bits
    // in the combiner (and by the cube map): N·L is off by up to ~0.01, 3 levels of 255.
    const Difference d = difference(reference.rgba8, result.rgba8);
    EXPECT_LE(d.max, 3);
    EXPECT_LE(d.mean, 1.5);
    EXPECT_GT(meanBrightness(result.rgba8, 60, 260, 20, 220), 60.0);
}

TEST_P(Dot3, LightSideDecidesWhichSlopeIsLit) {
    if (!ensureGlContext()) return;
    for (float side : {1.0f, -1.0f}) {
        SCOPED_TRACE(side > 0 ? "light from +x" : "light from -x");
        auto world = loadWorldString(quadWorld(ridgeNormalMap(), {-0.7f * side, 0.0f, -0.7f}));
        const RenderResult result = renderWithOptions(*world, withMethod(GetParam()));
        EXPECT_EQ(result.glErrors, "");
        const double left = meanBrightness(result.rgba8, 90, 140, 60, 180);
        const double right = meanBrightness(result.rgba8, 180, 230, 60, 180);
        // N·L is 1 on the slope facing the light and 0 on the other (45° light, 45° slopes).
        if (side > 0) EXPECT_GT(right, left + 60.0);
        else EXPECT_GT(left, right + 60.0);
    }
}

TEST_P(Dot3, RecomputesLightVectorsOnlyWhenTheLightMoves) {
    if (!ensureGlContext()) return;
    auto world = loadWorldFile(kQuads);
    const RenderResult still = renderWithOptions(*world, withMethod(GetParam()), 3);
    EXPECT_EQ(still.glErrors, "");
    EXPECT_EQ(still.statistics.lightVectorUpdates, 3u);
    EXPECT_EQ(still.statistics.lightVectorUpdatesLastFrame, 0u);
    EXPECT_EQ(still.statistics.bufferUploadsLastFrame, 0u);
    const glm::quat turn = glm::angleAxis(0.4f, glm::vec3(0.0f, 0.0f, 1.0f));
    const RenderResult moved = renderWithOptions(*world, withMethod(GetParam()), 2, {turn});
    EXPECT_EQ(moved.statistics.lightVectorUpdatesLastFrame, 3u);
}

INSTANTIATE_TEST_SUITE_P(FixedFunction, Dot3, ::testing::Values(BumpMethod::Dot3, BumpMethod::Dot3CubeMap),
                         [](const auto& info) { return info.param == BumpMethod::Dot3 ? "Dot3" : "Dot3CubeMap"; });

// A point light 0.3 above the middle of the quad: the unit light vectors of the four
// corners interpolate to a vector far shorter than 1 in the middle, so plain dot3 is
// too dark there; the cube map renormalises it and stays close to per-pixel lighting.
TEST(Dot3CubeMap, RenormalisesTheInterpolatedLightVector) {
    if (!ensureGlContext()) return;
    const std::string text =
        "#X3D V3.3 utf8\nPROFILE Interchange\nNavigationInfo { headlight FALSE }\n"
        "Viewpoint { position 0 0 2.6 fieldOfView 0.8 }\n"
        "PointLight { location 0 0 0.3 intensity 1 ambientIntensity 0 }\n"
        "Shape { appearance Appearance { material Material { diffuseColor 1 1 1 }\n"
        "  normalMap " + kFlatMap + " }\n"
        "  geometry IndexedFaceSet { coordIndex [ 0 1 2 3 -1 ]\n"
        "    coord Coordinate { point [ -1 -1 0, 1 -1 0, 1 1 0, -1 1 0 ] }\n"
        "    texCoord TextureCoordinate { point [ 0 0, 1 0, 1 1, 0 1 ] } } }\n";
    auto world = loadWorldString(text);
    ASSERT_FALSE(world->diagnostics.hasErrors()) << world->messages();
    const RenderResult reference = renderWithOptions(*world, withMethod(BumpMethod::None));
    const RenderResult plain = renderWithOptions(*world, withMethod(BumpMethod::Dot3));
    const RenderResult cube = renderWithOptions(*world, withMethod(BumpMethod::Dot3CubeMap));
    EXPECT_EQ(plain.glErrors, "");
    EXPECT_EQ(cube.glErrors, "");
    const double centreReference = meanBrightness(reference.rgba8, 150, 170, 110, 130);
    const double centrePlain = meanBrightness(plain.rgba8, 150, 170, 110, 130);
    const double centreCube = meanBrightness(cube.rgba8, 150, 170, 110, 130);
    EXPECT_LT(centrePlain, centreReference - 40.0);
    // The cube map's 64² faces and linear filtering leave a few levels.
    EXPECT_NEAR(centreCube, centreReference, 6.0);
}

}  // namespace
}  // namespace bumpview::testing
