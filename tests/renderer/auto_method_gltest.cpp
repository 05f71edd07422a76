// `--method auto` in the renderer (spec/tradeoff.md "Auto"): every bump-mapped shape gets, each
// frame, the cheapest measured configuration whose uv error at its own view angle and
// heightMapScale stays under the bound, and the GPU really draws each shape with its choice.
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gl_test_context.h"
#include "renderer/auto_method.h"
#include "renderer/camera.h"
#include "renderer/gl_loader.h"
#include "renderer/technique.h"

namespace bumpview::testing {
namespace {

using renderer::AutoChoice;
using renderer::AutoMethodTable;
using renderer::BumpMethod;

// A small measured table: at 45° the plain techniques are good enough for 1 texel, at 89° only
// the refined march is; taps as the shader counts them (colour texture included).
constexpr const char* kTable =
    "method,steps,angle_deg,height_scale,heightmap,uv_err_p95,taps_per_pixel\n"
    "normal,,45,0.05,a,1.0,2\n"
    "parallax,,45,0.05,a,0.5,3\n"
    "steep,30,45,0.05,a,0.3,13\n"
    "relief,24,45,0.05,a,0.2,12\n"
    "castle-steep,30,45,0.05,a,0.01,1\n"  // the baseline is never a candidate, however cheap
    "normal,,89,0.05,a,20,2\n"
    "parallax,,89,0.05,a,9,3\n"
    "steep,15,89,0.05,a,3,18\n"
    "steep,30,89,0.05,a,1.5,33\n"
    "relief,12,89,0.05,a,0.9,19\n"
    "relief,24,89,0.05,a,0.5,31\n";

const AutoMethodTable& testTable() {
    static const AutoMethodTable table = *AutoMethodTable::fromCsv(kTable);
    return table;
}

constexpr int kWidth = 128;
constexpr int kHeight = 64;

// Two 2×2 quads seen from (0 0 4): the left one nearly head-on (17°), the right one turned
// by 63.3° about y so that it is seen at 80°. The left one is entirely in columns < 64, the
// right one in columns ≥ 64.
std::string twoQuads() {
    const std::string appearance =
        "appearance Appearance { material Material { }\n"
        "  texture PixelTexture { image 2 2 3 0xff8040 0x40ff80 0x8040ff 0xffffff }\n"
        "  normalMap ImageTexture { url \"" + std::string(BUMPVIEW_SOURCE_DIR) +
        "/worlds/textures/bricks_normal_height.png\" }\n  heightMapScale 0.05 }\n";
    const std::string quad = "geometry IndexedFaceSet { coordIndex [ 0 1 2 3 -1 ]\n"
                             "  coord Coordinate { point [ -1 -1 0, 1 -1 0, 1 1 0, -1 1 0 ] }\n"
                             "  texCoord TextureCoordinate { point [ 0 0, 1 0, 1 1, 0 1 ] } }\n";
    return "#X3D V3.3 utf8\nPROFILE Interchange\nNavigationInfo { headlight FALSE }\n"
           "Viewpoint { position 0 0 4 }\nDirectionalLight { direction 0 0 -1 }\n"
           "Transform { translation -1.2 0 0 children Shape { " + appearance + quad + "} }\n"
           "Transform { translation 1.2 0 0 rotation 0 1 0 1.1048 children Shape { " + appearance + quad + "} }\n";
}

struct AutoFrame {
    std::vector<renderer::AutoShapeChoice> choices;
    std::vector<float> taps;  ///< Red = fetches of the pixel (RendererOptions::countTaps).
};

AutoFrame drawAuto(renderer::Renderer& r, const renderer::Camera& camera) {
    renderer::OffscreenTarget target(camera.width, camera.height, renderer::TargetFormat::Rgba32F);
    target.bind();
    r.drawFrame(camera);
    return {r.autoChoicesLastFrame(), target.readRgbaFloat()};
}

renderer::RendererOptions autoOptions(double maxError, bool countTaps) {
    renderer::RendererOptions options;
    options.autoMaxError = maxError;
    options.autoTable = &testTable();
    options.countTaps = countTaps;
    return options;
}

/// The most fetches any lit pixel made in columns [begin, end).
float mostTaps(const std::vector<float>& taps, int begin, int end) {
    float most = 0.0f;
    for (int y = 0; y < kHeight; ++y)
        for (int x = begin; x < end; ++x) most = std::max(most, taps[(static_cast<std::size_t>(y) * kWidth + x) * 4]);
    return most;
}

TEST(AutoMethod, TwoShapesAtDifferentAnglesGetDifferentTechniques) {
    if (!ensureGlContext()) return;
    auto loaded = loadWorldString(twoQuads());
    ASSERT_FALSE(loaded->diagnostics.hasErrors()) << loaded->messages();
    renderer::Renderer r(loaded->diagnostics, autoOptions(1.0, true));
    r.setWorld(loaded->world, loaded->sources);
    const renderer::Camera camera = renderer::initialCamera(loaded->world, 0, kWidth, kHeight);
    const AutoFrame frame = drawAuto(r, camera);
    EXPECT_EQ(renderer::takeGlErrors(), "");
    EXPECT_EQ(r.statistics().programsFailed, 0u);
    ASSERT_EQ(frame.choices.size(), 2u);
    const renderer::AutoShapeChoice& left = frame.choices[0];
    const renderer::AutoShapeChoice& right = frame.choices[1];
    EXPECT_NEAR(left.viewAngleDegrees, 16.7, 0.5);
    EXPECT_NEAR(right.viewAngleDegrees, 80.0, 0.5);
    EXPECT_EQ(left.choice.method, BumpMethod::Normal);
    EXPECT_EQ(right.choice.method, BumpMethod::Relief);
    EXPECT_EQ(right.choice.steps, 12);
    EXPECT_FLOAT_EQ(right.choice.layerScale, 0.5f);
    // What the GPU did: `normal` fetches the normal map and the colour texture, exactly 2 per
    // pixel; relief marches the height field, more than parallax's 3 fetches on a quad seen at
    // 80° (this 512² map on a quad ~30 pixels wide is minified, and relief counts its layers in
    // texels of the sampled level, spec/techniques.md "relief", so not many more).
    EXPECT_EQ(mostTaps(frame.taps, 0, kWidth / 2), 2.0f);
    EXPECT_GT(mostTaps(frame.taps, kWidth / 2, kWidth), 3.0f);
}

TEST(AutoMethod, ChoiceIsTheCheapestUnderTheBound) {
    if (!ensureGlContext()) return;
    auto loaded = loadWorldString(twoQuads());
    const renderer::Camera camera = renderer::initialCamera(loaded->world, 0, kWidth, kHeight);
    struct Case {
        double maxError;
        BumpMethod left, right;
        int leftSteps, rightSteps;
        bool rightWithinBound;
    };
    const Case cases[] = {
        {25.0, BumpMethod::Normal, BumpMethod::Normal, 0, 0, true},
        {10.0, BumpMethod::Normal, BumpMethod::Parallax, 0, 0, true},
        {5.0, BumpMethod::Normal, BumpMethod::Steep, 0, 15, true},
        {1.0, BumpMethod::Normal, BumpMethod::Relief, 0, 12, true},
        {0.6, BumpMethod::Parallax, BumpMethod::Relief, 0, 24, true},
        {0.25, BumpMethod::Relief, BumpMethod::Relief, 24, 24, false},  // nothing at 89°: most accurate
    };
    for (const Case& c : cases) {
        SCOPED_TRACE("max error " + std::to_string(c.maxError));
        renderer::Renderer r(loaded->diagnostics, autoOptions(c.maxError, false));
        r.setWorld(loaded->world, loaded->sources);
        const AutoFrame frame = drawAuto(r, camera);
        ASSERT_EQ(frame.choices.size(), 2u);
        const AutoChoice& left = frame.choices[0].choice;
        const AutoChoice& right = frame.choices[1].choice;
        EXPECT_EQ(left.method, c.left);
        EXPECT_EQ(left.steps, c.leftSteps);
        EXPECT_TRUE(left.withinBound);
        EXPECT_LE(left.expectedError, c.maxError);
        EXPECT_EQ(right.method, c.right);
        EXPECT_EQ(right.steps, c.rightSteps);
        EXPECT_EQ(right.withinBound, c.rightWithinBound);
        if (c.rightWithinBound) {
            EXPECT_LE(right.expectedError, c.maxError);
        }
        EXPECT_EQ(r.statistics().programsFailed, 0u);
    }
    EXPECT_EQ(renderer::takeGlErrors(), "");
}

TEST(AutoMethod, SwitchingBackCompilesNothing) {
    if (!ensureGlContext()) return;
    auto loaded = loadWorldString(twoQuads());
    renderer::Renderer r(loaded->diagnostics, autoOptions(1.0, false));
    r.setWorld(loaded->world, loaded->sources);
    const renderer::Camera front = renderer::initialCamera(loaded->world, 0, kWidth, kHeight);
    // From far along +x the left quad is seen at 84° (89° in the table) and the right one at 21°.
    renderer::Camera side = front;
    side.position = glm::vec3(40.0f, 0.0f, 4.0f);
    const AutoFrame first = drawAuto(r, front);
    const AutoFrame swapped = drawAuto(r, side);
    ASSERT_EQ(first.choices.size(), 2u);
    ASSERT_EQ(swapped.choices.size(), 2u);
    EXPECT_EQ(first.choices[0].choice.method, BumpMethod::Normal);
    EXPECT_EQ(swapped.choices[0].choice.method, BumpMethod::Relief);
    EXPECT_EQ(swapped.choices[1].choice.method, BumpMethod::Normal);
    const std::size_t compiled = r.statistics().programsCompiled;
    for (int i = 0; i < 3; ++i) {
        drawAuto(r, front);
        drawAuto(r, side);
    }
    EXPECT_EQ(r.statistics().programsCompiled, compiled) << "every variant is cached after its first use";
    EXPECT_EQ(r.statistics().bufferUploadsLastFrame, 0u);
}

TEST(AutoMethod, LeavingAutoModeWithSetMethod) {
    if (!ensureGlContext()) return;
    auto loaded = loadWorldString(twoQuads());
    renderer::Renderer r(loaded->diagnostics, autoOptions(1.0, false));
    r.setWorld(loaded->world, loaded->sources);
    const renderer::Camera camera = renderer::initialCamera(loaded->world, 0, kWidth, kHeight);
    EXPECT_EQ(drawAuto(r, camera).choices.size(), 2u);
    ASSERT_TRUE(r.setMethod(BumpMethod::Steep));
    EXPECT_TRUE(drawAuto(r, camera).choices.empty());
    EXPECT_EQ(r.method(), BumpMethod::Steep);
}

// The shipped table (bench/results/tradeoff.csv, embedded at build time) is the full sweep.
TEST(AutoMethodTable, BuiltInTableHoldsTheMeasuredSweep) {
    const AutoMethodTable& table = AutoMethodTable::builtIn();
    ASSERT_FALSE(table.empty()) << "bench/results/tradeoff.csv was not embedded";
    for (BumpMethod m : {BumpMethod::Normal, BumpMethod::Parallax, BumpMethod::ParallaxLimited, BumpMethod::Steep,
                         BumpMethod::SteepShadow, BumpMethod::Relief, BumpMethod::CastleSteep})
        EXPECT_TRUE(std::any_of(table.rows().begin(), table.rows().end(),
                                [m](const renderer::MeasuredConfig& row) { return row.method == m; }))
            << renderer::bumpMethodName(m);
    EXPECT_EQ(table.measuredAngle(0.0), 0.0);
    EXPECT_EQ(table.measuredAngle(90.0), 89.0);
    EXPECT_EQ(table.measuredScale(1.0), 0.1);
    const AutoChoice choice = table.choose(89.0, 0.1, 1e-9);
    EXPECT_FALSE(choice.withinBound);
}

}  // namespace
}  // namespace bumpview::testing
