#include "imaging/horizon.h"

#include <cmath>
#include <cstddef>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace bumpview::imaging {
namespace {

/// S_k(x, y) by its definition: every texel along the line, two periods far where it repeats,
/// to the edge where it does not.
double bruteForceSlope(const std::vector<float>& heights, int width, int height, const HorizonOptions& options, int x,
                       int y, int k) {
    const int dx = kHorizonStepX[k];
    const int dy = kHorizonStepY[k];
    const double stepLength = std::hypot(dx * options.spacingX, dy * options.spacingY);
    const int period = std::lcm(width, height);
    const double a = heights[static_cast<std::size_t>(y * width + x)];
    double best = 0.0;
    for (int j = 1; j <= 2 * period; ++j) {
        int px = x + j * dx;
        int py = y + j * dy;
        if (!options.wrapX && (px < 0 || px >= width)) break;
        if (!options.wrapY && (py < 0 || py >= height)) break;
        px = (px % width + width) % width;
        py = (py % height + height) % height;
        best = std::max(best, (heights[static_cast<std::size_t>(py * width + px)] - a) / (j * stepLength));
    }
    return best;
}

std::vector<float> slopesOf(const std::vector<float>& heights, int width, int height, const HorizonOptions& options = {}) {
    std::vector<float> slopes(heights.size() * kHorizonDirections, -1.0f);
    horizonSlopes(heights, width, height, slopes, options);
    return slopes;
}

std::vector<float> randomHeights(int width, int height, unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    std::vector<float> heights(static_cast<std::size_t>(width) * height);
    for (float& h : heights) h = uniform(random);
    return heights;
}

TEST(Horizon, MatchesTheDefinitionOnRandomNonSquareMaps) {
    // 7x5: every diagonal is one cycle of 35 texels; 6x4: two cycles of 12; 1x3: a column.
    // Each map repeating, clamped, and repeating along one axis only.
    struct Case {
        int width, height;
        double spacingX, spacingY;
    };
    for (const Case c : {Case{7, 5, 1.0, 1.0}, Case{6, 4, 2.0, 1.5}, Case{1, 3, 1.0, 1.0}, Case{8, 8, 4.0, 4.0}}) {
        const std::vector<float> heights = randomHeights(c.width, c.height, 17u + static_cast<unsigned>(c.width));
        for (const auto& [wrapX, wrapY] : {std::pair{true, true}, {false, false}, {true, false}, {false, true}}) {
            HorizonOptions options;
            options.spacingX = c.spacingX;
            options.spacingY = c.spacingY;
            options.wrapX = wrapX;
            options.wrapY = wrapY;
            const std::vector<float> slopes = slopesOf(heights, c.width, c.height, options);
            ASSERT_EQ(slopes.size(), heights.size() * kHorizonDirections);
            for (int y = 0; y < c.height; ++y)
                for (int x = 0; x < c.width; ++x)
                    for (int k = 0; k < kHorizonDirections; ++k)
                        EXPECT_NEAR(slopes[static_cast<std::size_t>((k * c.height + y) * c.width + x)],
                                    bruteForceSlope(heights, c.width, c.height, options, x, y, k), 1e-6)
                            << c.width << "x" << c.height << " wrap " << wrapX << wrapY << " at (" << x << ", " << y
                            << ") direction " << k;
        }
    }
}

TEST(Horizon, WallDistancesInEveryDirection) {
    // A one-texel wall of height 1 at column 5 of a flat 16x16 map, seen from (3, 7).
    constexpr int kSize = 16;
    std::vector<float> heights(kSize * kSize, 0.0f);
    for (int y = 0; y < kSize; ++y) heights[static_cast<std::size_t>(y * kSize + 5)] = 1.0f;
    const std::vector<float> slopes = slopesOf(heights, kSize, kSize);
    auto s = [&](int k) { return slopes[static_cast<std::size_t>((k * kSize + 7) * kSize + 3)]; };
    EXPECT_FLOAT_EQ(s(0), 1.0f / 2.0f);                         // +x: the wall 2 texels away
    EXPECT_FLOAT_EQ(s(1), 1.0f / (2.0f * std::sqrt(2.0f)));     // +x+y: 2 diagonal steps
    EXPECT_FLOAT_EQ(s(2), 0.0f);                                // +y: along the floor, never the wall
    EXPECT_FLOAT_EQ(s(4), 1.0f / 14.0f);                        // -x: round the repeat, 14 texels
    EXPECT_FLOAT_EQ(s(5), 1.0f / (14.0f * std::sqrt(2.0f)));
    // Clamped, the line ends at the map's edge: the wall is not seen round the back.
    HorizonOptions clamped;
    clamped.wrapX = false;
    clamped.wrapY = false;
    const std::vector<float> ended = slopesOf(heights, kSize, kSize, clamped);
    EXPECT_FLOAT_EQ(ended[static_cast<std::size_t>((0 * kSize + 7) * kSize + 3)], 1.0f / 2.0f);
    EXPECT_EQ(ended[static_cast<std::size_t>((4 * kSize + 7) * kSize + 3)], 0.0f);
    // On the wall nothing is higher.
    for (int k = 0; k < kHorizonDirections; ++k)
        EXPECT_EQ(slopes[static_cast<std::size_t>((k * kSize + 7) * kSize + 5)], 0.0f);
}

TEST(Horizon, FlatAndSlopedFieldsAndThreadCounts) {
    const std::vector<float> flat(9 * 9, 0.5f);
    for (float s : slopesOf(flat, 9, 9)) EXPECT_EQ(s, 0.0f);
    // Any split over threads gives the same values (lines are independent).
    const std::vector<float> heights = randomHeights(32, 24, 3u);
    const std::vector<float> one = slopesOf(heights, 32, 24);
    for (std::size_t threads : {2u, 3u, 8u}) {
        HorizonOptions options;
        options.threads = threads;
        EXPECT_EQ(slopesOf(heights, 32, 24, options), one);
    }
}

}  // namespace
}  // namespace bumpview::imaging
