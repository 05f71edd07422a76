#include "geometry/tangents.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>

#include "core/assert.h"
#include "geometry/parallel.h"
#include "geometry/vector_math.h"

namespace bumpview::geometry {

using detail::normalizeOr;

glm::vec3 perpendicularTangent(glm::vec3 n) {
    const glm::vec3 a{std::abs(n.x), std::abs(n.y), std::abs(n.z)};
    glm::vec3 axis{1.0f, 0.0f, 0.0f};
    if (a.y < a.x && a.y <= a.z) axis = {0.0f, 1.0f, 0.0f};
    else if (a.z < a.x && a.z < a.y) axis = {0.0f, 0.0f, 1.0f};
    const glm::vec3 t = axis - n * glm::dot(n, axis);
    return normalizeOr(t, glm::vec3{1.0f, 0.0f, 0.0f});
}

namespace {

// Relative thresholds: below them a triangle (or its UV image) counts as
// degenerate. They compare sines of angles, so they do not depend on scale.
constexpr double kMinSine = 1e-7;

/// One triangle's UV-space frame: ∂P/∂s (sign-corrected so it follows +s) and the
/// double area |e1 × e2|, or sign 0 when the triangle or its UVs are degenerate.
struct FaceFrame {
    glm::dvec3 tangent;
    glm::dvec3 e1, e2;
    double doubleArea = 0.0;
    int sign = 0;
};

FaceFrame faceFrame(const MeshData& mesh, const std::vector<glm::vec2>& uv, const std::uint32_t* index) {
    FaceFrame frame;
    const glm::dvec3 p0{mesh.positions[index[0]]};
    frame.e1 = glm::dvec3{mesh.positions[index[1]]} - p0;
    frame.e2 = glm::dvec3{mesh.positions[index[2]]} - p0;
    const glm::dvec2 uv0{uv[index[0]]};
    const glm::dvec2 d1 = glm::dvec2{uv[index[1]]} - uv0;
    const glm::dvec2 d2 = glm::dvec2{uv[index[2]]} - uv0;
    // Squared forms of the scale-free tests |e1 × e2| > kMinSine·|e1||e2| and
    // |det| > kMinSine·|d1||d2|: one square root per triangle instead of five.
    const double area2 = glm::dot(glm::cross(frame.e1, frame.e2), glm::cross(frame.e1, frame.e2));
    const double det = d1.x * d2.y - d2.x * d1.y;
    constexpr double kMinSine2 = kMinSine * kMinSine;
    if (!(area2 > kMinSine2 * glm::dot(frame.e1, frame.e1) * glm::dot(frame.e2, frame.e2)) ||
        !(det * det > kMinSine2 * glm::dot(d1, d1) * glm::dot(d2, d2)) || !std::isfinite(area2) || !std::isfinite(det))
        return frame;
    frame.sign = det > 0.0 ? 1 : -1;
    frame.tangent = (frame.e1 * d2.y - frame.e2 * d1.y) * double(frame.sign);
    frame.doubleArea = std::sqrt(area2);
    return frame;
}

}  // namespace

void generateTangentsInto(MeshData& mesh, std::size_t set) {
    BUMPVIEW_ASSERT(mesh.primitive == Primitive::Triangles, "geometry::generateTangentsInto(): needs triangles");
    BUMPVIEW_ASSERT(mesh.normals.size() == mesh.positions.size(), "geometry::generateTangentsInto(): needs normals");
    BUMPVIEW_ASSERT(set < mesh.texCoords.size() && mesh.texCoords[set].size() == mesh.positions.size(),
                    "geometry::generateTangentsInto(): needs the texture-coordinate set");
    const std::size_t triangleCount = mesh.indices.size() / 3;
    const auto originalCount = static_cast<std::uint32_t>(mesh.positions.size());
    const std::vector<glm::vec2>& uv = mesh.texCoords[set];

    // One pass over the triangles: each triangle's frame is computed once, and its
    // angle-weighted corner contributions go to the positive sums (the tangents
    // array, xyz) or to the negative ones, by the triangle's handedness. A vertex
    // with both is split afterwards: the negative sum goes to its copy. Each
    // thread owns a range of vertices and adds only to those, visiting the
    // triangles in order, so every sum is added up in the serial order and the
    // result does not depend on the thread count. A triangle whose corners have
    // several owners is computed by each of them.
    std::vector<std::int8_t> faceSign;
    detail::resizeForWriting(faceSign, triangleCount);
    std::vector<std::uint8_t> handedness;  // bit 0: positive, bit 1: negative
    detail::resizeForWriting(handedness, originalCount);
    detail::resizeForWriting(mesh.tangents, originalCount);
    // Most meshes have no negative triangle: calloc's zero pages are then never touched.
    const std::unique_ptr<glm::vec3[], decltype(&std::free)> negative{
        static_cast<glm::vec3*>(std::calloc(originalCount + 1u, sizeof(glm::vec3))), &std::free};
    BUMPVIEW_ASSERT(negative != nullptr, "geometry::generateTangentsInto(): out of memory");
    const std::uint32_t* indices = mesh.indices.data();
    detail::parallelRanges(originalCount, detail::partCount(triangleCount), [&](std::size_t, std::size_t begin,
                                                                                std::size_t end) {
        const auto low = static_cast<std::uint32_t>(begin), width = static_cast<std::uint32_t>(end - begin);
        for (std::size_t t = 0; t < triangleCount; ++t) {
            const std::uint32_t* index = indices + 3 * t;
            const bool owned[3] = {index[0] - low < width, index[1] - low < width, index[2] - low < width};
            if (!owned[0] && !owned[1] && !owned[2]) continue;
            const FaceFrame frame = faceFrame(mesh, uv, index);
            if (owned[0]) faceSign[t] = static_cast<std::int8_t>(frame.sign);
            if (frame.sign == 0) continue;
            // Projected onto the corner's normal plane and normalized (as MikkTSpace does),
            // weighted by the corner's angle.
            double angles[3];
            detail::triangleAnglesInto(frame.e1, frame.e2, frame.doubleArea, angles);
            const std::uint8_t bit = frame.sign > 0 ? 1 : 2;
            for (int k = 0; k < 3; ++k) {
                if (!owned[k]) continue;
                const std::uint32_t v = index[k];
                handedness[v] |= bit;
                const double angle = angles[k];
                const glm::dvec3 n{mesh.normals[v]};
                const glm::dvec3 projected = frame.tangent - n * glm::dot(n, frame.tangent);
                const glm::vec3 contribution{angle * detail::unitOrZero(projected)};
                if (frame.sign > 0) mesh.tangents[v] += glm::vec4{contribution, 0.0f};
                else negative[v] += contribution;
            }
        }
    });

    // Split vertices used by triangles of both handednesses: the copy takes the
    // negative side, so w is constant per vertex.
    constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> twin;
    std::vector<std::uint32_t> twinSource;
    for (std::uint32_t v = 0; v < originalCount; ++v) {
        if (handedness[v] != 3) continue;
        if (twin.empty()) twin.assign(originalCount, kNone);
        twin[v] = originalCount + static_cast<std::uint32_t>(twinSource.size());
        twinSource.push_back(v);
    }
    if (!twinSource.empty()) {
        const auto duplicate = [&twinSource](auto& values) {
            if (values.empty()) return;
            values.reserve(values.size() + twinSource.size());
            for (std::uint32_t v : twinSource) values.push_back(values[v]);
        };
        duplicate(mesh.positions);
        duplicate(mesh.normals);
        duplicate(mesh.colors);
        for (std::vector<glm::vec2>& coordinates : mesh.texCoords) duplicate(coordinates);
        mesh.tangents.reserve(originalCount + twinSource.size());
        for (std::uint32_t v : twinSource) mesh.tangents.emplace_back(negative[v], -1.0f);
        for (std::size_t t = 0; t < triangleCount; ++t) {
            if (faceSign[t] >= 0) continue;
            for (int k = 0; k < 3; ++k) {
                std::uint32_t& index = mesh.indices[3 * t + k];
                if (twin[index] != kNone) index = twin[index];
            }
        }
    }

    // Each sum made orthogonal to the normal and normalized.
    const std::size_t vertexCount = mesh.positions.size();
    detail::parallelRanges(vertexCount, detail::partCount(vertexCount), [&](std::size_t, std::size_t begin,
                                                                            std::size_t end) {
        for (std::size_t v = begin; v < end; ++v) {
            glm::vec4& tangent = mesh.tangents[v];
            const bool negativeSide = v >= originalCount || handedness[v] == 2;
            const glm::vec3 sum = v < originalCount && handedness[v] == 2 ? negative[v] : glm::vec3{tangent};
            const glm::vec3 n = normalizeOr(mesh.normals[v], glm::vec3{0.0f, 0.0f, 1.0f});
            const glm::vec3 orthogonal = sum - n * glm::dot(n, sum);
            // A sum that (nearly) cancels has no direction worth keeping.
            const float kept = glm::length(orthogonal);
            glm::vec3 direction = kept > 1e-6f ? orthogonal / kept : perpendicularTangent(n);
            if (!detail::isFinite(direction)) direction = perpendicularTangent(n);
            tangent = glm::vec4{direction, negativeSide ? -1.0f : 1.0f};
        }
    });
}

}  // namespace bumpview::geometry
