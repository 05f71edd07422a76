#include "imaging/horizon.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/parallel.h"

namespace bumpview::imaging {

namespace {

/// A point of a line's upper convex hull: its position along the line (in steps) and height.
struct HullPoint {
    float position;
    float height;
};

/// The rise and run from each texel of a line to its tangent point on the hull of the texels
/// ahead, into `rise`/`run` (run 0: nothing ahead). Backwards from the line's end. A
/// repeating line (`cyclic`) is swept once round from its highest texel M: the texels beyond
/// the first M ahead of a point are no higher than M and farther, so they never rise more
/// steeply, and the hull holds exactly the texels up to that M (M itself: nothing is higher).
void lineRises(const float* line, std::size_t length, bool cyclic, HullPoint* hull, float* rise, float* run) {
    std::size_t last = length - 1;
    if (cyclic) {
        last = 0;
        for (std::size_t j = 1; j < length; ++j)
            if (line[j] > line[last]) last = j;
    }
    auto position = static_cast<float>(length);
    hull[0] = {position, line[last]};
    std::size_t size = 1;
    rise[last] = 0.0f;
    run[last] = 0.0f;
    std::size_t t = last;
    for (std::size_t n = 1; n < length; ++n) {
        t = t == 0 ? length - 1 : t - 1;
        position -= 1.0f;
        const float a = line[t];
        // Drop hull points on or below the chord from this point to the one behind them: no
        // point farther back can see over the chord either.
        while (size >= 2) {
            const HullPoint& top = hull[size - 1];
            const HullPoint& next = hull[size - 2];
            if ((top.height - a) * (next.position - position) > (next.height - a) * (top.position - position)) break;
            --size;
        }
        rise[t] = hull[size - 1].height - a;
        run[t] = hull[size - 1].position - position;
        hull[size++] = {position, a};
    }
}

/// One line of texels in direction (dx, dy): its first texel and length; cyclic lines repeat.
struct Line {
    std::size_t x = 0;
    std::size_t y = 0;
    std::size_t length = 0;
    bool cyclic = false;
};

/// Every line of direction (dx, dy) through a w × h map, each texel on exactly one. An axis
/// that does not wrap ends the lines: they start at its back edge (where the direction comes
/// from). A line that wraps in every axis it moves along is a cycle: a row or column, or one of
/// the gcd(w, h) diagonals of lcm(w, h) texels, one through each (c, 0).
std::vector<Line> linesOf(int dx, int dy, std::size_t w, std::size_t h, bool wrapX, bool wrapY) {
    std::vector<Line> lines;
    const std::size_t backX = dx < 0 ? w - 1 : 0;
    const std::size_t backY = dy < 0 ? h - 1 : 0;
    if (dy == 0) {
        for (std::size_t y = 0; y < h; ++y) lines.push_back({backX, y, w, wrapX});
    } else if (dx == 0) {
        for (std::size_t x = 0; x < w; ++x) lines.push_back({x, backY, h, wrapY});
    } else if (wrapX && wrapY) {
        const std::size_t cycles = std::gcd(w, h);
        for (std::size_t c = 0; c < cycles; ++c) lines.push_back({c, 0, w / cycles * h, true});
    } else if (wrapX) {
        for (std::size_t x = 0; x < w; ++x) lines.push_back({x, backY, h, false});
    } else if (wrapY) {
        for (std::size_t y = 0; y < h; ++y) lines.push_back({backX, y, w, false});
    } else {
        // From the back row and the back column, until the line leaves the map.
        auto length = [&](std::size_t x, std::size_t y) {
            const std::size_t alongX = dx > 0 ? w - x : x + 1;
            const std::size_t alongY = dy > 0 ? h - y : y + 1;
            return std::min(alongX, alongY);
        };
        for (std::size_t x = 0; x < w; ++x) lines.push_back({x, backY, length(x, backY), false});
        for (std::size_t y = 0; y < h; ++y)
            if (y != backY) lines.push_back({backX, y, length(backX, y), false});
    }
    return lines;
}

}  // namespace

void horizonSlopes(std::span<const float> heights, int width, int height, std::span<float> slopes,
                   const HorizonOptions& options) {
    const auto w = static_cast<std::size_t>(width);
    const auto h = static_cast<std::size_t>(height);
    for (int k = 0; k < kHorizonDirections; ++k) {
        const int dx = kHorizonStepX[k];
        const int dy = kHorizonStepY[k];
        const auto perStep = static_cast<float>(1.0 / std::hypot(dx * options.spacingX, dy * options.spacingY));
        float* plane = slopes.data() + static_cast<std::size_t>(k) * w * h;
        const std::vector<Line> lines = linesOf(dx, dy, w, h, options.wrapX, options.wrapY);
        const std::size_t stepX = dx < 0 ? w - 1 : static_cast<std::size_t>(dx);  // dx modulo w
        const std::size_t stepY = dy < 0 ? h - 1 : static_cast<std::size_t>(dy);
        core::parallelRanges(lines.size(), std::clamp<std::size_t>(options.threads, 1, lines.size()),
                             [&](std::size_t, std::size_t begin, std::size_t end) {
            std::vector<std::size_t> texels;
            std::vector<float> values, rise, run;
            std::vector<HullPoint> hull;
            for (std::size_t i = begin; i < end; ++i) {
                const Line& line = lines[i];
                texels.resize(line.length);
                values.resize(line.length);
                rise.resize(line.length);
                run.resize(line.length);
                std::size_t x = line.x;
                std::size_t y = line.y;
                for (std::size_t j = 0; j < line.length; ++j) {
                    texels[j] = y * w + x;
                    values[j] = heights[texels[j]];
                    x += stepX;
                    if (x >= w) x -= w;
                    y += stepY;
                    if (y >= h) y -= h;
                }
                hull.resize(line.length);
                lineRises(values.data(), line.length, line.cyclic, hull.data(), rise.data(), run.data());
                for (std::size_t j = 0; j < line.length; ++j)
                    plane[texels[j]] = rise[j] > 0.0f ? rise[j] / run[j] * perStep : 0.0f;
            }
        });
    }
}

}  // namespace bumpview::imaging
