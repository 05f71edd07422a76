#include "scene/world_view.h"

#include <algorithm>
#include <cmath>

#include "core/diagnostics.h"
#include "core/finite.h"
#include "nodes/node.h"
#include "scene/text_layout.h"

namespace bumpview::scene {

void Bounds::add(const glm::vec3& point) {
    if (empty()) {
        min = point;
        max = point;
        return;
    }
    min = glm::min(min, point);
    max = glm::max(max, point);
}

void Bounds::add(const Bounds& other) {
    if (other.empty()) return;
    add(other.min);
    add(other.max);
}

Bounds Bounds::transformed(const glm::mat4& matrix) const {
    Bounds out;
    if (empty()) return out;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p{(corner & 1) ? max.x : min.x, (corner & 2) ? max.y : min.y, (corner & 4) ? max.z : min.z};
        out.add(glm::vec3(matrix * glm::vec4(p, 1.0f)));
    }
    return out;
}

namespace {

// Non-finite points are bad input; they would poison every box they touch, so they are skipped.
void addFinite(Bounds& bounds, const glm::vec3& point) {
    if (core::isFinite(point)) bounds.add(point);
}

Bounds coordinateBounds(const nodes::Node* coord) {
    Bounds out;
    if (coord == nullptr) return out;
    if (const auto* points = coord->find<nodes::MFVec3f>("point")) {
        for (const glm::vec3& p : *points) addFinite(out, p);
    } else if (const auto* doubles = coord->find<nodes::MFVec3d>("point")) {
        for (const glm::dvec3& p : *doubles) addFinite(out, glm::vec3(p));
    }
    return out;
}

Bounds boxAround(const glm::vec3& halfExtent) {
    Bounds out;
    const glm::vec3 h = glm::abs(halfExtent);
    if (!core::isFinite(h)) return out;
    out.add(-h);
    out.add(h);
    return out;
}

Bounds elevationGridBounds(const nodes::Node& grid) {
    Bounds out;
    const int xDimension = fieldOr<nodes::SFInt32>(grid, "xDimension", 0);
    const int zDimension = fieldOr<nodes::SFInt32>(grid, "zDimension", 0);
    if (xDimension < 2 || zDimension < 2) return out;
    const float xSpacing = fieldOr<nodes::SFFloat>(grid, "xSpacing", 1.0f);
    const float zSpacing = fieldOr<nodes::SFFloat>(grid, "zSpacing", 1.0f);
    const nodes::MFFloat* heights = grid.find<nodes::MFFloat>("height");
    // Only the first xDimension*zDimension heights are vertices (§13.3.4); missing ones count as 0.
    const std::size_t needed = std::size_t(xDimension) * std::size_t(zDimension);
    const std::size_t used = heights == nullptr ? 0 : std::min(heights->size(), needed);
    bool any = used < needed;
    float low = 0.0f;
    float high = 0.0f;
    for (std::size_t i = 0; i < used; ++i) {
        const float h = (*heights)[i];
        if (!std::isfinite(h)) continue;
        low = any ? std::min(low, h) : h;
        high = any ? std::max(high, h) : h;
        any = true;
    }
    addFinite(out, glm::vec3(0.0f, low, 0.0f));
    addFinite(out, glm::vec3(float(xDimension - 1) * xSpacing, high, float(zDimension - 1) * zSpacing));
    return out;
}

// Approximation (spec/scene.md): each spine point grown by the largest cross-section radius
// times the largest scale. It contains the exact extrusion, since every vertex lies within that
// distance of its spine point.
Bounds extrusionBounds(const nodes::Node& extrusion) {
    Bounds out;
    const nodes::MFVec3f* spine = extrusion.find<nodes::MFVec3f>("spine");
    const nodes::MFVec2f* crossSection = extrusion.find<nodes::MFVec2f>("crossSection");
    const nodes::MFVec2f* scale = extrusion.find<nodes::MFVec2f>("scale");
    if (spine == nullptr || crossSection == nullptr || spine->empty() || crossSection->empty()) return out;
    float radius = 0.0f;
    for (const glm::vec2& c : *crossSection)
        if (std::isfinite(c.x) && std::isfinite(c.y)) radius = std::max(radius, glm::length(c));
    float largestScale = scale == nullptr || scale->empty() ? 1.0f : 0.0f;
    if (scale != nullptr)
        for (const glm::vec2& s : *scale)
            if (std::isfinite(s.x) && std::isfinite(s.y)) largestScale = std::max({largestScale, std::abs(s.x), std::abs(s.y)});
    const glm::vec3 grow{radius * largestScale};
    for (const glm::vec3& p : *spine) {
        if (!core::isFinite(p)) continue;
        out.add(p - grow);
        out.add(p + grow);
    }
    return out;
}

/// Text without its font: scene does not read fonts, so the layout uses estimated metrics
/// (spec/scene.md); the renderer's quads come from the real font.
Bounds textBounds(const nodes::Node& text) {
    core::DiagnosticList ignored;  // the renderer reports bad FontStyle values
    const float maxExtent = fieldOr<nodes::SFFloat>(text, "maxExtent", 0.0f);
    const TextLayout layout = layoutText(textStyle(text, ignored), estimatedTextMetrics(text),
                                         text.get<nodes::MFFloat>("length"), std::isfinite(maxExtent) ? maxExtent : 0.0f);
    Bounds out;
    if (layout.lines.empty()) return out;
    out.add(glm::vec3{layout.min, 0.0f});
    out.add(glm::vec3{layout.max, 0.0f});
    return out;
}

}  // namespace

Bounds geometryBounds(const nodes::Node& geometry) {
    const nodes::NodeType& type = geometry.type();
    if (type.isA("Box")) return boxAround(fieldOr<nodes::SFVec3f>(geometry, "size", glm::vec3(2.0f)) * 0.5f);
    if (type.isA("Sphere")) return boxAround(glm::vec3(fieldOr<nodes::SFFloat>(geometry, "radius", 1.0f)));
    if (type.isA("Cone") || type.isA("Cylinder")) {
        const float radius = type.isA("Cone") ? fieldOr<nodes::SFFloat>(geometry, "bottomRadius", 1.0f)
                                              : fieldOr<nodes::SFFloat>(geometry, "radius", 1.0f);
        const float height = fieldOr<nodes::SFFloat>(geometry, "height", 2.0f);
        return boxAround(glm::vec3(radius, height * 0.5f, radius));
    }
    if (type.isA("Teapot")) {
        // The teapot mesh's proportions (spec/geometry.md "Teapot"): X is the longest side, size.x
        // long; tests/geometry checks them against the built mesh.
        constexpr glm::vec3 kProportions{1.0f, 0.48965f, 0.62178f};
        return boxAround(fieldOr<nodes::SFVec3f>(geometry, "size", glm::vec3(3.0f)) * kProportions * 0.5f);
    }
    if (type.isA("ElevationGrid")) return elevationGridBounds(geometry);
    if (type.isA("Extrusion")) return extrusionBounds(geometry);
    if (type.isA("Text")) return textBounds(geometry);
    if (const nodes::SFNode* coord = geometry.find<nodes::SFNode>("coord"))
        return coordinateBounds(*coord != nullptr ? (*coord)->effective() : nullptr);
    return Bounds{};
}

}  // namespace bumpview::scene
