#include "geometry/tangents.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include "core/assert.h"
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

template <class T>
void duplicateInto(std::vector<T>& values, std::uint32_t from) {
    if (!values.empty()) values.push_back(values[from]);
}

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

    // Pass 1: each triangle's handedness (0: degenerate). Only the sign is kept;
    // pass 2 recomputes the frame, which is cheaper than storing it.
    const auto originalCount = static_cast<std::uint32_t>(mesh.positions.size());
    std::vector<std::int8_t> faceSign(triangleCount);
    std::vector<std::uint8_t> handedness(originalCount, 0);  // bit 0: positive, bit 1: negative
    bool mixed = false;
    for (std::size_t t = 0; t < triangleCount; ++t) {
        const std::uint32_t* index = &mesh.indices[3 * t];
        const int sign = faceFrame(mesh, mesh.texCoords[set], index).sign;
        faceSign[t] = static_cast<std::int8_t>(sign);
        if (sign == 0) continue;
        const std::uint8_t bit = sign > 0 ? 1 : 2;
        for (int k = 0; k < 3; ++k) {
            std::uint8_t& h = handedness[index[k]];
            h |= bit;
            mixed |= h == 3;
        }
    }

    // Split vertices used by triangles of both handednesses: the negative side
    // gets a copy, so w is constant per vertex.
    mesh.tangents.clear();
    if (mixed) {
        constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
        std::vector<std::uint32_t> twin(originalCount, kNone);
        for (std::uint32_t v = 0; v < originalCount; ++v) {
            if (handedness[v] != 3) continue;
            twin[v] = static_cast<std::uint32_t>(mesh.positions.size());
            duplicateInto(mesh.positions, v);
            duplicateInto(mesh.normals, v);
            duplicateInto(mesh.colors, v);
            for (std::vector<glm::vec2>& coordinates : mesh.texCoords) duplicateInto(coordinates, v);
        }
        for (std::size_t t = 0; t < triangleCount; ++t) {
            if (faceSign[t] >= 0) continue;
            for (int k = 0; k < 3; ++k) {
                std::uint32_t& index = mesh.indices[3 * t + k];
                if (index < originalCount && twin[index] != kNone) index = twin[index];
            }
        }
    }
    // The tangents array doubles as the accumulator: xyz sums, w the handedness.
    const std::size_t vertexCount = mesh.positions.size();
    mesh.tangents.assign(vertexCount, glm::vec4{0.0f, 0.0f, 0.0f, 1.0f});
    for (std::uint32_t v = 0; v < originalCount; ++v)
        if (handedness[v] == 2) mesh.tangents[v].w = -1.0f;
    for (std::size_t v = originalCount; v < vertexCount; ++v) mesh.tangents[v].w = -1.0f;

    // Pass 2: angle-weighted sum of the triangle tangents, each first projected
    // onto the corner's normal plane and normalized (as MikkTSpace does). The
    // three corner angles share the sine |e1 × e2|, so each is one atan2.
    const std::vector<glm::vec2>& uv = mesh.texCoords[set];
    for (std::size_t t = 0; t < triangleCount; ++t) {
        if (faceSign[t] == 0) continue;
        const std::uint32_t* index = &mesh.indices[3 * t];
        const FaceFrame frame = faceFrame(mesh, uv, index);
        const glm::dvec3 e3 = frame.e2 - frame.e1;  // corner 1 to corner 2
        const double cosines[3] = {glm::dot(frame.e1, frame.e2), -glm::dot(frame.e1, e3), glm::dot(frame.e2, e3)};
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = index[k];
            const double angle = detail::angleFromSineCosine(frame.doubleArea, cosines[k]);
            const glm::dvec3 n{mesh.normals[v]};
            const glm::dvec3 projected = frame.tangent - n * glm::dot(n, frame.tangent);
            glm::vec4& sum = mesh.tangents[v];
            sum = glm::vec4{glm::vec3{sum} + glm::vec3{angle * normalizeOr(projected, glm::dvec3{0.0})}, sum.w};
        }
    }

    for (std::size_t v = 0; v < vertexCount; ++v) {
        glm::vec4& tangent = mesh.tangents[v];
        const glm::vec3 n = normalizeOr(mesh.normals[v], glm::vec3{0.0f, 0.0f, 1.0f});
        const glm::vec3 sum{tangent};
        const glm::vec3 orthogonal = sum - n * glm::dot(n, sum);
        // A sum that (nearly) cancels has no direction worth keeping.
        const float kept = glm::length(orthogonal);
        glm::vec3 direction = kept > 1e-6f ? orthogonal / kept : perpendicularTangent(n);
        if (!detail::isFinite(direction)) direction = perpendicularTangent(n);
        tangent = glm::vec4{direction, tangent.w};
    }
}

}  // namespace bumpview::geometry
