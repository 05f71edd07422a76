#pragma once

#include <filesystem>
#include <iosfwd>

namespace bumpview::bench {

/// What `bumpview bench tradeoff` runs (spec/tradeoff.md has the method and the metrics).
struct TradeoffOptions {
    bool quick = false;              ///< Fewer angles, scales, steps and pixels: under 3 minutes on 2 cores.
    int size = 0;                    ///< Frame width and height in pixels; 0: 192, or 96 with quick.
    std::filesystem::path outputDir; ///< Receives tradeoff.csv, tradeoff.md and tradeoff.png.
};

/// Renders every technique and its ground truth over the sweep, measures accuracy and cost on
/// the same frames and writes the results. Needs no current context: it creates its own
/// OSMesa one. Progress and problems go to `log`; returns false when a result is missing
/// (a world failed to load, GL failed, the plot script failed).
bool runTradeoff(const TradeoffOptions& options, std::ostream& log);

}  // namespace bumpview::bench
