#include "geometry/subdivide.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "geometry/vector_math.h"

namespace bumpview::geometry {

namespace {

/// Lattice point (i, j) of an n-lattice over the triangle (a, b, c): weights
/// ((n − i − j), i, j) / n, each computed from its integer, so the point of a shared edge
/// gets the same two weights for the same two corners in both triangles. The corner
/// whose weight is 0 adds an exact zero, and the other two products are summed in either
/// order with the same result (IEEE addition commutes).
struct Weights {
    float a, b, c;
};

Weights latticeWeights(std::uint32_t i, std::uint32_t j, std::uint32_t n) {
    const float scale = static_cast<float>(n);
    return {static_cast<float>(n - i - j) / scale, static_cast<float>(i) / scale, static_cast<float>(j) / scale};
}

template <class T>
T blend(const T& a, const T& b, const T& c, Weights w) {
    return a * w.a + b * w.b + c * w.c;
}

/// The n of subdivideForTexCoordLengthInto (1 = unchanged).
std::uint32_t texCoordSubdivisionFactor(const MeshData& mesh, std::size_t set, float maxLength,
                                        std::size_t maxTriangles) {
    if (mesh.primitive != Primitive::Triangles || set >= mesh.texCoords.size() || !(maxLength > 0.0f) ||
        mesh.indices.size() < 3)
        return 1;
    const std::vector<glm::vec2>& uv = mesh.texCoords[set];
    float longest = 0.0f;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const glm::vec2 p0 = uv[mesh.indices[t]], p1 = uv[mesh.indices[t + 1]], p2 = uv[mesh.indices[t + 2]];
        for (const float length : {glm::length(p1 - p0), glm::length(p2 - p1), glm::length(p0 - p2)})
            if (std::isfinite(length)) longest = std::max(longest, length);
    }
    const double wanted = std::ceil(static_cast<double>(longest) / static_cast<double>(maxLength));
    const double allowed =
        std::floor(std::sqrt(static_cast<double>(maxTriangles) / static_cast<double>(mesh.triangleCount())));
    return static_cast<std::uint32_t>(std::max(1.0, std::min(wanted, allowed)));
}

}  // namespace

void scaleTangentsByTexCoordDensityInto(MeshData& mesh, std::size_t set) {
    if (mesh.primitive != Primitive::Triangles || set >= mesh.texCoords.size() ||
        mesh.tangents.size() != mesh.positions.size())
        return;
    const std::vector<glm::vec2>& uv = mesh.texCoords[set];
    std::vector<double> weightedDensity(mesh.positions.size(), 0.0), weight(mesh.positions.size(), 0.0);
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        const double area = glm::length(glm::cross(glm::dvec3{mesh.positions[b] - mesh.positions[a]},
                                                   glm::dvec3{mesh.positions[c] - mesh.positions[a]}));
        const glm::dvec2 du = glm::dvec2{uv[b] - uv[a]}, dv = glm::dvec2{uv[c] - uv[a]};
        const double uvArea = std::abs(du.x * dv.y - du.y * dv.x);
        if (!(uvArea > 0.0) || !std::isfinite(area) || !std::isfinite(uvArea)) continue;
        const double density = std::sqrt(area / uvArea);
        if (!std::isfinite(density)) continue;
        for (const std::uint32_t v : {a, b, c}) {
            weightedDensity[v] += area * density;
            weight[v] += area;
        }
    }
    for (std::size_t v = 0; v < mesh.tangents.size(); ++v) {
        const double density = weight[v] > 0.0 ? weightedDensity[v] / weight[v] : 1.0;
        const glm::vec3 direction = detail::normalizeOr(glm::vec3{mesh.tangents[v]}, glm::vec3{1.0f, 0.0f, 0.0f});
        mesh.tangents[v] = glm::vec4{direction * static_cast<float>(density), mesh.tangents[v].w};
    }
}

void subdivideForTexCoordLengthInto(MeshData& mesh, std::size_t set, float maxLength, std::size_t maxTriangles) {
    const std::uint32_t n = texCoordSubdivisionFactor(mesh, set, maxLength, maxTriangles);
    if (n <= 1) return;
    const std::size_t triangles = mesh.triangleCount();
    const std::size_t perTriangle = (n + 1u) * (n + 2u) / 2u;
    MeshData out;
    out.primitive = mesh.primitive;
    out.solid = mesh.solid;
    out.texCoords.resize(mesh.texCoords.size());
    const std::size_t vertices = triangles * perTriangle;
    out.positions.reserve(vertices);
    if (!mesh.normals.empty()) out.normals.reserve(vertices);
    if (!mesh.colors.empty()) out.colors.reserve(vertices);
    if (!mesh.tangents.empty()) out.tangents.reserve(vertices);
    for (auto& coordinates : out.texCoords) coordinates.reserve(vertices);
    out.indices.reserve(triangles * n * n * 3u);

    for (std::size_t t = 0; t < triangles; ++t) {
        const std::uint32_t a = mesh.indices[3 * t], b = mesh.indices[3 * t + 1], c = mesh.indices[3 * t + 2];
        const auto first = static_cast<std::uint32_t>(out.positions.size());
        // Row i (weight of b) holds n − i + 1 points, j (weight of c) from 0.
        auto index = [first, n](std::uint32_t i, std::uint32_t j) {
            return first + i * (n + 1u) - i * (i - 1u) / 2u + j;
        };
        for (std::uint32_t i = 0; i <= n; ++i) {
            for (std::uint32_t j = 0; i + j <= n; ++j) {
                const Weights w = latticeWeights(i, j, n);
                out.positions.push_back(blend(mesh.positions[a], mesh.positions[b], mesh.positions[c], w));
                if (!mesh.normals.empty())
                    out.normals.push_back(detail::normalizeOr(
                        blend(mesh.normals[a], mesh.normals[b], mesh.normals[c], w), mesh.normals[a]));
                if (!mesh.colors.empty())
                    out.colors.push_back(blend(mesh.colors[a], mesh.colors[b], mesh.colors[c], w));
                if (!mesh.tangents.empty()) {
                    const glm::vec4 ta = mesh.tangents[a], tb = mesh.tangents[b], tc = mesh.tangents[c];
                    const glm::vec4 blended = blend(ta, tb, tc, w);
                    const float length = blend(glm::length(glm::vec3{ta}), glm::length(glm::vec3{tb}),
                                               glm::length(glm::vec3{tc}), w);
                    const glm::vec3 direction = detail::normalizeOr(
                        glm::vec3{blended}, detail::normalizeOr(glm::vec3{ta}, glm::vec3{1.0f, 0.0f, 0.0f}));
                    out.tangents.emplace_back(direction * length, blended.w < 0.0f ? -1.0f : 1.0f);
                }
                for (std::size_t s = 0; s < mesh.texCoords.size(); ++s) {
                    const std::vector<glm::vec2>& uv = mesh.texCoords[s];
                    out.texCoords[s].push_back(blend(uv[a], uv[b], uv[c], w));
                }
            }
        }
        // Each lattice cell gives the triangle pointing like (a, b, c), and all but the
        // last of a row the one pointing the other way: both keep the winding.
        for (std::uint32_t i = 0; i < n; ++i) {
            for (std::uint32_t j = 0; i + j < n; ++j) {
                out.indices.insert(out.indices.end(), {index(i, j), index(i + 1, j), index(i, j + 1)});
                if (i + j + 1 < n)
                    out.indices.insert(out.indices.end(), {index(i + 1, j), index(i + 1, j + 1), index(i, j + 1)});
            }
        }
    }
    out.boundsMin = mesh.boundsMin;
    out.boundsMax = mesh.boundsMax;
    mesh = std::move(out);
}

}  // namespace bumpview::geometry
