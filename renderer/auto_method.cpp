#include "renderer/auto_method.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>

#include <glm/geometric.hpp>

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

/// The smallest measured value ≥ `query`, else the largest measured.
double nextMeasured(const std::vector<double>& sorted, double query) {
    for (double v : sorted)
        if (v >= query - 1e-9) return v;
    return sorted.back();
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
        table.rows_.push_back(std::move(row));
    }
    return table;
}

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
    std::vector<double> angles, scales;
    for (const MeasuredConfig& r : rows_) {
        angles.push_back(r.angleDegrees);
        scales.push_back(r.heightScale);
    }
    for (std::vector<double>* v : {&angles, &scales}) {
        std::sort(v->begin(), v->end());
        v->erase(std::unique(v->begin(), v->end()), v->end());
    }
    const double angle = nextMeasured(angles, angleDegrees);
    const double scale = nextMeasured(scales, heightScale);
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

double shapeViewAngleDegrees(const scene::Bounds& bounds, const glm::vec3& eye) {
    if (bounds.empty()) return 89.0;
    const glm::vec3 extent = bounds.max - bounds.min;
    int smallest = 0;
    for (int axis = 1; axis < 3; ++axis)
        if (extent[axis] < extent[smallest]) smallest = axis;
    const float largest = std::max({extent.x, extent.y, extent.z});
    if (!(extent[smallest] <= 0.05f * largest)) return 89.0;
    const glm::vec3 toEye = eye - (bounds.min + bounds.max) * 0.5f;
    const float length = glm::length(toEye);
    if (!(length > 0.0f)) return 89.0;
    const double cosine = std::abs(toEye[smallest]) / length;
    return std::min(89.0, std::acos(std::clamp(cosine, 0.0, 1.0)) * 180.0 / 3.14159265358979323846);
}

}  // namespace bumpview::renderer
