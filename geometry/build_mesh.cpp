#include "geometry/build_mesh.h"

#include <algorithm>
#include <limits>
#include <optional>

#include "geometry/build_context.h"
#include "geometry/limits.h"
#include "geometry/parallel.h"
#include "geometry/subdivide.h"
#include "geometry/tangents.h"
#include "geometry/vector_math.h"

namespace bumpview::geometry {

namespace {

using Builder = MeshData (*)(const detail::BuildContext&);

struct Entry {
    std::string_view type;
    Builder build;
};

constexpr Entry kBuilders[] = {
    {"Box", detail::buildBox},
    {"Sphere", detail::buildSphere},
    {"Cone", detail::buildCone},
    {"Cylinder", detail::buildCylinder},
    {"IndexedFaceSet", detail::buildIndexedFaceSet},
    {"TriangleSet", detail::buildComposedSet},
    {"TriangleFanSet", detail::buildComposedSet},
    {"TriangleStripSet", detail::buildComposedSet},
    {"IndexedTriangleSet", detail::buildComposedSet},
    {"IndexedTriangleFanSet", detail::buildComposedSet},
    {"IndexedTriangleStripSet", detail::buildComposedSet},
    {"QuadSet", detail::buildComposedSet},
    {"IndexedQuadSet", detail::buildComposedSet},
    {"ElevationGrid", detail::buildElevationGrid},
    {"Extrusion", detail::buildExtrusion},
    {"LineSet", detail::buildLineSet},
    {"IndexedLineSet", detail::buildIndexedLineSet},
    {"PointSet", detail::buildPointSet},
    {"Teapot", detail::buildTeapot},
};

Builder findBuilder(std::string_view type) {
    for (const Entry& e : kBuilders)
        if (e.type == type) return e.build;
    return nullptr;
}

glm::vec2 transformed(const glm::mat3& m, glm::vec2 uv) {
    const glm::vec3 r = m * glm::vec3{uv, 1.0f};
    return {r.x, r.y};
}

/// The last guard: whatever arithmetic did, no NaN or infinity leaves buildMesh. Also
/// finds the mesh's bounds. Vertex ranges are checked on several threads, each range's
/// sums kept apart so the result does not depend on the threads; `parts` bounds the
/// number of ranges. Only the arrays buildMesh keeps are checked (`keep*`).
class FiniteGuard {
public:
    FiniteGuard(MeshData& mesh, std::size_t parts, bool keepNormals, std::size_t keepTexCoordSets, bool keepColors)
        : mesh_{mesh}, replaced_(parts, 0), low_(parts, glm::vec3{std::numeric_limits<float>::max()}),
          high_(parts, glm::vec3{std::numeric_limits<float>::lowest()}), keepNormals_{keepNormals},
          keepTexCoordSets_{keepTexCoordSets}, keepColors_{keepColors} {}

    void check(std::size_t part, std::size_t begin, std::size_t end) {
        // Counts and bounds in locals: stores to the members could alias the arrays, which
        // kept GCC from holding them in registers.
        std::size_t replaced = 0;
        auto fix = [&](auto& values, auto fallback) {
            auto* data = values.data();
            const std::size_t stop = std::min(end, values.size());
            for (std::size_t v = begin; v < stop; ++v) {
                if (!detail::isFinite(data[v])) {
                    data[v] = fallback;
                    ++replaced;
                }
            }
        };
        fix(mesh_.positions, glm::vec3{0.0f});
        if (keepNormals_) fix(mesh_.normals, glm::vec3{0.0f, 0.0f, 1.0f});
        for (std::size_t set = 0; set < mesh_.texCoords.size() && set < keepTexCoordSets_; ++set)
            fix(mesh_.texCoords[set], glm::vec2{0.0f});
        if (keepColors_) fix(mesh_.colors, glm::vec4{1.0f});
        fix(mesh_.tangents, glm::vec4{1.0f, 0.0f, 0.0f, 1.0f});
        glm::vec3 low = low_[part], high = high_[part];
        const glm::vec3* positions = mesh_.positions.data();
        for (std::size_t v = begin; v < end; ++v) {
            low = glm::min(low, positions[v]);
            high = glm::max(high, positions[v]);
        }
        low_[part] = low;
        high_[part] = high;
        replaced_[part] += replaced;
    }

    /// Sets the bounds; returns how many values were replaced.
    std::size_t finish() {
        std::size_t total = 0;
        for (std::size_t part = 0; part < replaced_.size(); ++part) {
            total += replaced_[part];
            if (mesh_.positions.empty()) continue;
            mesh_.boundsMin = part == 0 ? low_[0] : glm::min(mesh_.boundsMin, low_[part]);
            mesh_.boundsMax = part == 0 ? high_[0] : glm::max(mesh_.boundsMax, high_[part]);
        }
        return total;
    }

private:
    MeshData& mesh_;
    std::vector<std::size_t> replaced_;
    std::vector<glm::vec3> low_, high_;
    bool keepNormals_;
    std::size_t keepTexCoordSets_;
    bool keepColors_;
};

}  // namespace

bool isSupportedGeometry(std::string_view typeName) { return findBuilder(typeName) != nullptr; }

MeshData buildMesh(const nodes::Node& geometry, const Requirements& requirements, core::DiagnosticSink& sink,
                   const Tessellation& tessellation) {
    const nodes::Node* node = geometry.effective();
    if (node == nullptr) return {};
    const Builder build = findBuilder(node->type().name());
    if (build == nullptr) {
        sink.warning(node->loc(), "geometry node '" + node->type().name() + "' is not supported; nothing is drawn");
        return {};
    }
    detail::BuildContext context{*node, requirements, sink, tessellation};
    context.normals = requirements.normals || requirements.tangents;
    context.texCoordSets = requirements.texCoordSets;
    if (requirements.tangents) context.texCoordSets = std::max<std::size_t>(context.texCoordSets, requirements.tangentSet + 1u);
    if (context.texCoordSets > 0 && detail::generatesFromNormals(context.child("texCoord"))) context.normals = true;
    MeshData mesh = build(context);

    const bool triangles = mesh.primitive == Primitive::Triangles;
    for (std::size_t set = 0; set < mesh.texCoords.size() && set < requirements.texCoordTransforms.size(); ++set) {
        const glm::mat3& m = requirements.texCoordTransforms[set];
        if (m == glm::mat3{1.0f}) continue;
        for (glm::vec2& uv : mesh.texCoords[set]) uv = transformed(m, uv);
    }
    const bool keepNormals = requirements.normals && triangles;
    const std::size_t keepTexCoordSets = triangles ? requirements.texCoordSets : 0;
    std::optional<FiniteGuard> guard;
    if (requirements.tangents && triangles && mesh.tangents.size() != mesh.positions.size() && !mesh.positions.empty()) {
        // Split vertices at most double the count, so this many parts cover the final pass's.
        guard.emplace(mesh, detail::partCount(2 * mesh.positions.size()), keepNormals, keepTexCoordSets,
                      requirements.colors);
        generateTangentsInto(mesh, requirements.tangentSet,
                             [&](std::size_t part, std::size_t begin, std::size_t end) { guard->check(part, begin, end); });
    }
    if (!requirements.tangents || !triangles) mesh.tangents.clear();
    if (!keepNormals) mesh.normals.clear();
    if (!requirements.colors) mesh.colors.clear();
    if (mesh.texCoords.size() > keepTexCoordSets || !triangles) mesh.texCoords.resize(keepTexCoordSets);
    if (!guard) {
        const std::size_t vertexCount = mesh.positions.size();
        const std::size_t parts = detail::partCount(vertexCount);
        guard.emplace(mesh, parts, keepNormals, keepTexCoordSets, requirements.colors);
        detail::parallelRanges(vertexCount, parts,
                               [&](std::size_t part, std::size_t begin, std::size_t end) { guard->check(part, begin, end); });
    }

    if (const std::size_t replaced = guard->finish(); replaced > 0)
        sink.warning(node->loc(), "'" + node->type().name() + "': " + std::to_string(replaced) +
                                      " vertex values overflowed to non-finite numbers and were replaced");
    // Subdivided points interpolate the triangles' corners, so the bounds computed above hold.
    if (requirements.maxPatchTexCoordLength > 0.0f) {
        scaleTangentsByTexCoordDensityInto(mesh, requirements.tangentSet);
        subdivideForTexCoordLengthInto(mesh, requirements.tangentSet, requirements.maxPatchTexCoordLength,
                                       kMaxSubdividedTriangles);
    }
    return mesh;
}

}  // namespace bumpview::geometry
