#include "imaging/compare.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/assert.h"

namespace bumpview::imaging {
namespace {

float bilinear(const Image& image, float x, float y, int channel) {
    // (x, y) in pixel units with pixel centres at +0.5; edges clamp.
    const float fx = std::clamp(x - 0.5f, 0.0f, static_cast<float>(image.width() - 1));
    const float fy = std::clamp(y - 0.5f, 0.0f, static_cast<float>(image.height() - 1));
    const int x0 = static_cast<int>(fx);
    const int y0 = static_cast<int>(fy);
    const int x1 = std::min(x0 + 1, image.width() - 1);
    const int y1 = std::min(y0 + 1, image.height() - 1);
    const float tx = fx - static_cast<float>(x0);
    const float ty = fy - static_cast<float>(y0);
    const float top = image.at(x0, y0, channel) * (1 - tx) + image.at(x1, y0, channel) * tx;
    const float bottom = image.at(x0, y1, channel) * (1 - tx) + image.at(x1, y1, channel) * tx;
    return top * (1 - ty) + bottom * ty;
}

// Linear RGB planes of an image, whatever its channel count and encoding.
struct LinearRgb {
    int width = 0;
    int height = 0;
    std::vector<std::array<double, 3>> pixels;
};

LinearRgb linearRgb(const Image& image) {
    LinearRgb result{image.width(), image.height(), {}};
    result.pixels.resize(static_cast<std::size_t>(image.width()) * static_cast<std::size_t>(image.height()));
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            std::array<double, 3>& p = result.pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width()) +
                                                     static_cast<std::size_t>(x)];
            for (int c = 0; c < 3; ++c) {
                const float stored = std::clamp(image.at(x, y, image.channels() < 3 ? 0 : c), 0.0f, 1.0f);
                p[static_cast<std::size_t>(c)] =
                    image.encoding() == ColorEncoding::Srgb ? srgbToLinear(stored) : static_cast<double>(stored);
            }
        }
    return result;
}

// CIE L*a*b* of linear sRGB (D65 white), CIE 15:2004.
std::array<double, 3> lab(const std::array<double, 3>& rgb) {
    const double x = (0.4124564 * rgb[0] + 0.3575761 * rgb[1] + 0.1804375 * rgb[2]) / 0.95047;
    const double y = 0.2126729 * rgb[0] + 0.7151522 * rgb[1] + 0.0721750 * rgb[2];
    const double z = (0.0193339 * rgb[0] + 0.1191920 * rgb[1] + 0.9503041 * rgb[2]) / 1.08883;
    auto f = [](double t) { return t > 216.0 / 24389.0 ? std::cbrt(t) : (24389.0 / 27.0 * t + 16.0) / 116.0; };
    return {116.0 * f(y) - 16.0, 500.0 * (f(x) - f(y)), 200.0 * (f(y) - f(z))};
}

double deltaE76(const std::array<double, 3>& labA, const std::array<double, 3>& labB) {
    return std::sqrt((labA[0] - labB[0]) * (labA[0] - labB[0]) + (labA[1] - labB[1]) * (labA[1] - labB[1]) +
                     (labA[2] - labB[2]) * (labA[2] - labB[2]));
}

// Whether `colour` is within `threshold` of a pixel of `plane` at most `radius` pixels from (x, y).
bool matchesNear(const std::array<double, 3>& colour, const std::vector<std::array<double, 3>>& plane, int width,
                 int height, int x, int y, int radius, double threshold) {
    for (int v = std::max(0, y - radius); v <= std::min(height - 1, y + radius); ++v)
        for (int u = std::max(0, x - radius); u <= std::min(width - 1, x + radius); ++u)
            if (deltaE76(colour, plane[static_cast<std::size_t>(v) * static_cast<std::size_t>(width) +
                                       static_cast<std::size_t>(u)]) <= threshold)
                return true;
    return false;
}

std::vector<double> blurGaussian(const std::vector<double>& plane, int width, int height) {
    constexpr int kRadius = 5;
    constexpr double kSigma = 1.5;
    std::array<double, 2 * kRadius + 1> weights{};
    double total = 0.0;
    for (int i = -kRadius; i <= kRadius; ++i) {
        weights[static_cast<std::size_t>(i + kRadius)] = std::exp(-0.5 * i * i / (kSigma * kSigma));
        total += weights[static_cast<std::size_t>(i + kRadius)];
    }
    for (double& w : weights) w /= total;
    auto index = [width](int x, int y) { return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                                                static_cast<std::size_t>(x); };
    std::vector<double> across(plane.size());
    std::vector<double> result(plane.size());
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            double sum = 0.0;
            for (int i = -kRadius; i <= kRadius; ++i)
                sum += weights[static_cast<std::size_t>(i + kRadius)] * plane[index(std::clamp(x + i, 0, width - 1), y)];
            across[index(x, y)] = sum;
        }
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            double sum = 0.0;
            for (int i = -kRadius; i <= kRadius; ++i)
                sum += weights[static_cast<std::size_t>(i + kRadius)] * across[index(x, std::clamp(y + i, 0, height - 1))];
            result[index(x, y)] = sum;
        }
    return result;
}

// Mean SSIM of two luma planes (Wang, Bovik, Sheikh, Simoncelli 2004, eq. 13), dynamic range L = 1.
double meanSsim(const std::vector<double>& a, const std::vector<double>& b, int width, int height) {
    constexpr double kC1 = 0.01 * 0.01;
    constexpr double kC2 = 0.03 * 0.03;
    std::vector<double> aa(a.size()), bb(a.size()), ab(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        aa[i] = a[i] * a[i];
        bb[i] = b[i] * b[i];
        ab[i] = a[i] * b[i];
    }
    const std::vector<double> muA = blurGaussian(a, width, height);
    const std::vector<double> muB = blurGaussian(b, width, height);
    const std::vector<double> meanAA = blurGaussian(aa, width, height);
    const std::vector<double> meanBB = blurGaussian(bb, width, height);
    const std::vector<double> meanAB = blurGaussian(ab, width, height);
    double sum = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const double varianceA = meanAA[i] - muA[i] * muA[i];
        const double varianceB = meanBB[i] - muB[i] * muB[i];
        const double covariance = meanAB[i] - muA[i] * muB[i];
        sum += (2 * muA[i] * muB[i] + kC1) * (2 * covariance + kC2) /
               ((muA[i] * muA[i] + muB[i] * muB[i] + kC1) * (varianceA + varianceB + kC2));
    }
    return sum / static_cast<double>(a.size());
}

std::array<float, 3> heatColor(double t) {
    // Piecewise-linear ramp through black, blue, red, yellow and white.
    static constexpr std::array<std::array<float, 3>, 5> kStops{{{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}}};
    const double position = std::clamp(t, 0.0, 1.0) * 4.0;
    const std::size_t low = std::min<std::size_t>(static_cast<std::size_t>(position), 3);
    const float f = static_cast<float>(position - static_cast<double>(low));
    std::array<float, 3> color{};
    for (std::size_t c = 0; c < 3; ++c) color[c] = kStops[low][c] * (1 - f) + kStops[low + 1][c] * f;
    return color;
}

}  // namespace

Image fitToSize(const Image& image, int width, int height) {
    BUMPVIEW_ASSERT(!image.empty() && width > 0 && height > 0, "imaging::fitToSize(): empty image or size");
    if (image.width() == width && image.height() == height) return image;
    const float scale = std::max(static_cast<float>(width) / static_cast<float>(image.width()),
                                 static_cast<float>(height) / static_cast<float>(image.height()));
    const float offsetX = 0.5f * (static_cast<float>(image.width()) * scale - static_cast<float>(width));
    const float offsetY = 0.5f * (static_cast<float>(image.height()) * scale - static_cast<float>(height));
    const int taps = std::max(1, static_cast<int>(std::ceil(1.0f / scale)));
    Image result{width, height, image.channels(), image.encoding()};
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < image.channels(); ++c) {
                float sum = 0.0f;
                for (int j = 0; j < taps; ++j)
                    for (int i = 0; i < taps; ++i) {
                        const float sx = (static_cast<float>(x) + (static_cast<float>(i) + 0.5f) / static_cast<float>(taps) +
                                          offsetX) / scale;
                        const float sy = (static_cast<float>(y) + (static_cast<float>(j) + 0.5f) / static_cast<float>(taps) +
                                          offsetY) / scale;
                        sum += bilinear(image, sx, sy, c);
                    }
                result.at(x, y, c) = sum / static_cast<float>(taps * taps);
            }
    return result;
}

CompareResult compare(const Image& a, const Image& bOriginal, const CompareOptions& options) {
    BUMPVIEW_ASSERT(!a.empty() && !bOriginal.empty(), "imaging::compare(): empty image");
    const Image b = fitToSize(bOriginal, a.width(), a.height());
    const LinearRgb linearA = linearRgb(a);
    const LinearRgb linearB = linearRgb(b);
    const std::size_t count = linearA.pixels.size();
    std::vector<double> lumaA(count), lumaB(count);
    std::vector<std::array<double, 3>> labA(count), labB(count);
    CompareResult result;
    result.heatMap = Image{a.width(), a.height(), 3, ColorEncoding::Srgb};
    double squared = 0.0;
    double deltaESum = 0.0;
    std::size_t above = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const std::array<double, 3>& pa = linearA.pixels[i];
        const std::array<double, 3>& pb = linearB.pixels[i];
        std::array<double, 3> encodedA{}, encodedB{};
        for (std::size_t c = 0; c < 3; ++c) {
            squared += (pa[c] - pb[c]) * (pa[c] - pb[c]);
            encodedA[c] = linearToSrgb(static_cast<float>(pa[c]));
            encodedB[c] = linearToSrgb(static_cast<float>(pb[c]));
            result.maxAbsDifference = std::max(result.maxAbsDifference, std::abs(encodedA[c] - encodedB[c]));
        }
        lumaA[i] = 0.2126 * encodedA[0] + 0.7152 * encodedA[1] + 0.0722 * encodedA[2];
        lumaB[i] = 0.2126 * encodedB[0] + 0.7152 * encodedB[1] + 0.0722 * encodedB[2];
        labA[i] = lab(pa);
        labB[i] = lab(pb);
        const double deltaE = deltaE76(labA[i], labB[i]);
        deltaESum += deltaE;
        const std::array<float, 3> heat = heatColor(deltaE / options.heatMapMaxDeltaE);
        const int x = static_cast<int>(i % static_cast<std::size_t>(a.width()));
        const int y = static_cast<int>(i / static_cast<std::size_t>(a.width()));
        for (int c = 0; c < 3; ++c) result.heatMap.at(x, y, c) = heat[static_cast<std::size_t>(c)];
    }
    // Each direction forgives a shift of up to the tolerance: a's colour found near p in b, and b's near p in a.
    const int radius = std::max(0, options.positionTolerance);
    for (std::size_t i = 0; i < count; ++i) {
        if (deltaE76(labA[i], labB[i]) <= options.deltaEThreshold) continue;
        const int x = static_cast<int>(i % static_cast<std::size_t>(a.width()));
        const int y = static_cast<int>(i / static_cast<std::size_t>(a.width()));
        if (!matchesNear(labA[i], labB, a.width(), a.height(), x, y, radius, options.deltaEThreshold) ||
            !matchesNear(labB[i], labA, a.width(), a.height(), x, y, radius, options.deltaEThreshold))
            ++above;
    }
    result.rmse = std::sqrt(squared / static_cast<double>(3 * count));
    result.meanDeltaE = deltaESum / static_cast<double>(count);
    result.shareAboveThreshold = static_cast<double>(above) / static_cast<double>(count);
    result.ssim = meanSsim(lumaA, lumaB, a.width(), a.height());
    return result;
}

}  // namespace bumpview::imaging
