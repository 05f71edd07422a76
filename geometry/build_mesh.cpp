#include "geometry/build_mesh.h"

#include <algorithm>
#include <limits>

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

/// The last guard: whatever arithmetic did, no NaN or infinity leaves buildMesh.
/// Also sets the mesh's bounds. Vertex ranges are checked on several threads.
std::size_t replaceNonFiniteAndBound(MeshData& mesh) {
    const std::size_t vertexCount = mesh.positions.size();
    const std::size_t parts = detail::partCount(vertexCount);
    std::vector<std::size_t> replaced(parts, 0);
    std::vector<glm::vec3> low(parts, glm::vec3{std::numeric_limits<float>::max()});
    std::vector<glm::vec3> high(parts, glm::vec3{std::numeric_limits<float>::lowest()});
    detail::parallelRanges(vertexCount, parts, [&](std::size_t part, std::size_t begin, std::size_t end) {
        auto fix = [&](auto& values, auto fallback) {
            for (std::size_t v = begin; v < end && v < values.size(); ++v) {
                if (!detail::isFinite(values[v])) {
                    values[v] = fallback;
                    ++replaced[part];
                }
            }
        };
        fix(mesh.positions, glm::vec3{0.0f});
        fix(mesh.normals, glm::vec3{0.0f, 0.0f, 1.0f});
        for (auto& set : mesh.texCoords) fix(set, glm::vec2{0.0f});
        fix(mesh.colors, glm::vec4{1.0f});
        fix(mesh.tangents, glm::vec4{1.0f, 0.0f, 0.0f, 1.0f});
        for (std::size_t v = begin; v < end; ++v) {
            low[part] = glm::min(low[part], mesh.positions[v]);
            high[part] = glm::max(high[part], mesh.positions[v]);
        }
    });
    std::size_t total = 0;
    for (std::size_t part = 0; part < parts; ++part) {
        total += replaced[part];
        if (vertexCount == 0) continue;
        mesh.boundsMin = part == 0 ? low[0] : glm::min(mesh.boundsMin, low[part]);
        mesh.boundsMax = part == 0 ? high[0] : glm::max(mesh.boundsMax, high[part]);
    }
    return total;
}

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
    if (requirements.tangents && triangles && mesh.tangents.size() != mesh.positions.size() && !mesh.positions.empty())
        generateTangentsInto(mesh, requirements.tangentSet);
    if (!requirements.tangents || !triangles) mesh.tangents.clear();
    if (!requirements.normals || !triangles) mesh.normals.clear();
    if (!requirements.colors) mesh.colors.clear();
    if (mesh.texCoords.size() > requirements.texCoordSets || !triangles) mesh.texCoords.resize(triangles ? requirements.texCoordSets : 0);

    if (const std::size_t replaced = replaceNonFiniteAndBound(mesh); replaced > 0)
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
