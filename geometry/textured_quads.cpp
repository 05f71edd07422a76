#include "geometry/textured_quads.h"

#include <cmath>

#include <glm/common.hpp>

namespace bumpview::geometry {

MeshData texturedQuadMesh(std::span<const TexturedQuad> quads, const Requirements& requirements, bool solid) {
    MeshData mesh;
    mesh.solid = solid;
    mesh.texCoords.resize(requirements.texCoordSets);
    const glm::vec2 corners[] = {{0.0f, 0.0f}, {1.0f, 0.0f}, {1.0f, 1.0f}, {0.0f, 1.0f}};
    for (const TexturedQuad& quad : quads) {
        const bool finite = std::isfinite(quad.min.x) && std::isfinite(quad.min.y) && std::isfinite(quad.max.x) &&
                            std::isfinite(quad.max.y) && std::isfinite(quad.uvMin.x) && std::isfinite(quad.uvMin.y) &&
                            std::isfinite(quad.uvMax.x) && std::isfinite(quad.uvMax.y);
        if (!finite || !(quad.max.x > quad.min.x && quad.max.y > quad.min.y)) continue;
        const auto base = static_cast<std::uint32_t>(mesh.positions.size());
        for (const glm::vec2& corner : corners) {
            mesh.positions.emplace_back(glm::mix(quad.min, quad.max, corner), 0.0f);
            if (requirements.normals || requirements.tangents) mesh.normals.emplace_back(0.0f, 0.0f, 1.0f);
            if (requirements.tangents) mesh.tangents.emplace_back(1.0f, 0.0f, 0.0f, 1.0f);
            for (auto& set : mesh.texCoords) set.push_back(glm::mix(quad.uvMin, quad.uvMax, corner));
        }
        for (std::uint32_t index : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + index);
        const glm::vec3 low{quad.min, 0.0f};
        const glm::vec3 high{quad.max, 0.0f};
        mesh.boundsMin = base == 0 ? low : glm::min(mesh.boundsMin, low);
        mesh.boundsMax = base == 0 ? high : glm::max(mesh.boundsMax, high);
    }
    return mesh;
}

}  // namespace bumpview::geometry
