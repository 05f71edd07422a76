#include "conform/runner.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <memory>
#include <system_error>

#include "core/diagnostics.h"
#include "imaging/compare.h"
#include "imaging/image_io.h"
#include "parser/load.h"
#include "platform/osmesa_context.h"
#include "renderer/camera.h"
#include "renderer/gl_loader.h"
#include "renderer/offscreen_render.h"
#include "renderer/technique.h"
#include "scene/world_view.h"

namespace bumpview::conform {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// The file name without its world extension: "dot_product.x3dv" -> "dot_product", "a.wrl.gz" -> "a".
std::string worldStem(const std::string& fileName) {
    std::string stem = fileName;
    if (stem.size() > 3 && stem.compare(stem.size() - 3, 3, ".gz") == 0) stem.resize(stem.size() - 3);
    const std::size_t dot = stem.rfind('.');
    return dot == std::string::npos || dot == 0 ? stem : stem.substr(0, dot);
}

bool isFile(const fs::path& path) {
    std::error_code error;
    return fs::is_regular_file(path, error);
}

std::optional<fs::path> referenceOf(const fs::path& worldPath, const std::string& relativePath,
                                    renderer::BumpMethod method, const fs::path& referenceDir, bool& golden) {
    if (!referenceDir.empty()) {
        const fs::path candidate =
            referenceDir / (relativePath + "." + std::string(renderer::bumpMethodName(method)) + ".png");
        if (isFile(candidate)) {
            golden = true;
            return candidate;
        }
    }
    golden = false;
    const std::string name = worldPath.filename().string();
    const std::string stem = worldStem(name);
    for (const std::string& base : {name, stem})
        for (const char* suffix : {"_screenshot.png", "_screen.png"}) {
            const fs::path candidate = worldPath.parent_path() / (base + suffix);
            if (isFile(candidate)) return candidate;
        }
    return std::nullopt;
}

/// The reference's background colour: per channel, the median of its border pixels (spec/conformance.md,
/// "Background"). A grey reference (one channel) gives the same value for R, G and B.
std::array<float, 3> borderColour(const imaging::Image& image) {
    std::array<std::vector<float>, 3> values;
    const auto add = [&](int x, int y) {
        for (int c = 0; c < 3; ++c) values[c].push_back(image.at(x, y, std::min(c, image.channels() - 1)));
    };
    for (int x = 0; x < image.width(); ++x) {
        add(x, 0);
        add(x, image.height() - 1);
    }
    for (int y = 1; y + 1 < image.height(); ++y) {
        add(0, y);
        add(image.width() - 1, y);
    }
    std::array<float, 3> colour{};
    for (int c = 0; c < 3; ++c) {
        std::vector<float>& v = values[c];
        std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
        colour[c] = v[v.size() / 2];
    }
    return colour;
}

std::string fixed(double value, int decimals) {
    char text[32];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
}

std::string fileSafe(const std::string& text) {
    std::string safe;
    for (char c : text) safe += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') ? c : '_';
    return safe;
}

/// Everything one OpenGL context needs; created on first use.
struct Gl {
    std::unique_ptr<platform::OsMesaContext> context;
    std::string error;
    bool ready = false;
    bool tried = false;

    bool ensure() {
        if (tried) return ready;
        tried = true;
        context = platform::OsMesaContext::create(64, 64, error);
        if (!context || !context->makeCurrent()) {
            if (error.empty()) error = "cannot make the OSMesa context current";
            return false;
        }
        renderer::GlInfo info;
        ready = renderer::loadGl(&platform::OsMesaContext::procAddress, info, error);
        return ready;
    }
};

void collectDiagnostics(core::DiagnosticList& list, const core::SourceManager& sources, WorldResult& result) {
    for (const core::Diagnostic& d : list.all()) result.diagnostics.push_back(core::formatDiagnostic(d, sources));
    result.errorCount += list.errorCount();
    result.warningCount += list.warningCount();
    list.clear();
}

void runOne(WorldResult& result, const RunOptions& options, Gl& gl, std::size_t index) {
    const Expectation* expectation = result.expectation ? &*result.expectation : nullptr;
    core::DiagnosticList referenceDiagnostics;
    std::optional<imaging::Image> reference;
    if (const auto path = findReference(result.world, result.method, options.referenceDir, expectation,
                                        result.referenceKind)) {
        result.reference = *path;
        reference = imaging::loadImage(*path, referenceDiagnostics, {});
    }

    result.width = options.width;
    result.height = options.height;
    if (result.width <= 0 || result.height <= 0) {
        result.width = reference ? reference->width() : kDefaultWidth;
        result.height = reference ? reference->height() : kDefaultHeight;
    }

    core::SourceManager sources;
    core::DiagnosticList diagnostics;
    const auto loadStart = Clock::now();
    const std::unique_ptr<nodes::Scene> scene = parser::loadFile(result.world.path.string(), sources, diagnostics);
    scene::WorldView world = scene::buildWorldView(*scene, diagnostics);
    result.loadMilliseconds = millisecondsSince(loadStart);
    collectDiagnostics(diagnostics, sources, result);
    collectDiagnostics(referenceDiagnostics, sources, result);

    if (!gl.ensure()) {
        result.status = Status::Error;
        result.why = "no OpenGL context: " + gl.error;
        return;
    }
    if (!renderer::isImplemented(result.method)) {
        result.status = Status::Error;
        result.why = "method '" + std::string(renderer::bumpMethodName(result.method)) + "' is not implemented";
        return;
    }

    // Without a bound Background the colour behind the shapes is the browser's choice (view3dscene's
    // differs from bumpview's black): against a screenshot, the world is drawn on the screenshot's
    // background colour, so blended and antialiased edges mix with it as they do there.
    result.backgroundFromReference = reference && !world.background && result.referenceKind.ends_with("screenshot");
    if (result.backgroundFromReference) {
        const std::array<float, 3> colour = borderColour(*reference);
        scene::BackgroundInputs background;
        background.skyColor = {glm::vec3{colour[0], colour[1], colour[2]}};
        world.background = background;
    }

    renderer::RendererOptions rendererOptions;
    rendererOptions.method = result.method;
    const renderer::Camera camera = renderer::initialCamera(world, world.boundViewpoint, result.width, result.height);
    const renderer::OffscreenRender offscreen = renderer::renderWorldOffscreen(
        world, sources, camera, rendererOptions, std::max(1, options.frames), diagnostics);
    result.prepareMilliseconds = offscreen.prepareMilliseconds;
    result.frameMilliseconds = offscreen.medianFrameMilliseconds();
    collectDiagnostics(diagnostics, sources, result);

    const imaging::Image render = imaging::imageFromRgba8(offscreen.rgba, result.width, result.height, 3);

    result.thresholds = thresholdsFor(options.thresholds, expectation);
    std::optional<imaging::CompareResult> comparison;
    if (reference) {
        imaging::CompareOptions compareOptions;
        compareOptions.deltaEThreshold = result.thresholds.deltaE;
        compareOptions.positionTolerance = result.thresholds.positionTolerance;
        comparison = imaging::compare(imaging::fitToSize(*reference, result.width, result.height), render,
                                      compareOptions);
        result.metrics = Metrics{comparison->ssim, comparison->shareAboveThreshold, comparison->meanDeltaE,
                                 comparison->rmse};
    }

    if (result.errorCount > 0) {
        result.status = Status::Error;
        result.why = std::to_string(result.errorCount) + " error diagnostic(s)";
    } else if (!result.reference.empty() && !reference) {
        result.status = Status::Error;
        result.why = "cannot read the reference image";
    } else if (!result.metrics) {
        result.status = Status::NoReference;
        result.why = "no reference image";
    } else {
        const Metrics& m = *result.metrics;
        const bool ssimOk = m.ssim >= result.thresholds.minSsim;
        const bool shareOk = m.shareAboveDeltaE <= result.thresholds.maxShare;
        result.status = ssimOk && shareOk ? Status::Pass : Status::Fail;
        if (!ssimOk) result.why = "SSIM " + fixed(m.ssim, 3) + " below " + fixed(result.thresholds.minSsim, 3);
        if (!shareOk)
            result.why += std::string(result.why.empty() ? "" : "; ") + "colour-difference share " + fixed(m.shareAboveDeltaE, 3) + " above " + fixed(result.thresholds.maxShare, 3);
    }

    if (options.imageDir.empty()) return;
    core::DiagnosticList saveDiagnostics;
    const std::string base = std::to_string(index + 1) + "_" + fileSafe(result.world.relativePath) + "_" +
                             std::string(renderer::bumpMethodName(result.method));
    result.renderImage = base + "_render.png";
    if (!imaging::savePng(render, options.imageDir / result.renderImage, saveDiagnostics)) result.renderImage.clear();
    if (reference) {
        result.referenceImage = base + "_reference.png";
        if (!imaging::savePng(*reference, options.imageDir / result.referenceImage, saveDiagnostics))
            result.referenceImage.clear();
    }
    if (comparison) {
        result.diffImage = base + "_diff.png";
        if (!imaging::savePng(comparison->heatMap, options.imageDir / result.diffImage, saveDiagnostics))
            result.diffImage.clear();
    }
    collectDiagnostics(saveDiagnostics, sources, result);
}

}  // namespace

std::string_view statusName(Status status) {
    switch (status) {
        case Status::Pass: return "pass";
        case Status::Fail: return "fail";
        case Status::Error: return "error";
        case Status::NoReference: return "no reference";
    }
    return "error";
}

bool WorldResult::expectedDifference() const {
    return expectation && expectation->outcome == Expectation::Outcome::Differs &&
           (status == Status::Fail || status == Status::Error);
}

bool WorldResult::unexpectedPass() const {
    return expectation && expectation->outcome == Expectation::Outcome::Differs && status == Status::Pass;
}

std::optional<fs::path> findReference(const WorldFile& world, renderer::BumpMethod method, const fs::path& referenceDir,
                                      const Expectation* expectation, std::string& kind) {
    bool golden = false;
    if (expectation && !expectation->referenceWorld.empty()) {
        const fs::path twin = (world.path.parent_path() / expectation->referenceWorld).lexically_normal();
        const std::string twinRelative =
            (fs::path(world.relativePath).parent_path() / expectation->referenceWorld).lexically_normal().generic_string();
        auto path = referenceOf(twin, twinRelative, method, referenceDir, golden);
        kind = golden ? "twin's golden" : "twin's screenshot";
        return path;
    }
    auto path = referenceOf(world.path, world.relativePath, method, referenceDir, golden);
    kind = golden ? "golden" : "screenshot";
    return path;
}

RunSummary runConformance(const std::vector<WorldFile>& worlds, const RunOptions& options, core::DiagnosticSink& sink,
                          const ProgressCallback& progress) {
    std::vector<renderer::BumpMethod> methods = options.methods;
    if (methods.empty()) methods.push_back(renderer::RendererOptions{}.method);
    if (!options.imageDir.empty()) {
        std::error_code error;
        fs::create_directories(options.imageDir, error);
        if (error) sink.error({}, "cannot create directory '" + options.imageDir.string() + "': " + error.message());
    }

    RunSummary summary;
    for (const WorldFile& world : worlds)
        for (renderer::BumpMethod method : methods) {
            WorldResult result;
            result.world = world;
            result.method = method;
            if (options.expectations)
                if (const Expectation* e = options.expectations->find(world.path, std::string(renderer::bumpMethodName(method))))
                    result.expectation = *e;
            summary.results.push_back(std::move(result));
        }

    Gl gl;
    const auto start = Clock::now();
    const std::size_t total = summary.results.size();
    for (std::size_t i = 0; i < total; ++i) {
        const double elapsed = millisecondsSince(start) / 1000.0;
        if (progress) progress(i, total, summary.results[i], i == 0 ? -1.0 : elapsed / i * (total - i));
        runOne(summary.results[i], options, gl, i);
    }
    if (gl.tried && !gl.ready) sink.error({}, "no OpenGL context: " + gl.error);
    summary.seconds = millisecondsSince(start) / 1000.0;

    for (const WorldResult& result : summary.results) {
        switch (result.status) {
            case Status::Pass: ++summary.passed; break;
            case Status::Fail: ++summary.failed; break;
            case Status::Error: ++summary.errors; break;
            case Status::NoReference: ++summary.noReference; break;
        }
        if (result.expectedDifference()) ++summary.expectedDifferences;
        if (result.unexpectedPass()) ++summary.unexpectedPasses;
    }
    return summary;
}

}  // namespace bumpview::conform
