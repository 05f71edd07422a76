// ElevationGrid (ISO/IEC 19775-1 §13.3.4) and Extrusion (§13.3.5).

#include <cmath>
#include <limits>

#include <glm/gtc/quaternion.hpp>
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/quaternion.hpp>

#include "geometry/build_context.h"
#include "geometry/limits.h"
#include "geometry/tangents.h"
#include "geometry/vector_math.h"

namespace bumpview::geometry::detail {

namespace {

/// Colour, normal and tangent indices of a grid-like node: per vertex the point,
/// per face the face number (§13.3.4).
void addAttributeIndices(PolygonSoup& soup, bool normals, bool tangents, bool colors, bool normalPerVertex,
                         bool colorPerVertex, std::int32_t point, std::int32_t face) {
    if (normals) soup.cornerNormal.push_back(normalPerVertex ? point : face);
    if (tangents) soup.cornerTangent.push_back(normalPerVertex ? point : face);
    if (colors) soup.cornerColor.push_back(colorPerVertex ? point : face);
}

}  // namespace

MeshData buildElevationGrid(const BuildContext& context) {
    const std::int32_t xDimension = context.field<nodes::SFInt32>("xDimension", 0);
    const std::int32_t zDimension = context.field<nodes::SFInt32>("zDimension", 0);
    if (xDimension == 0 && zDimension == 0) return {};
    if (xDimension < 2 || zDimension < 2) {
        context.warning("'xDimension' and 'zDimension' must be at least 2, found " + std::to_string(xDimension) +
                        " and " + std::to_string(zDimension) + "; nothing is drawn");
        return {};
    }
    const auto nx = static_cast<std::size_t>(xDimension), nz = static_cast<std::size_t>(zDimension);
    if ((nx - 1) * (nz - 1) * 2 > kMaxPrimitivesPerShape) {
        context.error("a " + std::to_string(nx) + " x " + std::to_string(nz) + " grid exceeds the limit of " +
                      std::to_string(kMaxPrimitivesPerShape) + " triangles; nothing is drawn");
        return {};
    }
    const float xSpacing = context.field<nodes::SFFloat>("xSpacing", 1.0f);
    const float zSpacing = context.field<nodes::SFFloat>("zSpacing", 1.0f);
    const nodes::MFFloat& height = context.list<nodes::MFFloat>("height");
    if (height.size() < nx * nz)
        context.warning("'height' has " + std::to_string(height.size()) + " values, expected xDimension * zDimension = " +
                        std::to_string(nx * nz) + "; the missing heights are 0");
    PolygonSoup soup;
    soup.pointStorage.resize(nx * nz);
    std::size_t nonFinite = 0;
    for (std::size_t j = 0; j < nz; ++j) {
        for (std::size_t i = 0; i < nx; ++i) {
            float h = i + j * nx < height.size() ? height[i + j * nx] : 0.0f;
            if (!std::isfinite(h)) {
                ++nonFinite;
                h = 0.0f;
            }
            soup.pointStorage[i + j * nx] = {xSpacing * float(i), h, zSpacing * float(j)};
        }
    }
    soup.points = soup.pointStorage;
    if (nonFinite > 0)
        context.warning(std::to_string(nonFinite) + " 'height' values are not finite; 0 is used instead");
    if (!std::isfinite(xSpacing) || !std::isfinite(zSpacing)) {
        context.warning("'xSpacing' and 'zSpacing' must be finite; nothing is drawn");
        return {};
    }

    const bool normalPerVertex = context.field<nodes::SFBool>("normalPerVertex", true);
    const bool colorPerVertex = context.field<nodes::SFBool>("colorPerVertex", true);
    const nodes::Node* normal = context.normals ? context.child("normal") : nullptr;
    const nodes::Node* tangent = context.requirements.tangents ? context.child("tangent") : nullptr;
    const nodes::Node* color = context.requirements.colors ? context.child("color") : nullptr;
    soup.normals = readNormals(normal);
    soup.tangents = readTangents(tangent);
    soup.colors = readColors(color);
    if (context.texCoordSets > 0) {
        // Default: S from 0 to 1 along +X, T from 0 to 1 along +Z.
        std::vector<glm::vec2> grid(nx * nz);
        for (std::size_t j = 0; j < nz; ++j)
            for (std::size_t i = 0; i < nx; ++i) grid[i + j * nx] = {float(i) / float(nx - 1), float(j) / float(nz - 1)};
        soup.texCoordSets = readTexCoordSets(context, context.child("texCoord"), soup.points, true, [&grid] { return grid; });
        if (soup.texCoordSets.empty()) soup.texCoordSets.emplace_back(std::move(grid), true);
    }
    soup.ccw = context.field<nodes::SFBool>("ccw", true);
    soup.solid = context.field<nodes::SFBool>("solid", true);
    soup.creaseAngle = context.field<nodes::SFFloat>("creaseAngle", 0.0f);
    soup.normalMode = normalPerVertex ? NormalMode::Crease : NormalMode::Flat;

    // Quad (i, j) runs (i, j) → (i, j+1) → (i+1, j+1) → (i+1, j): counter-clockwise seen from +Y.
    for (std::size_t j = 0; j + 1 < nz; ++j) {
        for (std::size_t i = 0; i + 1 < nx; ++i) {
            const auto face = static_cast<std::int32_t>(i + j * (nx - 1));
            const std::size_t corners[4] = {i + j * nx, i + (j + 1) * nx, i + 1 + (j + 1) * nx, i + 1 + j * nx};
            for (std::size_t p : corners) {
                soup.cornerPoint.push_back(static_cast<std::uint32_t>(p));
                addAttributeIndices(soup, normal != nullptr, tangent != nullptr, color != nullptr, normalPerVertex,
                                    colorPerVertex, static_cast<std::int32_t>(p), face);
            }
            soup.endFace();
        }
    }
    return assembleSoup(soup, {context.normals, context.requirements.colors, context.texCoordSets}, context.node.loc(),
                        context.name(), context.sink);
}

namespace {

/// Spine-aligned cross-section planes (§13.3.5.3): per spine point the X, Y, Z axes.
struct Frames {
    std::vector<glm::vec3> x, y, z;
};

Frames spineFrames(const std::vector<glm::vec3>& spine, bool closed) {
    const std::size_t n = spine.size();
    Frames f;
    f.y.resize(n);
    f.z.resize(n, glm::vec3{0.0f});
    for (std::size_t i = 0; i < n; ++i) {
        glm::vec3 previous, next;
        const bool end = i == 0 || i + 1 == n;
        if (closed && end) {
            previous = spine[n - 2];
            next = spine[1];
        } else {
            previous = spine[i == 0 ? 0 : i - 1];
            next = spine[i + 1 == n ? i : i + 1];
        }
        f.y[i] = normalizeOr(next - previous, glm::vec3{0.0f});
        if (!end || closed) f.z[i] = normalizeOr(glm::cross(next - spine[i], previous - spine[i]), glm::vec3{0.0f});
    }
    if (!closed && n > 2) {
        f.z[0] = f.z[1];
        f.z[n - 1] = f.z[n - 2];
    }
    // Coincident spine points: borrow the nearest defined Y (then Z).
    auto fill = [n](std::vector<glm::vec3>& v) {
        std::size_t first = n;
        for (std::size_t i = 0; i < n && first == n; ++i)
            if (v[i] != glm::vec3{0.0f}) first = i;
        if (first == n) return false;
        for (std::size_t i = 0; i < first; ++i) v[i] = v[first];
        for (std::size_t i = first + 1; i < n; ++i)
            if (v[i] == glm::vec3{0.0f}) v[i] = v[i - 1];
        return true;
    };
    if (!fill(f.y)) f.y.assign(n, glm::vec3{0.0f, 1.0f, 0.0f});
    if (!fill(f.z)) {
        // A straight spine: rotate the Y = 0 plane so +Y follows the spine.
        const glm::quat r = glm::rotation(glm::vec3{0.0f, 1.0f, 0.0f}, f.y[0]);
        f.z.assign(n, r * glm::vec3{0.0f, 0.0f, 1.0f});
    }
    for (std::size_t i = 1; i < n; ++i)
        if (glm::dot(f.z[i], f.z[i - 1]) < 0.0f) f.z[i] = -f.z[i];
    f.x.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        f.z[i] = normalizeOr(f.z[i] - f.y[i] * glm::dot(f.y[i], f.z[i]), perpendicularTangent(f.y[i]));
        f.x[i] = glm::cross(f.y[i], f.z[i]);
    }
    return f;
}

}  // namespace

MeshData buildExtrusion(const BuildContext& context) {
    const nodes::MFVec3f& spine = context.list<nodes::MFVec3f>("spine");
    const nodes::MFVec2f& crossSection = context.list<nodes::MFVec2f>("crossSection");
    if (spine.size() < 2 || crossSection.size() < 2) {
        if (!spine.empty() && !crossSection.empty())
            context.warning("needs at least 2 'spine' and 2 'crossSection' points, found " +
                            std::to_string(spine.size()) + " and " + std::to_string(crossSection.size()) +
                            "; nothing is drawn");
        return {};
    }
    for (const glm::vec3& p : spine)
        if (!isFinite(p)) {
            context.warning("'spine' has non-finite points; nothing is drawn");
            return {};
        }
    for (const glm::vec2& p : crossSection)
        if (!isFinite(p)) {
            context.warning("'crossSection' has non-finite points; nothing is drawn");
            return {};
        }
    const std::size_t ns = spine.size(), nc = crossSection.size();
    if ((ns - 1) * (nc - 1) * 2 + 2 * nc > kMaxPrimitivesPerShape) {
        context.error(std::to_string(ns) + " spine by " + std::to_string(nc) +
                      " cross-section points exceed the limit of " + std::to_string(kMaxPrimitivesPerShape) +
                      " triangles; nothing is drawn");
        return {};
    }
    const bool closedSpine = ns > 2 && spine.front() == spine.back();
    const bool closedSection = nc > 2 && crossSection.front() == crossSection.back();

    auto perSpine = [&](const char* field, auto values, auto fallback) {
        if (values.size() > 1 && values.size() < ns)
            context.warning("'" + std::string{field} + "' has " + std::to_string(values.size()) + " values but the spine has " +
                            std::to_string(ns) + " points; the last value is repeated");
        if (values.empty()) values.push_back(fallback);
        values.resize(ns, values.back());
        return values;
    };
    const std::vector<glm::vec2> scale = perSpine("scale", context.list<nodes::MFVec2f>("scale"), glm::vec2{1.0f});
    const std::vector<nodes::Rotation> orientation =
        perSpine("orientation", context.list<nodes::MFRotation>("orientation"), nodes::Rotation{});

    const Frames frames = spineFrames(spine, closedSpine);
    PolygonSoup soup;
    soup.pointStorage.resize(ns * nc);
    for (std::size_t i = 0; i < ns; ++i) {
        const nodes::Rotation& o = orientation[i];
        const glm::vec3 axis = normalizeOr(o.axis, glm::vec3{0.0f});
        const glm::mat3 rotate =
            axis == glm::vec3{0.0f} || !std::isfinite(o.angle) ? glm::mat3{1.0f} : glm::mat3_cast(glm::angleAxis(o.angle, axis));
        const glm::mat3 plane{frames.x[i], frames.y[i], frames.z[i]};
        for (std::size_t j = 0; j < nc; ++j) {
            const glm::vec3 local{crossSection[j].x * scale[i].x, 0.0f, crossSection[j].y * scale[i].y};
            soup.pointStorage[i * nc + j] = spine[i] + plane * (rotate * local);
        }
    }
    soup.points = soup.pointStorage;
    // A closed spine or cross-section shares its seam points, so smoothing crosses the seam.
    auto point = [&](std::size_t i, std::size_t j) {
        if (closedSpine && i == ns - 1) i = 0;
        if (closedSection && j == nc - 1) j = 0;
        return static_cast<std::uint32_t>(i * nc + j);
    };

    // Texture coordinates: S along the cross-section, T along the spine, both by
    // accumulated length; caps: the cross-section's bounding box, uniformly scaled.
    std::vector<glm::vec2> texCoords;
    const bool withTexCoords = context.texCoordSets > 0;
    if (withTexCoords) {
        std::vector<float> s(nc, 0.0f), t(ns, 0.0f);
        for (std::size_t j = 1; j < nc; ++j) s[j] = s[j - 1] + glm::length(crossSection[j] - crossSection[j - 1]);
        for (std::size_t i = 1; i < ns; ++i) t[i] = t[i - 1] + glm::length(spine[i] - spine[i - 1]);
        for (std::size_t j = 0; j < nc; ++j) s[j] = s.back() > 0.0f ? s[j] / s.back() : float(j) / float(nc - 1);
        for (std::size_t i = 0; i < ns; ++i) t[i] = t.back() > 0.0f ? t[i] / t.back() : float(i) / float(ns - 1);
        texCoords.resize(ns * nc);
        for (std::size_t i = 0; i < ns; ++i)
            for (std::size_t j = 0; j < nc; ++j) texCoords[i * nc + j] = {s[j], t[i]};
        glm::vec2 low{std::numeric_limits<float>::max()}, high{std::numeric_limits<float>::lowest()};
        for (const glm::vec2& c : crossSection) {
            low = glm::min(low, c);
            high = glm::max(high, c);
        }
        const float size = std::max(high.x - low.x, high.y - low.y);
        for (const glm::vec2& c : crossSection) texCoords.push_back(size > 0.0f ? (c - low) / size : glm::vec2{0.0f});
        soup.texCoordSets.emplace_back(std::move(texCoords), false);
    }

    for (std::size_t i = 0; i + 1 < ns; ++i) {
        for (std::size_t j = 0; j + 1 < nc; ++j) {
            const std::size_t corners[4][2] = {{i, j}, {i, j + 1}, {i + 1, j + 1}, {i + 1, j}};
            for (const auto& c : corners) {
                soup.cornerPoint.push_back(point(c[0], c[1]));
                if (withTexCoords) soup.cornerTexCoord.push_back(static_cast<std::int32_t>(c[0] * nc + c[1]));
            }
            soup.endFace();
        }
    }
    // Caps (not on a closed spine, where they would be inside the tube).
    const std::size_t capCorners = closedSection ? nc - 1 : nc;
    const auto capTexCoord = [&](std::size_t j) { return static_cast<std::int32_t>(ns * nc + j); };
    if (!closedSpine && capCorners >= 3) {
        if (context.field<nodes::SFBool>("beginCap", true)) {
            for (std::size_t k = capCorners; k-- > 0;) {
                soup.cornerPoint.push_back(point(0, k));
                if (withTexCoords) soup.cornerTexCoord.push_back(capTexCoord(k));
            }
            soup.endFace();
        }
        if (context.field<nodes::SFBool>("endCap", true)) {
            for (std::size_t k = 0; k < capCorners; ++k) {
                soup.cornerPoint.push_back(point(ns - 1, k));
                if (withTexCoords) soup.cornerTexCoord.push_back(capTexCoord(k));
            }
            soup.endFace();
        }
    }
    soup.ccw = context.field<nodes::SFBool>("ccw", true);
    soup.solid = context.field<nodes::SFBool>("solid", true);
    soup.convex = context.field<nodes::SFBool>("convex", true);
    soup.creaseAngle = context.field<nodes::SFFloat>("creaseAngle", 0.0f);
    soup.normalMode = NormalMode::Crease;
    return assembleSoup(soup, {context.normals, false, context.texCoordSets}, context.node.loc(), context.name(),
                        context.sink);
}

}  // namespace bumpview::geometry::detail
