#include "renderer/auto_method.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

namespace bumpview::renderer {

// Generated from bench/results/tradeoff.csv by renderer/embed_tradeoff.cmake: one CSV line each.
extern const char* const kTradeoffTableLines[];
extern const std::size_t kTradeoffTableLineCount;

namespace {

std::vector<std::string_view> splitCsv(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = line.find(',', start);
        out.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
        if (comma == std::string_view::npos) return out;
        start = comma + 1;
    }
}

bool parseNumber(std::string_view text, double& value) {
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    return result.ec == std::errc() && result.ptr == text.data() + text.size();
}

/// The layered methods' counts at grazing incidence with layerScale 1 (spec/techniques.md).
int baseLayers(BumpMethod method) {
    switch (method) {
        case BumpMethod::Steep:
        case BumpMethod::SteepShadow: return 30;
        case BumpMethod::Relief: return 24;
        default: return 0;
    }
}

bool isCandidate(BumpMethod method) {
    return method == BumpMethod::Normal || method == BumpMethod::Parallax || method == BumpMethod::ParallaxLimited ||
           method == BumpMethod::Steep || method == BumpMethod::SteepShadow || method == BumpMethod::Relief;
}

/// The smallest measured value ≥ `query`, else the largest measured; 0 when nothing was measured.
double nextMeasured(const std::vector<double>& sorted, double query) {
    if (sorted.empty()) return 0.0;
    const auto at = std::lower_bound(sorted.begin(), sorted.end(), query - 1e-9);
    return at == sorted.end() ? sorted.back() : *at;
}

void sortUnique(std::vector<double>& values) {
    std::sort(values.begin(), values.end());
    values.erase(std::unique(values.begin(), values.end()), values.end());
}

}  // namespace

std::optional<AutoMethodTable> AutoMethodTable::fromCsv(std::string_view text) {
    AutoMethodTable table;
    std::vector<std::string_view> header;
    std::map<std::string, std::size_t> column;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(start, end - start);
        start = end + 1;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (line.empty()) continue;
        const std::vector<std::string_view> fields = splitCsv(line);
        if (column.empty()) {
            for (std::size_t i = 0; i < fields.size(); ++i) column[std::string(fields[i])] = i;
            for (const char* needed : {"method", "steps", "angle_deg", "height_scale", "heightmap", "uv_err_p95",
                                       "taps_per_pixel"})
                if (!column.count(needed)) return std::nullopt;
            continue;
        }
        auto field = [&](const char* name) -> std::string_view {
            const std::size_t i = column[name];
            return i < fields.size() ? fields[i] : std::string_view{};
        };
        if (field("uv_err_p95").empty()) continue;
        // steep-shadow's rows of the classic light march: auto chooses among the default
        // (horizon) ones, whose view march is the same and whose taps are fewer.
        if (column.count("shadow") && field("shadow") == "march") continue;
        const std::optional<BumpMethod> method = bumpMethodFromName(field("method"));
        if (!method) return std::nullopt;
        MeasuredConfig row;
        row.method = *method;
        double steps = 0.0;
        if (!field("steps").empty() && !parseNumber(field("steps"), steps)) return std::nullopt;
        row.steps = static_cast<int>(steps);
        if (!parseNumber(field("angle_deg"), row.angleDegrees) || !parseNumber(field("height_scale"), row.heightScale) ||
            !parseNumber(field("uv_err_p95"), row.uvErrorP95) || !parseNumber(field("taps_per_pixel"), row.taps))
            return std::nullopt;
        row.heightMap = std::string(field("heightmap"));
        table.angles_.push_back(row.angleDegrees);
        table.scales_.push_back(row.heightScale);
        table.rows_.push_back(std::move(row));
    }
    sortUnique(table.angles_);
    sortUnique(table.scales_);
    return table;
}

double AutoMethodTable::measuredAngle(double angleDegrees) const { return nextMeasured(angles_, angleDegrees); }

double AutoMethodTable::measuredScale(double heightScale) const { return nextMeasured(scales_, heightScale); }

const AutoMethodTable& AutoMethodTable::builtIn() {
    static const AutoMethodTable table = [] {
        std::string text;
        for (std::size_t i = 0; i < kTradeoffTableLineCount; ++i) text.append(kTradeoffTableLines[i]).push_back('\n');
        std::optional<AutoMethodTable> parsed = fromCsv(text);
        return parsed ? *parsed : AutoMethodTable{};
    }();
    return table;
}

AutoChoice AutoMethodTable::choose(double angleDegrees, double heightScale, double maxError) const {
    AutoChoice best;
    if (rows_.empty()) return best;
    const double angle = measuredAngle(angleDegrees);
    const double scale = measuredScale(heightScale);
    // Worst height map per configuration at that angle and scale.
    std::map<std::pair<BumpMethod, int>, AutoChoice> configs;
    for (const MeasuredConfig& r : rows_) {
        if (!isCandidate(r.method) || std::abs(r.angleDegrees - angle) > 1e-9 || std::abs(r.heightScale - scale) > 1e-12)
            continue;
        AutoChoice& c = configs[{r.method, r.steps}];
        c.method = r.method;
        c.steps = r.steps;
        c.layerScale = baseLayers(r.method) && r.steps ? static_cast<float>(r.steps) / baseLayers(r.method) : 1.0f;
        c.expectedError = std::max(c.expectedError, r.uvErrorP95);
        c.taps = std::max(c.taps, r.taps);
    }
    bool found = false, haveFallback = false;
    AutoChoice fallback;
    for (auto& [key, c] : configs) {
        if (c.expectedError <= maxError) {
            if (!found || c.taps < best.taps || (c.taps == best.taps && c.expectedError < best.expectedError)) best = c;
            found = true;
        }
        if (!haveFallback || c.expectedError < fallback.expectedError) fallback = c, haveFallback = true;
    }
    if (found) {
        best.withinBound = true;
        return best;
    }
    return haveFallback ? fallback : best;
}

double shapeViewAngleDegrees(const scene::ShapeInstance& shape, const glm::vec3& eye) {
    constexpr double kUnknown = 89.0;
    const scene::Bounds& bounds = shape.localBounds;
    if (bounds.empty()) return kUnknown;
    const glm::vec3 extent = bounds.max - bounds.min;
    int smallest = 0;
    for (int axis = 1; axis < 3; ++axis)
        if (extent[axis] < extent[smallest]) smallest = axis;
    const float largest = std::max({extent.x, extent.y, extent.z});
    if (!(extent[smallest] <= 0.05f * largest)) return kUnknown;
    // A plane stays a plane under any affine transform; its normal maps by the inverse transpose.
    const glm::dmat4 worldFromLocal(shape.worldFromLocal);
    const glm::dmat3 linear(worldFromLocal);
    if (!(std::abs(glm::determinant(linear)) > 1e-300)) return kUnknown;
    glm::dvec3 localNormal(0.0);
    localNormal[smallest] = 1.0;
    const glm::dvec3 normal = glm::transpose(glm::inverse(linear)) * localNormal;
    const glm::dvec3 center(worldFromLocal * glm::dvec4(glm::dvec3(bounds.min + bounds.max) * 0.5, 1.0));
    const glm::dvec3 toEye = glm::dvec3(eye) - center;
    const double lengths = glm::length(normal) * glm::length(toEye);
    if (!(lengths > 0.0) || !std::isfinite(lengths)) return kUnknown;
    const double cosine = std::abs(glm::dot(normal, toEye)) / lengths;
    return std::min(kUnknown, glm::degrees(std::acos(std::clamp(cosine, 0.0, 1.0))));
}

}  // namespace bumpview::renderer
