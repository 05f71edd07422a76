#include "imaging/compare.h"

#include <cmath>
#include <cstdint>
#include <initializer_list>

#include <gtest/gtest.h>

namespace bumpview::imaging {
namespace {

// A deterministic textured RGB image: smooth gradients plus a checker, so SSIM has structure to see.
Image textured(int width, int height) {
    Image image{width, height, 3, ColorEncoding::Srgb};
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const float checker = ((x / 4 + y / 4) % 2) ? 0.25f : 0.0f;
            image.at(x, y, 0) = 0.2f + 0.5f * static_cast<float>(x) / static_cast<float>(width) + checker;
            image.at(x, y, 1) = 0.3f + 0.4f * static_cast<float>(y) / static_cast<float>(height) + checker;
            image.at(x, y, 2) = 0.5f + checker;
        }
    return image;
}

Image uniform(int size, float value, ColorEncoding encoding) {
    Image image{size, size, 3, encoding};
    for (float& v : image.pixels()) v = value;
    return image;
}

TEST(Compare, IdenticalImagesAreAPerfectMatch) {
    const Image a = textured(48, 32);
    const CompareResult result = compare(a, a);
    EXPECT_DOUBLE_EQ(result.ssim, 1.0);
    EXPECT_EQ(result.rmse, 0.0);
    EXPECT_EQ(result.maxAbsDifference, 0.0);
    EXPECT_EQ(result.shareAboveThreshold, 0.0);
    EXPECT_EQ(result.meanDeltaE, 0.0);
    ASSERT_EQ(result.heatMap.width(), 48);
    for (float v : result.heatMap.pixels()) EXPECT_EQ(v, 0.0f);
}

TEST(Compare, KnownRmseOfLinearImages) {
    const Image a = uniform(16, 0.25f, ColorEncoding::Linear);
    const Image b = uniform(16, 0.75f, ColorEncoding::Linear);
    const CompareResult result = compare(a, b);
    EXPECT_NEAR(result.rmse, 0.5, 1e-6);
    EXPECT_EQ(result.shareAboveThreshold, 1.0);
}

TEST(Compare, RmseIsMeasuredInLinearLight) {
    // sRGB-encoded 0.5 is linear 0.21404.
    const Image a = uniform(8, 0.0f, ColorEncoding::Srgb);
    const Image b = uniform(8, 0.5f, ColorEncoding::Srgb);
    const CompareResult result = compare(a, b);
    EXPECT_NEAR(result.rmse, 0.214041, 1e-5);
    EXPECT_NEAR(result.maxAbsDifference, 0.5, 1e-6);
}

TEST(Compare, RmseOfOneChangedPixel) {
    const Image a = uniform(10, 0.0f, ColorEncoding::Linear);
    Image b = a;
    b.at(3, 4, 1) = 1.0f;
    const CompareResult result = compare(a, b);
    EXPECT_NEAR(result.rmse, std::sqrt(1.0 / 300.0), 1e-9);
    EXPECT_NEAR(result.maxAbsDifference, 1.0, 1e-6);
    EXPECT_NEAR(result.shareAboveThreshold, 0.01, 1e-12);
    EXPECT_GT(result.heatMap.at(3, 4, 0) + result.heatMap.at(3, 4, 1) + result.heatMap.at(3, 4, 2), 0.0f);
    EXPECT_EQ(result.heatMap.at(0, 0, 0), 0.0f);
}

TEST(Compare, ShiftLowersSsim) {
    const Image a = textured(64, 64);
    Image shifted{64, 64, 3, ColorEncoding::Srgb};
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            for (int c = 0; c < 3; ++c) shifted.at(x, y, c) = a.at((x + 2) % 64, y, c);
    const CompareResult result = compare(a, shifted);
    EXPECT_LT(result.ssim, 0.9);
    EXPECT_GT(result.rmse, 0.01);
}

TEST(Compare, MoreNoiseLowersSsimMore) {
    const Image a = textured(64, 64);
    auto noisy = [&](float amplitude) {
        Image b = a;
        std::uint32_t state = 12345;
        for (float& v : b.pixels()) {
            state = state * 1664525u + 1013904223u;
            v += amplitude * (static_cast<float>(state >> 8) / static_cast<float>(1u << 24) - 0.5f);
        }
        return b;
    };
    const CompareResult little = compare(a, noisy(0.02f));
    const CompareResult lots = compare(a, noisy(0.2f));
    EXPECT_LT(little.ssim, 1.0);
    EXPECT_GT(little.ssim, 0.9);
    EXPECT_LT(lots.ssim, little.ssim);
    EXPECT_GT(lots.rmse, little.rmse);
    EXPECT_GT(lots.shareAboveThreshold, little.shareAboveThreshold);
}

TEST(Compare, FitsLargerImageOfSameAspect) {
    // b is a twice as large rendering of the same smooth content: after fitting, nearly equal.
    Image a{32, 16, 1, ColorEncoding::Linear};
    Image b{64, 32, 1, ColorEncoding::Linear};
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 32; ++x) a.at(x, y, 0) = (static_cast<float>(x) + 0.5f) / 32.0f;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 64; ++x) b.at(x, y, 0) = (static_cast<float>(x) + 0.5f) / 64.0f;
    const CompareResult result = compare(a, b);
    EXPECT_LT(result.maxAbsDifference, 0.02);
    EXPECT_GT(result.ssim, 0.99);
}

TEST(Compare, FitToSizeCropsTheCentreOfAWiderImage) {
    // 8x2 with columns 0..7 -> scale 1, crop the middle 2 columns (3 and 4) for 2x2.
    Image wide{8, 2, 1, ColorEncoding::Linear};
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 8; ++x) wide.at(x, y, 0) = static_cast<float>(x) / 10.0f;
    const Image fitted = fitToSize(wide, 2, 2);
    EXPECT_FLOAT_EQ(fitted.at(0, 0, 0), 0.3f);
    EXPECT_FLOAT_EQ(fitted.at(1, 1, 0), 0.4f);
}

TEST(Compare, GreyAndRgbOfTheSameValuesMatch) {
    Image grey{4, 4, 1, ColorEncoding::Srgb};
    Image rgb{4, 4, 3, ColorEncoding::Srgb};
    for (float& v : grey.pixels()) v = 0.6f;
    for (float& v : rgb.pixels()) v = 0.6f;
    const CompareResult result = compare(grey, rgb);
    EXPECT_EQ(result.rmse, 0.0);
    EXPECT_EQ(result.meanDeltaE, 0.0);
}

// A black image with white vertical lines, one pixel wide, at the given columns.
Image lines(int size, std::initializer_list<int> columns) {
    Image image = uniform(size, 0.0f, ColorEncoding::Srgb);
    for (int x : columns)
        for (int y = 0; y < size; ++y)
            for (int c = 0; c < 3; ++c) image.at(x, y, c) = 1.0f;
    return image;
}

CompareOptions withTolerance(int pixels) {
    CompareOptions options;
    options.deltaEThreshold = 10.0;
    options.positionTolerance = pixels;
    return options;
}

TEST(Compare, PositionToleranceForgivesAShiftUpToItsSize) {
    const Image a = lines(20, {5, 12});
    const Image shifted = lines(20, {6, 11});
    // Pixel by pixel, the four columns the lines left or reached differ.
    EXPECT_NEAR(compare(a, shifted, withTolerance(0)).shareAboveThreshold, 4.0 / 20.0, 1e-12);
    EXPECT_EQ(compare(a, shifted, withTolerance(1)).shareAboveThreshold, 0.0);
    const Image farther = lines(20, {7, 10});
    EXPECT_NEAR(compare(a, farther, withTolerance(1)).shareAboveThreshold, 4.0 / 20.0, 1e-12);
    EXPECT_EQ(compare(a, farther, withTolerance(2)).shareAboveThreshold, 0.0);
    // The tolerance changes only the share: the per-pixel metrics and the heat map stay pixel by pixel.
    EXPECT_EQ(compare(a, shifted, withTolerance(1)).meanDeltaE, compare(a, shifted, withTolerance(0)).meanDeltaE);
    EXPECT_GT(compare(a, shifted, withTolerance(1)).heatMap.at(5, 3, 0), 0.0f);
}

TEST(Compare, PositionToleranceStillCountsWhatIsMissingOrAdded) {
    // A one-pixel line missing from b: b's black is found next to the line in a, but a's white is not
    // found anywhere near in b, so the line's pixels count in both orders of the arguments.
    const Image a = lines(20, {5, 12});
    const Image missing = lines(20, {5});
    EXPECT_NEAR(compare(a, missing, withTolerance(1)).shareAboveThreshold, 1.0 / 20.0, 1e-12);
    EXPECT_NEAR(compare(missing, a, withTolerance(1)).shareAboveThreshold, 1.0 / 20.0, 1e-12);
    // A wrong colour is not a shift: every pixel of it counts.
    Image red = a;
    for (int y = 0; y < 20; ++y) red.at(12, y, 1) = red.at(12, y, 2) = 0.0f;
    EXPECT_NEAR(compare(a, red, withTolerance(1)).shareAboveThreshold, 1.0 / 20.0, 1e-12);
}

TEST(Compare, DeltaEOfBlackAgainstWhiteIsOneHundred) {
    const CompareResult result = compare(uniform(4, 0.0f, ColorEncoding::Srgb), uniform(4, 1.0f, ColorEncoding::Srgb));
    EXPECT_NEAR(result.meanDeltaE, 100.0, 1e-3);
    // Full-scale heat: white.
    EXPECT_FLOAT_EQ(result.heatMap.at(1, 1, 2), 1.0f);
}

}  // namespace
}  // namespace bumpview::imaging
