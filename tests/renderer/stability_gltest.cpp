// Numerical stability of every technique at the extremes (spec/tradeoff.md "Stability"):
// grazing views up to 89.9°, heightMapScale 0, 1e-6, 1e3 and negative, degenerate and
// mirrored texture coordinates, zero-area triangles, (128,128,128) normal texels,
// coordinates around 1e7, 1000:1 non-uniform scale and 1e-6-sized triangles. Every case
// renders into an Rgba32F target and checks that no pixel is NaN or Inf; the GLSL
// techniques also check their fetch count against the documented maximum (every loop
// bounded) and, where spec/techniques.md states one, the bound of the uv shift.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "gl_test_context.h"
#include "renderer/camera.h"
#include "renderer/gl_loader.h"
#include "renderer/technique.h"

namespace bumpview::testing {
namespace {

using renderer::BumpMethod;

std::vector<BumpMethod> implementedMethods() {
    std::vector<BumpMethod> out;
    for (BumpMethod m : renderer::allBumpMethods())
        if (renderer::isImplemented(m)) out.push_back(m);
    return out;
}

bool isGlsl(BumpMethod m) {
    return m != BumpMethod::Emboss && m != BumpMethod::Dot3 && m != BumpMethod::Dot3CubeMap;
}

/// spec/techniques.md "Cost": the most fetches a pixel may make with a colour texture.
int maximumTaps(BumpMethod m) {
    switch (m) {
        case BumpMethod::None: return 1;
        case BumpMethod::Normal: return 2;
        case BumpMethod::Parallax:
        case BumpMethod::ParallaxLimited: return 3;
        case BumpMethod::Steep: return 33;
        case BumpMethod::SteepShadow: return 33 + 2 * 23;  // both lights of world(), march (horizon: 33 + 2)
        case BumpMethod::Relief: return 29;
        case BumpMethod::CastleSteep: return 65 + 1 + 1;
        case BumpMethod::Displace: return 2;
        default: return 0;
    }
}

/// The most fetches at any TechniqueOptions::layerScale: every march loop stops at
/// BUMP_MAX_LAYERS = 64 layers (64 + 1 heights; 63 shadow steps per light; relief adds 2).
int maximumTapsAtAnyLayerScale(BumpMethod m) {
    switch (m) {
        case BumpMethod::Steep: return 65 + 1 + 1;
        case BumpMethod::SteepShadow: return 65 + 1 + 1 + 2 * 63;
        case BumpMethod::Relief: return 65 + 2 + 1 + 1;
        default: return maximumTaps(m);
    }
}

/// spec/techniques.md: |uv' − uv| ≤ 10·s for the parallax family (V.z clamped at 0.1); no
/// bound is stated for castle-steep (V.z floored at 1e-3 only); displace and the others do not shift.
bool hasShiftBound(BumpMethod m) { return m != BumpMethod::CastleSteep && m != BumpMethod::None; }
double shiftBound(BumpMethod m, double scale) {
    switch (m) {
        case BumpMethod::Parallax:
        case BumpMethod::ParallaxLimited:
        case BumpMethod::Steep:
        case BumpMethod::SteepShadow:
        case BumpMethod::Relief: return 10.0 * scale * (1.0 + 1e-4) + 1e-5;
        default: return 1e-5;
    }
}

std::string methodName(const ::testing::TestParamInfo<BumpMethod>& info) {
    std::string name(renderer::bumpMethodName(info.param));
    std::replace(name.begin(), name.end(), '-', '_');
    return name;
}

const std::string kBrickNormalMap =
    "ImageTexture { url \"" + std::string(BUMPVIEW_SOURCE_DIR) + "/worlds/textures/bricks_normal_height.png\" }";
const std::string kColor = "PixelTexture { image 2 2 3 0xff8040 0x40ff80 0x8040ff 0xffffff }";

std::string number(double value) {
    std::ostringstream out;
    out.precision(17);
    out << value;
    return out.str();
}

/// A Viewpoint at `eye` looking at `target`.
std::string viewpoint(glm::dvec3 eye, glm::dvec3 target) {
    const glm::vec3 forward = glm::normalize(glm::vec3(target - eye));
    const glm::vec3 up = std::abs(forward.y) > 0.99f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
    const glm::quat orientation = glm::quatLookAtRH(forward, up);
    float angle = glm::angle(orientation);
    glm::vec3 axis = glm::axis(orientation);
    if (!(std::abs(angle) > 1e-6f)) axis = glm::vec3(0, 0, 1), angle = 0.0f;
    return "Viewpoint { position " + number(eye.x) + ' ' + number(eye.y) + ' ' + number(eye.z) + " orientation " +
           number(axis.x) + ' ' + number(axis.y) + ' ' + number(axis.z) + ' ' + number(angle) + " }\n";
}

struct Surface {
    std::string normalMap = kBrickNormalMap;
    std::string heightScale = "0.05";
    std::string points = "-1 -1 0, 1 -1 0, 1 1 0, -1 1 0";
    std::string texCoords = "0 0, 1 0, 1 1, 0 1";
    std::string coordIndex = "0 1 2 3 -1";
    std::string transform;  ///< Fields of an enclosing Transform, "" for none.
};

std::string world(const std::string& view, const Surface& s) {
    std::string shape = "Shape { appearance Appearance { material Material { diffuseColor 1 1 1 specularColor 0.5 0.5 0.5 }\n"
                        "  texture " + kColor + "\n  normalMap " + s.normalMap + "\n  heightMapScale " + s.heightScale +
                        " }\n  geometry IndexedFaceSet { solid FALSE coordIndex [ " + s.coordIndex +
                        " ]\n    coord Coordinate { point [ " + s.points + " ] }\n    texCoord TextureCoordinate { point [ " +
                        s.texCoords + " ] } } }\n";
    // The lights move with the shape, so that a translated world is lit the same.
    shape = "DirectionalLight { direction -0.5 -0.4 -0.6 }\nPointLight { location 0 1 1 radius 10 }\n" + shape;
    if (!s.transform.empty()) shape = "Transform { " + s.transform + " children [\n" + shape + "] }\n";
    return "#X3D V3.3 utf8\nPROFILE Interchange\nNavigationInfo { headlight FALSE }\n" + view + shape;
}

struct Output {
    std::vector<float> color, uv, taps;
    std::string diagnostics;
    std::size_t warnings = 0, errors = 0;
    std::string glErrors;
};

constexpr int kSize = 64;

Output render(const std::string& text, BumpMethod method, float layerScale = 1.0f,
              renderer::ShadowMethod shadow = renderer::ShadowMethod::Horizon) {
    Output out;
    auto loaded = loadWorldString(text);
    out.diagnostics = loaded->messages();
    out.warnings = loaded->diagnostics.warningCount();
    out.errors = loaded->diagnostics.errorCount();
    const renderer::Camera camera = renderer::initialCamera(loaded->world, loaded->world.viewpoints.empty() ? -1 : 0,
                                                            kSize, kSize);
    auto pass = [&](bool uv, bool taps) {
        renderer::RendererOptions options;
        options.method = method;
        options.technique.layerScale = layerScale;
        options.technique.shadowMethod = shadow;
        options.outputShiftedUV = uv;
        options.countTaps = taps;
        renderer::Renderer r(loaded->diagnostics, options);
        r.setWorld(loaded->world, loaded->sources);
        renderer::OffscreenTarget target(kSize, kSize, renderer::TargetFormat::Rgba32F);
        target.bind();
        r.drawFrame(camera);
        EXPECT_EQ(r.statistics().programsFailed, 0u) << loaded->messages();
        return target.readRgbaFloat();
    };
    out.color = pass(false, false);
    if (isGlsl(method)) {
        out.uv = pass(true, false);
        out.taps = pass(false, true);
    }
    out.glErrors = renderer::takeGlErrors();
    return out;
}

int nonFinite(const std::vector<float>& pixels) {
    return static_cast<int>(std::count_if(pixels.begin(), pixels.end(), [](float v) { return !std::isfinite(v); }));
}

class Stability : public ::testing::TestWithParam<BumpMethod> {
protected:
    /// Renders and checks: no diagnostics of kind error, no GL error, no NaN/Inf in any output,
    /// fetches within the documented maximum, and the uv shift against the unshifted uv (the
    /// `normal` technique's output) within the stated bound when `scale` is given. steep-shadow is
    /// checked with both ways of shadowing.
    Output check(const std::string& text, double scale = -1.0) {
        const BumpMethod method = GetParam();
        Output out = render(text, method, layerScale_);
        EXPECT_EQ(out.errors, 0u) << out.diagnostics;
        checkOutput(out, method);
        if (method == BumpMethod::SteepShadow) {
            SCOPED_TRACE("--shadow march");
            checkOutput(render(text, method, layerScale_, renderer::ShadowMethod::March), method);
        }
        if (!isGlsl(method)) return out;
        if (scale >= 0.0 && hasShiftBound(method) && method != BumpMethod::Displace) {
            const Output unshifted = render(text, BumpMethod::Normal);
            double largest = 0.0;
            // Background pixels are (0, 0, 0); f₀ = 0 alone is a shadowed pixel.
            auto background = [](const std::vector<float>& uv, std::size_t i) {
                return uv[i] == 0.0f && uv[i + 1] == 0.0f && uv[i + 2] == 0.0f;
            };
            for (std::size_t i = 0; i < out.uv.size(); i += 4) {
                if (background(out.uv, i) || background(unshifted.uv, i)) continue;
                largest = std::max(largest, std::hypot(double(out.uv[i]) - unshifted.uv[i],
                                                       double(out.uv[i + 1]) - unshifted.uv[i + 1]));
            }
            EXPECT_LE(largest, shiftBound(method, scale));
        }
        return out;
    }
    /// No GL error, no NaN/Inf in any output, fetches within the documented maximum.
    void checkOutput(const Output& out, BumpMethod method) const {
        EXPECT_EQ(out.glErrors, "");
        EXPECT_EQ(nonFinite(out.color), 0) << "colour";
        if (!isGlsl(method)) return;
        EXPECT_EQ(nonFinite(out.uv), 0) << "shifted uv";
        EXPECT_EQ(nonFinite(out.taps), 0) << "taps";
        float most = 0.0f;
        for (std::size_t i = 0; i < out.taps.size(); i += 4) most = std::max(most, out.taps[i]);
        const int allowed = layerScale_ == 1.0f ? maximumTaps(method) : maximumTapsAtAnyLayerScale(method);
        EXPECT_LE(most, static_cast<float>(allowed));
    }
    float layerScale_ = 1.0f;  ///< TechniqueOptions::layerScale of the technique under test.
};

std::string grazing(double degrees) {
    const double t = glm::radians(degrees);
    return viewpoint({0.3 + 2.0 * std::sin(t) * 0.8, 2.0 * std::sin(t) * 0.6, 2.0 * std::cos(t)}, {0.3, 0.0, 0.0});
}

TEST_P(Stability, GrazingView80Degrees) {
    if (!ensureGlContext()) return;
    check(world(grazing(80.0), Surface{}), 0.05);
}

TEST_P(Stability, GrazingView89Degrees) {
    if (!ensureGlContext()) return;
    check(world(grazing(89.0), Surface{}), 0.05);
}

TEST_P(Stability, GrazingView89_9Degrees) {
    if (!ensureGlContext()) return;
    check(world(grazing(89.9), Surface{}), 0.05);
}

TEST_P(Stability, HeightScaleZeroIsRejectedWithWarning) {
    if (!ensureGlContext()) return;
    Surface s;
    s.heightScale = "0";
    const Output out = check(world(grazing(70.0), s), 0.01);  // the default replaces it
    EXPECT_NE(out.diagnostics.find("warning: 'heightMapScale' must be > 0"), std::string::npos) << out.diagnostics;
}

TEST_P(Stability, HeightScaleOneMillionth) {
    if (!ensureGlContext()) return;
    Surface s;
    s.heightScale = "1e-6";
    const Output out = check(world(grazing(85.0), s), 1e-6);
    EXPECT_EQ(out.warnings, 0u) << out.diagnostics;
}

TEST_P(Stability, HeightScaleThousand) {
    if (!ensureGlContext()) return;
    Surface s;
    s.heightScale = "1e3";
    const Output out = check(world(grazing(60.0), s), 1e3);
    EXPECT_EQ(out.warnings, 0u) << out.diagnostics;
}

TEST_P(Stability, NegativeHeightScaleIsRejectedWithWarning) {
    if (!ensureGlContext()) return;
    Surface s;
    s.heightScale = "-0.05";
    const Output out = check(world(grazing(45.0), s), 0.01);
    EXPECT_NE(out.diagnostics.find("warning: 'heightMapScale' must be > 0, found -0.05"), std::string::npos)
        << out.diagnostics;
}

TEST_P(Stability, DegenerateTextureCoordinates) {
    if (!ensureGlContext()) return;
    Surface s;
    s.texCoords = "0.5 0.5, 0.5 0.5, 0.5 0.5, 0.5 0.5";
    check(world(grazing(40.0), s), 0.05);
    s.texCoords = "0 0, 1 1, 1 1, 0 0";  // collinear: T and B parallel
    check(world(grazing(40.0), s), 0.05);
}

TEST_P(Stability, MirroredTextureCoordinates) {
    if (!ensureGlContext()) return;
    Surface s;
    s.texCoords = "1 0, 0 0, 0 1, 1 1";
    check(world(grazing(50.0), s), 0.05);
}

TEST_P(Stability, ZeroAreaTriangles) {
    if (!ensureGlContext()) return;
    Surface s;
    s.points = "-1 -1 0, 1 -1 0, 1 1 0, -1 1 0, 0 0 0, 0 0 0, 0.5 0.5 0";
    s.texCoords = "0 0, 1 0, 1 1, 0 1, 0.5 0.5, 0.5 0.5, 0.7 0.7";
    s.coordIndex = "0 1 2 3 -1 4 5 6 -1 4 4 4 -1 0 4 2 -1";  // coincident, a repeated point, collinear
    check(world(grazing(30.0), s), 0.05);
}

TEST_P(Stability, FlatGreyNormalTexels) {
    if (!ensureGlContext()) return;
    Surface s;
    s.normalMap = "PixelTexture { image 2 2 4 0x80808080 0x80808080 0x80808080 0x808080ff }";
    check(world(grazing(60.0), s), 0.05);
}

// Coordinates around 1e7: the same quad and view, translated by 1e7 on every axis, must give
// the image at the origin. A float world-to-eye product loses ~1 unit at 1e7; the renderer
// composes eyeFromLocal relative to the camera in double precision (spec/tradeoff.md).
TEST_P(Stability, CoordinatesAroundTenMillionRenderLikeTheOrigin) {
    if (!ensureGlContext()) return;
    const double offset = 1e7;
    // Whole numbers: exactly representable as floats at 1e7 (SFVec3f is single precision).
    const glm::dvec3 eye(1.0, 1.0, 2.0), target(0.0, 0.0, 0.0);
    Surface near;
    Surface far;
    far.transform = "translation " + number(offset) + ' ' + number(offset) + ' ' + number(offset);
    const Output atOrigin = check(world(viewpoint(eye, target), near), 0.05);
    const Output atOffset =
        check(world(viewpoint(eye + glm::dvec3(offset), target + glm::dvec3(offset)), far), 0.05);
    ASSERT_EQ(atOrigin.color.size(), atOffset.color.size());
    int differing = 0;
    for (std::size_t i = 0; i < atOrigin.color.size(); ++i)
        if (std::abs(atOrigin.color[i] - atOffset.color[i]) > 0.05f) ++differing;
    // Allowed: one row/column of edge pixels (the viewpoint's float orientation differs in its last bit).
    EXPECT_LE(differing, 4 * 2 * kSize) << "of " << atOrigin.color.size() << " channel values";
}

TEST_P(Stability, NonUniformScaleThousandToOne) {
    if (!ensureGlContext()) return;
    Surface s;
    s.transform = "scale 1000 1 1";
    check(world(viewpoint({300.0, 1.2, 2.5}, {0.0, 0.0, 0.0}), s), 0.05);
}

TEST_P(Stability, TrianglesOfOneMillionth) {
    if (!ensureGlContext()) return;
    Surface s;
    s.points = "-1e-6 -1e-6 0, 1e-6 -1e-6 0, 1e-6 1e-6 0, -1e-6 1e-6 0";
    const Output out = check(world(viewpoint({1e-6, 0.8e-6, 2.5e-6}, {0.0, 0.0, 0.0}), s), 0.05);
    int covered = 0;
    for (std::size_t i = 0; i < out.color.size(); i += 4)
        if (out.color[i] + out.color[i + 1] + out.color[i + 2] > 0.0f) ++covered;
    EXPECT_GT(covered, kSize * kSize / 10) << "the tiny quad should fill much of the view";
}

// The bench's step sweep multiplies every layer count (TechniqueOptions::layerScale): none, a huge
// and a NaN factor must still end every loop within BUMP_MAX_LAYERS, at a grazing 89.9° view of a
// deep map where the marches are longest.
TEST_P(Stability, LayerScaleExtremesKeepEveryLoopBounded) {
    if (!ensureGlContext()) return;
    Surface s;
    s.heightScale = "0.1";
    for (float layerScale : {0.0f, 1e6f, std::numeric_limits<float>::quiet_NaN()}) {
        SCOPED_TRACE("layerScale " + number(layerScale));
        layerScale_ = layerScale;
        check(world(grazing(89.9), s), 0.1);
    }
}

INSTANTIATE_TEST_SUITE_P(EveryTechnique, Stability, ::testing::ValuesIn(implementedMethods()), methodName);

}  // namespace
}  // namespace bumpview::testing
