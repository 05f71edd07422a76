#include "imaging/text_panel.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "core/diagnostics.h"

namespace bumpview::imaging {
namespace {

TEST(TextPanel, WhiteTextOnATranslucentPanelSizedToTheLines) {
    TextPanelOptions options;
    const Image one = textPanel({"method: steep"}, options);
    const Image three = textPanel({"method: steep", "Examine", "12.50 ms/frame (80 FPS)"}, options);
    ASSERT_FALSE(one.empty());
    ASSERT_EQ(three.channels(), 4);
    EXPECT_GT(three.height(), one.height());
    EXPECT_GT(three.width(), one.width());  // the longest line sets the width
    // The corner is background only: black at the stated alpha.
    EXPECT_FLOAT_EQ(three.at(0, 0, 0), 0.0f);
    EXPECT_FLOAT_EQ(three.at(0, 0, 3), options.backgroundAlpha);
    // Somewhere inside, a glyph is drawn white and opaque.
    float brightest = 0.0f;
    for (int y = 0; y < three.height(); ++y)
        for (int x = 0; x < three.width(); ++x) brightest = std::max(brightest, three.at(x, y, 0));
    EXPECT_GT(brightest, 0.9f);
}

TEST(TextPanel, MissingFontIsOneWarningAndAnEmptyImage) {
    TextPanelOptions options;
    options.font = "/nonexistent/font.ttf";
    core::DiagnosticList list;
    const Image panel = textPanel({"a", "b"}, options, &list);
    EXPECT_TRUE(panel.empty());
    ASSERT_EQ(list.all().size(), 1u);
    EXPECT_EQ(list.all().front().severity, core::Severity::Warning);
    EXPECT_EQ(list.all().front().message.rfind("cannot render overlay text with font '/nonexistent/font.ttf'", 0), 0u);
}

TEST(TextPanel, NoTextIsAnEmptyImage) { EXPECT_TRUE(textPanel({"", ""}).empty()); }

}  // namespace
}  // namespace bumpview::imaging
