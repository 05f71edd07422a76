// "displace" (renderer/technique_displace.cpp and shaders/displace.tes{c,e}.glsl):
// golden, the silhouette moving, a flat height giving the normal-mapped image, and no
// per-frame uploads.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "fixed_technique_test_util.h"

namespace bumpview::testing {
namespace {

using renderer::BumpMethod;

std::size_t litPixels(const std::vector<std::uint8_t>& rgba) {
    std::size_t count = 0;
    for (std::size_t i = 0; i < rgba.size(); i += 4)
        if (rgba[i] + rgba[i + 1] + rgba[i + 2] > 30) ++count;
    return count;
}

TEST(DisplaceTechnique, MatchesGolden) {
    if (!ensureGlContext()) return;
    auto world = loadWorldFile(
        (std::filesystem::path(BUMPVIEW_SOURCE_DIR) / "tests/data/techniques_ff/displace.x3dv").string());
    ASSERT_FALSE(world->diagnostics.hasErrors()) << world->messages();
    const RenderResult result = renderWithOptions(*world, withMethod(BumpMethod::Displace), 2);
    EXPECT_EQ(result.glErrors, "");
    EXPECT_EQ(result.statistics.programsFailed, 0u) << world->messages();
    EXPECT_EQ(world->diagnostics.warningCount(), 0u) << world->messages();
    EXPECT_EQ(result.statistics.bufferUploadsLastFrame, 0u);
    expectMatchesGolden("displace", toImage(result.rgba8));
}

// `geometry` drawn emissive white (every drawn pixel bright whatever the lighting) with
// the demo's bumps as normal and height map, seen from `position` along −Z.
std::string emissiveBumpsWorld(const std::string& position, const std::string& heightScale,
                               const std::string& geometry) {
    return "#X3D V3.3 utf8\nPROFILE Interchange\n"
           "Viewpoint { position " + position + " fieldOfView 0.8 }\n"
           "Shape { appearance Appearance {\n"
           "  material Material { diffuseColor 0 0 0 emissiveColor 1 1 1 }\n"
           "  normalMap ImageTexture { url \"" BUMPVIEW_SOURCE_DIR "/worlds/textures/bumps_normal_height.png\" }\n"
           "  heightMapScale " + heightScale + " }\n"
           "  geometry " + geometry + " }\n";
}

// A 2×2 quad in the plane y = 0, seen exactly edge-on: flat, it covers (almost) no
// pixel; displaced, the carved bumps hang below the plane and show.
TEST(DisplaceTechnique, MovesTheSilhouette) {
    if (!ensureGlContext()) return;
    auto world = loadWorldString(emissiveBumpsWorld("0 0 4", "0.1",
                                                    "IndexedFaceSet { solid FALSE coordIndex [ 0 1 2 3 -1 ]\n"
                                                    "    coord Coordinate { point [ -1 0 1, 1 0 1, 1 0 -1, -1 0 -1 ] }\n"
                                                    "    texCoord TextureCoordinate { point [ 0 0, 1 0, 1 1, 0 1 ] } }"));
    ASSERT_FALSE(world->diagnostics.hasErrors()) << world->messages();
    const RenderResult flat = renderWithOptions(*world, withMethod(BumpMethod::Normal));
    const RenderResult displaced = renderWithOptions(*world, withMethod(BumpMethod::Displace));
    EXPECT_EQ(displaced.glErrors, "");
    EXPECT_EQ(displaced.statistics.programsFailed, 0u) << world->messages();
    // Flat: at most a row of pixels (the plane through the pixel centres' row).
    EXPECT_LE(litPixels(flat.rgba8), static_cast<std::size_t>(kFixedWidth));
    // Displaced by up to 0.2 units (s = 0.1 texture units, 2 object units per texture
    // unit) about 4 units away: up to ~10 rows below the plane; at least 3 rows' worth.
    EXPECT_GT(litPixels(displaced.rgba8), static_cast<std::size_t>(3 * kFixedWidth / 2));
    // Nothing above the plane: the surface is carved below the polygon (A = 1 at the top).
    EXPECT_EQ(meanBrightness(displaced.rgba8, 0, kFixedWidth, 0, kFixedHeight / 2 - 1), 0.0);
}

// Pixels left undrawn with drawn pixels on all four sides: pinholes between patches.
std::size_t pinholes(const std::vector<std::uint8_t>& rgba) {
    auto lit = [&rgba](int x, int y) {
        const std::size_t i = 4u * static_cast<std::size_t>(y * kFixedWidth + x);
        return rgba[i] + rgba[i + 1] + rgba[i + 2] > 30;
    };
    std::size_t count = 0;
    for (int y = 1; y + 1 < kFixedHeight; ++y)
        for (int x = 1; x + 1 < kFixedWidth; ++x)
            if (!lit(x, y) && lit(x - 1, y) && lit(x + 1, y) && lit(x, y - 1) && lit(x, y + 1)) ++count;
    return count;
}

// A displaced sphere (vertices shared by triangles of different texture density) must
// stay closed: every patch around a vertex or along an edge moves it by the same depth.
TEST(DisplaceTechnique, SphereHasNoPinholes) {
    if (!ensureGlContext()) return;
    auto world = loadWorldString(emissiveBumpsWorld("0 0 2.6", "0.03", "Sphere { }"));
    ASSERT_FALSE(world->diagnostics.hasErrors()) << world->messages();
    const RenderResult displaced = renderWithOptions(*world, withMethod(BumpMethod::Displace));
    EXPECT_EQ(displaced.glErrors, "");
    EXPECT_GT(litPixels(displaced.rgba8), static_cast<std::size_t>(kFixedWidth * kFixedHeight / 4));
    EXPECT_EQ(pinholes(displaced.rgba8), 0u);
}

TEST(DisplaceTechnique, FlatHeightLooksLikeNormalMapping) {
    if (!ensureGlContext()) return;
    // Height 1 everywhere: no displacement, so the image is "normal"'s up to the
    // different triangulation (interpolation along other edges: a level or two).
    auto world = loadWorldString(quadWorld(ridgeNormalMap(), {0.5f, -0.4f, -0.77f},
                                           "    heightMap PixelTexture { image 1 1 1 0xFF }\n    heightMapScale 0.05\n"));
    ASSERT_FALSE(world->diagnostics.hasErrors()) << world->messages();
    const RenderResult normal = renderWithOptions(*world, withMethod(BumpMethod::Normal));
    const RenderResult displaced = renderWithOptions(*world, withMethod(BumpMethod::Displace));
    EXPECT_EQ(displaced.glErrors, "");
    const Difference d = difference(normal.rgba8, displaced.rgba8);
    EXPECT_LE(d.max, 2);
    EXPECT_LE(d.mean, 0.1);
}

}  // namespace
}  // namespace bumpview::testing
