#include "imaging/font.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <memory>
#include <system_error>
#include <utility>

#include <ft2build.h>
#include FT_FREETYPE_H

namespace bumpview::imaging {

namespace {

constexpr const char* kFontFolders[] = {"/usr/share/fonts", "/usr/local/share/fonts"};

/// Lower case, letters and digits only: "DejaVu Sans-Bold" and "dejavusansbold" compare equal.
std::string folded(std::string_view name) {
    std::string out;
    for (char c : name)
        if (std::isalnum(static_cast<unsigned char>(c))) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

/// The generic families as font-file name stems (fonts-dejavu-core).
std::string genericStem(const std::string& family) {
    if (family == "SERIF") return "DejaVu Serif";
    if (family == "SANS") return "DejaVu Sans";
    if (family == "TYPEWRITER") return "DejaVu Sans Mono";
    return {};
}

/// Style suffixes of font file names, preferred first, for each style.
std::vector<std::string> styleSuffixes(bool bold, bool italic) {
    if (bold && italic) return {"bolditalic", "boldoblique"};
    if (bold) return {"bold"};
    if (italic) return {"italic", "oblique"};
    return {"", "regular", "book", "roman"};
}

/// Font files (.ttf, .otf) under the system folders, by folded stem; the first one found wins.
const std::vector<std::pair<std::string, std::string>>& installedFonts() {
    static const std::vector<std::pair<std::string, std::string>> fonts = [] {
        std::vector<std::pair<std::string, std::string>> found;
        for (const char* folder : kFontFolders) {
            std::error_code error;
            std::filesystem::recursive_directory_iterator it{folder, error}, end;
            for (; !error && it != end; it.increment(error)) {
                const std::filesystem::path& path = it->path();
                const std::string extension = folded(path.extension().string());
                if (extension != "ttf" && extension != "otf") continue;
                found.emplace_back(folded(path.stem().string()), path.string());
            }
        }
        std::sort(found.begin(), found.end());
        return found;
    }();
    return fonts;
}

std::string fontFile(const std::string& stem, bool bold, bool italic) {
    const std::string base = folded(stem);
    if (base.empty()) return {};
    const auto& fonts = installedFonts();
    auto lookup = [&](const std::string& name) -> std::string {
        const auto it = std::lower_bound(fonts.begin(), fonts.end(), std::pair<std::string, std::string>{name, ""});
        return it != fonts.end() && it->first == name ? it->second : std::string{};
    };
    for (const std::string& suffix : styleSuffixes(bold, italic))
        if (std::string path = lookup(base + suffix); !path.empty()) return path;
    if (bold || italic) return fontFile(stem, false, false);
    return {};
}

struct LibraryDeleter {
    void operator()(FT_Library library) const { FT_Done_FreeType(library); }
};
struct FaceDeleter {
    void operator()(FT_Face face) const { FT_Done_Face(face); }
};

/// Loads each glyph of `text` with `flags` and calls draw(pen, slot) at its pen position
/// (16.16 fixed-point pixels, with kerning); returns the line's advance. Advances are the font's design
/// advances (unhinted), so the layout in em does not depend on the pixels per em.
template <class Draw>
long placeGlyphs(FT_Face face, std::span<const char32_t> text, FT_Int32 flags, Draw draw) {
    long pen = 0;
    FT_UInt previous = 0;
    for (char32_t c : text) {
        const FT_UInt glyph = FT_Get_Char_Index(face, c);
        if (previous != 0 && FT_HAS_KERNING(face)) {
            FT_Vector kerning{};
            if (FT_Get_Kerning(face, previous, glyph, FT_KERNING_UNFITTED, &kerning) == 0) pen += kerning.x * 1024;
        }
        previous = glyph;
        if (FT_Load_Glyph(face, glyph, flags) != 0) continue;
        draw(pen, face->glyph);
        pen += face->glyph->linearHoriAdvance;  // the unhinted, unrounded advance
    }
    return pen;
}

/// The line box of spec/imaging.md "Fonts" in font units: the highest and the lowest point of
/// the unscaled outlines of 'W' and 'y', with the baseline in between (Castle Game Engine's
/// TTextureFontData.RowHeight, TextHeight('Wy'), measured on outlines instead of 20-pixel bitmaps).
/// {0, 0} when the font has neither glyph.
std::pair<FT_Pos, FT_Pos> rowBox(FT_Face face) {
    FT_Pos top = 0, bottom = 0;
    for (const char32_t c : {U'W', U'y'}) {
        const FT_UInt glyph = FT_Get_Char_Index(face, c);
        if (glyph == 0 || FT_Load_Glyph(face, glyph, FT_LOAD_NO_SCALE) != 0) continue;
        const FT_Glyph_Metrics& metrics = face->glyph->metrics;
        top = std::max(top, metrics.horiBearingY);
        bottom = std::min(bottom, metrics.horiBearingY - metrics.height);
    }
    return {top, bottom};
}

}  // namespace

std::vector<char32_t> decodeUtf8(const std::string& text) {
    std::vector<char32_t> out;
    out.reserve(text.size());
    const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
    const std::size_t size = text.size();
    for (std::size_t i = 0; i < size;) {
        const unsigned char lead = bytes[i];
        int extra = lead < 0x80 ? 0 : (lead >> 5) == 0x6 ? 1 : (lead >> 4) == 0xe ? 2 : (lead >> 3) == 0x1e ? 3 : -1;
        if (extra < 0) {
            out.push_back(U'\uFFFD');
            ++i;
            continue;
        }
        char32_t value = extra == 0 ? lead : lead & (0x3f >> extra);
        std::size_t j = 1;
        for (; j <= static_cast<std::size_t>(extra); ++j) {
            if (i + j >= size || (bytes[i + j] & 0xc0) != 0x80) break;
            value = value << 6 | (bytes[i + j] & 0x3f);
        }
        // Truncated, overlong, surrogate or beyond U+10FFFF: one replacement for what was read.
        constexpr char32_t kSmallest[] = {0, 0x80, 0x800, 0x10000};
        if (j <= static_cast<std::size_t>(extra) || value < kSmallest[extra] || (value >= 0xd800 && value <= 0xdfff) ||
            value > 0x10ffff)
            value = U'\uFFFD';
        out.push_back(value);
        i += j;
    }
    return out;
}

FontChoice chooseFont(const FontRequest& request) {
    for (const std::string& family : request.families) {
        const std::string generic = genericStem(family);
        std::string path = fontFile(generic.empty() ? family : generic, request.bold, request.italic);
        if (!path.empty()) return {std::move(path), family, true};
    }
    return {fontFile(genericStem("SERIF"), request.bold, request.italic), "SERIF", false};
}

std::optional<TextRaster> rasterizeText(std::span<const std::string> lines, const std::string& fontPath,
                                        bool rightToLeft, const TextRasterOptions& options, std::string& error) {
    FT_Library rawLibrary = nullptr;
    if (FT_Init_FreeType(&rawLibrary) != 0) {
        error = "FreeType cannot be initialised";
        return std::nullopt;
    }
    const std::unique_ptr<FT_LibraryRec_, LibraryDeleter> library{rawLibrary};
    FT_Face rawFace = nullptr;
    if (fontPath.empty() || FT_New_Face(library.get(), fontPath.c_str(), 0, &rawFace) != 0) {
        error = fontPath.empty() ? "no font file is installed for it" : "font file '" + fontPath + "' cannot be read";
        return std::nullopt;
    }
    const std::unique_ptr<FT_FaceRec_, FaceDeleter> face{rawFace};
    if (!FT_IS_SCALABLE(face.get()) || face->units_per_EM == 0) {
        error = "font file '" + fontPath + "' is not a scalable font";
        return std::nullopt;
    }

    std::vector<std::vector<char32_t>> text;
    text.reserve(lines.size());
    std::size_t codePoints = 0;
    for (const std::string& line : lines) {
        text.push_back(decodeUtf8(line));
        if (rightToLeft) std::reverse(text.back().begin(), text.back().end());
        codePoints += text.back().size();
    }
    if (codePoints > options.maxCodePoints) {
        error = "the text is too large to draw (" + std::to_string(codePoints) + " characters, at most " +
                std::to_string(options.maxCodePoints) + ")";
        return std::nullopt;
    }

    TextRaster raster;
    raster.padding = options.padding;
    raster.ascent = static_cast<float>(face->ascender) / static_cast<float>(face->units_per_EM);
    raster.descent = -static_cast<float>(face->descender) / static_cast<float>(face->units_per_EM);
    const auto [rowTop, rowBottom] = rowBox(face.get());
    const bool hasRow = rowTop > rowBottom;
    raster.rowAscent = hasRow ? static_cast<float>(rowTop) / static_cast<float>(face->units_per_EM) : raster.ascent;
    raster.rowDescent = hasRow ? -static_cast<float>(rowBottom) / static_cast<float>(face->units_per_EM) : raster.descent;
    // Measure at the requested size; when the image would be too large, lower the size in
    // proportion and measure again (hinted advances do not scale exactly).
    int pixelsPerEm = std::max(options.pixelsPerEm, 4);
    std::vector<long> advances(text.size());
    long width = 0, height = 0;
    for (int attempt = 0;; ++attempt) {
        FT_Set_Pixel_Sizes(face.get(), 0, static_cast<FT_UInt>(pixelsPerEm));
        raster.ascentPixels = static_cast<int>(std::ceil(raster.ascent * static_cast<float>(pixelsPerEm)));
        raster.descentPixels = static_cast<int>(std::ceil(raster.descent * static_cast<float>(pixelsPerEm)));
        width = 0;
        for (std::size_t i = 0; i < text.size(); ++i) {
            advances[i] = std::max(0L, placeGlyphs(face.get(), text[i], FT_LOAD_NO_HINTING, [](long, FT_GlyphSlot) {}));
            width = std::max(width, (advances[i] + 0xffff) / 0x10000 + 2L * options.padding);
        }
        const long band = raster.ascentPixels + raster.descentPixels + 2L * options.padding;
        height = band * static_cast<long>(text.size());
        const double over = std::max({static_cast<double>(width) / options.maxDimension,
                                      static_cast<double>(height) / options.maxDimension,
                                      std::sqrt(static_cast<double>(width) * static_cast<double>(height) /
                                                static_cast<double>(options.maxPixels))});
        if (over <= 1.0) break;
        if (pixelsPerEm == 4 || attempt == 8) {
            error = "the text is too large to draw (" + std::to_string(text.size()) + " lines, " +
                    std::to_string(width) + " x " + std::to_string(height) + " pixels at " +
                    std::to_string(pixelsPerEm) + " pixels per em)";
            return std::nullopt;
        }
        pixelsPerEm = std::max(4, std::min(pixelsPerEm - 1, static_cast<int>(pixelsPerEm / over)));
    }
    raster.pixelsPerEm = pixelsPerEm;
    if (width <= 0 || height <= 0) return raster;

    raster.image = Image{static_cast<int>(width), static_cast<int>(height), 2, ColorEncoding::Linear};
    Image& image = raster.image;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) image.at(x, y, 0) = 1.0f;
    const int band = raster.ascentPixels + raster.descentPixels + 2 * options.padding;
    for (std::size_t i = 0; i < text.size(); ++i) {
        TextRaster::Line& line = raster.lines.emplace_back();
        line.advance = static_cast<float>(advances[i]) / 65536.0f / static_cast<float>(pixelsPerEm);
        line.y = static_cast<int>(i) * band;
        line.width = static_cast<int>((advances[i] + 0xffff) / 0x10000) + 2 * options.padding;
        line.height = band;
        const int baseline = line.y + options.padding + raster.ascentPixels;
        placeGlyphs(face.get(), text[i], FT_LOAD_RENDER | FT_LOAD_NO_HINTING, [&](long pen, FT_GlyphSlot slot) {
            const FT_Bitmap& bitmap = slot->bitmap;
            const int left = options.padding + static_cast<int>(pen / 0x10000) + slot->bitmap_left;
            const int top = baseline - slot->bitmap_top;
            // Glyph pixels outside the line's band (tall accents, deep descenders) are clipped.
            for (unsigned row = 0; row < bitmap.rows; ++row) {
                const int y = top + static_cast<int>(row);
                if (y < line.y || y >= line.y + band) continue;
                for (unsigned column = 0; column < bitmap.width; ++column) {
                    const int x = left + static_cast<int>(column);
                    if (x < 0 || x >= image.width()) continue;
                    const float coverage =
                        bitmap.pixel_mode == FT_PIXEL_MODE_GRAY
                            ? static_cast<float>(bitmap.buffer[row * bitmap.pitch + column]) / 255.0f
                            : ((bitmap.buffer[row * bitmap.pitch + column / 8] >> (7 - column % 8)) & 1) ? 1.0f : 0.0f;
                    float& alpha = image.at(x, y, 1);
                    alpha = std::max(alpha, coverage);
                }
            }
        });
    }
    return raster;
}

}  // namespace bumpview::imaging
