// LineSet, IndexedLineSet and PointSet (ISO/IEC 19775-1 §11.4): lines and
// points with optional colours, never normals or texture coordinates.

#include <cmath>
#include <span>

#include "core/finite.h"
#include "geometry/build_context.h"
#include "geometry/limits.h"

namespace bumpview::geometry::detail {

namespace {

/// Emits one vertex per polyline corner and a segment per consecutive pair.
class LineBuilder {
public:
    LineBuilder(const BuildContext& context, const Points& points, std::vector<glm::vec4> colors)
        : context_{context}, points_{points}, colors_{std::move(colors)} {
        mesh_.primitive = Primitive::Lines;
        withColors_ = context.requirements.colors && context.child("color") != nullptr;
    }

    /// Adds the polyline through `corners` (point indices), coloured by `colorOf(k)`.
    template <class ColorIndex>
    void addPolyline(std::span<const std::int32_t> corners, std::size_t position, ColorIndex colorOf) {
        if (corners.size() < 2) {
            ++tooShort_;
            return;
        }
        std::uint32_t previous = kNone;
        for (std::size_t k = 0; k < corners.size(); ++k) {
            const std::int32_t i = corners[k];
            if (i < 0 || static_cast<std::size_t>(i) >= points_.values.size()) {
                if (outOfRange_++ == 0) {
                    outOfRangeValue_ = i;
                    outOfRangePosition_ = position + k;
                }
                previous = kNone;
                continue;
            }
            if (!points_.isValid(static_cast<std::size_t>(i))) {
                previous = kNone;
                continue;
            }
            const auto vertex = static_cast<std::uint32_t>(mesh_.positions.size());
            mesh_.positions.push_back(points_.values[static_cast<std::size_t>(i)]);
            if (withColors_) mesh_.colors.push_back(color(colorOf(k)));
            if (previous != kNone) {
                if (mesh_.indices.size() / 2 >= kMaxPrimitivesPerShape) {
                    limitReached_ = true;
                    return;
                }
                mesh_.indices.insert(mesh_.indices.end(), {previous, vertex});
            }
            previous = vertex;
        }
    }

    MeshData finish(const char* indexField) {
        if (tooShort_ > 0)
            context_.warning(std::to_string(tooShort_) + " polyline" + (tooShort_ == 1 ? " has" : "s have") +
                             " fewer than 2 vertices; skipped");
        if (outOfRange_ > 0)
            context_.warning("'" + std::string{indexField} + "' value " + std::to_string(outOfRangeValue_) +
                             " at position " + std::to_string(outOfRangePosition_) +
                             " is out of range: the 'coord' node has " + std::to_string(points_.values.size()) +
                             " points; " + std::to_string(outOfRange_) + " vertices skipped");
        if (missingColors_ > 0)
            context_.warning(std::to_string(missingColors_) + " vertices have no valid 'color' value (" +
                             std::to_string(colors_.size()) + " given); white is used");
        if (limitReached_)
            context_.error("more than " + std::to_string(kMaxPrimitivesPerShape) + " segments; the rest is dropped");
        return std::move(mesh_);
    }

private:
    static constexpr std::uint32_t kNone = ~0u;
    glm::vec4 color(std::int32_t i) {
        if (i >= 0 && static_cast<std::size_t>(i) < colors_.size() && core::isFinite(colors_[static_cast<std::size_t>(i)]))
            return colors_[static_cast<std::size_t>(i)];
        ++missingColors_;
        return glm::vec4{1.0f};
    }

    const BuildContext& context_;
    const Points& points_;
    std::vector<glm::vec4> colors_;
    MeshData mesh_;
    bool withColors_ = false;
    bool limitReached_ = false;
    std::size_t tooShort_ = 0, outOfRange_ = 0, outOfRangePosition_ = 0, missingColors_ = 0;
    std::int32_t outOfRangeValue_ = 0;
};

}  // namespace

MeshData buildLineSet(const BuildContext& context) {
    const Points points = readPoints(context, context.child("coord"));
    LineBuilder lines{context, points, readColors(context.child("color"))};
    const nodes::MFInt32& counts = context.list<nodes::MFInt32>("vertexCount");
    std::vector<std::int32_t> corners;
    std::size_t start = 0;
    for (std::int32_t count : counts) {
        const std::size_t n = count > 0 ? static_cast<std::size_t>(count) : 0;
        corners.resize(n);
        for (std::size_t k = 0; k < n; ++k) corners[k] = static_cast<std::int32_t>(start + k);
        lines.addPolyline(corners, start, [&](std::size_t k) { return static_cast<std::int32_t>(start + k); });
        start += n;
    }
    return lines.finish("vertexCount");
}

MeshData buildIndexedLineSet(const BuildContext& context) {
    const Points points = readPoints(context, context.child("coord"));
    LineBuilder lines{context, points, readColors(context.child("color"))};
    const nodes::MFInt32& coordIndex = context.list<nodes::MFInt32>("coordIndex");
    const nodes::MFInt32& colorIndex = context.list<nodes::MFInt32>("colorIndex");
    const bool perVertex = context.field<nodes::SFBool>("colorPerVertex", true);
    std::size_t polyline = 0;
    for (std::size_t start = 0; start < coordIndex.size();) {
        std::size_t end = start;
        while (end < coordIndex.size() && coordIndex[end] != -1) ++end;
        if (end > start) {
            lines.addPolyline(std::span{coordIndex}.subspan(start, end - start), start, [&](std::size_t k) {
                const std::size_t at = perVertex ? start + k : polyline;
                if (colorIndex.empty()) return perVertex ? coordIndex[at] : static_cast<std::int32_t>(at);
                return at < colorIndex.size() ? colorIndex[at] : -1;
            });
            ++polyline;
        }
        start = end + 1;
    }
    return lines.finish("coordIndex");
}

MeshData buildPointSet(const BuildContext& context) {
    const Points points = readPoints(context, context.child("coord"));
    MeshData mesh;
    mesh.primitive = Primitive::Points;
    const std::vector<glm::vec4> colors = readColors(context.child("color"));
    const bool withColors = context.requirements.colors && context.child("color") != nullptr;
    std::size_t missing = 0;
    for (std::size_t i = 0; i < points.values.size(); ++i) {
        if (!points.isValid(i)) continue;
        if (mesh.indices.size() >= kMaxPrimitivesPerShape) {
            context.error("more than " + std::to_string(kMaxPrimitivesPerShape) + " points; the rest is dropped");
            break;
        }
        mesh.indices.push_back(static_cast<std::uint32_t>(mesh.positions.size()));
        mesh.positions.push_back(points.values[i]);
        if (withColors) {
            const bool ok = i < colors.size() && std::isfinite(colors[i].x) && std::isfinite(colors[i].y) &&
                            std::isfinite(colors[i].z) && std::isfinite(colors[i].w);
            if (!ok) ++missing;
            mesh.colors.push_back(ok ? colors[i] : glm::vec4{1.0f});
        }
    }
    if (missing > 0)
        context.warning(std::to_string(missing) + " points have no valid 'color' value (" +
                        std::to_string(colors.size()) + " given); white is used");
    return mesh;
}

}  // namespace bumpview::geometry::detail
