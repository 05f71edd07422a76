// Font choice by FontStyle family and style, UTF-8 decoding, and glyph rasterisation
// (spec/imaging.md "Fonts"). Needs fonts-dejavu-core (scripts/setup.sh).
#include "imaging/font.h"

#include <filesystem>

#include <gtest/gtest.h>

namespace bumpview::imaging {
namespace {

std::string fileName(const std::string& path) { return std::filesystem::path(path).filename().string(); }

TEST(ChooseFont, GenericFamiliesAreDejaVuInEveryStyle) {
    struct Case {
        const char* family;
        bool bold;
        bool italic;
        const char* file;
    };
    const Case cases[] = {{"SERIF", false, false, "DejaVuSerif.ttf"},
                          {"SERIF", true, true, "DejaVuSerif-BoldItalic.ttf"},
                          {"SANS", false, true, "DejaVuSans-Oblique.ttf"},
                          {"SANS", true, false, "DejaVuSans-Bold.ttf"},
                          {"TYPEWRITER", false, false, "DejaVuSansMono.ttf"},
                          {"TYPEWRITER", true, true, "DejaVuSansMono-BoldOblique.ttf"}};
    for (const Case& c : cases) {
        SCOPED_TRACE(c.family);
        const FontChoice choice = chooseFont({{c.family}, c.bold, c.italic});
        EXPECT_TRUE(choice.matched);
        EXPECT_EQ(choice.family, c.family);
        EXPECT_EQ(fileName(choice.path), c.file);
    }
}

TEST(ChooseFont, FontNamesAreTriedInOrderAndUnknownOnesFallBackToSerif) {
    const FontChoice named = chooseFont({{"No Such Font", "DejaVu Sans Mono", "SANS"}, true, false});
    EXPECT_TRUE(named.matched);
    EXPECT_EQ(named.family, "DejaVu Sans Mono");
    EXPECT_EQ(fileName(named.path), "DejaVuSansMono-Bold.ttf");

    const FontChoice unknown = chooseFont({{"No Such Font", "serif"}, false, false});  // names are case-sensitive
    EXPECT_FALSE(unknown.matched);
    EXPECT_EQ(unknown.family, "SERIF");
    EXPECT_EQ(fileName(unknown.path), "DejaVuSerif.ttf");
}

TEST(DecodeUtf8, GivesCodePointsAndReplacesBadSequences) {
    EXPECT_EQ(decodeUtf8("A\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80"), (std::vector<char32_t>{U'A', 0xE9, 0x20AC, 0x1F600}));
    EXPECT_EQ(decodeUtf8("\xFF" "a"), (std::vector<char32_t>{0xFFFD, U'a'}));
    EXPECT_EQ(decodeUtf8("\xC3"), (std::vector<char32_t>{0xFFFD})) << "truncated at the end";
    EXPECT_EQ(decodeUtf8("\xC0\xAF"), (std::vector<char32_t>{0xFFFD})) << "overlong";
    EXPECT_EQ(decodeUtf8("\xED\xA0\x80"), (std::vector<char32_t>{0xFFFD})) << "surrogate";
    EXPECT_EQ(decodeUtf8("\xE2\x82" "b"), (std::vector<char32_t>{0xFFFD, U'b'})) << "cut short by an ASCII byte";
}

/// Summed alpha of columns [from, to) of the line's band.
float inkIn(const TextRaster& raster, std::size_t line, int from, int to) {
    float sum = 0.0f;
    const TextRaster::Line& l = raster.lines[line];
    for (int y = l.y; y < l.y + l.height; ++y)
        for (int x = from; x < to; ++x) sum += raster.image.at(x, y, 1);
    return sum;
}

TEST(RasterizeText, DrawsEachLineInItsBandWithDesignAdvances) {
    const std::string path = chooseFont({{"TYPEWRITER"}, false, false}).path;
    const std::vector<std::string> lines{"....", "", "WW"};
    std::string error;
    TextRasterOptions options;
    const auto raster = rasterizeText(lines, path, false, options, error);
    ASSERT_TRUE(raster.has_value()) << error;
    ASSERT_EQ(raster->lines.size(), 3u);
    // DejaVu Sans Mono: every glyph advances 1233/2048 em; ascent 1901/2048, descent 483/2048.
    EXPECT_NEAR(raster->lines[0].advance, 4 * 1233.0f / 2048.0f, 1e-3f);
    EXPECT_FLOAT_EQ(raster->lines[1].advance, 0.0f);
    EXPECT_NEAR(raster->lines[2].advance, 2 * 1233.0f / 2048.0f, 1e-3f);
    EXPECT_NEAR(raster->ascent, 1901.0f / 2048.0f, 1e-4f);
    EXPECT_NEAR(raster->descent, 483.0f / 2048.0f, 1e-4f);
    EXPECT_EQ(raster->pixelsPerEm, options.pixelsPerEm);
    EXPECT_EQ(raster->image.channels(), 2);
    EXPECT_EQ(raster->image.height(), 3 * raster->lines[0].height);
    EXPECT_EQ(raster->lines[2].y, 2 * raster->lines[0].height);
    EXPECT_FLOAT_EQ(raster->image.at(0, 0, 0), 1.0f) << "intensity is 1 everywhere";
    const int width = raster->image.width();
    EXPECT_GT(inkIn(*raster, 0, 0, width), 10.0f);
    EXPECT_EQ(inkIn(*raster, 1, 0, width), 0.0f) << "the empty line has no ink";
    EXPECT_GT(inkIn(*raster, 2, 0, width), inkIn(*raster, 0, 0, width)) << "two W have more ink than four dots";
    EXPECT_EQ(inkIn(*raster, 0, 0, options.padding), 0.0f) << "padding stays transparent";
}

TEST(RasterizeText, TheLineBoxRunsFromTheTopOfWToTheBottomOfY) {
    // Outlines in font units (2048 per em): 'W' reaches 1493 in both fonts; 'y' goes down to
    // -426 in DejaVu Sans Mono and -455 in DejaVu Serif. The font's ascent and descent
    // (1901, 483) are larger and stay the band of the image.
    struct Case {
        const char* family;
        float descent;
    };
    for (const Case& c : {Case{"TYPEWRITER", 426.0f}, Case{"SERIF", 455.0f}}) {
        SCOPED_TRACE(c.family);
        std::string error;
        const auto raster = rasterizeText(std::vector<std::string>{"a"}, chooseFont({{c.family}, false, false}).path,
                                          false, TextRasterOptions{}, error);
        ASSERT_TRUE(raster.has_value()) << error;
        EXPECT_NEAR(raster->rowAscent, 1493.0f / 2048.0f, 1e-5f);
        EXPECT_NEAR(raster->rowDescent, c.descent / 2048.0f, 1e-5f);
        EXPECT_NEAR(raster->ascent, 1901.0f / 2048.0f, 1e-5f);
        EXPECT_NEAR(raster->descent, 483.0f / 2048.0f, 1e-5f);
    }
}

TEST(RasterizeText, RightToLeftReversesTheCharacters) {
    const std::string path = chooseFont({{"SANS"}, false, false}).path;
    const std::vector<std::string> line{".W"};
    std::string error;
    const auto forward = rasterizeText(line, path, false, {}, error);
    const auto backward = rasterizeText(line, path, true, {}, error);
    ASSERT_TRUE(forward && backward) << error;
    const int half = forward->image.width() / 2;
    // ".W": the W's ink is on the right; reversed ("W."), on the left.
    EXPECT_GT(inkIn(*forward, 0, half, forward->image.width()), inkIn(*forward, 0, 0, half));
    EXPECT_GT(inkIn(*backward, 0, 0, half), inkIn(*backward, 0, half, backward->image.width()));
}

TEST(RasterizeText, LowersTheResolutionToFitAndRefusesWhatCannotFit) {
    const std::string path = chooseFont({{"SERIF"}, false, false}).path;
    std::string error;
    const std::vector<std::string> wide{std::string(40, 'M')};
    const auto full = rasterizeText(wide, path, false, {}, error);
    TextRasterOptions small;
    small.maxDimension = 256;
    const auto lowered = rasterizeText(wide, path, false, small, error);
    ASSERT_TRUE(full && lowered) << error;
    EXPECT_LT(lowered->pixelsPerEm, small.pixelsPerEm);
    EXPECT_LE(lowered->image.width(), 256);
    EXPECT_NEAR(lowered->lines[0].advance, full->lines[0].advance, 0.01f) << "advances in em do not depend on pixels";

    TextRasterOptions tiny;
    tiny.maxDimension = 16;
    EXPECT_FALSE(rasterizeText(wide, path, false, tiny, error).has_value());
    EXPECT_EQ(error, "the text is too large to draw (1 lines, 176 x 17 pixels at 4 pixels per em)");
    TextRasterOptions few;
    few.maxCodePoints = 39;
    EXPECT_FALSE(rasterizeText(wide, path, false, few, error).has_value());
    EXPECT_EQ(error, "the text is too large to draw (40 characters, at most 39)");
    EXPECT_FALSE(rasterizeText(wide, "/no/such/font.ttf", false, {}, error).has_value());
    EXPECT_EQ(error, "font file '/no/such/font.ttf' cannot be read");
}

}  // namespace
}  // namespace bumpview::imaging
