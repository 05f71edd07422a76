#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace bumpview::imaging {

/// How the stored values relate to light. Values are stored as they are in the
/// file (sRGB-encoded for PNG/JPEG); nothing is converted on load.
enum class ColorEncoding {
    Srgb,    ///< Stored values are sRGB-encoded colours (PNG, JPEG, GIF).
    Linear,  ///< Stored values are linear: colours from float formats, or data (heights, normals).
};

/// A CPU image: interleaved float channels in [0, 1] for 8/16-bit sources,
/// row 0 at the TOP (image convention; texture T = 1 is row 0).
class Image {
public:
    Image() = default;
    /// A zero-filled image. Expects: width, height >= 0 and 1 <= channels <= 4.
    Image(int width, int height, int channels, ColorEncoding encoding = ColorEncoding::Srgb);

    int width() const { return width_; }
    int height() const { return height_; }
    int channels() const { return channels_; }
    ColorEncoding encoding() const { return encoding_; }
    void setEncoding(ColorEncoding encoding) { encoding_ = encoding; }
    bool empty() const { return width_ == 0 || height_ == 0; }

    /// Expects: 0 <= x < width, 0 <= y < height, 0 <= channel < channels.
    float& at(int x, int y, int channel) { return pixels_[index(x, y, channel)]; }
    float at(int x, int y, int channel) const { return pixels_[index(x, y, channel)]; }
    /// The value at (x, y) with both coordinates wrapped around (tileable images).
    float wrapped(int x, int y, int channel) const;

    std::vector<float>& pixels() { return pixels_; }
    const std::vector<float>& pixels() const { return pixels_; }

private:
    std::size_t index(int x, int y, int channel) const;

    int width_ = 0;
    int height_ = 0;
    int channels_ = 0;
    ColorEncoding encoding_ = ColorEncoding::Srgb;
    std::vector<float> pixels_;
};

/// IEC 61966-2-1 sRGB transfer functions, on values in [0, 1].
float srgbToLinear(float encoded);
float linearToSrgb(float linear);

/// Rec. 709 luma of the pixel's stored values: grey for 1-2 channels, 0.2126 R + 0.7152 G + 0.0722 B for 3-4.
float luma(const Image& image, int x, int y);

/// An image of `channels` (1-4) channels from 8-bit RGBA pixels as a GL read-back gives them
/// (width x height x 4 bytes, rows in the same order), each code divided by 255. Pixels missing
/// from a shorter `rgba` stay 0.
Image imageFromRgba8(const std::vector<std::uint8_t>& rgba, int width, int height, int channels);

/// Integer 8-bit code of a value in [0, 1]: round(clamp(v, 0, 1) * 255).
unsigned char quantize8(float value);

}  // namespace bumpview::imaging
