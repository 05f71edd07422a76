// MultiTexture (spec/multitexture.md): every Table 18.3 mode, the sources, the functions
// and the split syntax checked at the centre pixel against the formula computed here,
// and Castle's multi_texturing worlds compared with their reference pictures.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <gtest/gtest.h>

#include "gl_test_context.h"
#include "imaging/compare.h"
#include "imaging/image_io.h"

namespace bumpview::testing {
namespace {

using glm::vec3;
using glm::vec4;

constexpr int kSize = 32;

// The colours of the tiny worlds. Texture alphas below 1 make the result's alpha visible:
// blended over the black clear colour the pixel is rgb·alpha.
constexpr vec4 kFirst{0.6f, 0.3f, 0.8f, 0.75f};   // stage 0 texture
constexpr vec4 kSecond{0.2f, 0.9f, 0.45f, 0.4f};  // stage 1 texture
constexpr vec3 kEmissive{0.5f, 0.25f, 0.9f};      // the lit colour: no lights, so emissive only
constexpr float kTransparency = 0.2f;             // DIFFUSE alpha 0.8
constexpr vec4 kFactor{0.3f, 0.55f, 0.7f, 0.6f};  // MultiTexture.color, alpha

std::string hexColor(vec4 c) {
    char text[16];
    auto byte = [](float v) { return static_cast<unsigned>(std::lround(v * 255.0f)); };
    std::snprintf(text, sizeof text, "0x%02X%02X%02X%02X", byte(c.r), byte(c.g), byte(c.b), byte(c.a));
    return text;
}

vec4 quantized(vec4 c) { return glm::round(c * 255.0f) / 255.0f; }

/// A quad filling the view, lit by nothing (headlight off), with a MultiTexture of 1×1
/// PixelTextures. `fields` go into the MultiTexture node.
std::string world(const std::vector<vec4>& textures, const std::string& fields, bool material = true,
                  vec4 factorColor = kFactor) {
    std::string text = "#X3D V3.2 utf8\nPROFILE Interchange\nNavigationInfo { headlight FALSE }\n"
                       "Viewpoint { position 0 0 1 fieldOfView 1.5 }\nShape {\n  appearance Appearance {\n";
    if (material) {
        char m[160];
        std::snprintf(m, sizeof m, "    material Material { diffuseColor 0 0 0 emissiveColor %g %g %g transparency %g }\n",
                      kEmissive.r, kEmissive.g, kEmissive.b, kTransparency);
        text += m;
    }
    char factor[96];
    std::snprintf(factor, sizeof factor, " color %g %g %g alpha %g ", factorColor.r, factorColor.g, factorColor.b,
                  factorColor.a);
    text += "    texture MultiTexture {" + std::string(factor) + fields + "\n      texture [";
    for (const vec4& t : textures) text += " PixelTexture { image 1 1 4 " + hexColor(t) + " }";
    text += " ]\n    }\n  }\n  geometry IndexedFaceSet { coord Coordinate { point [-4 -4 0, 4 -4 0, 4 4 0, -4 4 0] }\n"
            "    coordIndex [0 1 2 3] texCoord TextureCoordinate { point [0 0, 1 0, 1 1, 0 1] } }\n}\n";
    return text;
}

struct Rendered {
    vec4 centre{0.0f};
    std::string messages;
};

Rendered renderCentre(const std::string& text) {
    Rendered out;
    auto loaded = loadWorldString(text);
    out.messages = loaded->messages();
    const RenderResult result = renderWorld(*loaded, kSize, kSize);
    EXPECT_EQ(result.glErrors, "");
    if (result.rgba8.empty()) return out;
    const std::size_t i = (static_cast<std::size_t>(kSize / 2) * kSize + kSize / 2) * 4;
    out.centre = vec4(result.rgba8[i], result.rgba8[i + 1], result.rgba8[i + 2], result.rgba8[i + 3]) / 255.0f;
    return out;
}

// ---- The formulas, written out from Table 18.3 (Arg1 = texture, Arg2 = source) ----

vec4 clamp01(vec4 v) { return glm::clamp(v, vec4(0.0f), vec4(1.0f)); }

float dot3(vec4 a, vec4 b) { return 4.0f * glm::dot(vec3(a) - 0.5f, vec3(b) - 0.5f); }

/// One mode on both channels (alpha by the same rule), before clamping.
vec4 mode(const std::string& name, vec4 a1, vec4 a2, vec4 current, vec4 diffuse) {
    auto blend = [&](float f) { return a1 * f + a2 * (1.0f - f); };
    auto rgbWithModulatedAlpha = [&](vec3 rgb) { return vec4(rgb, a1.a * a2.a); };
    if (name == "MODULATE") return a1 * a2;
    if (name == "MODULATE2X") return 2.0f * a1 * a2;
    if (name == "MODULATE4X") return 4.0f * a1 * a2;
    if (name == "REPLACE" || name == "SELECTARG1") return a1;
    if (name == "SELECTARG2") return a2;
    if (name == "ADD") return a1 + a2;
    if (name == "ADDSIGNED") return a1 + a2 - 0.5f;
    if (name == "ADDSIGNED2X") return 2.0f * (a1 + a2 - 0.5f);
    if (name == "ADDSMOOTH") return a1 + a2 - a1 * a2;
    if (name == "SUBTRACT") return a1 - a2;
    if (name == "BLENDDIFFUSEALPHA") return blend(diffuse.a);
    if (name == "BLENDTEXTUREALPHA") return blend(a1.a);
    if (name == "BLENDFACTORALPHA") return blend(kFactor.a);
    if (name == "BLENDCURRENTALPHA") return blend(current.a);
    if (name == "MODULATEALPHA_ADDCOLOR") return rgbWithModulatedAlpha(vec3(a1) + a1.a * vec3(a2));
    if (name == "MODULATEINVALPHA_ADDCOLOR") return rgbWithModulatedAlpha((1.0f - a1.a) * vec3(a2) + vec3(a1));
    if (name == "MODULATEINVCOLOR_ADDALPHA") return rgbWithModulatedAlpha((vec3(1.0f) - vec3(a1)) * vec3(a2) + a1.a);
    if (name == "DOTPRODUCT3") return vec4(dot3(a1, a2));
    if (name == "OFF") return current;
    ADD_FAILURE() << "no formula for " << name;
    return vec4(0.0f);
}

/// The pixel a shape of final colour `c` leaves on black: blended (rgb·a) when a < 1.
vec4 onBlack(vec4 c) { return c.a < 1.0f ? vec4(vec3(c) * c.a, 1.0f) : vec4(vec3(c), 1.0f); }

const vec4 kLit{kEmissive, 1.0f - kTransparency};

void expectNear(vec4 actual, vec4 expected, const std::string& what) {
    // 8-bit textures and target: the inputs are quantised and the output is rounded, and
    // 2X/4X modes amplify the input rounding, hence 3/255.
    constexpr float kTolerance = 3.0f / 255.0f;
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(actual[c], expected[c], kTolerance) << what << " channel " << c << " expected (" << expected.r
                                                      << ", " << expected.g << ", " << expected.b << ") got ("
                                                      << actual.r << ", " << actual.g << ", " << actual.b << ")";
}

constexpr std::array<const char*, 20> kModes = {
    "MODULATE",          "MODULATE2X",       "MODULATE4X",       "REPLACE",
    "SELECTARG1",        "SELECTARG2",       "ADD",              "ADDSIGNED",
    "ADDSIGNED2X",       "ADDSMOOTH",        "SUBTRACT",         "BLENDDIFFUSEALPHA",
    "BLENDTEXTUREALPHA", "BLENDFACTORALPHA", "BLENDCURRENTALPHA", "MODULATEALPHA_ADDCOLOR",
    "MODULATEINVALPHA_ADDCOLOR", "MODULATEINVCOLOR_ADDALPHA", "DOTPRODUCT3", "OFF",
};

class MultiTextureMode : public ::testing::TestWithParam<const char*> {};

// Stage 0 REPLACEs the lit colour with the first texture; stage 1 applies the mode under
// test with the second texture as Arg1 and that as Arg2.
TEST_P(MultiTextureMode, CentrePixelFollowsTable18_3) {
    if (!ensureGlContext()) return;
    const std::string name = GetParam();
    const vec4 first = quantized(kFirst), second = quantized(kSecond);
    const Rendered r = renderCentre(world({kFirst, kSecond}, "mode [\"REPLACE\" \"" + name + "\"]"));
    EXPECT_EQ(r.messages, "");
    const vec4 expected = clamp01(mode(name, second, first, first, kLit));
    expectNear(r.centre, onBlack(expected), name);
}

INSTANTIATE_TEST_SUITE_P(EveryMode, MultiTextureMode, ::testing::ValuesIn(kModes),
                         [](const ::testing::TestParamInfo<const char*>& info) { return std::string(info.param); });

TEST(MultiTexture, FirstStageCombinesWithTheLitColour) {
    if (!ensureGlContext()) return;
    const vec4 first = quantized(kFirst);
    for (const char* name : {"MODULATE", "ADD", "SUBTRACT", "SELECTARG2", "BLENDCURRENTALPHA"}) {
        const Rendered r = renderCentre(world({kFirst}, std::string("mode \"") + name + "\""));
        expectNear(r.centre, onBlack(clamp01(mode(name, first, kLit, kLit, kLit))), name);
    }
}

TEST(MultiTexture, SourcesSelectArg2) {
    if (!ensureGlContext()) return;
    const vec4 first = quantized(kFirst), second = quantized(kSecond);
    const vec4 specular{0.0f, 0.0f, 0.0f, kLit.a};  // no lights: no specular
    const std::pair<const char*, vec4> sources[] = {{"DIFFUSE", kLit}, {"SPECULAR", specular}, {"FACTOR", kFactor}};
    for (const auto& [source, arg2] : sources) {
        for (const char* name : {"MODULATE", "ADD", "SELECTARG2", "SUBTRACT"}) {
            const Rendered r = renderCentre(world({kFirst, kSecond}, std::string("mode [\"REPLACE\" \"") + name +
                                                                          "\"] source [\"\" \"" + source + "\"]"));
            EXPECT_EQ(r.messages, "");
            expectNear(r.centre, onBlack(clamp01(mode(name, second, arg2, first, kLit))),
                       std::string(name) + " with " + source);
        }
    }
}

TEST(MultiTexture, SplitModeAndSourceSeparateRgbFromAlpha) {
    if (!ensureGlContext()) return;
    const vec4 first = quantized(kFirst), second = quantized(kSecond);
    // RGB: ADD with the previous stage; alpha: SELECTARG2 of FACTOR.
    const Rendered r = renderCentre(world({kFirst, kSecond}, "mode [\"REPLACE\" \"ADD / SELECTARG2\"] "
                                                             "source [\"\" \" / FACTOR\"]"));
    EXPECT_EQ(r.messages, "");
    const vec4 rgb = clamp01(mode("ADD", second, first, first, kLit));
    const vec4 alpha = clamp01(mode("SELECTARG2", second, kFactor, first, kLit));
    expectNear(r.centre, onBlack(vec4(vec3(rgb), alpha.a)), "ADD / SELECTARG2");
}

TEST(MultiTexture, FunctionsActOnTheStageResult) {
    if (!ensureGlContext()) return;
    const vec4 first = quantized(kFirst), second = quantized(kSecond);
    const vec4 modulated = clamp01(mode("MODULATE", second, first, first, kLit));
    const Rendered complement =
        renderCentre(world({kFirst, kSecond}, "mode [\"REPLACE\" \"MODULATE\"] function [\"\" \"COMPLEMENT\"]"));
    EXPECT_EQ(complement.messages, "");
    expectNear(complement.centre, onBlack(vec4(vec3(1.0f) - vec3(modulated), modulated.a)), "COMPLEMENT");
    const Rendered replicate =
        renderCentre(world({kFirst, kSecond}, "mode [\"REPLACE\" \"MODULATE\"] function [\"\" \"ALPHAREPLICATE\"]"));
    expectNear(replicate.centre, onBlack(vec4(vec3(modulated.a), modulated.a)), "ALPHAREPLICATE");
    // COMPLEMENT of stage 0 feeds stage 1 (functions.x3dv's double complement).
    const Rendered twice = renderCentre(
        world({kFirst, kSecond}, "mode [\"REPLACE\" \"MODULATE\"] function [\"COMPLEMENT\" \"COMPLEMENT\"]"));
    const vec4 inverted{vec3(1.0f) - vec3(first), first.a};
    const vec4 stage1 = clamp01(mode("MODULATE", second, inverted, inverted, kLit));
    expectNear(twice.centre, onBlack(vec4(vec3(1.0f) - vec3(stage1), stage1.a)), "COMPLEMENT twice");
}

// A range-compressed tangent-space normal in the texture and the light vector in
// MultiTexture.color (dot_product.x3dv's set-up), on an unlit shape.
TEST(MultiTexture, DotProduct3WithFactorLightIsClampedAndWritesRgbaOrRgb) {
    if (!ensureGlContext()) return;
    struct Case {
        vec4 normal;
        vec3 light;
    };
    const Case cases[] = {{{0.8f, 0.5f, 0.9f, 1.0f}, {0.5f, 0.85f, 0.85f}},  // d = 0.56
                          {{0.5f, 0.5f, 1.0f, 1.0f}, {0.5f, 0.5f, 1.0f}},    // d = 1
                          {{0.1f, 0.5f, 0.5f, 1.0f}, {0.9f, 0.5f, 0.5f}},    // d < 0: clamped to 0
                          {{1.0f, 1.0f, 1.0f, 1.0f}, {1.0f, 1.0f, 1.0f}}};   // d = 3: clamped to 1
    for (const Case& c : cases) {
        const vec4 light{c.light, 1.0f};
        const vec4 normal = quantized(c.normal);
        const float d = std::clamp(dot3(normal, light), 0.0f, 1.0f);
        const Rendered rgba = renderCentre(world({c.normal}, "source \"FACTOR\" mode \"DOTPRODUCT3\"", false, light));
        expectNear(rgba.centre, onBlack(vec4(d)), "DOTPRODUCT3 (RGBA) d=" + std::to_string(d));
        const Rendered rgb =
            renderCentre(world({c.normal}, "source \"FACTOR\" mode \"DOTPRODUCT3 / REPLACE\"", false, light));
        expectNear(rgb.centre, onBlack(vec4(vec3(d), normal.a)), "DOTPRODUCT3 / REPLACE d=" + std::to_string(d));
    }
}

TEST(MultiTexture, MissingModesModulateAndUnknownModesWarnWithLocation) {
    if (!ensureGlContext()) return;
    const vec4 first = quantized(kFirst), second = quantized(kSecond);
    // Castle model-viewer #124: a two-entry mode list with three textures.
    const Rendered three = renderCentre(world({kFirst, kSecond, kSecond}, "mode [\"REPLACE\" \"ADD\"]"));
    EXPECT_EQ(three.messages, "");
    const vec4 added = clamp01(mode("ADD", second, first, first, kLit));
    expectNear(three.centre, onBlack(clamp01(mode("MODULATE", second, added, added, kLit))), "third stage MODULATE");

    const Rendered unknown = renderCentre(world({kFirst, kSecond}, "mode [\"REPLACE\" \"MULTIPLY\"]"));
    EXPECT_EQ(unknown.messages, "<in>:8:13: warning: 'mode' of stage 1 is 'MULTIPLY', which is not a MultiTexture "
                                "mode; using 'MODULATE'\n");
    expectNear(unknown.centre, onBlack(clamp01(mode("MODULATE", second, first, first, kLit))), "MULTIPLY → MODULATE");
}

TEST(MultiTexture, EachStageUsesItsCoordinateSetAndTransform) {
    if (!ensureGlContext()) return;
    // A 2×1 texture (red | green) on stage 0 and (blue | white) on stage 1, ADDed. Set 0
    // maps the quad to s = 0.25 (red), set 1 to s = 0.75 (white); the transform of stage 1
    // then shifts it by −0.5 (blue).
    const std::string text =
        "#X3D V3.2 utf8\nPROFILE Interchange\nNavigationInfo { headlight FALSE }\nViewpoint { position 0 0 1 fieldOfView 1.5 }\n"
        "Shape { appearance Appearance {\n"
        "  texture MultiTexture { mode [\"REPLACE\" \"ADD\"] texture [\n"
        "    PixelTexture { image 2 1 3 0xFF0000 0x00FF00 repeatS FALSE }\n"
        "    PixelTexture { image 2 1 3 0x0000FF 0xFFFFFF repeatS FALSE } ] }\n"
        "  textureTransform MultiTextureTransform { textureTransform [ TextureTransform { }\n"
        "    TextureTransform { translation -0.5 0 } ] } }\n"
        "  geometry IndexedFaceSet { coord Coordinate { point [-4 -4 0, 4 -4 0, 4 4 0, -4 4 0] } coordIndex [0 1 2 3]\n"
        "    texCoord MultiTextureCoordinate { texCoord [\n"
        "      TextureCoordinate { point [0.25 0.5, 0.25 0.5, 0.25 0.5, 0.25 0.5] }\n"
        "      TextureCoordinate { point [0.75 0.5, 0.75 0.5, 0.75 0.5, 0.75 0.5] } ] } } }\n";
    const Rendered r = renderCentre(text);
    EXPECT_EQ(r.messages, "");
    expectNear(r.centre, vec4(1.0f, 0.0f, 1.0f, 1.0f), "red + blue");
}

// ---- Castle's multi_texturing worlds against their reference pictures ----

struct CorpusWorld {
    const char* file;
    double minSsim;
};

// Thresholds: the SSIM measured on Mesa 22.3 llvmpipe (in brackets, 2026-12-14) minus about
// 0.02-0.03 for other Mesa versions and filtering. What keeps them below 1: the Text captions'
// strokes (Castle magnifies 20-pixel hinted glyph bitmaps; the size follows Castle's rule,
// spec/rendering.md "Text"; most of modes_blend's picture is caption) and the deliberate
// differences of spec/multitexture.md (DOTPRODUCT3 alpha, BLENDDIFFUSEALPHA). A broken mode or
// stage order drops a world well below its threshold (a grey or wrongly coloured quad changes
// whole 11×11 windows).
constexpr CorpusWorld kCorpusWorlds[] = {
    {"dot_product.x3dv", 0.92},                      // [0.945]
    {"dot_product.x3d", 0.92},                       // [0.945]
    {"modes_and_sources.x3dv", 0.97},                // [0.996]
    {"modes_blend.x3d", 0.845},                      // [0.865]
    {"primitives.x3dv", 0.96},                       // [0.996]
    {"transform_and_coordinates_faces.x3dv", 0.96},  // [0.995]
    {"functions.x3dv", 0.96},                        // [0.995]
};

class MultiTextureCorpus : public ::testing::TestWithParam<CorpusWorld> {};

TEST_P(MultiTextureCorpus, LooksLikeCastleReference) {
    if (!ensureGlContext()) return;
    const std::filesystem::path dir = std::filesystem::path(BUMPVIEW_CORPUS_DIR) / "cge-demo-models/multi_texturing";
    const std::string file = GetParam().file;
    auto loaded = loadWorldFile((dir / file).string());
    ASSERT_FALSE(loaded->diagnostics.hasErrors()) << loaded->messages();
    // Castle clears to grey 0.1 when a world has no Background; so does this comparison.
    if (!loaded->world.background) {
        scene::BackgroundInputs background;
        background.skyColor = {vec3(0.1f)};
        loaded->world.background = background;
    }
    constexpr int kWidth = 1536, kHeight = 864;  // the reference pictures' size
    const RenderResult result = renderWorld(*loaded, kWidth, kHeight);
    EXPECT_EQ(result.glErrors, "");
    ASSERT_EQ(result.rgba8.size(), static_cast<std::size_t>(kWidth) * kHeight * 4);
    const imaging::Image actual = imaging::imageFromRgba8(result.rgba8, kWidth, kHeight, 3);
    const std::string stem = file.substr(0, file.find('.'));
    core::DiagnosticList list;
    const auto reference = imaging::loadImage(dir / (stem + "_screen.png"), list, {});
    ASSERT_TRUE(reference.has_value()) << stem;
    const imaging::CompareResult compared = imaging::compare(*reference, actual);
    const std::filesystem::path output = BUMPVIEW_TEST_OUTPUT_DIR;
    std::filesystem::create_directories(output);
    imaging::savePng(actual, output / (file + ".png"), list);
    std::printf("%s: SSIM %.4f, mean Delta E %.2f\n", file.c_str(), compared.ssim, compared.meanDeltaE);
    EXPECT_GE(compared.ssim, GetParam().minSsim) << file << " rendered to " << (output / (file + ".png"));
}

INSTANTIATE_TEST_SUITE_P(CastleMultiTexturing, MultiTextureCorpus, ::testing::ValuesIn(kCorpusWorlds),
                         [](const ::testing::TestParamInfo<CorpusWorld>& info) {
                             std::string name = info.param.file;
                             std::replace(name.begin(), name.end(), '.', '_');
                             return name;
                         });

}  // namespace
}  // namespace bumpview::testing
