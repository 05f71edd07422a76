#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "conform/discovery.h"
#include "conform/expectations.h"
#include "core/fwd.h"
#include "renderer/shader_key.h"

namespace bumpview::conform {

/// How one world compared, for one method (spec/conformance.md, "Outcomes").
enum class Status {
    Pass,         ///< Rendered, no error diagnostics, within the thresholds.
    Fail,         ///< Rendered, outside the thresholds.
    Error,        ///< An error diagnostic (load, scene, renderer) or no image could be made.
    NoReference,  ///< Rendered without errors, but there is nothing to compare with.
};

/// "pass", "fail", "error", "no reference".
std::string_view statusName(Status status);

struct RunOptions {
    /// Golden images DIR/<relative path>.<method>.png; empty: none (spec/conformance.md, "References").
    std::filesystem::path referenceDir;
    /// Render size; 0 x 0: the reference's size, or kDefaultWidth x kDefaultHeight without one.
    int width = 0;
    int height = 0;
    /// Methods to render each world with; empty: the renderer's default (renderer::RendererOptions).
    std::vector<renderer::BumpMethod> methods;
    Thresholds thresholds;
    /// Per-world overrides and known differences; nullptr: none.
    const Expectations* expectations = nullptr;
    /// Where the reference copy, the render and the heat map of each result are written as PNG;
    /// empty: nowhere (the images are dropped after comparing).
    std::filesystem::path imageDir;
    /// Frames drawn per world and method; the median frame time is reported.
    int frames = 3;
};

inline constexpr int kDefaultWidth = 800;
inline constexpr int kDefaultHeight = 600;

/// Metric values of one comparison (imaging::compare, after fitting the reference to the render).
struct Metrics {
    double ssim = 0.0;
    double shareAboveDeltaE = 0.0;  ///< Share of pixels with Delta E above Thresholds::deltaE.
    double meanDeltaE = 0.0;
    double rmse = 0.0;
};

struct WorldResult {
    WorldFile world;
    renderer::BumpMethod method = renderer::BumpMethod::None;
    Status status = Status::Error;
    std::string why;  ///< One line: what failed, or which reference was used.
    std::optional<Expectation> expectation;  ///< The matching expectations entry, if any.
    /// Status is Fail or Error and the expectations list it as 'differs'.
    bool expectedDifference() const;
    /// Listed as 'differs' but it passes: the entry is stale.
    bool unexpectedPass() const;

    std::filesystem::path reference;  ///< Empty without one.
    std::string referenceKind;        ///< "golden", "screenshot", "twin's golden", "twin's screenshot".
    int width = 0;
    int height = 0;
    std::optional<Metrics> metrics;
    Thresholds thresholds;
    /// The world binds no Background and the reference is a screenshot: the pixels no shape covers
    /// were given the screenshot's border colour before comparing (spec/conformance.md, "Comparison").
    bool backgroundFromReference = false;

    std::vector<std::string> diagnostics;  ///< Formatted "file:line:col: severity: message".
    std::size_t errorCount = 0;
    std::size_t warningCount = 0;
    double loadMilliseconds = 0.0;     ///< Parse and scene traversal.
    double prepareMilliseconds = 0.0;  ///< Renderer::setWorld (meshes, uploads, programs).
    double frameMilliseconds = 0.0;    ///< Median drawFrame + glFinish.

    /// File names inside RunOptions::imageDir (empty when not written).
    std::string referenceImage;
    std::string renderImage;
    std::string diffImage;
};

struct RunSummary {
    std::vector<WorldResult> results;
    std::size_t passed = 0;
    std::size_t failed = 0;
    std::size_t errors = 0;
    std::size_t noReference = 0;
    std::size_t expectedDifferences = 0;  ///< Failed or errors listed as 'differs'.
    std::size_t unexpectedPasses = 0;
    double seconds = 0.0;
    bool allPassed() const { return failed == 0 && errors == 0 && noReference == 0 && !results.empty(); }
};

/// The reference of `world` for `method`: its golden in `referenceDir`, else a screenshot beside it;
/// with an expectation naming a reference world, that world's instead. Sets `kind`.
std::optional<std::filesystem::path> findReference(const WorldFile& world, renderer::BumpMethod method,
                                                   const std::filesystem::path& referenceDir,
                                                   const Expectation* expectation, std::string& kind);

/// Called before each world/method: index (0-based) of total, and the estimated seconds left
/// (negative before the first one finished).
using ProgressCallback =
    std::function<void(std::size_t index, std::size_t total, const WorldResult& next, double secondsLeft)>;

/// Renders every world with every method through one OSMesa context and compares each image
/// with its reference. Problems that stop the whole run (no OpenGL context) go to `sink`;
/// everything about one world goes into its result.
RunSummary runConformance(const std::vector<WorldFile>& worlds, const RunOptions& options, core::DiagnosticSink& sink,
                          const ProgressCallback& progress = {});

}  // namespace bumpview::conform
