#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "geometry/mesh.h"
#include "renderer/gl_objects.h"
#include "renderer/statistics.h"
#include "renderer/technique.h"

namespace bumpview::nodes {
class Node;
}

namespace bumpview::renderer {

/// One mesh on the GPU: a range of the shared buffers of its vertex layout.
struct GpuMesh {
    MeshBuffers names;
    bool solid = true;
    bool hasColors = false;
    bool colorsHaveAlpha = false;
    bool hasTangents = false;
    int texCoordSets = 0;
    std::size_t triangles = 0;
};

/// GPU meshes keyed by geometry node identity and requirements: a USEd geometry is
/// uploaded once. Meshes with the same attributes (the vertex layout) are packed into
/// shared blocks: one buffer per attribute, one index buffer and one vertex array per
/// block (spec/rendering.md "Uploads once"). Owns the buffers.
class MeshCache {
public:
    /// The cached mesh, or nullptr when not uploaded yet or when the key has nothing to draw.
    GpuMesh* find(const nodes::Node* geometry, const geometry::Requirements& requirements);
    /// Whether the key was uploaded or recorded as having nothing to draw.
    bool contains(const nodes::Node* geometry, const geometry::Requirements& requirements) const;
    /// Uploads `mesh` under the key. Expects: not cached yet, a current context.
    GpuMesh& upload(const nodes::Node* geometry, const geometry::Requirements& requirements,
                    const geometry::MeshData& mesh, Statistics& statistics);
    /// Records that the key's mesh is empty, so it is not built (and warned about) again.
    /// Expects: not cached yet.
    void addEmpty(const nodes::Node* geometry, const geometry::Requirements& requirements);
    void clear() {
        entries_.clear();
        byNode_.clear();
        blocks_.clear();
    }

private:
    struct Entry {
        const nodes::Node* geometry;
        geometry::Requirements requirements;
        std::unique_ptr<GpuMesh> mesh;  ///< nullptr: nothing to draw.
    };
    const Entry* entryFor(const nodes::Node* geometry, const geometry::Requirements& requirements) const;
    /// Storage shared by meshes of one layout: the attribute buffers (absent ones empty)
    /// hold `vertexCapacity` vertices, the index buffer `indexCapacity` indices.
    struct Block {
        std::uint32_t layout = 0;
        std::size_t vertexCapacity = 0;
        std::size_t indexCapacity = 0;
        std::size_t verticesUsed = 0;
        std::size_t indicesUsed = 0;
        gl::VertexArray vertexArray;
        std::vector<gl::Buffer> buffers;
        MeshBuffers names;  ///< The block's buffer names; the range fields unused.
    };
    Block& blockFor(std::uint32_t layout, std::size_t vertices, std::size_t indices, Statistics& statistics);

    std::vector<Entry> entries_;  // few distinct requirements per node; searched linearly per node
    std::multimap<const nodes::Node*, std::size_t> byNode_;
    std::vector<std::unique_ptr<Block>> blocks_;  // the last block of each layout takes new meshes
};

}  // namespace bumpview::renderer
