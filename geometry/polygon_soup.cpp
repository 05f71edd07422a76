#include "geometry/polygon_soup.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <span>
#include <string>

#include "core/assert.h"
#include "core/diagnostics.h"
#include "geometry/limits.h"
#include "geometry/parallel.h"
#include "geometry/triangulate.h"
#include "geometry/vector_math.h"

namespace bumpview::geometry::detail {

namespace {

constexpr glm::vec3 kFallbackNormal{0.0f, 0.0f, 1.0f};

struct Missing {
    std::size_t count = 0;
    void add() { ++count; }
};

/// A face's unit normal, from the side where it is counter-clockwise, times
/// `orientation` (±1); zero for a degenerate face. Polygons: Newell's normal; a
/// triangle: the cross product of its edges from corner 0 (the same vector, fewer
/// operations).
glm::vec3 unitFaceNormal(std::span<const glm::vec3> points, std::span<const std::uint32_t> corners, float orientation) {
    if (corners.size() != 3) return orientation * glm::vec3{normalizeOr(newellNormal(points, corners), glm::dvec3{0.0})};
    const glm::dvec3 p0{points[corners[0]]};
    const glm::dvec3 cross = glm::cross(glm::dvec3{points[corners[1]]} - p0, glm::dvec3{points[corners[2]]} - p0);
    return orientation * glm::vec3{unitOrZero(cross)};
}

/// The face's angle at each corner (radians), the weights of smooth and crease
/// normals. A triangle's angles share the sine |e1 × e2| and add up to π (triangleAnglesInto).
void cornerAnglesInto(std::span<const glm::vec3> points, std::span<const std::uint32_t> corners, float* angles) {
    const std::size_t count = corners.size();
    if (count == 3) {
        const glm::dvec3 p0{points[corners[0]]};
        const glm::dvec3 e1 = glm::dvec3{points[corners[1]]} - p0, e2 = glm::dvec3{points[corners[2]]} - p0;
        double triangle[3];
        triangleAnglesInto(e1, e2, glm::length(glm::cross(e1, e2)), triangle);
        for (int k = 0; k < 3; ++k) angles[k] = static_cast<float>(triangle[k]);
        return;
    }
    for (std::size_t k = 0; k < count; ++k) {
        const glm::dvec3 p{points[corners[k]]};
        const glm::dvec3 before{points[corners[k == 0 ? count - 1 : k - 1]]};
        const glm::dvec3 after{points[corners[k + 1 == count ? 0 : k + 1]]};
        angles[k] = static_cast<float>(angleBetween(before - p, after - p));
    }
}

/// `values` is a std::vector or std::span of T.
template <class Values, class T>
bool lookUp(const Values& values, const std::vector<std::int32_t>& indices, std::size_t corner, T& out) {
    const std::int32_t i = indices[corner];
    if (i < 0 || static_cast<std::size_t>(i) >= values.size()) return false;
    out = values[static_cast<std::size_t>(i)];
    return true;
}

void reportMissing(core::DiagnosticSink& sink, core::SourceLoc loc, std::string_view nodeName, std::size_t count,
                   const std::string& what, std::size_t available, const std::string& instead) {
    if (count == 0) return;
    sink.warning(loc, "'" + std::string{nodeName} + "': " + std::to_string(count) + " corner" +
                          (count == 1 ? " has" : "s have") + " no valid " + what + " (" + std::to_string(available) +
                          " given); " + instead);
}

std::string texCoordWhat(std::size_t set, std::size_t setCount) {
    return "'texCoord' point" + (setCount > 1 ? " in set " + std::to_string(set) : "");
}

/// The soup's triangles as corner numbers, three per triangle, with the faces'
/// winding. Faces from the one that would pass the per-shape limit on are
/// dropped (reported) and `faceCount` is cut there.
std::vector<std::uint32_t> triangulatedCorners(const PolygonSoup& soup, std::size_t& faceCount, core::SourceLoc loc,
                                               std::string_view nodeName, core::DiagnosticSink& sink) {
    std::size_t triangles = 0;
    for (std::size_t f = 0; f < faceCount; ++f) {
        const std::uint32_t count = soup.faceStart[f + 1] - soup.faceStart[f];
        if (count < 3) continue;
        if (triangles + (count - 2) > kMaxPrimitivesPerShape) {
            sink.error(loc, "'" + std::string{nodeName} + "' has more than " + std::to_string(kMaxPrimitivesPerShape) +
                                " triangles; the faces from " + std::to_string(f) + " on are dropped");
            faceCount = f;
            break;
        }
        triangles += count - 2;
    }
    std::vector<std::uint32_t> corners;
    resizeForWriting(corners, 3 * triangles);
    std::uint32_t* out = corners.data();
    PolygonTriangulator triangulator;
    std::vector<std::uint32_t> local;
    for (std::size_t f = 0; f < faceCount; ++f) {
        const std::uint32_t start = soup.faceStart[f];
        const std::uint32_t count = soup.faceStart[f + 1] - start;
        if (count < 3) continue;
        if (soup.convex || count == 3) {
            // The fan PolygonTriangulator makes for these, written in place.
            for (std::uint32_t i = 1; i + 1 < count; ++i) {
                *out++ = start;
                *out++ = start + i;
                *out++ = start + i + 1;
            }
            continue;
        }
        local.clear();
        triangulator.triangulateInto(soup.points, std::span{soup.cornerPoint}.subspan(start, count), false, local);
        BUMPVIEW_ASSERT(local.size() == 3 * (count - 2), "geometry::assembleSoup(): a polygon gave a wrong triangle count");
        for (std::uint32_t i : local) *out++ = start + i;
    }
    return corners;
}

/// True when the per-corner `indices` are the corners' point numbers.
bool indexedByPoint(const std::vector<std::int32_t>& indices, const PolygonSoup& soup, std::size_t cornerCount) {
    for (std::size_t c = 0; c < cornerCount; ++c)
        if (indices[c] != static_cast<std::int32_t>(soup.cornerPoint[c])) return false;
    return true;
}

/// Corners whose point has no valid value in `values` (missing or not finite).
template <class Values>
std::size_t cornersWithoutValue(const PolygonSoup& soup, std::size_t cornerCount, const Values& values) {
    std::size_t count = 0;
    for (std::size_t c = 0; c < cornerCount; ++c) {
        const std::uint32_t p = soup.cornerPoint[c];
        if (p >= values.size() || !isFinite(values[p])) ++count;
    }
    return count;
}

/// The fast path of assembleSoup: when every attribute of a corner is a function
/// of its point alone (per-vertex indices equal to the point indices, smooth or
/// explicit normals), equal corners are exactly the corners of one point, so
/// each used point becomes one vertex without per-corner attribute arrays or a
/// merge search. Vertices are numbered in order of first use, as the general
/// path numbers them, so both give the same mesh. Returns false, leaving `mesh`
/// and `triangleCorners` alone, when some corner depends on its face.
bool assemblePerPointInto(const PolygonSoup& soup, const SoupOutput& output, NormalMode mode, std::size_t faceCount,
                          std::vector<std::uint32_t>& triangleCorners, core::SourceLoc loc, std::string_view nodeName,
                          core::DiagnosticSink& sink, MeshData& mesh) {
    const std::size_t cornerCount = soup.faceStart[faceCount];
    const bool explicitNormals = !soup.cornerNormal.empty() || soup.normalsByPoint;
    const std::size_t setCount = soup.texCoordSets.empty() ? 0 : output.texCoordSets;
    const bool withColors = output.colors && (!soup.cornerColor.empty() || soup.colorsByPoint);
    const bool explicitTangents = !soup.cornerTangent.empty() || soup.tangentsByPoint;
    bool withTangents = explicitTangents;
    if (output.normals &&
        (explicitNormals ? !soup.normalsByPoint && !indexedByPoint(soup.cornerNormal, soup, cornerCount)
                         : mode != NormalMode::Smooth))
        return false;
    for (std::size_t s = 0; s < setCount; ++s)
        if (!soup.texCoordSets[std::min(s, soup.texCoordSets.size() - 1)].byPoint) return false;
    if (withColors && !soup.colorsByPoint && !indexedByPoint(soup.cornerColor, soup, cornerCount)) return false;
    if (withTangents && !soup.tangentsByPoint && !indexedByPoint(soup.cornerTangent, soup, cornerCount)) return false;

    constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> vertexOfPoint(soup.points.size(), kNone);
    std::vector<std::uint32_t> vertexPoint;
    vertexPoint.reserve(soup.points.size());
    for (std::size_t f = 0; f < faceCount; ++f) {
        if (soup.faceStart[f + 1] - soup.faceStart[f] < 3) continue;
        for (std::uint32_t c = soup.faceStart[f]; c < soup.faceStart[f + 1]; ++c) {
            const std::uint32_t p = soup.cornerPoint[c];
            if (vertexOfPoint[p] != kNone) continue;
            vertexOfPoint[p] = static_cast<std::uint32_t>(vertexPoint.size());
            vertexPoint.push_back(p);
        }
    }
    const std::size_t vertexCount = vertexPoint.size();

    // Threads own ranges of vertices and write only those (parallel.h).
    const std::size_t parts = partCount(cornerCount);
    std::vector<glm::vec3> normals;
    if (output.normals) {
        resizeForWriting(normals, vertexCount);
        std::atomic<bool> lacking{false};
        if (explicitNormals) {
            parallelRanges(vertexCount, parts, [&](std::size_t, std::size_t begin, std::size_t end) {
                for (std::size_t v = begin; v < end; ++v) {
                    const std::uint32_t p = vertexPoint[v];
                    const glm::vec3 n = p < soup.normals.size() ? soup.normals[p] : glm::vec3{0.0f};
                    normals[v] = isFinite(n) ? normalizeOr(n, glm::vec3{0.0f}) : glm::vec3{0.0f};
                    // A missing normal falls back to the corner's face normal: not per point.
                    if (normals[v] == glm::vec3{0.0f}) lacking = true;
                }
            });
        } else {
            const float orientation = soup.ccw ? 1.0f : -1.0f;
            const std::span<const glm::vec3> points{soup.points};
            // Every thread visits the faces in order and adds to the vertices it owns, so each
            // sum is added up in the serial order; a face at a range border is computed twice.
            parallelRanges(vertexCount, parts, [&](std::size_t, std::size_t begin, std::size_t end) {
                const auto low = static_cast<std::uint32_t>(begin), width = static_cast<std::uint32_t>(end - begin);
                std::vector<float> angles;
                for (std::size_t f = 0; f < faceCount; ++f) {
                    const std::uint32_t start = soup.faceStart[f];
                    const std::uint32_t count = soup.faceStart[f + 1] - start;
                    if (count < 3) continue;
                    const std::span<const std::uint32_t> corners = std::span{soup.cornerPoint}.subspan(start, count);
                    bool owned = false;
                    for (std::uint32_t p : corners) owned |= vertexOfPoint[p] - low < width;
                    if (!owned) continue;
                    const glm::vec3 n = unitFaceNormal(points, corners, orientation);
                    if (n == glm::vec3{0.0f}) continue;
                    angles.resize(count);
                    cornerAnglesInto(points, corners, angles.data());
                    for (std::uint32_t k = 0; k < count; ++k) {
                        const std::uint32_t v = vertexOfPoint[corners[k]];
                        if (v - low < width) normals[v] += angles[k] * n;
                    }
                }
                for (std::size_t v = begin; v < end; ++v) {
                    normals[v] = normalizeOr(normals[v], glm::vec3{0.0f});
                    // No direction at the point: the general path falls back per face.
                    if (normals[v] == glm::vec3{0.0f}) lacking = true;
                }
            });
        }
        if (lacking) return false;
    }

    // Explicit tangents count only when every used point has one.
    for (std::size_t v = 0; v < vertexCount && withTangents; ++v)
        withTangents = vertexPoint[v] < soup.tangents.size() && isFinite(soup.tangents[vertexPoint[v]]);

    resizeForWriting(mesh.positions, vertexCount);
    mesh.normals = std::move(normals);
    mesh.texCoords.assign(setCount, {});
    for (std::vector<glm::vec2>& out : mesh.texCoords) resizeForWriting(out, vertexCount);
    std::vector<std::uint8_t> missingInSet(setCount * parts, 0);  // per set and part
    parallelRanges(vertexCount, parts, [&](std::size_t part, std::size_t begin, std::size_t end) {
        for (std::size_t v = begin; v < end; ++v) mesh.positions[v] = soup.points[vertexPoint[v]];
        for (std::size_t s = 0; s < setCount; ++s) {
            const std::span<const glm::vec2> values = soup.texCoordSets[std::min(s, soup.texCoordSets.size() - 1)].values;
            std::vector<glm::vec2>& out = mesh.texCoords[s];
            bool missing = false;
            for (std::size_t v = begin; v < end; ++v) {
                const std::uint32_t p = vertexPoint[v];
                const bool valid = p < values.size() && isFinite(values[p]);
                out[v] = valid ? values[p] : glm::vec2{0.0f};
                missing |= !valid;
            }
            missingInSet[s * parts + part] = missing;
        }
    });
    std::vector<std::size_t> missingTexCoords(setCount, 0);
    for (std::size_t s = 0; s < setCount; ++s) {
        const auto first = missingInSet.begin() + static_cast<std::ptrdiff_t>(s * parts);
        if (std::find(first, first + static_cast<std::ptrdiff_t>(parts), std::uint8_t{1}) != first + static_cast<std::ptrdiff_t>(parts))
            missingTexCoords[s] = cornersWithoutValue(soup, cornerCount,
                                                      soup.texCoordSets[std::min(s, soup.texCoordSets.size() - 1)].values);
    }
    std::size_t missingColors = 0;
    if (withColors) {
        mesh.colors.resize(vertexCount);
        bool missing = false;
        for (std::size_t v = 0; v < vertexCount; ++v) {
            const std::uint32_t p = vertexPoint[v];
            const bool valid = p < soup.colors.size() && isFinite(soup.colors[p]);
            mesh.colors[v] = valid ? soup.colors[p] : glm::vec4{1.0f};
            missing |= !valid;
        }
        if (missing) missingColors = cornersWithoutValue(soup, cornerCount, soup.colors);
    }
    if (withTangents) {
        mesh.tangents.resize(vertexCount);
        for (std::size_t v = 0; v < vertexCount; ++v) {
            const glm::vec4 t = soup.tangents[vertexPoint[v]];
            glm::vec3 direction = normalizeOr(glm::vec3{t}, glm::vec3{0.0f});
            if (direction == glm::vec3{0.0f}) direction = glm::vec3{1.0f, 0.0f, 0.0f};
            mesh.tangents[v] = glm::vec4{direction, t.w < 0.0f ? -1.0f : 1.0f};
        }
    }
    parallelRanges(triangleCorners.size(), partCount(triangleCorners.size()),
                   [&](std::size_t, std::size_t begin, std::size_t end) {
                       for (std::size_t i = begin; i < end; ++i)
                           triangleCorners[i] = vertexOfPoint[soup.cornerPoint[triangleCorners[i]]];
                   });
    mesh.indices = std::move(triangleCorners);

    reportMissing(sink, loc, nodeName, missingColors, "'color' value", soup.colors.size(), "white is used");
    for (std::size_t s = 0; s < setCount; ++s)
        reportMissing(sink, loc, nodeName, missingTexCoords[s], texCoordWhat(s, setCount),
                      soup.texCoordSets[std::min(s, soup.texCoordSets.size() - 1)].values.size(), "(0, 0) is used");
    if (explicitTangents && !withTangents)
        reportMissing(sink, loc, nodeName, cornersWithoutValue(soup, cornerCount, soup.tangents), "'tangent' vector",
                      soup.tangents.size(), "the 'Tangent' node is ignored and tangents are generated");
    return true;
}

/// Fills the sets generated from normals (SPHERE-LOCAL). Corners are merged on their
/// normals already, so each vertex's value is that of all its corners.
void generateFromNormalsInto(const PolygonSoup& soup, MeshData& mesh) {
    for (std::size_t s = 0; s < mesh.texCoords.size(); ++s) {
        if (!soup.texCoordSets[std::min(s, soup.texCoordSets.size() - 1)].fromNormals) continue;
        for (std::size_t v = 0; v < mesh.texCoords[s].size(); ++v)
            mesh.texCoords[s][v] = glm::vec2{0.5f} + 0.5f * glm::vec2{mesh.normals[v]};
    }
}

}  // namespace

void PolygonSoup::reserveCorners(std::size_t corners) {
    cornerPoint.reserve(corners);
    core::adviseHugePages(cornerPoint.data(), corners * sizeof(std::uint32_t));
    faceStart.reserve(corners / 3 + 2);
    core::adviseHugePages(faceStart.data(), (corners / 3 + 2) * sizeof(std::uint32_t));
}

MeshData assembleSoup(const PolygonSoup& soup, const SoupOutput& output, core::SourceLoc loc,
                      std::string_view nodeName, core::DiagnosticSink& sink) {
    MeshData mesh;
    mesh.solid = soup.solid;
    const std::span<const glm::vec3> points{soup.points};

    // Triangulate, face by face, up to the per-shape limit.
    std::size_t faceCount = soup.faceCount();
    std::vector<std::uint32_t> triangleCorners = triangulatedCorners(soup, faceCount, loc, nodeName, sink);
    const std::size_t cornerCount = soup.faceStart[faceCount];
    if (!soup.ccw) {
        for (std::size_t t = 0; t + 2 < triangleCorners.size(); t += 3) std::swap(triangleCorners[t + 1], triangleCorners[t + 2]);
    }
    const NormalMode mode = soup.normalMode == NormalMode::Crease && !(soup.creaseAngle > 0.0f)
                                ? NormalMode::Flat
                                : soup.normalMode == NormalMode::Crease && soup.creaseAngle >= std::numbers::pi_v<float>
                                      ? NormalMode::Smooth
                                      : soup.normalMode;
    if (assemblePerPointInto(soup, output, mode, faceCount, triangleCorners, loc, nodeName, sink, mesh)) {
        if (output.normals) generateFromNormalsInto(soup, mesh);
        return mesh;
    }

    // Attributes indexed by point keep no corner list; this path reads lists.
    std::vector<std::int32_t> pointIndices;
    const auto cornerList = [&](const std::vector<std::int32_t>& list, bool byPoint) -> const std::vector<std::int32_t>& {
        if (!byPoint) return list;
        if (pointIndices.empty()) pointIndices.assign(soup.cornerPoint.begin(), soup.cornerPoint.end());
        return pointIndices;
    };
    const std::vector<std::int32_t>& cornerNormal = cornerList(soup.cornerNormal, soup.normalsByPoint);
    const std::vector<std::int32_t>& cornerTangent = cornerList(soup.cornerTangent, soup.tangentsByPoint);
    const std::vector<std::int32_t>& cornerColor = cornerList(soup.cornerColor, soup.colorsByPoint);

    // Normals per corner.
    std::vector<glm::vec3> cornerNormals;
    Missing missingNormals;
    if (output.normals) {
        const bool explicitNormals = !cornerNormal.empty();
        // With a complete, valid Normal node nothing needs computing.
        bool needComputed = !explicitNormals;
        for (std::size_t c = 0; c < cornerCount && !needComputed; ++c) {
            glm::vec3 n{0.0f};
            needComputed = !lookUp(soup.normals, cornerNormal, c, n) || !isFinite(n) || n == glm::vec3{0.0f};
        }
        std::vector<glm::vec3> faceNormal(needComputed ? faceCount : 0);
        std::vector<std::uint32_t> cornerFace(needComputed ? cornerCount : 0);
        const float orientation = soup.ccw ? 1.0f : -1.0f;
        for (std::size_t f = 0; f < faceNormal.size(); ++f) {
            const std::uint32_t start = soup.faceStart[f];
            const std::uint32_t count = soup.faceStart[f + 1] - start;
            faceNormal[f] = unitFaceNormal(points, std::span{soup.cornerPoint}.subspan(start, count), orientation);
            for (std::uint32_t c = start; c < start + count; ++c) cornerFace[c] = static_cast<std::uint32_t>(f);
        }
        const bool needSmooth = needComputed && mode != NormalMode::Flat;
        std::vector<float> cornerAngle;
        std::vector<glm::vec3> pointSum;
        std::vector<std::uint32_t> pointStart, pointCorners;
        if (needSmooth) {
            cornerAngle.resize(cornerCount);
            for (std::size_t f = 0; f < faceCount; ++f) {
                const std::uint32_t start = soup.faceStart[f];
                const std::uint32_t count = soup.faceStart[f + 1] - start;
                cornerAnglesInto(points, std::span{soup.cornerPoint}.subspan(start, count), &cornerAngle[start]);
            }
            if (mode == NormalMode::Smooth) {
                pointSum.assign(points.size(), glm::vec3{0.0f});
                for (std::size_t c = 0; c < cornerCount; ++c)
                    pointSum[soup.cornerPoint[c]] += cornerAngle[c] * faceNormal[cornerFace[c]];
            } else {
                // Corners of each point, so a corner can look at its neighbours' faces.
                pointStart.assign(points.size() + 1, 0);
                for (std::size_t c = 0; c < cornerCount; ++c) ++pointStart[soup.cornerPoint[c] + 1];
                for (std::size_t p = 0; p < points.size(); ++p) pointStart[p + 1] += pointStart[p];
                pointCorners.resize(cornerCount);
                std::vector<std::uint32_t> fill(pointStart.begin(), pointStart.end() - 1);
                for (std::size_t c = 0; c < cornerCount; ++c)
                    pointCorners[fill[soup.cornerPoint[c]]++] = static_cast<std::uint32_t>(c);
            }
        }
        const float cosCrease = std::cos(soup.creaseAngle);
        cornerNormals.resize(cornerCount);
        for (std::size_t c = 0; c < cornerCount; ++c) {
            if (explicitNormals) {
                glm::vec3 n{0.0f};
                if (lookUp(soup.normals, cornerNormal, c, n) && isFinite(n)) {
                    const glm::vec3 unit = normalizeOr(n, glm::vec3{0.0f});
                    if (unit != glm::vec3{0.0f}) {
                        cornerNormals[c] = unit;
                        continue;
                    }
                }
                missingNormals.add();
            }
            const glm::vec3 own = faceNormal[cornerFace[c]];
            const glm::vec3 fallback = own != glm::vec3{0.0f} ? own : kFallbackNormal;
            if (mode == NormalMode::Flat) {
                cornerNormals[c] = fallback;
            } else if (mode == NormalMode::Smooth) {
                cornerNormals[c] = normalizeOr(pointSum[soup.cornerPoint[c]], fallback);
            } else {
                const std::uint32_t p = soup.cornerPoint[c];
                glm::vec3 sum{0.0f};
                for (std::uint32_t k = pointStart[p]; k < pointStart[p + 1]; ++k) {
                    const std::uint32_t other = pointCorners[k];
                    const glm::vec3 n = faceNormal[cornerFace[other]];
                    // A degenerate own face takes every neighbour: it has no crease to respect.
                    if (own == glm::vec3{0.0f} || glm::dot(own, n) >= cosCrease) sum += cornerAngle[other] * n;
                }
                cornerNormals[c] = normalizeOr(sum, fallback);
            }
        }
    }

    // Pack each corner's attributes, then merge corners of the same point whose
    // attributes are bitwise equal.
    const bool withColors = output.colors && !cornerColor.empty();
    bool withTangents = !cornerTangent.empty();
    Missing missingTangents, missingColors;
    if (withTangents) {
        for (std::size_t c = 0; c < cornerCount; ++c) {
            glm::vec4 t{0.0f};
            if (!lookUp(soup.tangents, cornerTangent, c, t) || !isFinite(t)) missingTangents.add();
        }
        if (missingTangents.count > 0) withTangents = false;
    }
    const std::size_t setCount = soup.texCoordSets.empty() ? 0 : output.texCoordSets;
    std::vector<Missing> missingTexCoords(setCount);
    const std::size_t stride = (output.normals ? 3 : 0) + 2 * setCount + (withColors ? 4 : 0) + (withTangents ? 4 : 0);
    std::vector<float> packed(cornerCount * stride);
    for (std::size_t c = 0; c < cornerCount; ++c) {
        float* out = packed.data() + c * stride;
        if (output.normals) {
            std::memcpy(out, &cornerNormals[c], sizeof(glm::vec3));
            out += 3;
        }
        for (std::size_t s = 0; s < setCount; ++s) {
            const TexCoordSet& source = soup.texCoordSets[std::min(s, soup.texCoordSets.size() - 1)];
            glm::vec2 uv{0.0f};
            const bool found = source.byPoint ? soup.cornerPoint[c] < source.values.size()
                                              : lookUp(source.values, soup.cornerTexCoord, c, uv);
            if (source.byPoint && found) uv = source.values[soup.cornerPoint[c]];
            if (!found || !isFinite(uv)) {
                missingTexCoords[s].add();
                uv = glm::vec2{0.0f};
            }
            std::memcpy(out, &uv, sizeof(uv));
            out += 2;
        }
        if (withColors) {
            glm::vec4 color{1.0f};
            if (!lookUp(soup.colors, cornerColor, c, color) || !isFinite(color)) {
                missingColors.add();
                color = glm::vec4{1.0f};
            }
            std::memcpy(out, &color, sizeof(color));
            out += 4;
        }
        if (withTangents) {
            glm::vec4 t{1.0f, 0.0f, 0.0f, 1.0f};
            lookUp(soup.tangents, cornerTangent, c, t);
            glm::vec3 direction = normalizeOr(glm::vec3{t}, glm::vec3{0.0f});
            if (direction == glm::vec3{0.0f}) direction = glm::vec3{1.0f, 0.0f, 0.0f};
            const glm::vec4 tangent{direction, t.w < 0.0f ? -1.0f : 1.0f};
            std::memcpy(out, &tangent, sizeof(tangent));
        }
    }

    reportMissing(sink, loc, nodeName, missingNormals.count, "'normal' vector", soup.normals.size(),
                  "computed normals are used");
    reportMissing(sink, loc, nodeName, missingColors.count, "'color' value", soup.colors.size(), "white is used");
    for (std::size_t s = 0; s < setCount; ++s)
        reportMissing(sink, loc, nodeName, missingTexCoords[s].count, texCoordWhat(s, setCount),
                      soup.texCoordSets[std::min(s, soup.texCoordSets.size() - 1)].values.size(), "(0, 0) is used");
    reportMissing(sink, loc, nodeName, missingTangents.count, "'tangent' vector", soup.tangents.size(),
                  "the 'Tangent' node is ignored and tangents are generated");

    // Merge: per point, a list of the vertices made so far.
    std::vector<std::int32_t> head(points.size(), -1);
    std::vector<std::int32_t> nextOfVertex;
    std::vector<std::uint32_t> vertexCorner;
    std::vector<std::uint32_t> cornerVertex(cornerCount, 0);
    std::vector<bool> used(cornerCount, false);
    for (std::uint32_t c : triangleCorners) used[c] = true;
    const std::size_t bytes = stride * sizeof(float);
    for (std::size_t c = 0; c < cornerCount; ++c) {
        if (!used[c]) continue;
        const std::uint32_t p = soup.cornerPoint[c];
        std::int32_t v = head[p];
        const float* attributes = packed.data() + c * stride;
        while (v >= 0 && std::memcmp(packed.data() + vertexCorner[static_cast<std::size_t>(v)] * stride, attributes,
                                     bytes) != 0)
            v = nextOfVertex[static_cast<std::size_t>(v)];
        if (v < 0) {
            v = static_cast<std::int32_t>(vertexCorner.size());
            vertexCorner.push_back(static_cast<std::uint32_t>(c));
            nextOfVertex.push_back(head[p]);
            head[p] = v;
        }
        cornerVertex[c] = static_cast<std::uint32_t>(v);
    }

    const std::size_t vertexCount = vertexCorner.size();
    mesh.positions.resize(vertexCount);
    if (output.normals) mesh.normals.resize(vertexCount);
    mesh.texCoords.assign(setCount, std::vector<glm::vec2>(vertexCount));
    if (withColors) mesh.colors.resize(vertexCount);
    if (withTangents) mesh.tangents.resize(vertexCount);
    for (std::size_t v = 0; v < vertexCount; ++v) {
        const std::uint32_t c = vertexCorner[v];
        mesh.positions[v] = points[soup.cornerPoint[c]];
        const float* in = packed.data() + c * stride;
        if (output.normals) {
            std::memcpy(&mesh.normals[v], in, sizeof(glm::vec3));
            in += 3;
        }
        for (std::size_t s = 0; s < setCount; ++s) {
            std::memcpy(&mesh.texCoords[s][v], in, sizeof(glm::vec2));
            in += 2;
        }
        if (withColors) {
            std::memcpy(&mesh.colors[v], in, sizeof(glm::vec4));
            in += 4;
        }
        if (withTangents) std::memcpy(&mesh.tangents[v], in, sizeof(glm::vec4));
    }
    mesh.indices.resize(triangleCorners.size());
    for (std::size_t i = 0; i < triangleCorners.size(); ++i) mesh.indices[i] = cornerVertex[triangleCorners[i]];
    if (output.normals) generateFromNormalsInto(soup, mesh);
    return mesh;
}

}  // namespace bumpview::geometry::detail
