#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "imaging/image.h"

namespace bumpview::imaging {

/// A font by X3D FontStyle rules (ISO/IEC 19775-1 §15.2.2.2): family names in preference order,
/// each "SERIF", "SANS", "TYPEWRITER" or the name of an installed font ("DejaVu Sans Mono").
struct FontRequest {
    std::vector<std::string> families{"SERIF"};
    bool bold = false;
    bool italic = false;
};

struct FontChoice {
    std::string path;    ///< The font file; empty when not even the default family is installed.
    std::string family;  ///< The entry of FontRequest::families that matched, or "SERIF".
    bool matched = false;  ///< False: no entry matched and the default family "SERIF" is used.
};

/// The first family of `request` that is installed (spec/imaging.md "Fonts"): SERIF, SANS and
/// TYPEWRITER are DejaVu Serif, Sans and Sans Mono (Debian fonts-dejavu-core); other names are
/// font files under the system font folders whose name matches with spaces ignored. A family
/// without the requested style gives its plain face.
FontChoice chooseFont(const FontRequest& request);

struct TextRasterOptions {
    int pixelsPerEm = 48;   ///< Glyph resolution; lowered (to 4 at least) when the image would exceed the limits.
    int padding = 6;        ///< Transparent pixels around each line (mipmaps do not mix lines).
    int maxDimension = 4096;
    long maxPixels = 8L << 20;
    std::size_t maxCodePoints = std::size_t{1} << 16;  ///< Characters of all lines together.
};

/// The lines of one Text node drawn one under the other: two channels, intensity 1 and alpha
/// the glyph coverage (linear), row 0 at the top.
struct TextRaster {
    struct Line {
        float advance = 0.0f;  ///< Pen advance in em.
        int y = 0;             ///< First image row of the line's band.
        int width = 0;         ///< Band size in pixels: advance plus padding on both sides.
        int height = 0;
    };
    Image image;
    int pixelsPerEm = 0;
    int padding = 0;
    int ascentPixels = 0;   ///< Band rows above the baseline (without padding): the font's ascent.
    int descentPixels = 0;  ///< Band rows below it: the font's descent.
    float ascent = 0.0f;    ///< In em.
    float descent = 0.0f;   ///< In em, positive.
    /// The line box in em (spec/imaging.md "Fonts"): the top of the outlines of 'W' and 'y' above
    /// the baseline and their bottom below it (positive); the font's ascent and descent when it has
    /// neither glyph. FontStyle.size is the height of this box (spec/rendering.md "Text").
    float rowAscent = 0.0f;
    float rowDescent = 0.0f;
    std::vector<Line> lines;
};

/// Draws `lines` (UTF-8; bad bytes become U+FFFD) with the font file at `fontPath`, left to right
/// unless `rightToLeft` (then each line's characters are reversed). nullopt with `error` set when
/// the font cannot be read or the text does not fit the limits even at 4 pixels per em.
std::optional<TextRaster> rasterizeText(std::span<const std::string> lines, const std::string& fontPath,
                                        bool rightToLeft, const TextRasterOptions& options, std::string& error);

/// Code points of UTF-8 `text`; invalid or truncated sequences give U+FFFD each.
std::vector<char32_t> decodeUtf8(const std::string& text);

}  // namespace bumpview::imaging
