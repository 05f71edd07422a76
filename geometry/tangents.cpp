#include "geometry/tangents.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>

#include "core/assert.h"
#include "geometry/parallel.h"
#include "geometry/vector_math.h"

namespace bumpview::geometry {

using detail::angleFromSineCosine;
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

// Relative threshold: below it a triangle (or its UV image) counts as degenerate.
// It compares sines of angles, so it does not depend on scale.
constexpr float kMinSine = 1e-7f;
constexpr float kLargest = std::numeric_limits<float>::max();

/// Triangles per batch. The per-triangle arithmetic runs over the lanes of a batch in
/// loops of this fixed length, which GCC and Clang vectorize (4 floats per SSE2 register,
/// 8 per AVX); every triangle goes through the same code, padded batches included, so the
/// result does not depend on where a batch starts.
constexpr std::size_t kLanes = 8;

/// Up to kLanes triangles in structure-of-arrays form: inputs gathered from the mesh, the
/// corner contributions computed by contributeBatch.
struct TriangleBatch {
    std::size_t triangle[kLanes];
    std::size_t size = 0;
    float e1[3][kLanes], e2[3][kLanes];  ///< Position edges from corner 0, per axis.
    float d1[2][kLanes], d2[2][kLanes];  ///< Texture-coordinate edges from corner 0.
    float normal[3][3][kLanes];          ///< Per corner, per axis.
    float tangent[3][kLanes];            ///< ∂P/∂s (zero when degenerate), per axis.
    float sine[kLanes];                  ///< |e1 × e2| of the scaled edges.
    float angle[3][kLanes];              ///< Per corner (first the cosine terms of corners 0 and 1).
    float contribution[3][3][kLanes];    ///< Per corner, per axis: angle · unit projected ∂P/∂s.
    float sign[kLanes];                  ///< Handedness ±1, 0 for a degenerate triangle.

    void gather(const MeshData& mesh, const std::vector<glm::vec2>& uv, const std::uint32_t* index, std::size_t t) {
        const std::size_t i = size++;
        triangle[i] = t;
        const glm::vec3 p0 = mesh.positions[index[0]];
        const glm::vec3 a = mesh.positions[index[1]] - p0, b = mesh.positions[index[2]] - p0;
        const glm::vec2 uv0 = uv[index[0]];
        const glm::vec2 c = uv[index[1]] - uv0, d = uv[index[2]] - uv0;
        for (int axis = 0; axis < 3; ++axis) {
            e1[axis][i] = a[axis];
            e2[axis][i] = b[axis];
            for (int k = 0; k < 3; ++k) normal[k][axis][i] = mesh.normals[index[k]][axis];
        }
        for (int axis = 0; axis < 2; ++axis) {
            d1[axis][i] = c[axis];
            d2[axis][i] = d[axis];
        }
    }

    /// Zero inputs in the unused lanes: degenerate triangles that contribute nothing.
    void pad() {
        for (std::size_t i = size; i < kLanes; ++i) {
            for (int axis = 0; axis < 3; ++axis) {
                e1[axis][i] = e2[axis][i] = 0.0f;
                for (int k = 0; k < 3; ++k) normal[k][axis][i] = 0.0f;
            }
            for (int axis = 0; axis < 2; ++axis) d1[axis][i] = d2[axis][i] = 0.0f;
        }
    }
};

/// max(a, b) by value: std::max returns a reference, which keeps GCC 12 from vectorizing.
inline float largerOf(float a, float b) { return a > b ? a : b; }

/// The corner contributions of every lane, in single precision (spec/geometry.md "Tangent
/// frames"): the UV frame and the scale-free degeneracy tests on edges scaled to a largest
/// component of 1 (so no squared length overflows or underflows), ∂P/∂s projected onto each
/// corner's normal plane and normalized (as MikkTSpace does), weighted by the corner's angle.
void contributeBatch(TriangleBatch& b) {
    constexpr float kMinSine2 = kMinSine * kMinSine;
    constexpr float kPi = 3.14159265358979324f;
    for (std::size_t i = 0; i < kLanes; ++i) {
        const float size = largerOf(largerOf(largerOf(std::abs(b.e1[0][i]), std::abs(b.e1[1][i])),
                                             largerOf(std::abs(b.e1[2][i]), std::abs(b.e2[0][i]))),
                                    largerOf(std::abs(b.e2[1][i]), std::abs(b.e2[2][i])));
        const float uvSize = largerOf(largerOf(std::abs(b.d1[0][i]), std::abs(b.d1[1][i])),
                                      largerOf(std::abs(b.d2[0][i]), std::abs(b.d2[1][i])));
        // `&`, not `&&`: no branches, so the loop vectorizes.
        const bool finite = (size > 0.0f) & (size <= kLargest) & (uvSize > 0.0f) & (uvSize <= kLargest);
        // Divisions are done either way and their results selected: a conditional division is a
        // branch to GCC. What a degenerate lane computes is dropped by `valid`.
        const float scale = 1.0f / (finite ? size : 1.0f), uvScale = 1.0f / (finite ? uvSize : 1.0f);
        const float ax = b.e1[0][i] * scale, ay = b.e1[1][i] * scale, az = b.e1[2][i] * scale;
        const float bx = b.e2[0][i] * scale, by = b.e2[1][i] * scale, bz = b.e2[2][i] * scale;
        const float cs = b.d1[0][i] * uvScale, ct = b.d1[1][i] * uvScale;
        const float ds = b.d2[0][i] * uvScale, dt = b.d2[1][i] * uvScale;
        const float nx = ay * bz - az * by, ny = az * bx - ax * bz, nz = ax * by - ay * bx;
        const float area2 = nx * nx + ny * ny + nz * nz;
        const float aa = ax * ax + ay * ay + az * az, bb = bx * bx + by * by + bz * bz, ab = ax * bx + ay * by + az * bz;
        const float det = cs * dt - ds * ct;
        const bool valid = finite & (area2 > kMinSine2 * aa * bb) &
                           (det * det > kMinSine2 * (cs * cs + ct * ct) * (ds * ds + dt * dt));
        const float sign = valid ? std::copysign(1.0f, det) : 0.0f;  // det != 0 when valid
        b.sign[i] = sign;
        // ∂P/∂s, zero for a degenerate triangle.
        b.tangent[0][i] = (ax * dt - bx * ct) * sign;
        b.tangent[1][i] = (ay * dt - by * ct) * sign;
        b.tangent[2][i] = (az * dt - bz * ct) * sign;
        // The angles share the sine |e1 × e2|; cosine terms e1 · e2 at corner 0, −e1 · (e2 − e1) at 1.
        b.sine[i] = std::sqrt(area2);
        b.angle[0][i] = ab;
        b.angle[1][i] = aa - ab;
    }
    // One angle per loop body: with two, GCC 12 no longer vectorizes the loop.
    for (int k = 0; k < 2; ++k)
        for (std::size_t i = 0; i < kLanes; ++i) b.angle[k][i] = angleFromSineCosine(b.sine[i], b.angle[k][i]);
    for (std::size_t i = 0; i < kLanes; ++i) b.angle[2][i] = largerOf(kPi - b.angle[0][i] - b.angle[1][i], 0.0f);
    for (int k = 0; k < 3; ++k) {
        for (std::size_t i = 0; i < kLanes; ++i) {
            const float tx = b.tangent[0][i], ty = b.tangent[1][i], tz = b.tangent[2][i];
            const float mx = b.normal[k][0][i], my = b.normal[k][1][i], mz = b.normal[k][2][i];
            const float along = mx * tx + my * ty + mz * tz;
            const float px = tx - mx * along, py = ty - my * along, pz = tz - mz * along;
            const float length2 = px * px + py * py + pz * pz;
            const bool kept = (length2 > 0.0f) & (length2 <= kLargest);
            const float weight = b.angle[k][i] / std::sqrt(kept ? length2 : 1.0f);
            b.contribution[k][0][i] = kept ? px * weight : 0.0f;
            b.contribution[k][1][i] = kept ? py * weight : 0.0f;
            b.contribution[k][2][i] = kept ? pz * weight : 0.0f;
        }
    }
}

}  // namespace

void generateTangentsInto(MeshData& mesh, std::size_t set) { generateTangentsInto(mesh, set, nullptr); }

void generateTangentsInto(MeshData& mesh, std::size_t set, const FinishedVertices& finished) {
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
    // triangles in order (in batches of kLanes), so every sum is added up in the
    // serial order and the result does not depend on the thread count. A triangle
    // whose corners have several owners is computed by each of them.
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
        TriangleBatch batch;
        const auto addBatch = [&] {
            batch.pad();
            contributeBatch(batch);
            for (std::size_t i = 0; i < batch.size; ++i) {
                const std::size_t t = batch.triangle[i];
                const std::uint32_t* index = indices + 3 * t;
                if (index[0] - low < width) faceSign[t] = static_cast<std::int8_t>(batch.sign[i]);
                if (batch.sign[i] == 0.0f) continue;
                const std::uint8_t bit = batch.sign[i] > 0.0f ? 1 : 2;
                for (int k = 0; k < 3; ++k) {
                    const std::uint32_t v = index[k];
                    if (v - low >= width) continue;
                    handedness[v] |= bit;
                    const glm::vec3 contribution{batch.contribution[k][0][i], batch.contribution[k][1][i],
                                                 batch.contribution[k][2][i]};
                    if (bit == 1) mesh.tangents[v] += glm::vec4{contribution, 0.0f};
                    else negative[v] += contribution;
                }
            }
            batch.size = 0;
        };
        for (std::size_t t = 0; t < triangleCount; ++t) {
            const std::uint32_t* index = indices + 3 * t;
            if (index[0] - low >= width && index[1] - low >= width && index[2] - low >= width) continue;
            batch.gather(mesh, uv, index, t);
            if (batch.size == kLanes) addBatch();
        }
        if (batch.size > 0) addBatch();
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
    detail::parallelRanges(vertexCount, detail::partCount(vertexCount), [&](std::size_t part, std::size_t begin,
                                                                            std::size_t end) {
        for (std::size_t v = begin; v < end; ++v) {
            glm::vec4& tangent = mesh.tangents[v];
            const bool negativeSide = v >= originalCount || handedness[v] == 2;
            const glm::vec3 sum = v < originalCount && handedness[v] == 2 ? negative[v] : glm::vec3{tangent};
            // Normals are usually unit already: one square root and a multiplication then, and
            // normalizeOr's scaling only for lengths whose square could leave the float range.
            const glm::vec3 given = mesh.normals[v];
            const float given2 = glm::dot(given, given);
            const glm::vec3 n = given2 > 1e-30f && given2 < 1e30f
                                    ? given * (1.0f / std::sqrt(given2))
                                    : normalizeOr(given, glm::vec3{0.0f, 0.0f, 1.0f});
            const glm::vec3 orthogonal = sum - n * glm::dot(n, sum);
            // A sum that (nearly) cancels has no direction worth keeping.
            const float kept = glm::length(orthogonal);
            glm::vec3 direction = kept > 1e-6f ? orthogonal * (1.0f / kept) : perpendicularTangent(n);
            if (!detail::isFinite(direction)) direction = perpendicularTangent(n);
            tangent = glm::vec4{direction, negativeSide ? -1.0f : 1.0f};
        }
        if (finished) finished(part, begin, end);
    });
}

}  // namespace bumpview::geometry
