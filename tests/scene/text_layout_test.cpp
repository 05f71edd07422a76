// Text layout (ISO/IEC 19775-1 §15.2.2, spec/scene.md "Text layout") with given metrics,
// FontStyle validation, and Text bounds.
#include <gtest/gtest.h>

#include "core/diagnostics.h"
#include "scene/text_layout.h"
#include "scene/world_view.h"
#include "scene_builder.h"

namespace bumpview::scene {
namespace {

using testing::SceneBuilder;
using testing::messages;
using Messages = std::vector<std::string>;

/// Three lines 4, 2 and 6 em long; a line box of 1 em (ascent 0.75 em, descent 0.25 em), so 1 em = size.
TextMetrics threeLines() {
    TextMetrics metrics;
    metrics.advances = {4.0f, 2.0f, 6.0f};
    metrics.ascent = 0.75f;
    metrics.descent = 0.25f;
    return metrics;
}

TextStyle styleWith(TextJustify major, TextJustify minor, float size = 1.0f, float spacing = 1.0f) {
    TextStyle style;
    style.major = major;
    style.minor = minor;
    style.size = size;
    style.spacing = spacing;
    return style;
}

TEST(TextLayout, BeginPutsEveryLineStartAtZeroAndTheFirstBaselineAtZero) {
    const TextLayout layout = layoutText(styleWith(TextJustify::Begin, TextJustify::First), threeLines(), {}, 0.0f);
    ASSERT_EQ(layout.lines.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_FLOAT_EQ(layout.lines[i].origin.x, 0.0f) << i;
        EXPECT_FLOAT_EQ(layout.lines[i].origin.y, -static_cast<float>(i)) << i;
        EXPECT_FLOAT_EQ(layout.lines[i].xScale, 1.0f);
    }
    EXPECT_FLOAT_EQ(layout.min.x, 0.0f);
    EXPECT_FLOAT_EQ(layout.max.x, 6.0f);
    EXPECT_FLOAT_EQ(layout.max.y, 0.75f);    // the first line's ascent
    EXPECT_FLOAT_EQ(layout.min.y, -2.25f);   // the last baseline minus the descent
}

TEST(TextLayout, MiddleCentresAndEndRightAlignsEachLine) {
    const TextLayout middle = layoutText(styleWith(TextJustify::Middle, TextJustify::First), threeLines(), {}, 0.0f);
    const TextLayout end = layoutText(styleWith(TextJustify::End, TextJustify::First), threeLines(), {}, 0.0f);
    const float advances[] = {4.0f, 2.0f, 6.0f};
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_FLOAT_EQ(middle.lines[i].origin.x, -advances[i] / 2.0f) << i;
        EXPECT_FLOAT_EQ(end.lines[i].origin.x, -advances[i]) << i;
        EXPECT_FLOAT_EQ(end.lines[i].origin.y, -static_cast<float>(i)) << "major justification leaves y alone";
    }
    EXPECT_FLOAT_EQ(middle.min.x, -3.0f);
    EXPECT_FLOAT_EQ(middle.max.x, 3.0f);
    EXPECT_FLOAT_EQ(end.max.x, 0.0f);
}

TEST(TextLayout, SizeScalesAndSpacingSeparatesBaselines) {
    const TextLayout layout =
        layoutText(styleWith(TextJustify::End, TextJustify::First, 0.5f, 2.0f), threeLines(), {}, 0.0f);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_FLOAT_EQ(layout.lines[i].origin.y, -1.0f * static_cast<float>(i)) << "size·spacing = 1 apart";
        EXPECT_FLOAT_EQ(layout.lines[i].xScale, 0.5f);
        EXPECT_FLOAT_EQ(layout.lines[i].yScale, 0.5f);
    }
    EXPECT_FLOAT_EQ(layout.lines[2].origin.x, -3.0f);  // 6 em at 0.5 units per em
    EXPECT_FLOAT_EQ(layout.max.y, 0.375f);
}

TEST(TextLayout, TheLineBoxIsSizeTall) {
    // A font whose line box is 0.8 em (0.6 above the baseline, 0.2 below): 1 em = size / 0.8,
    // so the glyphs grow while baselines stay size·spacing apart (Castle's rule, spec/rendering.md).
    TextMetrics metrics = threeLines();
    metrics.ascent = 0.6f;
    metrics.descent = 0.2f;
    const TextLayout layout = layoutText(styleWith(TextJustify::Begin, TextJustify::First, 2.0f), metrics, {}, 0.0f);
    EXPECT_FLOAT_EQ(layout.lines[0].yScale, 2.5f);
    EXPECT_FLOAT_EQ(layout.lines[0].xScale, 2.5f);
    EXPECT_FLOAT_EQ(layout.lines[1].origin.y, -2.0f) << "baselines size·spacing apart";
    EXPECT_FLOAT_EQ(layout.max.x, 15.0f) << "the 6 em line at 2.5 units per em";
    EXPECT_FLOAT_EQ(layout.max.y, 1.5f) << "the line box's top: 0.6 em";
    EXPECT_FLOAT_EQ(layout.min.y, -4.5f) << "the last baseline (-4) minus 0.2 em";

    metrics.ascent = 0.0f;  // a font without a line box: 1 em = size
    metrics.descent = 0.0f;
    EXPECT_FLOAT_EQ(layoutText(styleWith(TextJustify::Begin, TextJustify::First, 2.0f), metrics, {}, 0.0f).lines[0].yScale,
                    2.0f);
}

TEST(TextLayout, MinorJustificationMovesTheBlock) {
    // Block from the first ascent (0.75) to the last descent (-2.25) when minor is FIRST.
    struct Case {
        TextJustify minor;
        float firstBaseline;
    };
    const Case cases[] = {{TextJustify::First, 0.0f},
                          {TextJustify::Begin, -0.75f},   // top of the block at 0
                          {TextJustify::Middle, 0.75f},   // centre (-0.75) moved to 0
                          {TextJustify::End, 2.25f}};     // bottom of the block at 0
    for (const Case& c : cases) {
        const TextLayout layout = layoutText(styleWith(TextJustify::Begin, c.minor), threeLines(), {}, 0.0f);
        EXPECT_FLOAT_EQ(layout.lines[0].origin.y, c.firstBaseline) << static_cast<int>(c.minor);
        EXPECT_FLOAT_EQ(layout.lines[1].origin.y, c.firstBaseline - 1.0f);
    }
}

TEST(TextLayout, BottomToTopAndRightToLeftMirror) {
    TextStyle style = styleWith(TextJustify::Begin, TextJustify::First);
    style.topToBottom = false;
    style.leftToRight = false;
    const TextLayout layout = layoutText(style, threeLines(), {}, 0.0f);
    EXPECT_FLOAT_EQ(layout.lines[1].origin.y, 1.0f) << "later lines go up";
    EXPECT_FLOAT_EQ(layout.lines[1].origin.x, -2.0f) << "BEGIN of right-to-left text: the line ends at x = 0";
    EXPECT_FLOAT_EQ(layout.max.x, 0.0f);
    style.minor = TextJustify::Begin;  // the first line's bottom at y = 0
    EXPECT_FLOAT_EQ(layoutText(style, threeLines(), {}, 0.0f).lines[0].origin.y, 0.25f);
}

TEST(TextLayout, LengthFitsEachLineAndMaxExtentSqueezesAllLines) {
    const float lengths[] = {8.0f, 0.0f, 3.0f};  // 0: natural length
    const TextLayout fitted = layoutText(styleWith(TextJustify::End, TextJustify::First), threeLines(), lengths, 0.0f);
    EXPECT_FLOAT_EQ(fitted.lines[0].xScale, 2.0f);
    EXPECT_FLOAT_EQ(fitted.lines[0].origin.x, -8.0f);
    EXPECT_FLOAT_EQ(fitted.lines[1].xScale, 1.0f);
    EXPECT_FLOAT_EQ(fitted.lines[2].xScale, 0.5f);
    EXPECT_FLOAT_EQ(fitted.lines[0].yScale, 1.0f) << "length changes only the width";

    const TextLayout squeezed = layoutText(styleWith(TextJustify::Begin, TextJustify::First), threeLines(), {}, 3.0f);
    EXPECT_FLOAT_EQ(squeezed.lines[2].xScale, 0.5f) << "the 6 em line fits 3 units";
    EXPECT_FLOAT_EQ(squeezed.lines[0].xScale, 0.5f) << "every line is squeezed alike";
    EXPECT_FLOAT_EQ(squeezed.max.x, 3.0f);
    const TextLayout loose = layoutText(styleWith(TextJustify::Begin, TextJustify::First), threeLines(), {}, 10.0f);
    EXPECT_FLOAT_EQ(loose.lines[2].xScale, 1.0f) << "maxExtent never stretches";
}

TEST(TextLayout, NoLinesGiveAnEmptyLayout) {
    const TextLayout layout = layoutText(TextStyle{}, TextMetrics{}, {}, 0.0f);
    EXPECT_TRUE(layout.lines.empty());
    EXPECT_EQ(layout.min, layout.max);
}

nodes::Node& textWithStyle(SceneBuilder& b, nodes::Node*& fontStyle) {
    nodes::Node& text = b.make("Text");
    fontStyle = &b.make("FontStyle");
    text.set<nodes::SFNode>("fontStyle", fontStyle);
    return text;
}

TEST(TextStyle, ReadsFontStyleFields) {
    SceneBuilder b;
    nodes::Node* fontStyle = nullptr;
    nodes::Node& text = textWithStyle(b, fontStyle);
    fontStyle->set("family", nodes::MFString{"Liberation Sans", "TYPEWRITER"});
    fontStyle->set("style", nodes::SFString{"BOLDITALIC"});
    fontStyle->set("size", 0.25f);
    fontStyle->set("spacing", 1.5f);
    fontStyle->set("justify", nodes::MFString{"MIDDLE", "END"});
    fontStyle->set("leftToRight", false);
    core::DiagnosticList diagnostics;
    const TextStyle style = textStyle(text, diagnostics);
    EXPECT_EQ(messages(diagnostics), Messages{});
    EXPECT_EQ(style.families, (std::vector<std::string>{"Liberation Sans", "TYPEWRITER"}));
    EXPECT_TRUE(style.bold);
    EXPECT_TRUE(style.italic);
    EXPECT_FLOAT_EQ(style.size, 0.25f);
    EXPECT_FLOAT_EQ(style.spacing, 1.5f);
    EXPECT_EQ(style.major, TextJustify::Middle);
    EXPECT_EQ(style.minor, TextJustify::End);
    EXPECT_FALSE(style.leftToRight);
    EXPECT_TRUE(style.topToBottom);

    core::DiagnosticList none;
    const TextStyle defaults = textStyle(b.make("Text"), none);
    EXPECT_EQ(defaults.families, std::vector<std::string>{"SERIF"});
    EXPECT_EQ(defaults.major, TextJustify::Begin);
    EXPECT_EQ(defaults.minor, TextJustify::First);
    EXPECT_FLOAT_EQ(defaults.size, 1.0f);
}

struct BadStyle {
    const char* name;
    void (*apply)(nodes::Node& fontStyle);
    const char* expected;
};
const BadStyle kBadStyles[] = {
    {"style", [](nodes::Node& f) { f.set("style", nodes::SFString{"FANCY"}); },
     "'FontStyle': 'style' is 'FANCY', expected 'PLAIN', 'BOLD', 'ITALIC' or 'BOLDITALIC'; using 'PLAIN'"},
    {"size", [](nodes::Node& f) { f.set("size", -2.0f); },
     "'FontStyle': 'size' must be a number > 0, found -2; using 1"},
    {"spacing", [](nodes::Node& f) { f.set("spacing", -1.0f); },
     "'FontStyle': 'spacing' must be a number >= 0, found -1; using 1"},
    {"major", [](nodes::Node& f) { f.set("justify", nodes::MFString{"LEFT"}); },
     "'FontStyle': 'justify' major value 'LEFT' is not 'FIRST', 'BEGIN', 'MIDDLE' or 'END'; using 'BEGIN'"},
    {"minor", [](nodes::Node& f) { f.set("justify", nodes::MFString{"BEGIN", "TOP"}); },
     "'FontStyle': 'justify' minor value 'TOP' is not 'FIRST', 'BEGIN', 'MIDDLE' or 'END'; using 'FIRST'"},
    {"vertical", [](nodes::Node& f) { f.set("horizontal", false); },
     "'FontStyle': vertical text ('horizontal' FALSE) is not supported; the lines are drawn horizontally"},
};

TEST(TextStyle, BadValuesAreWarnedAtTheFontStyleAndReplaced) {
    for (const BadStyle& c : kBadStyles) {
        SCOPED_TRACE(c.name);
        SceneBuilder b;
        nodes::Node* fontStyle = nullptr;
        nodes::Node& text = textWithStyle(b, fontStyle);
        c.apply(*fontStyle);
        core::DiagnosticList diagnostics;
        const TextStyle style = textStyle(text, diagnostics);
        ASSERT_EQ(messages(diagnostics), Messages{c.expected});
        EXPECT_EQ(diagnostics.all().front().loc.offset, fontStyle->loc().offset);
        EXPECT_FLOAT_EQ(style.size, 1.0f);
        EXPECT_FLOAT_EQ(style.spacing, 1.0f);
        EXPECT_FALSE(style.bold);
        EXPECT_EQ(style.major, TextJustify::Begin);
        EXPECT_EQ(style.minor, TextJustify::First);
    }
}

TEST(TextBounds, EstimatedFromCharacterCountAndJustification) {
    SceneBuilder b;
    nodes::Node* fontStyle = nullptr;
    nodes::Node& text = textWithStyle(b, fontStyle);
    text.set("string", nodes::MFString{"abcde", "\xC3\xA9t\xC3\xA9"});  // 5 and 3 characters
    fontStyle->set("size", 2.0f);
    fontStyle->set("justify", nodes::MFString{"MIDDLE"});
    const Bounds bounds = geometryBounds(text);
    ASSERT_FALSE(bounds.empty());
    EXPECT_FLOAT_EQ(bounds.min.x, -3.0f);  // 5 · 0.6 em · 2 units, centred
    EXPECT_FLOAT_EQ(bounds.max.x, 3.0f);
    EXPECT_FLOAT_EQ(bounds.max.y, 1.6f);   // ascent 0.8 em
    EXPECT_FLOAT_EQ(bounds.min.y, -2.4f);  // second baseline at -2, descent 0.2 em
    EXPECT_TRUE(geometryBounds(b.make("Text")).empty()) << "no strings, no bounds";
}

}  // namespace
}  // namespace bumpview::scene
