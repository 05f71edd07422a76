// A baked corpus world renders like the original (spec/geometry.md "Baking").
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "bake_test_util.h"
#include "gl_test_context.h"
#include "parser/load.h"

namespace bumpview::testing {
namespace {

TEST(BakeRender, BakedPrimitivesWithNormalMapsRenderLikeTheOriginal) {
    if (!ensureGlContext()) return;
    // Box, Sphere, Cone, Cylinder and a Teapot with normal maps (tangents baked).
    const std::string path = std::string{BUMPVIEW_CORPUS_DIR} + "/cge-demo-models/bump_mapping/bump_mapping_on_primitives.wrl";
    const auto baked = bakeWorld(path, "", renderer::BumpMethod::Normal);
    ASSERT_FALSE(baked->reloadDiagnostics.hasErrors());
    ASSERT_GT(baked->statistics.tangentSets, 0u);

    auto original = loadWorldFile(path);
    auto reloaded = std::make_unique<LoadedWorld>();
    reloaded->scene = parser::loadString(baked->text, path, reloaded->sources, reloaded->diagnostics);
    reloaded->world = scene::buildWorldView(*reloaded->scene, reloaded->diagnostics);
    constexpr int kWidth = 120, kHeight = 90;
    const RenderResult a = renderWorld(*original, kWidth, kHeight, renderer::BumpMethod::Normal);
    const RenderResult b = renderWorld(*reloaded, kWidth, kHeight, renderer::BumpMethod::Normal);
    EXPECT_EQ(a.glErrors, "");
    EXPECT_EQ(b.glErrors, "");
    ASSERT_EQ(a.rgba8.size(), b.rgba8.size());
    // Same meshes up to the rounding of T⁻¹·T on texture coordinates: a pixel may differ by a
    // rounding step where a texel boundary or an edge falls; the mean must stay near zero.
    int worst = 0;
    double sum = 0.0;
    std::size_t lit = 0;
    for (std::size_t i = 0; i < a.rgba8.size(); ++i) {
        if (i % 4 == 3) continue;
        const int d = std::abs(int(a.rgba8[i]) - int(b.rgba8[i]));
        worst = std::max(worst, d);
        sum += d;
        lit += a.rgba8[i] > 0;
    }
    const double mean = sum / double(a.rgba8.size() / 4 * 3);
    EXPECT_GT(lit, a.rgba8.size() / 8);  // the shapes fill a good part of the frame
    EXPECT_LE(worst, 8);
    EXPECT_LE(mean, 0.05);
    RecordProperty("max_difference", worst);
    RecordProperty("mean_difference", std::to_string(mean));
}

}  // namespace
}  // namespace bumpview::testing
