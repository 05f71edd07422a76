// Text drawn as glyph quads (spec/rendering.md "Text"): in its material's colour, where the
// layout puts it, uploaded once.
#include <cstddef>
#include <string>

#include <gtest/gtest.h>

#include "gl_test_context.h"
#include "renderer/camera.h"

namespace bumpview::testing {
namespace {

constexpr int kTextWidth = 96;
constexpr int kTextHeight = 64;

/// A red Text "HHH" of size 3 at the origin, seen from (0 0 10) looking down -z.
std::string textWorld(const std::string& fontStyleFields) {
    return "#X3D V3.3 utf8\nPROFILE Interchange\nViewpoint { position 0 0 10 }\n"
           "Shape { appearance Appearance { material Material { diffuseColor 1 0 0 } }\n"
           "  geometry Text { string \"HHH\" fontStyle FontStyle { size 3 " +
           fontStyleFields + " } } }\n";
}

struct Ink {
    int left = 0;   ///< Red pixels left of the centre column.
    int right = 0;  ///< Red pixels right of it.
    int other = 0;  ///< Pixels that are neither background nor red.
    int top = kTextHeight;     ///< First row with red.
    int bottom = -1;       ///< Last row with red.
};

Ink inkOf(const RenderResult& result) {
    Ink ink;
    for (int y = 0; y < kTextHeight; ++y) {
        for (int x = 0; x < kTextWidth; ++x) {
            const std::uint8_t* p = &result.rgba8[(static_cast<std::size_t>(y) * kTextWidth + x) * 4];
            if (p[0] == 0 && p[1] == 0 && p[2] == 0) continue;
            // Glyph edges blend red into the black background: red, with no green or blue.
            if (p[1] > 8 || p[2] > 8) {
                ++ink.other;
                continue;
            }
            if (p[0] < 128) continue;
            (x < kTextWidth / 2 ? ink.left : ink.right)++;
            ink.top = std::min(ink.top, y);
            ink.bottom = std::max(ink.bottom, y);
        }
    }
    return ink;
}

TEST(TextRender, BeginJustifiedTextIsDrawnInItsMaterialColourRightOfTheOrigin) {
    if (!ensureGlContext()) return;
    auto world = loadWorldString(textWorld(""));
    ASSERT_EQ(world->world.shapes.size(), 1u) << world->messages();
    const RenderResult result = renderWorld(*world, kTextWidth, kTextHeight);
    EXPECT_EQ(result.glErrors, "");
    EXPECT_EQ(world->messages(), "");
    const Ink ink = inkOf(result);
    EXPECT_GT(ink.right, 100) << "three H of 3 units, about 20 pixels high";
    EXPECT_EQ(ink.left, 0) << "BEGIN: the text starts at x = 0 and runs right";
    EXPECT_EQ(ink.other, 0);
    // The first baseline is y = 0 (the centre row); capitals stand on it.
    EXPECT_LE(ink.bottom, kTextHeight / 2);
    EXPECT_LT(ink.top, kTextHeight / 2 - 10);
    EXPECT_EQ(result.statistics.texturesUploaded, 1u);
    EXPECT_EQ(result.statistics.meshesUploaded, 1u);
}

TEST(TextRender, MiddleAndEndJustificationMoveTheText) {
    if (!ensureGlContext()) return;
    auto middle = loadWorldString(textWorld("justify [\"MIDDLE\", \"MIDDLE\"]"));
    auto end = loadWorldString(textWorld("justify \"END\""));
    const Ink centred = inkOf(renderWorld(*middle, kTextWidth, kTextHeight));
    const Ink leftOfOrigin = inkOf(renderWorld(*end, kTextWidth, kTextHeight));
    EXPECT_GT(centred.left, 50);
    EXPECT_GT(centred.right, 50);
    EXPECT_LT(std::abs(centred.left - centred.right), (centred.left + centred.right) / 5) << "centred on x = 0";
    EXPECT_GT(centred.bottom, kTextHeight / 2) << "minor MIDDLE: the block's centre is at y = 0";
    EXPECT_LT(centred.top, kTextHeight / 2);
    EXPECT_GT(leftOfOrigin.left, 100);
    EXPECT_EQ(leftOfOrigin.right, 0) << "END: the text ends at x = 0";
}

TEST(TextRender, AnUnknownFamilyIsWarnedAndDrawnInSerif) {
    if (!ensureGlContext()) return;
    auto world = loadWorldString(textWorld("family \"NoSuchFamily\""));
    const Ink ink = inkOf(renderWorld(*world, kTextWidth, kTextHeight));
    EXPECT_EQ(world->messages(),
              "<in>:5:42: warning: 'FontStyle': no installed font for 'family' 'NoSuchFamily'; using 'SERIF'\n");
    EXPECT_GT(ink.right, 100);
}

TEST(TextRender, StaticFramesUploadNothing) {
    if (!ensureGlContext()) return;
    auto world = loadWorldString(textWorld(""));
    renderer::Renderer renderer(world->diagnostics);
    renderer.setWorld(world->world, world->sources);
    const std::size_t buffers = renderer.statistics().bufferUploads;
    const std::size_t textures = renderer.statistics().texturesUploaded;
    EXPECT_EQ(textures, 1u);
    renderer::OffscreenTarget target(kTextWidth, kTextHeight);
    const renderer::Camera camera = renderer::initialCamera(world->world, -1, kTextWidth, kTextHeight);
    for (int frame = 0; frame < 3; ++frame) {
        target.bind();
        renderer.drawFrame(camera);
        EXPECT_EQ(renderer.statistics().bufferUploadsLastFrame, 0u) << "frame " << frame;
        EXPECT_EQ(renderer.statistics().drawCallsLastFrame, 1u);
    }
    EXPECT_EQ(renderer.statistics().bufferUploads, buffers);
    EXPECT_EQ(renderer.statistics().texturesUploaded, textures);
}

}  // namespace
}  // namespace bumpview::testing
