#include "renderer/overlay.h"

#include <array>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "core/diagnostics.h"
#include "gl_test_context.h"
#include "imaging/image.h"
#include "renderer/gl_loader.h"
#include "renderer/offscreen_target.h"

namespace bumpview::renderer {
namespace {

// Red where alpha is 1, nothing where alpha is 0: a 4x2 image whose left half is opaque.
imaging::Image halfOpaqueRed() {
    imaging::Image image(4, 2, 4);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x) {
            image.at(x, y, 0) = 1.0f;
            image.at(x, y, 3) = x < 2 ? 1.0f : 0.0f;
        }
    return image;
}

std::array<int, 3> pixelAt(const std::vector<std::uint8_t>& rgba, int width, int x, int yFromTop) {
    const std::size_t i = (static_cast<std::size_t>(yFromTop) * width + x) * 4;
    return {rgba[i], rgba[i + 1], rgba[i + 2]};
}

// Clears a width x height target to (r, g, b), sets each image in turn on one Overlay, draws
// the last one `margin` pixels in, and reads the target back.
std::vector<std::uint8_t> drawOverlay(int width, int height, float r, float g, float b,
                                      const std::vector<imaging::Image>& images, int margin,
                                      core::DiagnosticList& diagnostics) {
    OffscreenTarget target(width, height);
    target.clear(r, g, b);
    Overlay overlay(diagnostics);
    for (const imaging::Image& image : images) overlay.setImage(image);
    overlay.draw(width, height, margin);
    finishGl();
    return target.readRgba8();
}

TEST(Overlay, DrawsUnscaledAtTheTopLeftMarginBlendedByAlpha) {
    ASSERT_TRUE(testing::ensureGlContext());
    core::DiagnosticList diagnostics;
    const std::vector<std::uint8_t> pixels = drawOverlay(16, 8, 0.0f, 0.0f, 1.0f, {halfOpaqueRed()}, 3, diagnostics);
    EXPECT_TRUE(diagnostics.all().empty());
    // Image pixels (0..3, 0..1) land at (3..6, 3..4); the left half replaces the blue, the right half leaves it.
    EXPECT_EQ(pixelAt(pixels, 16, 3, 3), (std::array<int, 3>{255, 0, 0}));
    EXPECT_EQ(pixelAt(pixels, 16, 4, 4), (std::array<int, 3>{255, 0, 0}));
    EXPECT_EQ(pixelAt(pixels, 16, 5, 3), (std::array<int, 3>{0, 0, 255}));
    EXPECT_EQ(pixelAt(pixels, 16, 2, 3), (std::array<int, 3>{0, 0, 255}));
    EXPECT_EQ(pixelAt(pixels, 16, 3, 5), (std::array<int, 3>{0, 0, 255}));
    EXPECT_EQ(pixelAt(pixels, 16, 3, 2), (std::array<int, 3>{0, 0, 255}));
}

TEST(Overlay, AnEmptyImageDrawsNothing) {
    ASSERT_TRUE(testing::ensureGlContext());
    core::DiagnosticList diagnostics;
    const std::vector<std::uint8_t> pixels =
        drawOverlay(8, 8, 0.0f, 1.0f, 0.0f, {halfOpaqueRed(), imaging::Image{}}, 0, diagnostics);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) EXPECT_EQ(pixelAt(pixels, 8, x, y), (std::array<int, 3>{0, 255, 0}));
}

}  // namespace
}  // namespace bumpview::renderer
