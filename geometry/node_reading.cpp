#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

#include "geometry/build_context.h"
#include "geometry/vector_math.h"

namespace bumpview::geometry::detail {

const nodes::Node* BuildContext::child(std::string_view name) const {
    const nodes::SFNode* value = node.find<nodes::SFNode>(name);
    return value != nullptr && *value != nullptr ? (*value)->effective() : nullptr;
}

Points readPoints(const BuildContext& context, const nodes::Node* coord) {
    Points result;
    if (coord == nullptr) return result;
    if (const nodes::MFVec3f* point = coord->find<nodes::MFVec3f>("point")) {
        result.values = *point;
    } else if (const nodes::MFVec3d* precise = coord->find<nodes::MFVec3d>("point")) {
        result.storage.reserve(precise->size());
        for (const glm::dvec3& p : *precise) result.storage.emplace_back(p);
        result.values = result.storage;
    }
    std::size_t bad = 0, first = 0;
    for (std::size_t i = 0; i < result.values.size(); ++i) {
        if (!isFinite(result.values[i]) && bad++ == 0) first = i;
    }
    if (bad == 0) return result;  // `valid` stays empty: every point is valid
    result.valid.resize(result.values.size());
    for (std::size_t i = 0; i < result.values.size(); ++i) result.valid[i] = isFinite(result.values[i]);
    context.warning(std::to_string(bad) + " coordinate point" + (bad == 1 ? " is" : "s are") +
                    " not finite (the first is point " + std::to_string(first) + "); whatever uses them is skipped");
    return result;
}

std::span<const glm::vec3> readNormals(const nodes::Node* normal) {
    if (normal == nullptr) return {};
    const nodes::MFVec3f* vectors = normal->find<nodes::MFVec3f>("vector");
    return vectors != nullptr ? std::span<const glm::vec3>{*vectors} : std::span<const glm::vec3>{};
}

std::span<const glm::vec4> readTangents(const nodes::Node* tangent) {
    if (tangent == nullptr) return {};
    const nodes::MFVec4f* vectors = tangent->find<nodes::MFVec4f>("vector");
    return vectors != nullptr ? std::span<const glm::vec4>{*vectors} : std::span<const glm::vec4>{};
}

std::vector<glm::vec4> readColors(const nodes::Node* color) {
    std::vector<glm::vec4> result;
    if (color == nullptr) return result;
    if (const nodes::MFColor* rgb = color->find<nodes::MFColor>("color")) {
        result.reserve(rgb->size());
        for (const nodes::SFColor& c : *rgb) result.emplace_back(c.rgb, 1.0f);
    } else if (const nodes::MFColorRGBA* rgba = color->find<nodes::MFColorRGBA>("color")) {
        result.reserve(rgba->size());
        for (const nodes::SFColorRGBA& c : *rgba) result.push_back(c.rgba);
    }
    return result;
}

std::vector<glm::vec2> boundingBoxTexCoords(std::span<const glm::vec3> points) {
    glm::vec3 low{std::numeric_limits<float>::max()}, high{std::numeric_limits<float>::lowest()};
    for (const glm::vec3& p : points) {
        if (!isFinite(p)) continue;
        low = glm::min(low, p);
        high = glm::max(high, p);
    }
    std::vector<glm::vec2> result(points.size(), glm::vec2{0.0f});
    if (low.x > high.x) return result;
    const glm::vec3 size = high - low;
    // Longest side first; ties keep X before Y before Z (stable sort).
    std::array<int, 3> axes{0, 1, 2};
    std::stable_sort(axes.begin(), axes.end(), [&](int a, int b) { return size[a] > size[b]; });
    const int s = axes[0], t = axes[1];
    const float scale = size[s] > 0.0f && std::isfinite(size[s]) ? 1.0f / size[s] : 1.0f;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (!isFinite(points[i])) continue;
        result[i] = {(points[i][s] - low[s]) * scale, (points[i][t] - low[t]) * scale};
        if (!isFinite(result[i])) result[i] = glm::vec2{0.0f};
    }
    return result;
}

namespace {

/// Why a TextureCoordinateGenerator mode is not generated (spec/geometry.md).
std::string generatorModeProblem(const std::string& mode) {
    static constexpr std::string_view kViewDependent[] = {"SPHERE", "CAMERASPACENORMAL", "CAMERASPACEPOSITION",
                                                          "CAMERASPACEREFLECTIONVECTOR", "COORD-EYE", "SPHERE-REFLECT"};
    static constexpr std::string_view kUnsupported[] = {"NOISE", "NOISE-EYE", "SPHERE-REFLECT-LOCAL"};
    for (std::string_view m : kViewDependent)
        if (mode == m) return "depends on the viewer and is not supported";
    for (std::string_view m : kUnsupported)
        if (mode == m) return "is not supported";
    return "is not a generator mode (ISO/IEC 19775-1 Table 18.6)";
}

void addSingleSet(const BuildContext& context, const nodes::Node& texCoord, std::span<const glm::vec3> points,
                  bool explicitByPoint, const std::function<std::vector<glm::vec2>()>& fallback,
                  std::vector<TexCoordSet>& out) {
    const std::string& type = texCoord.type().name();
    if (type == "TextureCoordinate") {
        const nodes::MFVec2f* point = texCoord.find<nodes::MFVec2f>("point");
        out.emplace_back(point != nullptr ? std::span<const glm::vec2>{*point} : std::span<const glm::vec2>{},
                         explicitByPoint);
        return;
    }
    if (type == "TextureCoordinateGenerator") {
        const nodes::SFString* found = texCoord.find<nodes::SFString>("mode");
        const std::string mode = found != nullptr ? *found : std::string{};
        if (mode == "COORD") {
            std::vector<glm::vec2> values;
            values.reserve(points.size());
            for (const glm::vec3& p : points) values.emplace_back(p.x, p.y);
            out.emplace_back(std::move(values), true);
            return;
        }
        if (mode == "SPHERE-LOCAL") {
            out.emplace_back(std::vector<glm::vec2>(points.size(), glm::vec2{0.0f}), true, true);
            return;
        }
        context.sink.warning(texCoord.loc(), "'TextureCoordinateGenerator' mode '" + mode + "' " +
                                                 generatorModeProblem(mode) + "; the default texture mapping is used");
        out.emplace_back(fallback(), true);
        return;
    }
    context.warning("texture-coordinate node '" + type + "' is not supported; the default texture mapping is used");
    out.emplace_back(fallback(), true);
}

}  // namespace

bool generatesFromNormals(const nodes::Node* texCoord) {
    if (texCoord == nullptr) return false;
    const auto sphereLocal = [](const nodes::Node* node) {
        const nodes::SFString* mode = node != nullptr && node->type().name() == "TextureCoordinateGenerator"
                                          ? node->find<nodes::SFString>("mode")
                                          : nullptr;
        return mode != nullptr && *mode == "SPHERE-LOCAL";
    };
    if (texCoord->type().name() != "MultiTextureCoordinate") return sphereLocal(texCoord);
    const nodes::MFNode* children = texCoord->find<nodes::MFNode>("texCoord");
    if (children == nullptr) return false;
    return std::any_of(children->begin(), children->end(), [&](const nodes::Node* child) {
        return child != nullptr && sphereLocal(child->effective());
    });
}

std::vector<TexCoordSet> readTexCoordSets(const BuildContext& context, const nodes::Node* texCoord,
                                          std::span<const glm::vec3> points, bool explicitByPoint,
                                          const std::function<std::vector<glm::vec2>()>& fallback) {
    std::vector<TexCoordSet> sets;
    if (texCoord == nullptr) return sets;
    if (texCoord->type().name() == "MultiTextureCoordinate") {
        if (const nodes::MFNode* children = texCoord->find<nodes::MFNode>("texCoord")) {
            for (const nodes::Node* child : *children) {
                const nodes::Node* effective = child != nullptr ? child->effective() : nullptr;
                if (effective != nullptr) addSingleSet(context, *effective, points, explicitByPoint, fallback, sets);
            }
        }
        return sets;
    }
    addSingleSet(context, *texCoord, points, explicitByPoint, fallback, sets);
    return sets;
}

}  // namespace bumpview::geometry::detail
