#include "imaging/image.h"

#include <algorithm>
#include <cmath>

#include "core/assert.h"

namespace bumpview::imaging {

Image::Image(int width, int height, int channels, ColorEncoding encoding)
    : width_{width}, height_{height}, channels_{channels}, encoding_{encoding} {
    BUMPVIEW_ASSERT(width >= 0 && height >= 0, "imaging::Image(): negative size");
    BUMPVIEW_ASSERT(channels >= 1 && channels <= 4, "imaging::Image(): channels must be 1 to 4");
    pixels_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * static_cast<std::size_t>(channels),
                   0.0f);
}

std::size_t Image::index(int x, int y, int channel) const {
    BUMPVIEW_ASSERT(x >= 0 && x < width_ && y >= 0 && y < height_ && channel >= 0 && channel < channels_,
                    "imaging::Image::at(): pixel out of range");
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)) *
               static_cast<std::size_t>(channels_) +
           static_cast<std::size_t>(channel);
}

float Image::wrapped(int x, int y, int channel) const {
    const int wx = ((x % width_) + width_) % width_;
    const int wy = ((y % height_) + height_) % height_;
    return at(wx, wy, channel);
}

float srgbToLinear(float encoded) {
    return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

float linearToSrgb(float linear) {
    return linear <= 0.0031308f ? linear * 12.92f : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

float luma(const Image& image, int x, int y) {
    if (image.channels() < 3) return image.at(x, y, 0);
    return 0.2126f * image.at(x, y, 0) + 0.7152f * image.at(x, y, 1) + 0.0722f * image.at(x, y, 2);
}

unsigned char quantize8(float value) {
    if (!(value > 0.0f)) return 0;  // also maps NaN to 0
    return static_cast<unsigned char>(std::lround(std::min(value, 1.0f) * 255.0f));
}

Image imageFromRgba8(const std::vector<std::uint8_t>& rgba, int width, int height, int channels) {
    BUMPVIEW_ASSERT(channels >= 1 && channels <= 4, "imageFromRgba8 takes 1 to 4 channels");
    Image image(width, height, channels);
    std::vector<float>& out = image.pixels();
    const std::size_t count = std::min(rgba.size() / 4, out.size() / static_cast<std::size_t>(channels));
    for (std::size_t pixel = 0; pixel < count; ++pixel)
        for (int c = 0; c < channels; ++c)
            out[pixel * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c)] =
                static_cast<float>(rgba[pixel * 4 + static_cast<std::size_t>(c)]) / 255.0f;
    return image;
}

}  // namespace bumpview::imaging
