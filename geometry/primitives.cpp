// Box, Sphere, Cone and Cylinder (ISO/IEC 19775-1 §13.3.1, §13.3.2, §13.3.3,
// §13.3.7) with the standard texture mapping of each part. Angles: a point at
// s ∈ [0, 1] around the Y axis sits at (−sin 2πs, y, −cos 2πs) · radius, so s = 0
// is the back (−Z) seam and s grows counter-clockwise seen from above (+Y).

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/shortest_decimal.h"
#include "geometry/build_context.h"
#include "geometry/limits.h"

namespace bumpview::geometry::detail {

namespace {

std::uint32_t clampCount(std::uint32_t value, std::uint32_t low) { return std::clamp(value, low, kMaxSlices); }

glm::vec3 around(float s) {
    const float angle = 2.0f * std::numbers::pi_v<float> * s;
    return {-std::sin(angle), 0.0f, -std::cos(angle)};
}

/// Accumulates vertices; one UV set, copied into every requested set at the end.
struct Builder {
    MeshData mesh;
    std::vector<glm::vec2> uv;
    std::uint32_t add(glm::vec3 position, glm::vec3 normal, glm::vec2 texCoord) {
        mesh.positions.push_back(position);
        mesh.normals.push_back(normal);
        uv.push_back(texCoord);
        return static_cast<std::uint32_t>(mesh.positions.size() - 1);
    }
    void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) { mesh.indices.insert(mesh.indices.end(), {a, b, c}); }
    MeshData finish(const BuildContext& context) {
        mesh.solid = context.field<nodes::SFBool>("solid", true);
        if (!context.normals) mesh.normals.clear();
        mesh.texCoords.assign(context.texCoordSets, uv);
        return std::move(mesh);
    }
};

/// A disc cap at height y facing `up` (+1: +Y, top texture rule; −1: −Y, bottom rule).
void addCap(Builder& b, std::uint32_t slices, float radius, float y, float up) {
    const glm::vec3 normal{0.0f, up, 0.0f};
    const std::uint32_t center = b.add({0.0f, y, 0.0f}, normal, {0.5f, 0.5f});
    const std::uint32_t first = static_cast<std::uint32_t>(b.mesh.positions.size());
    for (std::uint32_t i = 0; i < slices; ++i) {
        const glm::vec3 d = around(float(i) / float(slices));
        // Top: right side up when the top tilts toward +Z (T grows toward −Z);
        // bottom: when it tilts toward −Z (T grows toward +Z).
        b.add(glm::vec3{d.x * radius, y, d.z * radius}, normal, {0.5f + 0.5f * d.x, 0.5f - 0.5f * up * d.z});
    }
    for (std::uint32_t i = 0; i < slices; ++i) {
        const std::uint32_t current = first + i, following = first + (i + 1) % slices;
        if (up > 0.0f) b.triangle(center, current, following);
        else b.triangle(center, following, current);
    }
}

}  // namespace

bool positiveField(const BuildContext& context, const char* field, float value) {
    if (value > 0.0f && std::isfinite(value)) return true;
    context.warning("'" + std::string{field} + "' must be positive and finite, found " + core::shortestDecimal(value) +
                    "; nothing is drawn");
    return false;
}

MeshData buildBox(const BuildContext& context) {
    const glm::vec3 size = context.field<nodes::SFVec3f>("size", glm::vec3{2.0f});
    if (!positiveField(context, "size.x", size.x) || !positiveField(context, "size.y", size.y) ||
        !positiveField(context, "size.z", size.z))
        return {};
    const glm::vec3 half = 0.5f * size;
    // Per face: outward normal, S axis, T axis (S × T = normal). Each face shows
    // the whole texture upright as seen from outside; top with −Z up, bottom with +Z up.
    struct Face {
        glm::vec3 n, s, t;
    };
    constexpr Face kFaces[] = {
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},    // front
        {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},  // back
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},   // right
        {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},   // left
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},   // top
        {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},   // bottom
    };
    Builder b;
    for (const Face& f : kFaces) {
        std::uint32_t corner[4];
        constexpr glm::vec2 kUv[] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        for (int k = 0; k < 4; ++k) {
            const glm::vec2 st = 2.0f * kUv[k] - 1.0f;
            corner[k] = b.add((f.n + st.x * f.s + st.y * f.t) * half, f.n, kUv[k]);
        }
        b.triangle(corner[0], corner[1], corner[2]);
        b.triangle(corner[0], corner[2], corner[3]);
    }
    return b.finish(context);
}

MeshData buildSphere(const BuildContext& context) {
    const float radius = context.field<nodes::SFFloat>("radius", 1.0f);
    if (!positiveField(context, "radius", radius)) return {};
    const std::uint32_t slices = clampCount(context.tessellation.sphereSlices, 3);
    const std::uint32_t stacks = clampCount(context.tessellation.sphereStacks, 2);
    Builder b;
    // Rings 1..stacks-1 (bottom to top) with a seam column at s = 1; each pole
    // gets one vertex per slice so its S can sit mid-slice.
    auto ring = [&](std::uint32_t i, std::uint32_t j) { return (j - 1) * (slices + 1) + i; };
    for (std::uint32_t j = 1; j < stacks; ++j) {
        const float t = float(j) / float(stacks);
        const float polar = std::numbers::pi_v<float> * t;
        const float y = -std::cos(polar), r = std::sin(polar);
        for (std::uint32_t i = 0; i <= slices; ++i) {
            const float s = float(i) / float(slices);
            const glm::vec3 d = around(s);
            const glm::vec3 n{d.x * r, y, d.z * r};
            b.add(n * radius, n, {s, t});
        }
    }
    const std::uint32_t bottom = static_cast<std::uint32_t>(b.mesh.positions.size());
    for (std::uint32_t i = 0; i < slices; ++i)
        b.add({0.0f, -radius, 0.0f}, {0.0f, -1.0f, 0.0f}, {(float(i) + 0.5f) / float(slices), 0.0f});
    const std::uint32_t top = static_cast<std::uint32_t>(b.mesh.positions.size());
    for (std::uint32_t i = 0; i < slices; ++i)
        b.add({0.0f, radius, 0.0f}, {0.0f, 1.0f, 0.0f}, {(float(i) + 0.5f) / float(slices), 1.0f});
    for (std::uint32_t i = 0; i < slices; ++i) {
        b.triangle(bottom + i, ring(i + 1, 1), ring(i, 1));
        for (std::uint32_t j = 1; j + 1 < stacks; ++j) {
            b.triangle(ring(i, j), ring(i + 1, j), ring(i + 1, j + 1));
            b.triangle(ring(i, j), ring(i + 1, j + 1), ring(i, j + 1));
        }
        b.triangle(ring(i, stacks - 1), ring(i + 1, stacks - 1), top + i);
    }
    return b.finish(context);
}

MeshData buildCylinder(const BuildContext& context) {
    const float radius = context.field<nodes::SFFloat>("radius", 1.0f);
    const float height = context.field<nodes::SFFloat>("height", 2.0f);
    if (!positiveField(context, "radius", radius) || !positiveField(context, "height", height)) return {};
    const std::uint32_t slices = clampCount(context.tessellation.circleSlices, 3);
    const float half = 0.5f * height;
    Builder b;
    if (context.field<nodes::SFBool>("side", true)) {
        const std::uint32_t first = static_cast<std::uint32_t>(b.mesh.positions.size());
        for (std::uint32_t i = 0; i <= slices; ++i) {
            const float s = float(i) / float(slices);
            const glm::vec3 d = around(s);
            b.add(glm::vec3{d.x * radius, -half, d.z * radius}, d, {s, 0.0f});
            b.add(glm::vec3{d.x * radius, half, d.z * radius}, d, {s, 1.0f});
        }
        for (std::uint32_t i = 0; i < slices; ++i) {
            const std::uint32_t a = first + 2 * i;  // bottom i; a+1 top i; a+2 bottom i+1; a+3 top i+1
            b.triangle(a, a + 2, a + 3);
            b.triangle(a, a + 3, a + 1);
        }
    }
    if (context.field<nodes::SFBool>("top", true)) addCap(b, slices, radius, half, 1.0f);
    if (context.field<nodes::SFBool>("bottom", true)) addCap(b, slices, radius, -half, -1.0f);
    return b.finish(context);
}

MeshData buildCone(const BuildContext& context) {
    const float radius = context.field<nodes::SFFloat>("bottomRadius", 1.0f);
    const float height = context.field<nodes::SFFloat>("height", 2.0f);
    if (!positiveField(context, "bottomRadius", radius) || !positiveField(context, "height", height)) return {};
    const std::uint32_t slices = clampCount(context.tessellation.circleSlices, 3);
    const std::uint32_t stacks = std::clamp(context.tessellation.coneStacks, 1u, kMaxSlices);
    const float half = 0.5f * height;
    Builder b;
    if (context.field<nodes::SFBool>("side", true)) {
        // Rings 0..stacks-1 from the base up (seam column at s = 1), then one apex
        // vertex per slice with the normal of the slice's middle.
        const std::uint32_t first = static_cast<std::uint32_t>(b.mesh.positions.size());
        auto ring = [&](std::uint32_t i, std::uint32_t k) { return first + k * (slices + 1) + i; };
        auto normalAt = [&](glm::vec3 d) { return glm::normalize(glm::vec3{d.x * height, radius, d.z * height}); };
        for (std::uint32_t k = 0; k < stacks; ++k) {
            const float t = float(k) / float(stacks);
            for (std::uint32_t i = 0; i <= slices; ++i) {
                const float s = float(i) / float(slices);
                const glm::vec3 d = around(s);
                const float r = radius * (1.0f - t);
                b.add(glm::vec3{d.x * r, -half + height * t, d.z * r}, normalAt(d), {s, t});
            }
        }
        const std::uint32_t apex = static_cast<std::uint32_t>(b.mesh.positions.size());
        for (std::uint32_t i = 0; i < slices; ++i) {
            const float s = (float(i) + 0.5f) / float(slices);
            b.add({0.0f, half, 0.0f}, normalAt(around(s)), {s, 1.0f});
        }
        for (std::uint32_t i = 0; i < slices; ++i) {
            for (std::uint32_t k = 0; k + 1 < stacks; ++k) {
                b.triangle(ring(i, k), ring(i + 1, k), ring(i + 1, k + 1));
                b.triangle(ring(i, k), ring(i + 1, k + 1), ring(i, k + 1));
            }
            b.triangle(ring(i, stacks - 1), ring(i + 1, stacks - 1), apex + i);
        }
    }
    if (context.field<nodes::SFBool>("bottom", true)) addCap(b, slices, radius, -half, -1.0f);
    return b.finish(context);
}

}  // namespace bumpview::geometry::detail
