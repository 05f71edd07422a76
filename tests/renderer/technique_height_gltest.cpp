// The height-field techniques (parallax, parallax-limited, steep, steep-shadow,
// relief, castle-steep; spec/techniques.md): golden images of a brick quad, and
// properties that hold for every one of them — a flat map looks like "none", the
// shift goes the right way at a height step, mirrored texture coordinates light
// like mirrored geometry, no NaN/Inf at extreme angles and scales, the scales are
// uniforms, and the fetch count stays within the documented bound.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "gl_test_context.h"
#include "imaging/compare.h"
#include "imaging/image_io.h"
#include "renderer/camera.h"
#include "renderer/gl_loader.h"

namespace bumpview::testing {
namespace {

using renderer::BumpMethod;

const std::filesystem::path kDataDir = std::filesystem::path(BUMPVIEW_SOURCE_DIR) / "tests/data/techniques";
const std::filesystem::path kOutputDir = BUMPVIEW_TEST_OUTPUT_DIR;

constexpr BumpMethod kHeightMethods[] = {BumpMethod::Parallax,    BumpMethod::ParallaxLimited, BumpMethod::Steep,
                                         BumpMethod::SteepShadow, BumpMethod::Relief,          BumpMethod::CastleSteep};

std::string methodName(const ::testing::TestParamInfo<BumpMethod>& info) {
    std::string name(renderer::bumpMethodName(info.param));
    std::replace(name.begin(), name.end(), '-', '_');
    return name;
}

/// A Viewpoint at `eye` looking at the origin (eye not on the y axis).
std::string viewpointAt(glm::vec3 eye) {
    const glm::vec3 forward = glm::normalize(-eye);
    const glm::quat orientation = glm::quatLookAtRH(forward, glm::vec3(0.0f, 1.0f, 0.0f));
    const float angle = glm::angle(orientation);
    glm::vec3 axis = glm::axis(orientation);
    if (!(std::abs(angle) > 1e-6f)) axis = glm::vec3(0.0f, 0.0f, 1.0f);
    std::ostringstream out;
    out << "Viewpoint { position " << eye.x << ' ' << eye.y << ' ' << eye.z << " orientation " << axis.x << ' '
        << axis.y << ' ' << axis.z << ' ' << angle << " }\n";
    return out.str();
}

/// A 2×2 quad in the z = 0 plane facing +z, u along +x (or −x when mirrored), v along +y.
struct Quad {
    std::string color;      ///< An X3D texture node for Appearance.texture ("" for none).
    std::string normalMap;  ///< An X3D texture node for Appearance.normalMap.
    float heightScale = 0.05f;
    bool mirrored = false;
};

std::string quadShape(const Quad& quad) {
    std::ostringstream out;
    out << "Shape { appearance Appearance { material Material { diffuseColor 1 1 1 specularColor 0 0 0 }\n";
    if (!quad.color.empty()) out << "  texture " << quad.color << "\n";
    out << "  normalMap " << quad.normalMap << "\n  heightMapScale " << quad.heightScale << " }\n"
        << "  geometry IndexedFaceSet { solid FALSE coordIndex [ 0 1 2 3 -1 ]\n"
        << "    coord Coordinate { point [ -1 -1 0, 1 -1 0, 1 1 0, -1 1 0 ] }\n"
        << "    texCoord TextureCoordinate { point "
        << (quad.mirrored ? "[ 1 0, 0 0, 0 1, 1 1 ]" : "[ 0 0, 1 0, 1 1, 0 1 ]") << " } } }\n";
    return out.str();
}

std::string world(const std::string& body) {
    return "#X3D V3.3 utf8\nPROFILE Interchange\nNavigationInfo { headlight FALSE }\n" + body;
}

/// A one-row PixelTexture of `count` texels `left` then `count` texels `right`,
/// clamped so that its two ends do not blend. Many texels keep the linear blend at the
/// step narrow (1/(2·count) of the quad).
std::string stepRow(int components, int count, const std::string& left, const std::string& right) {
    std::string out = "PixelTexture { repeatS FALSE repeatT FALSE image " + std::to_string(2 * count) + " 1 " +
                      std::to_string(components);
    for (int i = 0; i < count; ++i) out += " " + left;
    for (int i = 0; i < count; ++i) out += " " + right;
    return out + " }";
}

const std::string kBrickNormalMap =
    "ImageTexture { url \"" + std::string(BUMPVIEW_SOURCE_DIR) + "/worlds/textures/bricks_normal_height.png\" }";
const std::string kBrickColor =
    "ImageTexture { url \"" + std::string(BUMPVIEW_SOURCE_DIR) + "/worlds/textures/bricks_color.png\" }";

struct Rgba {
    const std::vector<std::uint8_t>* pixels;
    int width;
    int at(int x, int y, int c) const { return (*pixels)[(static_cast<std::size_t>(y) * width + x) * 4 + c]; }
};

RenderResult renderChecked(const std::string& text, int width, int height, BumpMethod method,
                           renderer::TargetFormat format = renderer::TargetFormat::Rgba8) {
    auto loaded = loadWorldString(text);
    EXPECT_FALSE(loaded->diagnostics.hasErrors()) << loaded->messages();
    RenderResult result = renderWorld(*loaded, width, height, method, 1, format);
    EXPECT_EQ(result.glErrors, "");
    EXPECT_EQ(result.statistics.programsFailed, 0u) << loaded->messages();
    EXPECT_EQ(loaded->diagnostics.warningCount(), 0u) << loaded->messages();
    return result;
}

/// renderChecked with steep-shadow and the given way of shadowing.
RenderResult renderSteepShadow(const std::string& text, int size, renderer::ShadowMethod shadow) {
    auto loaded = loadWorldString(text);
    EXPECT_FALSE(loaded->diagnostics.hasErrors()) << loaded->messages();
    renderer::RendererOptions options;
    options.method = BumpMethod::SteepShadow;
    options.technique.shadowMethod = shadow;
    RenderResult result = renderWorld(*loaded, size, size, options);
    EXPECT_EQ(result.glErrors, "");
    EXPECT_EQ(result.statistics.programsFailed, 0u) << loaded->messages();
    EXPECT_EQ(loaded->diagnostics.warningCount(), 0u) << loaded->messages();
    return result;
}

constexpr renderer::ShadowMethod kShadowMethods[] = {renderer::ShadowMethod::Horizon, renderer::ShadowMethod::March};

class HeightTechnique : public ::testing::TestWithParam<BumpMethod> {};

// A flat normal map (128,128,255) with constant height 1 (alpha 255) is the polygon
// itself: no shift, no shadow, the geometric normal. Tolerance 3/255: 128 decodes to
// 0.0039, not 0, so the map's normal is tilted by 0.3°, which changes N·L by < 1%.
TEST_P(HeightTechnique, FlatNormalMapLooksLikeNone) {
    if (!ensureGlContext()) return;
    Quad quad;
    quad.color = "PixelTexture { image 4 4 3 0xff0000 0x00ff00 0xff0000 0x00ff00 0x0000ff 0xffff00 0x0000ff 0xffff00 "
                 "0xff0000 0x00ff00 0xff0000 0x00ff00 0x0000ff 0xffff00 0x0000ff 0xffff00 }";
    quad.normalMap = "PixelTexture { image 2 2 4 0x8080ffff 0x8080ffff 0x8080ffff 0x8080ffff }";
    quad.heightScale = 0.1f;
    const std::string text = world(viewpointAt({2.0f, 0.8f, 2.2f}) +
                                   "DirectionalLight { direction -0.6 -0.3 -1 }\n" + quadShape(quad));
    const RenderResult none = renderChecked(text, 96, 96, BumpMethod::None);
    const RenderResult bumped = renderChecked(text, 96, 96, GetParam());
    ASSERT_EQ(none.rgba8.size(), bumped.rgba8.size());
    int largest = 0;
    for (std::size_t i = 0; i < none.rgba8.size(); ++i)
        largest = std::max(largest, std::abs(int(none.rgba8[i]) - int(bumped.rgba8[i])));
    EXPECT_LE(largest, 3) << "largest difference " << largest;
}

// Height step: u < 0.5 at the polygon (A = 1, red), u > 0.5 a pit of depth s (A = 0,
// green). Seen from +x, a pixel of the pit near the step looks along −u into the
// wall of the high part: the red side grows towards +u by about s·V.x/V.z
// (s·V.x for offset limiting). Seen from −x the pit's near edge is hidden under the
// ray and the boundary stays where it is (the parallax family shifts the pit
// further away, which stays green).
TEST_P(HeightTechnique, ShiftsTowardsTheHighSideWhenSeenFromIt) {
    if (!ensureGlContext()) return;
    Quad quad;
    quad.color = stepRow(3, 32, "0xff0000", "0x00ff00");
    quad.normalMap = stepRow(4, 32, "0x8080ffff", "0x8080ff00");
    quad.heightScale = 0.1f;
    constexpr int kSize = 128;
    auto redCount = [&](float eyeX, BumpMethod method) {
        const std::string text =
            world(viewpointAt({eyeX, 0.0f, 2.8f}) + "DirectionalLight { direction 0 0 -1 }\n" + quadShape(quad));
        const RenderResult result = renderChecked(text, kSize, kSize, method);
        const Rgba image{&result.rgba8, kSize};
        int red = 0;
        for (int x = 0; x < kSize; ++x) red += image.at(x, kSize / 2, 0) > 128 && image.at(x, kSize / 2, 1) < 128;
        return red;
    };
    const int flatFromPlus = redCount(2.0f, BumpMethod::None);
    const int bumpedFromPlus = redCount(2.0f, GetParam());
    const int flatFromMinus = redCount(-2.0f, BumpMethod::None);
    const int bumpedFromMinus = redCount(-2.0f, GetParam());
    // From +x at 35.5°: V.x/V.z ≈ 0.71, so the red part gains ≈ 0.07 in u (0.058 limited),
    // ≈ 4 pixels of the ≈ 60 the quad spans across the middle row; at least 2 must show.
    EXPECT_GE(bumpedFromPlus - flatFromPlus, 2) << "flat " << flatFromPlus << ", bumped " << bumpedFromPlus;
    EXPECT_LE(std::abs(bumpedFromMinus - flatFromMinus), 1) << "flat " << flatFromMinus << ", bumped "
                                                            << bumpedFromMinus;
}

// Mirror symmetry: a quad whose u runs along −x, lit from +x and seen from +x, must
// look exactly like the mirror image of the ordinary quad lit and seen from −x. This
// needs the tangent handedness (w = −1 on the mirrored quad) right in the normal, the
// view vector and the shift. Tolerance: 2/255 per channel inside, for rounding.
TEST_P(HeightTechnique, MirroredTextureCoordinatesLightLikeMirroredGeometry) {
    if (!ensureGlContext()) return;
    constexpr int kSize = 96;
    auto render = [&](bool mirrored) {
        Quad quad;
        quad.color = kBrickColor;
        quad.normalMap = kBrickNormalMap;
        quad.mirrored = mirrored;
        const float side = mirrored ? 1.0f : -1.0f;
        std::ostringstream light;
        light << "DirectionalLight { direction " << -side << " -0.4 -0.8 }\n";
        const std::string text = world(viewpointAt({side * 1.6f, 0.3f, 2.4f}) + light.str() + quadShape(quad));
        return renderChecked(text, kSize, kSize, GetParam());
    };
    const RenderResult plain = render(false);
    const RenderResult mirrored = render(true);
    const Rgba a{&plain.rgba8, kSize};
    const Rgba b{&mirrored.rgba8, kSize};
    int largest = 0;
    int covered = 0;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            const int mx = kSize - 1 - x;
            // Skip pixels next to the background: rasterisation of mirrored edges may differ there.
            bool interior = true;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int yy = std::clamp(y + dy, 0, kSize - 1);
                    const int xx = std::clamp(x + dx, 0, kSize - 1);
                    if (a.at(xx, yy, 3) == 0 || (a.at(xx, yy, 0) | a.at(xx, yy, 1) | a.at(xx, yy, 2)) == 0)
                        interior = false;
                }
            if (!interior) continue;
            ++covered;
            for (int c = 0; c < 3; ++c) largest = std::max(largest, std::abs(a.at(x, y, c) - b.at(mx, y, c)));
        }
    }
    EXPECT_GT(covered, kSize * kSize / 4);
    EXPECT_LE(largest, 2);
}

// Extremes: views from the normal to 89.9°, height scales 0, 1e-6, 1e3 and the
// default, normal scales 0 and 1e3, and texels decoding to (almost) the zero vector:
// no pixel of a float target may be NaN or infinite. One renderer draws them all,
// so this also shows that scales are uniforms: one program for every value.
TEST_P(HeightTechnique, NoNanOrInfAtExtremes) {
    if (!ensureGlContext()) return;
    const std::string zeroTexels =
        "PixelTexture { image 2 2 4 0x80808080 0x808080ff 0x80808000 0x8080807f }";
    for (const std::string& normalMap : {zeroTexels, kBrickNormalMap}) {
        SCOPED_TRACE(normalMap);
        Quad quad;
        quad.color = kBrickColor;
        quad.normalMap = normalMap;
        auto loaded = loadWorldString(world("PointLight { location 0.5 0.5 0.3 }\n"
                                            "DirectionalLight { direction 0.3 0.2 -1 }\n"
                                            "DirectionalLight { direction 1 0 0.05 }\n" +
                                            quadShape(quad)));
        ASSERT_FALSE(loaded->diagnostics.hasErrors()) << loaded->messages();
        ASSERT_EQ(loaded->world.shapes.size(), 1u);
        scene::ShapeInstance& shape = loaded->world.shapes[0];
        renderer::RendererOptions options;
        options.method = GetParam();
        renderer::Renderer renderer(loaded->diagnostics, options);
        renderer.setWorld(loaded->world, loaded->sources);
        constexpr int kSize = 48;
        renderer::OffscreenTarget target(kSize, kSize, renderer::TargetFormat::Rgba32F);
        for (float degrees : {0.0f, 45.0f, 80.0f, 89.0f, 89.9f}) {
            for (float heightScale : {0.0f, 1e-6f, 0.01f, 1e3f}) {
                for (float normalScale : {1.0f, 0.0f, 1e3f}) {
                    SCOPED_TRACE(std::to_string(degrees) + "° height scale " + std::to_string(heightScale) +
                                 " normal scale " + std::to_string(normalScale));
                    shape.bump.heightScale = heightScale;
                    shape.bump.normalScale = normalScale;
                    const float radians = glm::radians(degrees);
                    renderer::Camera camera;
                    camera.position = 3.0f * glm::vec3(std::sin(radians) * 0.8f, std::sin(radians) * 0.6f,
                                                       std::cos(radians));
                    camera.orientation = glm::quatLookAtRH(glm::normalize(-camera.position),
                                                           degrees > 0.0f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0));
                    camera.width = kSize;
                    camera.height = kSize;
                    camera.nearDistance = 0.05f;
                    camera.farDistance = 20.0f;
                    target.bind();
                    renderer.drawFrame(camera);
                    const std::vector<float> pixels = target.readRgbaFloat();
                    std::size_t bad = 0;
                    for (float v : pixels) bad += std::isfinite(v) ? 0 : 1;
                    EXPECT_EQ(bad, 0u);
                }
            }
        }
        EXPECT_EQ(renderer::takeGlErrors(), "");
        EXPECT_EQ(renderer.statistics().programsCompiled, 1u);
        EXPECT_EQ(renderer.statistics().programsFailed, 0u) << loaded->messages();
    }
}

INSTANTIATE_TEST_SUITE_P(Techniques, HeightTechnique, ::testing::ValuesIn(kHeightMethods), methodName);

// Self-shadowing scene: a wall (A = 1, u in [20/48, 28/48]) across a floor of depth
// s = 0.15 (A = 0), flat normals, seen head-on so that the view march barely moves.
// `lights` are X3D light nodes; ambient only comes from them.
// `texels` wide (48 by default; the wall is the texels at u in [20/48, 28/48)).
std::string wallWorld(const std::string& lights, int texels = 48) {
    Quad quad;
    std::string map = "PixelTexture { repeatS FALSE repeatT FALSE image " + std::to_string(texels) + " 1 4";
    for (int i = 0; i < texels; ++i) {
        const int at = i * 48 / texels;
        map += (at >= 20 && at < 28) ? " 0x8080ffff" : " 0x8080ff00";
    }
    quad.normalMap = map + " }";
    quad.heightScale = 0.15f;
    return world("Viewpoint { position 0 0 3 }\n" + lights + quadShape(quad));
}

constexpr int kWallSize = 128;
constexpr int kWallRow = kWallSize / 2;
// The wall's left and right edges on the middle row (the quad spans about 103 pixels
// per unit of u around the centre pixel 64): u = 20/48 and 28/48.
constexpr int kWallLeft = 64 - 9;
constexpr int kWallRight = 64 + 9;

// Lit from +x at 45° (L = (0.71, 0, 0.71)), the wall's shadow covers s·L.x/L.z = 0.15 in
// u on its −x side, about 15 pixels; the +x side and the wall's top stay lit. Both ways of
// shadowing; the map does not repeat, so the horizon must not see the wall round the back.
TEST(SteepShadow, ShadowFallsOnTheSideAwayFromTheLight) {
    if (!ensureGlContext()) return;
    const std::string text = wallWorld("DirectionalLight { direction -1 0 -1 }\n");
    const RenderResult plain = renderChecked(text, kWallSize, kWallSize, BumpMethod::Steep);
    for (const renderer::ShadowMethod shadow : kShadowMethods) {
        SCOPED_TRACE(std::string(renderer::shadowMethodName(shadow)));
        const RenderResult shadowed = renderSteepShadow(text, kWallSize, shadow);
        const Rgba a{&plain.rgba8, kWallSize};
        const Rgba b{&shadowed.rgba8, kWallSize};
        int left = 0, right = 0, top = 0;
        for (int x = 0; x < kWallSize; ++x) {
            const bool dark = b.at(x, kWallRow, 0) + 40 < a.at(x, kWallRow, 0);
            if (!dark) continue;
            if (x < kWallLeft - 1) ++left;
            else if (x > kWallRight + 1) ++right;
            else if (x > kWallLeft + 1 && x < kWallRight - 1) ++top;
        }
        EXPECT_GE(left, 10);
        EXPECT_LE(left, 20);
        EXPECT_EQ(right, 0);
        EXPECT_EQ(top, 0);
    }
}

// The horizon's shadow edge is where the wall's top edge hides the light: from a floor point
// at distance d (in u) left of the wall's top (texel centre 20, u = 0.427), the light is
// blocked while d < s·L.x/L.z. With the light at 60° from the normal (L.x/L.z = √3) that is
// 0.15·√3 = 0.26 in u: 27 pixels at the polygon, 24 on the floor 0.3 units farther from the
// camera (×3/3.3), of which the 2 at the wall's bilinear ramp are not counted. About 22, so
// longer than the 10-20 at 45°, and the march draws the same edge.
TEST(SteepShadow, HorizonShadowLengthFollowsTheLightsElevation) {
    if (!ensureGlContext()) return;
    const std::string text = wallWorld("DirectionalLight { direction -0.8660254 0 -0.5 }\n");
    const RenderResult plain = renderChecked(text, kWallSize, kWallSize, BumpMethod::Steep);
    int lengths[2] = {0, 0};
    for (int i = 0; i < 2; ++i) {
        const RenderResult shadowed = renderSteepShadow(text, kWallSize, kShadowMethods[i]);
        const Rgba a{&plain.rgba8, kWallSize};
        const Rgba b{&shadowed.rgba8, kWallSize};
        for (int x = 0; x < kWallLeft - 1; ++x) lengths[i] += b.at(x, kWallRow, 0) + 40 < a.at(x, kWallRow, 0) ? 1 : 0;
    }
    EXPECT_GE(lengths[0], 20);
    EXPECT_LE(lengths[0], 25);
    EXPECT_LE(std::abs(lengths[0] - lengths[1]), 2) << "horizon " << lengths[0] << " px, march " << lengths[1] << " px";
}

// A map wider than kMaxHorizonSide (1024): its horizon starts at level 3 (512 texels), so it takes
// 16 layers × 4 bytes × (512 + 256 + … + 1) = 65 KB, not the 525 KB of all 13 levels, and still
// casts the wall's shadow as in ShadowFallsOnTheSideAwayFromTheLight (the view march then reads
// the normal map, and the shadow is a fetch of its own).
TEST(SteepShadow, HorizonOfAWideMapStartsAtASmallerLevel) {
    if (!ensureGlContext()) return;
    const std::string text = wallWorld("DirectionalLight { direction -1 0 -1 }\n", 4100);
    const RenderResult plain = renderChecked(text, kWallSize, kWallSize, BumpMethod::Steep);
    const RenderResult shadowed = renderSteepShadow(text, kWallSize, renderer::ShadowMethod::Horizon);
    const std::uint64_t horizonBytes = shadowed.statistics.textureBytes - plain.statistics.textureBytes;
    EXPECT_EQ(horizonBytes, 64u * (512 + 256 + 128 + 64 + 32 + 16 + 8 + 4 + 2 + 1));
    const Rgba a{&plain.rgba8, kWallSize};
    const Rgba b{&shadowed.rgba8, kWallSize};
    int left = 0, right = 0;
    for (int x = 0; x < kWallSize; ++x) {
        if (!(b.at(x, kWallRow, 0) + 40 < a.at(x, kWallRow, 0))) continue;
        if (x < kWallLeft - 1) ++left;
        else if (x > kWallRight + 1) ++right;
    }
    EXPECT_GE(left, 10);
    EXPECT_LE(left, 20);
    EXPECT_EQ(right, 0);
}

// With one light the view march reads the horizon map and takes the normal and the light's
// horizon from the texel it stops at (HORIZON_MARCH); with more it reads the normal map and
// fetches each light's horizon. A second light that adds nothing (intensity and ambient 0)
// switches paths, so the two pictures must agree: the same shadow, the normal up to the horizon
// map's 8-bit x and y (z rebuilt), within 3/255. The wall world's normals are tilted here, to
// (0.51, −0.25, 0.63) before normalising, so that the rebuilt normal shows.
TEST(SteepShadow, OneLightMarchesTheHorizonMapAsSeveralLightsFetchIt) {
    if (!ensureGlContext()) return;
    auto tilted = [](std::string text) {
        for (std::size_t at = text.find("0x8080ff"); at != std::string::npos; at = text.find("0x8080ff", at))
            text.replace(at, 8, "0xc160d0");
        return text;
    };
    const std::string light = "DirectionalLight { direction -1 0 -1 }\n";
    const RenderResult one = renderSteepShadow(tilted(wallWorld(light)), kWallSize, renderer::ShadowMethod::Horizon);
    const RenderResult two = renderSteepShadow(
        tilted(wallWorld(light + "DirectionalLight { direction 1 0 -1 intensity 0 ambientIntensity 0 }\n")), kWallSize,
        renderer::ShadowMethod::Horizon);
    const Rgba a{&one.rgba8, kWallSize};
    const Rgba b{&two.rgba8, kWallSize};
    int largest = 0, shadowed = 0;
    for (int y = 0; y < kWallSize; ++y) {
        for (int x = 0; x < kWallSize; ++x) {
            for (int c = 0; c < 3; ++c) largest = std::max(largest, std::abs(a.at(x, y, c) - b.at(x, y, c)));
        }
    }
    const RenderResult plain = renderChecked(tilted(wallWorld(light)), kWallSize, kWallSize, BumpMethod::Steep);
    const Rgba p{&plain.rgba8, kWallSize};
    for (int x = 0; x < kWallLeft - 1; ++x) shadowed += a.at(x, kWallRow, 0) + 40 < p.at(x, kWallRow, 0) ? 1 : 0;
    EXPECT_LE(largest, 3) << "largest difference " << largest;
    EXPECT_GE(shadowed, 10);
}

// Two lights, from +x and from −x, each with ambient 0.4: where the wall blocks one
// light, the pixel keeps that light's ambient and all of the other light. So the
// shadow left of the wall must equal the same scene with the +x light's intensity 0
// (ambient kept) drawn without shadows, and symmetrically on the right. Castle halves
// the whole colour instead. Tolerance 2/255 for rounding.
TEST(SteepShadow, ShadowRemovesOnlyThatLightsDiffuse) {
    if (!ensureGlContext()) return;
    auto lights = [](float fromPlusIntensity, float fromMinusIntensity) {
        std::ostringstream out;
        out << "DirectionalLight { direction -1 0 -1 ambientIntensity 0.4 intensity " << fromPlusIntensity << " }\n"
            << "DirectionalLight { direction 1 0 -1 ambientIntensity 0.4 intensity " << fromMinusIntensity << " }\n";
        return out.str();
    };
    for (const renderer::ShadowMethod shadow : kShadowMethods) {
        SCOPED_TRACE(std::string(renderer::shadowMethodName(shadow)));
        const RenderResult both = renderSteepShadow(wallWorld(lights(0.5f, 0.5f)), kWallSize, shadow);
        const RenderResult withoutPlus = renderChecked(wallWorld(lights(0.0f, 0.5f)), kWallSize, kWallSize, BumpMethod::Steep);
        const RenderResult withoutMinus = renderChecked(wallWorld(lights(0.5f, 0.0f)), kWallSize, kWallSize, BumpMethod::Steep);
        const Rgba all{&both.rgba8, kWallSize};
        const Rgba plusOff{&withoutPlus.rgba8, kWallSize};
        const Rgba minusOff{&withoutMinus.rgba8, kWallSize};
        // Well inside the two shadows (4 to 10 pixels from the wall).
        for (int d = 4; d <= 10; ++d) {
            SCOPED_TRACE(d);
            const int xl = kWallLeft - d;
            const int xr = kWallRight + d;
            EXPECT_LE(std::abs(all.at(xl, kWallRow, 0) - plusOff.at(xl, kWallRow, 0)), 2);
            EXPECT_LE(std::abs(all.at(xr, kWallRow, 0) - minusOff.at(xr, kWallRow, 0)), 2);
            EXPECT_GT(all.at(xl, kWallRow, 0), 100) << "the other light and the ambient must remain";
        }
    }
}

// Texture fetches per pixel (RendererOptions::countTaps) at the centre of a head-on quad (V.z ≈ 1)
// with a colour texture and the normal map `image` (an SFImage), lit by `lights`.
float centreTaps(const std::string& lights, const std::string& image, BumpMethod method,
                 renderer::ShadowMethod shadow = renderer::ShadowMethod::Horizon) {
    constexpr int kSize = 32;
    Quad quad;
    quad.color = "PixelTexture { image 1 1 3 0xffffff }";
    quad.normalMap = "PixelTexture { image " + image + " }";
    auto loaded = loadWorldString(world("Viewpoint { position 0 0 3 }\n" + lights + quadShape(quad)));
    EXPECT_FALSE(loaded->diagnostics.hasErrors()) << loaded->messages();
    renderer::RendererOptions options;
    options.method = method;
    options.technique.shadowMethod = shadow;
    options.countTaps = true;
    renderer::Renderer renderer(loaded->diagnostics, options);
    renderer.setWorld(loaded->world, loaded->sources);
    renderer::OffscreenTarget target(kSize, kSize, renderer::TargetFormat::Rgba32F);
    target.bind();
    renderer.drawFrame(renderer::initialCamera(loaded->world, 0, kSize, kSize));
    const std::vector<float> pixels = target.readRgbaFloat();
    EXPECT_EQ(renderer::takeGlErrors(), "");
    return pixels[(static_cast<std::size_t>(kSize / 2) * kSize + kSize / 2) * 4];
}

// A map at the polygon (A = 1), and one whose centre is at the deepest point (A = 0) but whose
// highest height is 1 (4 × 1 texels, the first at A = 1; the centre pixel reads texels 1 and 2).
constexpr const char* kAtPolygon = "1 1 4 0x8080ffff";
constexpr const char* kDeepCentre = "4 1 4 0x8080ffff 0x8080ff00 0x8080ff00 0x8080ff00";

// Per method, for those two maps, lit head-on by one light; spec/techniques.md "Cost".
// A = 0 head-on: steep marches all round(mix(30, 10, 1)) = 10 layers (11 heights),
// relief takes parallax's guess from the entry without a step (the shift is nil at the
// centre, far within half a pixel, so the entry's texel also gives the normal: no fetch),
// steep-shadow's march adds round(mix(24, 8, 1)) − 1 = 7 shadow steps (none at A = 1, where
// nothing can rise above the point) and its horizon nothing (the one light's horizon is in the
// march's last texel; HeightTechniqueCost.SeveralLightsFetchTheirHorizons), castle-steep's float steps end
// after 10 or 11 decrements. The steep family and relief read the normal from the height
// texel at their result (no normal fetch; at A = 1 that is the entry); castle-steep, like
// Castle, fetches the normal at the unshifted uv.
struct TapCase {
    BumpMethod method;
    int atPolygon;
    int deepMin;
    int deepMax;
    renderer::ShadowMethod shadow = renderer::ShadowMethod::Horizon;
};

TEST(HeightTechniqueCost, CountsTexelTapsPerPixel) {
    if (!ensureGlContext()) return;
    constexpr TapCase kCases[] = {
        {BumpMethod::None, 1, 1, 1},         {BumpMethod::Normal, 2, 2, 2},
        {BumpMethod::Parallax, 3, 3, 3},     {BumpMethod::ParallaxLimited, 3, 3, 3},
        {BumpMethod::Steep, 2, 12, 12},      {BumpMethod::SteepShadow, 2, 12, 12},
        {BumpMethod::SteepShadow, 2, 19, 19, renderer::ShadowMethod::March},
        {BumpMethod::Relief, 2, 2, 2},       {BumpMethod::CastleSteep, 3, 13, 14},
    };
    for (const TapCase& c : kCases) {
        for (const char* image : {kAtPolygon, kDeepCentre}) {
            SCOPED_TRACE(std::string(renderer::bumpMethodName(c.method)) + " " +
                         std::string(renderer::shadowMethodName(c.shadow)) + " image " + image);
            const float taps = centreTaps("DirectionalLight { direction 0 0 -1 }\n", image, c.method, c.shadow);
            if (image == kAtPolygon) {
                EXPECT_EQ(taps, float(c.atPolygon));
            } else {
                EXPECT_GE(taps, float(c.deepMin));
                EXPECT_LE(taps, float(c.deepMax));
            }
        }
    }
}

// steep-shadow's horizon with two lights lit head-on, on the quad of CountsTexelTapsPerPixel: the
// march reads the normal map as steep does (2 taps at A = 1, 12 at A = 0) and each light's horizon
// is one fetch more.
TEST(HeightTechniqueCost, SeveralLightsFetchTheirHorizons) {
    if (!ensureGlContext()) return;
    const std::string lights = "DirectionalLight { direction 0 0 -1 }\nDirectionalLight { direction 0 0 -1 }\n";
    EXPECT_EQ(centreTaps(lights, kAtPolygon, BumpMethod::SteepShadow), 4.0f);
    EXPECT_EQ(centreTaps(lights, kDeepCentre, BumpMethod::SteepShadow), 14.0f);
}

// The steep family's march starts at the first layer at or below the map's highest height: with
// every texel at A = 0 (head-on, 10 layers) at layer 10, one height instead of 11; at A = 128/255
// at layer 5 (0.5 ≤ 0.502 < 0.6), where it stops. The march shadow of A* = 0 keeps its 7 steps.
// (castle-steep, Castle's own march, always starts at the top: CountsTexelTapsPerPixel.)
TEST(HeightTechniqueCost, MarchStartsAtTheHighestHeight) {
    if (!ensureGlContext()) return;
    const std::string light = "DirectionalLight { direction 0 0 -1 }\n";
    for (const char* image : {"1 1 4 0x8080ff00", "1 1 4 0x8080ff80"}) {
        SCOPED_TRACE(image);
        EXPECT_EQ(centreTaps(light, image, BumpMethod::Steep), 2.0f);
        EXPECT_EQ(centreTaps(light, image, BumpMethod::SteepShadow), 2.0f);
    }
    EXPECT_EQ(centreTaps(light, "1 1 4 0x8080ff00", BumpMethod::SteepShadow, renderer::ShadowMethod::March), 9.0f);
}

// Golden images: tests/data/techniques/<world>.<method>.png, thresholds in golden.tsv.
struct Golden {
    std::string world;
    BumpMethod method;
    double max;
    double mean;
};

std::vector<Golden> readGoldens() {
    std::vector<Golden> goldens;
    std::ifstream in(kDataDir / "golden.tsv");
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream fields(line);
        std::string worldName, method;
        Golden g;
        if (!(fields >> worldName >> method >> g.max >> g.mean)) continue;
        const auto parsed = renderer::bumpMethodFromName(method);
        if (!parsed) continue;
        g.world = worldName;
        g.method = *parsed;
        goldens.push_back(g);
    }
    return goldens;
}

TEST(HeightTechniqueGolden, EveryHeightTechniqueHasAGolden) {
    const std::vector<Golden> goldens = readGoldens();
    for (BumpMethod method : kHeightMethods) {
        EXPECT_TRUE(std::any_of(goldens.begin(), goldens.end(), [&](const Golden& g) { return g.method == method; }))
            << renderer::bumpMethodName(method);
    }
}

TEST(HeightTechniqueGolden, MatchesWithinThresholds) {
    if (!ensureGlContext()) return;
    constexpr int kWidth = 320;
    constexpr int kHeight = 240;
    std::filesystem::create_directories(kOutputDir);
    for (const Golden& g : readGoldens()) {
        const std::string name = g.world + "." + std::string(renderer::bumpMethodName(g.method));
        SCOPED_TRACE(name);
        auto loaded = loadWorldFile((kDataDir / (g.world + ".x3dv")).string());
        ASSERT_FALSE(loaded->diagnostics.hasErrors()) << loaded->messages();
        const RenderResult result = renderWorld(*loaded, kWidth, kHeight, g.method);
        EXPECT_EQ(result.glErrors, "");
        EXPECT_EQ(loaded->diagnostics.warningCount(), 0u) << loaded->messages();
        const imaging::Image actual = imaging::imageFromRgba8(result.rgba8, kWidth, kHeight, 3);
        const std::filesystem::path goldenPath = kDataDir / (name + ".png");
        core::DiagnosticList list;
        if (std::getenv("BUMPVIEW_UPDATE_GOLDEN") != nullptr) {
            EXPECT_TRUE(imaging::savePng(actual, goldenPath, list));
            continue;
        }
        const auto golden = imaging::loadImage(goldenPath, list, {});
        const std::filesystem::path actualPath = kOutputDir / (name + ".actual.png");
        if (!golden) {
            imaging::savePng(actual, actualPath, list);
            ADD_FAILURE() << "no golden image " << goldenPath << "; actual written to " << actualPath
                          << " (BUMPVIEW_UPDATE_GOLDEN=1 writes goldens; look at them before committing)";
            continue;
        }
        const imaging::CompareResult compared = imaging::compare(*golden, actual);
        if (compared.maxAbsDifference > g.max || compared.meanDeltaE > g.mean) {
            imaging::savePng(actual, actualPath, list);
            imaging::savePng(compared.heatMap, kOutputDir / (name + ".diff.png"), list);
        }
        EXPECT_LE(compared.maxAbsDifference, g.max) << "actual and diff written to " << kOutputDir;
        EXPECT_LE(compared.meanDeltaE, g.mean) << "actual and diff written to " << kOutputDir;
    }
}

}  // namespace
}  // namespace bumpview::testing
