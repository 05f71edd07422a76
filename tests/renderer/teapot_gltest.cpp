// Castle's Teapot drawn with the normal-mapping techniques (geometry: tests/geometry/teapot_test.cpp).
#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "gl_test_context.h"

namespace bumpview::testing {
namespace {

constexpr int kTeapotWidth = 96, kTeapotHeight = 64;

std::string teapotWorld(bool withTeapot) {
    const std::string textures = std::string(BUMPVIEW_SOURCE_DIR) + "/worlds/textures/";
    return "#VRML V2.0 utf8\n"
           "Viewpoint { position 0 0.6 3 orientation 1 0 0 -0.2 }\n"
           "Shape {\n"
           "  appearance Appearance {\n"
           "    material Material { normalTexture ImageTexture { url \"" + textures + "stones_normal_height.png\" } }\n"
           "    texture ImageTexture { url \"" + textures + "stones_color.png\" }\n"
           "  }\n" +
           (withTeapot ? "  geometry Teapot { }\n" : "") + "}\n";
}

/// Pixels whose colour differs between two frames of the same size.
std::size_t differingPixels(const RenderResult& a, const RenderResult& b) {
    std::size_t count = 0;
    for (std::size_t i = 0; i + 3 < a.rgba8.size() && i + 3 < b.rgba8.size(); i += 4)
        count += a.rgba8[i] != b.rgba8[i] || a.rgba8[i + 1] != b.rgba8[i + 1] || a.rgba8[i + 2] != b.rgba8[i + 2];
    return count;
}

class TeapotRender : public ::testing::TestWithParam<renderer::BumpMethod> {};

TEST_P(TeapotRender, DrawsTheTeapotWithoutGlErrors) {
    if (!ensureGlContext()) return;
    auto world = loadWorldString(teapotWorld(true));
    auto empty = loadWorldString(teapotWorld(false));
    EXPECT_EQ(world->messages(), "");
    const RenderResult teapot = renderWorld(*world, kTeapotWidth, kTeapotHeight, GetParam());
    const RenderResult background = renderWorld(*empty, kTeapotWidth, kTeapotHeight, GetParam());
    const RenderResult plain = renderWorld(*world, kTeapotWidth, kTeapotHeight, renderer::BumpMethod::None);
    EXPECT_EQ(teapot.glErrors, "");
    ASSERT_EQ(teapot.rgba8.size(), background.rgba8.size());
    // The teapot covers a good part of the frame, and the normal map changes its shading.
    const std::size_t pixels = std::size_t{kTeapotWidth} * kTeapotHeight;
    const std::size_t covered = differingPixels(teapot, background);
    EXPECT_GT(covered, pixels / 5);
    EXPECT_LT(covered, pixels * 4 / 5);
    EXPECT_GT(differingPixels(teapot, plain), covered / 4);
    EXPECT_EQ(teapot.statistics.trianglesLastFrame, 4032u);
}

INSTANTIATE_TEST_SUITE_P(Methods, TeapotRender,
                         ::testing::Values(renderer::BumpMethod::Normal, renderer::BumpMethod::SteepShadow),
                         [](const auto& info) {
                             return info.param == renderer::BumpMethod::Normal ? std::string{"Normal"}
                                                                               : std::string{"SteepShadow"};
                         });

}  // namespace
}  // namespace bumpview::testing
