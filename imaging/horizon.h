#pragma once

#include <cstddef>
#include <span>

namespace bumpview::imaging {

/// Directions of a horizon map: direction k steps (kHorizonStepX[k], kHorizonStepY[k]) texels,
/// i.e. k·45° counter-clockwise from +x in texel space (+y = the next row of `heights`).
inline constexpr int kHorizonDirections = 8;
inline constexpr int kHorizonStepX[kHorizonDirections] = {1, 1, 0, -1, -1, -1, 0, 1};
inline constexpr int kHorizonStepY[kHorizonDirections] = {0, 1, 1, 1, 0, -1, -1, -1};

/// How the map's texels are spaced and continued (horizonSlopes).
struct HorizonOptions {
    /// Level-0 texels one texel spans along x and y (2^level for a mip level of a power-of-two
    /// map): slopes are per level-0 texel of distance.
    double spacingX = 1.0;
    double spacingY = 1.0;
    /// Whether the map repeats along x / y (GL_REPEAT). An axis that does not ends the lines
    /// at its edges: nothing beyond them is seen (for a clamped map the texels beyond repeat the
    /// edge, which rises no more steeply than the edge texel itself).
    bool wrapX = true;
    bool wrapY = true;
    std::size_t threads = 1;  ///< Lines are split over this many threads (≥ 1); results do not depend on it.
};

/// The horizon of a height field (spec/techniques.md "steep-shadow"): for every texel p and
/// direction k, the steepest rise from p to any texel centre on the line p + j·d_k (j ≥ 1),
///   S_k(p) = max(0, max_j (A(p + j·d_k) − A(p)) / (j·|d_k|)),
/// in height units per level-0 texel of distance, |d_k| = |(dx·spacingX, dy·spacingY)|. Along
/// the line the height field is taken as linear between texel centres, so the maximum over the
/// centres is exact for it, over the whole line (repeated where the map wraps); computed in
/// O(texels) per direction by an upper convex hull swept backwards along each line.
///
/// `heights`: width × height values in [0, 1], row after row (+y = the next row). `slopes`
/// receives one plane per direction, S_k of texel (x, y) at [k·width·height + y·width + x]
/// (every value is written). Expects: width, height ≥ 1, heights.size() = width·height,
/// slopes.size() = 8·width·height, spacingX/Y > 0.
void horizonSlopes(std::span<const float> heights, int width, int height, std::span<float> slopes,
                   const HorizonOptions& options = {});

}  // namespace bumpview::imaging
