// What MeshCache puts into the index buffer: large triangle meshes in bands
// (spec/rendering.md "Triangle order"), small ones as the geometry stage built them.
#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "geometry/triangle_order.h"
#include "gl_test_context.h"
#include "nodes/node.h"
#include "nodes/node_type.h"
#include "renderer/internal/gl.h"
#include "renderer/internal/mesh_cache.h"

namespace bumpview::testing {
namespace {

// A grid of `quads` x `quads` quads in the XY plane, listed row by row.
geometry::MeshData rowOrderGrid(std::uint32_t quads) {
    geometry::MeshData mesh;
    for (std::uint32_t j = 0; j <= quads; ++j)
        for (std::uint32_t i = 0; i <= quads; ++i) {
            mesh.positions.emplace_back(static_cast<float>(i), static_cast<float>(j), 0.0f);
            mesh.normals.emplace_back(0.0f, 0.0f, 1.0f);
        }
    const std::uint32_t side = quads + 1;
    for (std::uint32_t j = 0; j < quads; ++j)
        for (std::uint32_t i = 0; i < quads; ++i) {
            const std::uint32_t a = j * side + i;
            mesh.indices.insert(mesh.indices.end(), {a, a + 1, a + side + 1, a, a + side + 1, a + side});
        }
    return mesh;
}

// The mesh's range of the index buffer, as the GPU holds it.
std::vector<std::uint32_t> uploadedIndices(const renderer::GpuMesh& gpu) {
    std::vector<std::uint32_t> indices(static_cast<std::size_t>(gpu.names.indexCount));
    glBindBuffer(GL_COPY_READ_BUFFER, gpu.names.indices);
    glGetBufferSubData(GL_COPY_READ_BUFFER, static_cast<GLintptr>(gpu.names.firstIndex * sizeof(std::uint32_t)),
                       static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data());
    glBindBuffer(GL_COPY_READ_BUFFER, 0);
    return indices;
}

TEST(MeshCache, LargeMeshesAreUploadedInBandsSmallOnesAsBuilt) {
    if (!ensureGlContext()) return;
    const nodes::NodeType& type = *nodes::NodeRegistry::standard().find("IndexedFaceSet");
    const nodes::Node small{type, {}};
    const nodes::Node large{type, {}};
    const geometry::MeshData smallMesh = rowOrderGrid(4);   // 32 triangles: one band
    const geometry::MeshData largeMesh = rowOrderGrid(64);  // 8192 triangles: round(sqrt(4096) / 16) = 4 bands
    renderer::MeshCache cache;
    renderer::Statistics statistics;
    const geometry::Requirements requirements;
    const renderer::GpuMesh& smallGpu = cache.upload(&small, requirements, smallMesh, statistics);
    const renderer::GpuMesh& largeGpu = cache.upload(&large, requirements, largeMesh, statistics);

    EXPECT_EQ(uploadedIndices(smallGpu), smallMesh.indices);
    const std::vector<std::uint32_t> banded = uploadedIndices(largeGpu);
    EXPECT_NE(banded, largeMesh.indices);
    EXPECT_EQ(banded, geometry::bandedTriangleOrder(largeMesh.positions, largeMesh.indices,
                                                     geometry::sweepAxis(largeMesh.positions, largeMesh.indices), 4));
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
}  // namespace bumpview::testing
