// "emboss" (renderer/technique_emboss.cpp): goldens of its variants, the two modulate
// variants agreeing, a flat map giving the unbumped lighting, the light's side
// deciding which slope changes, and light vectors recomputed only when a light moves.
#include <filesystem>
#include <string>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "fixed_technique_test_util.h"

namespace bumpview::testing {
namespace {

using renderer::BumpMethod;
using renderer::EmbossVariant;


renderer::RendererOptions emboss(EmbossVariant variant) {
    renderer::RendererOptions options;
    options.method = BumpMethod::Emboss;
    options.technique.embossVariant = variant;
    return options;
}

TEST(EmbossTechnique, VariantsMatchTheirGoldens) {
    if (!ensureGlContext()) return;
    for (EmbossVariant variant : {EmbossVariant::Modulate3, EmbossVariant::Add}) {
        const std::string name = "emboss_" + std::string(renderer::embossVariantName(variant));
        SCOPED_TRACE(name);
        auto world = loadWorldFile(kQuads);
        ASSERT_FALSE(world->diagnostics.hasErrors()) << world->messages();
        const RenderResult result = renderWithOptions(*world, emboss(variant));
        EXPECT_EQ(result.glErrors, "");
        EXPECT_EQ(world->diagnostics.warningCount(), 0u) << world->messages();
        expectMatchesGolden(name, toImage(result.rgba8));
    }
}

TEST(EmbossTechnique, ModulateWithThreeUnitsEqualsModulateWithBlending) {
    if (!ensureGlContext()) return;
    auto world = loadWorldFile(kQuads);
    const RenderResult three = renderWithOptions(*world, emboss(EmbossVariant::Modulate3));
    const RenderResult blend = renderWithOptions(*world, emboss(EmbossVariant::Modulate2Blend));
    EXPECT_EQ(three.glErrors, "");
    EXPECT_EQ(blend.glErrors, "");
    // Both compute colour·(1 − a) in floating point and round once to 8 bits; one
    // level of difference is the rounding of the blender's inputs.
    const Difference d = difference(three.rgba8, blend.rgba8);
    EXPECT_LE(d.max, 1);
    EXPECT_LE(d.mean, 0.05);
    // And the image is not trivially equal because nothing was drawn.
    EXPECT_GT(meanBrightness(three.rgba8, 0, kFixedWidth, 0, kFixedHeight), 20.0);
}

TEST(EmbossTechnique, FlatMapLooksLikeUnbumpedLighting) {
    if (!ensureGlContext()) return;
    auto world = loadWorldString(quadWorld(kFlatMap, {0.5f, -0.4f, -0.77f}));
    ASSERT_FALSE(world->diagnostics.hasErrors()) << world->messages();
    renderer::RendererOptions none;
    const RenderResult reference = renderWithOptions(*world, none);
    for (EmbossVariant variant : {EmbossVariant::Modulate3, EmbossVariant::Modulate2Blend, EmbossVariant::Add}) {
        SCOPED_TRACE(std::string(renderer::embossVariantName(variant)));
        const RenderResult result = renderWithOptions(*world, emboss(variant));
        EXPECT_EQ(result.glErrors, "");
        // A directional light on a flat quad: Gouraud (fixed-function) and per-pixel
        // lighting agree exactly in theory; 2 levels cover the different evaluation order.
        const Difference d = difference(reference.rgba8, result.rgba8);
        EXPECT_LE(d.max, 2);
        EXPECT_LE(d.mean, 0.5);
    }
}

TEST(EmbossTechnique, LightSideDecidesWhichSlopeIsLit) {
    if (!ensureGlContext()) return;
    // The quad covers x in [~60, ~260]; compare its left and right thirds (the ridge's two slopes).
    for (EmbossVariant variant : {EmbossVariant::Modulate3, EmbossVariant::Add}) {
        SCOPED_TRACE(std::string(renderer::embossVariantName(variant)));
        for (float side : {1.0f, -1.0f}) {
            SCOPED_TRACE(side > 0 ? "light from +x" : "light from -x");
            auto world = loadWorldString(quadWorld(ridgeNormalMap(), {-0.7f * side, 0.0f, -0.7f}));
            ASSERT_FALSE(world->diagnostics.hasErrors()) << world->messages();
            const RenderResult result = renderWithOptions(*world, emboss(variant));
            EXPECT_EQ(result.glErrors, "");
            const double left = meanBrightness(result.rgba8, 90, 140, 60, 180);
            const double right = meanBrightness(result.rgba8, 180, 230, 60, 180);
            // The slope facing the light is brighter by a clear margin (the ridge's
            // emboss term is about 0.1–0.2 of full scale on these slopes).
            if (side > 0) EXPECT_GT(right, left + 8.0);
            else EXPECT_GT(left, right + 8.0);
        }
    }
}

TEST(EmbossTechnique, RecomputesLightVectorsOnlyWhenTheLightMoves) {
    if (!ensureGlContext()) return;
    auto world = loadWorldFile(kQuads);
    // Three static frames: the per-vertex arrays are computed in the first one only.
    const RenderResult still = renderWithOptions(*world, emboss(EmbossVariant::Modulate3), 3);
    EXPECT_EQ(still.glErrors, "");
    EXPECT_EQ(still.statistics.lightVectorUpdates, 3u);  // the three bumped shapes (one is dot3's fallback)
    EXPECT_EQ(still.statistics.lightVectorUpdatesLastFrame, 0u);
    EXPECT_EQ(still.statistics.bufferUploadsLastFrame, 0u);
    // The lights turned before frame 2: every shape's array once more, none in frame 3.
    const glm::quat turn = glm::angleAxis(0.4f, glm::vec3(0.0f, 0.0f, 1.0f));
    const RenderResult moved = renderWithOptions(*world, emboss(EmbossVariant::Modulate3), 3, {turn, turn});
    EXPECT_EQ(moved.statistics.lightVectorUpdates, 6u);
    EXPECT_EQ(moved.statistics.lightVectorUpdatesLastFrame, 0u);
    const RenderResult movedLast = renderWithOptions(*world, emboss(EmbossVariant::Modulate3), 2, {turn});
    EXPECT_EQ(movedLast.statistics.lightVectorUpdatesLastFrame, 3u);
}

}  // namespace
}  // namespace bumpview::testing
