#pragma once

// The interface between bumpview_imaging and its OpenImageIO module (libbumpview_oiio.so,
// imaging/oiio_module.cpp), which the imaging library loads with dlopen the first time it reads
// or writes an image or draws text (imaging/oiio_loader.cpp). OpenImageIO pulls in about 260
// shared libraries (OpenCV, FFmpeg, GDAL, ...) whose loading and relocation cost every process
// close to a second before main(); commands that touch no image (check, info, convert) no longer
// pay it. spec/imaging.md "Loading OpenImageIO". Only standard types cross: both sides are built
// together, by the same compiler, from this header.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace bumpview::imaging::oiio {

/// Raised whenever an entry's meaning or signature changes; the loader refuses another version.
inline constexpr int kApiVersion = 1;

/// The decoder's limits (imaging::ImageLimits).
struct Limits {
    int maxWidth = 0;
    int maxHeight = 0;
    std::uint64_t maxBytes = 0;
};

/// Where decoded pixels go: `allocate` is called once, after the header passed the limits, and
/// returns the memory for width × height × channels floats (rows from the top, channels
/// interleaved), or nullptr to give up.
struct PixelSink {
    void* context = nullptr;
    float* (*allocate)(void* context, int width, int height, int channels, bool linear) = nullptr;
};

/// Horizontal and vertical placement of rendered text (OIIO::ImageBufAlgo::TextAlignX/Y).
enum class Align : int { Start = 0, Centre = 1 };

/// A float image the text entries draw into in place (rows from the top, channels interleaved).
struct Canvas {
    float* pixels = nullptr;
    int width = 0;
    int height = 0;
    int channels = 0;
};

struct Api {
    int version = kApiVersion;
    /// Decodes with exactly OpenImageIO's reader `format` ("png", "jpeg", ...): the file `name`,
    /// or `memory` when it is not empty (`name` then only names it). Unassociated alpha, at most
    /// the first 4 channels of the first subimage. Returns "" on success, else the reason, as
    /// the text after "cannot read image 'NAME': ".
    std::string (*read)(const char* format, const std::string& name, std::span<const std::byte> memory,
                        const Limits& limits, const PixelSink& sink) = nullptr;
    /// Writes an 8-bit PNG of width × height × channels bytes (rows from the top), unassociated
    /// alpha. Returns "" on success, else the reason.
    std::string (*writePng)(const std::string& name, int width, int height, int channels,
                            const unsigned char* bytes) = nullptr;
    /// The right end, in pixels from the pen position, of `text` in `font` at `size` pixels;
    /// -1 when the font cannot be used.
    int (*textWidth)(const std::string& text, int size, const std::string& font) = nullptr;
    /// Draws `text` in `colour` (one value per canvas channel) at (x, y) — the baseline's start, or
    /// the centre for Align::Centre — clipped to [clipX0, clipX1) × [clipY0, clipY1). Returns ""
    /// on success, else the reason.
    std::string (*drawText)(const Canvas& canvas, int x, int y, const std::string& text, int size,
                            const std::string& font, const float* colour, Align alignX, Align alignY, int clipX0,
                            int clipX1, int clipY0, int clipY1) = nullptr;
};

/// The reason a header of this size breaks `limits`, or "" when it does not (shared by the
/// module, which checks the opened spec, and the imaging library, which checks claimed sizes).
inline std::string limitViolation(std::int64_t width, std::int64_t height, int channels, const Limits& limits) {
    if (width > limits.maxWidth || height > limits.maxHeight)
        return "image is " + std::to_string(width) + "x" + std::to_string(height) + ", larger than the limit " +
               std::to_string(limits.maxWidth) + "x" + std::to_string(limits.maxHeight);
    const std::uint64_t bytes = static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height) *
                                static_cast<std::uint64_t>(channels) * sizeof(float);
    if (bytes > limits.maxBytes)
        return "image needs " + std::to_string(bytes) + " bytes, more than the limit " + std::to_string(limits.maxBytes);
    return {};
}

/// The module's entry, the one symbol libbumpview_oiio.so exports.
inline constexpr const char* kEntrySymbol = "bumpview_oiio_api";

/// The loaded module's entries, loading it on the first call (thread-safe); nullptr when it
/// cannot be loaded, with the reason in `*reason` when given.
const Api* api(std::string* reason = nullptr);

}  // namespace bumpview::imaging::oiio
