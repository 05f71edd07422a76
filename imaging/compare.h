#pragma once

#include "imaging/image.h"

namespace bumpview::imaging {

struct CompareOptions {
    /// A pixel "differs" when its CIE76 colour difference (Delta E*ab) exceeds this; 2.3 is about one just-noticeable difference.
    double deltaEThreshold = 2.3;
    /// Position deviation, in pixels, that shareAboveThreshold forgives (Chebyshev distance; 0 = pixel by
    /// pixel): a pixel counts only when a's colour there matches no colour of b within this distance, or
    /// b's matches none of a's (spec/imaging.md, "Comparing images").
    int positionTolerance = 0;
    /// Delta E shown as full white in the heat map.
    double heatMapMaxDeltaE = 20.0;
};

/// How far image b is from the reference a. See spec/imaging.md, "Comparing images".
struct CompareResult {
    double ssim = 0.0;               ///< mean SSIM of luma (Wang et al. 2004, 11x11 Gaussian window, sigma 1.5), 1 = identical
    double rmse = 0.0;               ///< root mean square error of linear RGB, over all pixels and the 3 channels
    double maxAbsDifference = 0.0;   ///< largest |a - b| of a stored (sRGB-encoded) RGB value, in [0, 1]
    double meanDeltaE = 0.0;         ///< mean CIE76 Delta E*ab
    double shareAboveThreshold = 0.0;///< share of pixels whose Delta E exceeds deltaEThreshold (after positionTolerance), in [0, 1]
    Image heatMap;                   ///< a's size, RGB: black (equal) -> blue -> red -> yellow -> white (heatMapMaxDeltaE)
};

/// Scales `image` uniformly so it covers width x height, then crops the centre: the aspect ratio is kept.
/// Minification averages ceil(1/scale)^2 bilinear taps per pixel. Expects: !image.empty(), width, height > 0.
Image fitToSize(const Image& image, int width, int height);

/// Compares b against the reference a, after fitting b to a's size with fitToSize(). Alpha is ignored;
/// grey images count as R = G = B. Expects: neither image is empty.
CompareResult compare(const Image& a, const Image& b, const CompareOptions& options = {});

}  // namespace bumpview::imaging
