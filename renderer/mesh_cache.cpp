#include "internal/mesh_cache.h"

#include <algorithm>
#include <cmath>

#include "core/assert.h"
#include "geometry/triangle_order.h"
#include "internal/gl.h"

namespace bumpview::renderer {

const MeshCache::Entry* MeshCache::entryFor(const nodes::Node* geometry,
                                            const geometry::Requirements& requirements) const {
    auto [begin, end] = byNode_.equal_range(geometry);
    for (auto it = begin; it != end; ++it) {
        const Entry& entry = entries_[it->second];
        if (entry.requirements == requirements) return &entry;
    }
    return nullptr;
}

GpuMesh* MeshCache::find(const nodes::Node* geometry, const geometry::Requirements& requirements) {
    const Entry* entry = entryFor(geometry, requirements);
    return entry != nullptr ? entry->mesh.get() : nullptr;
}

bool MeshCache::contains(const nodes::Node* geometry, const geometry::Requirements& requirements) const {
    return entryFor(geometry, requirements) != nullptr;
}

void MeshCache::addEmpty(const nodes::Node* geometry, const geometry::Requirements& requirements) {
    BUMPVIEW_ASSERT(!contains(geometry, requirements), "renderer::MeshCache::addEmpty(): already cached");
    entries_.push_back({geometry, requirements, nullptr});
    byNode_.emplace(geometry, entries_.size() - 1);
}

namespace {

// A vertex layout: which attributes a mesh uploads. Positions are always there.
constexpr std::uint32_t kHasNormals = 1u << 0;
constexpr std::uint32_t kHasColors = 1u << 1;
constexpr std::uint32_t kHasTangents = 1u << 2;
constexpr std::uint32_t texCoordBit(std::size_t set) { return 1u << (3 + set); }

// Block sizes (spec/rendering.md "Uploads once"): the first block of a layout holds
// kFirstBlockVertices, each further one twice the previous up to kMaxBlockVertices (and
// likewise for indices), so a small world wastes little and a large one needs few
// blocks; a mesh larger than that gets a block of its own size.
constexpr std::size_t kFirstBlockVertices = std::size_t{1} << 12;
constexpr std::size_t kMaxBlockVertices = std::size_t{1} << 16;
constexpr std::size_t kFirstBlockIndices = std::size_t{1} << 13;
constexpr std::size_t kMaxBlockIndices = std::size_t{1} << 18;

// Triangle order (spec/rendering.md "Triangle order"): a mesh of T triangles is drawn in
// bands about kBandQuads quads of a square grid wide, round(sqrt(T / 2) / kBandQuads) of
// them, when that is at least 2.
constexpr double kBandQuads = 16.0;

std::size_t bandCountFor(const geometry::MeshData& mesh) {
    if (mesh.primitive != geometry::Primitive::Triangles) return 1;
    return static_cast<std::size_t>(
        std::max(1.0, std::round(std::sqrt(static_cast<double>(mesh.triangleCount()) / 2.0) / kBandQuads)));
}

bool matches(std::size_t attributeSize, const geometry::MeshData& mesh) {
    return attributeSize != 0 && attributeSize == mesh.positions.size();
}

std::uint32_t layoutOf(const geometry::MeshData& mesh) {
    std::uint32_t layout = 0;
    if (matches(mesh.normals.size(), mesh)) layout |= kHasNormals;
    if (matches(mesh.colors.size(), mesh)) layout |= kHasColors;
    if (matches(mesh.tangents.size(), mesh)) layout |= kHasTangents;
    for (std::size_t set = 0; set < mesh.texCoords.size() && set < kMaxTexCoordSets; ++set)
        if (matches(mesh.texCoords[set].size(), mesh)) layout |= texCoordBit(set);
    return layout;
}

std::size_t grown(std::size_t previous, std::size_t first, std::size_t max, std::size_t needed) {
    return std::max(needed, previous == 0 ? first : std::min(previous * 2, max));
}

/// An attribute buffer of a block: storage for `capacity` elements of `stride` bytes,
/// filled by later glNamedBufferSubData calls.
unsigned makeBuffer(std::vector<gl::Buffer>& buffers, std::size_t capacity, std::size_t stride,
                    Statistics& statistics) {
    gl::Buffer buffer;
    glNamedBufferStorage(buffer.id(), static_cast<GLsizeiptr>(capacity * stride), nullptr, GL_DYNAMIC_STORAGE_BIT);
    ++statistics.bufferObjects;
    const unsigned id = buffer.id();
    buffers.push_back(std::move(buffer));
    return id;
}

void attach(GLuint vertexArray, GLuint location, GLuint buffer, GLint components, GLsizei stride) {
    glVertexArrayVertexBuffer(vertexArray, location, buffer, 0, stride);
    glVertexArrayAttribFormat(vertexArray, location, components, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vertexArray, location, location);
    glEnableVertexArrayAttrib(vertexArray, location);
}

/// Writes `data` at element `first` of `buffer`.
template <class T>
void uploadRange(unsigned buffer, std::size_t first, const std::vector<T>& data, std::uint64_t& bytesCounter,
                 Statistics& statistics) {
    const std::size_t bytes = data.size() * sizeof(T);
    glNamedBufferSubData(buffer, static_cast<GLintptr>(first * sizeof(T)), static_cast<GLsizeiptr>(bytes),
                         data.data());
    bytesCounter += bytes;
    ++statistics.bufferUploads;
}

}  // namespace

MeshCache::Block& MeshCache::blockFor(std::uint32_t layout, std::size_t vertices, std::size_t indices,
                                      Statistics& statistics) {
    const auto last = std::find_if(blocks_.rbegin(), blocks_.rend(),
                                   [layout](const std::unique_ptr<Block>& block) { return block->layout == layout; });
    if (last != blocks_.rend() && (*last)->verticesUsed + vertices <= (*last)->vertexCapacity &&
        (*last)->indicesUsed + indices <= (*last)->indexCapacity)
        return **last;

    auto block = std::make_unique<Block>();
    block->layout = layout;
    const bool first = last == blocks_.rend();
    block->vertexCapacity =
        grown(first ? 0 : (*last)->vertexCapacity, kFirstBlockVertices, kMaxBlockVertices, vertices);
    block->indexCapacity = grown(first ? 0 : (*last)->indexCapacity, kFirstBlockIndices, kMaxBlockIndices, indices);
    const GLuint vao = block->vertexArray.id();
    MeshBuffers& names = block->names;
    names.vertexArray = vao;
    const std::size_t capacity = block->vertexCapacity;
    names.positions = makeBuffer(block->buffers, capacity, sizeof(glm::vec3), statistics);
    attach(vao, kPositionLocation, names.positions, 3, sizeof(glm::vec3));
    if (layout & kHasNormals) {
        names.normals = makeBuffer(block->buffers, capacity, sizeof(glm::vec3), statistics);
        attach(vao, kNormalLocation, names.normals, 3, sizeof(glm::vec3));
    }
    if (layout & kHasColors) {
        names.colors = makeBuffer(block->buffers, capacity, sizeof(glm::vec4), statistics);
        attach(vao, kColorLocation, names.colors, 4, sizeof(glm::vec4));
    }
    if (layout & kHasTangents) {
        names.tangents = makeBuffer(block->buffers, capacity, sizeof(glm::vec4), statistics);
        attach(vao, kTangentLocation, names.tangents, 4, sizeof(glm::vec4));
    }
    for (std::size_t set = 0; set < kMaxTexCoordSets; ++set) {
        if (!(layout & texCoordBit(set))) continue;
        names.texCoords[set] = makeBuffer(block->buffers, capacity, sizeof(glm::vec2), statistics);
        attach(vao, kTexCoordLocation + static_cast<GLuint>(set), names.texCoords[set], 2, sizeof(glm::vec2));
    }
    names.indices = makeBuffer(block->buffers, block->indexCapacity, sizeof(std::uint32_t), statistics);
    glVertexArrayElementBuffer(vao, names.indices);
    ++statistics.vertexArrays;
    blocks_.push_back(std::move(block));
    return *blocks_.back();
}

GpuMesh& MeshCache::upload(const nodes::Node* geometry, const geometry::Requirements& requirements,
                           const geometry::MeshData& mesh, Statistics& statistics) {
    BUMPVIEW_ASSERT(!contains(geometry, requirements), "renderer::MeshCache::upload(): already cached");
    BUMPVIEW_ASSERT(!mesh.positions.empty() && !mesh.indices.empty(),
                    "renderer::MeshCache::upload(): expected vertices and indices");
    const std::uint32_t layout = layoutOf(mesh);
    Block& block = blockFor(layout, mesh.positions.size(), mesh.indices.size(), statistics);
    auto gpu = std::make_unique<GpuMesh>();
    MeshBuffers& names = gpu->names;
    names = block.names;
    names.baseVertex = static_cast<int>(block.verticesUsed);
    names.vertexCount = static_cast<int>(mesh.positions.size());
    names.firstIndex = block.indicesUsed;
    names.indexCount = static_cast<int>(mesh.indices.size());
    names.primitive = mesh.primitive;
    const std::size_t base = block.verticesUsed;
    uploadRange(names.positions, base, mesh.positions, statistics.gpuBytes.positions, statistics);
    if (layout & kHasNormals) uploadRange(names.normals, base, mesh.normals, statistics.gpuBytes.normals, statistics);
    if (layout & kHasColors) {
        uploadRange(names.colors, base, mesh.colors, statistics.gpuBytes.colors, statistics);
        gpu->hasColors = true;
        gpu->colorsHaveAlpha =
            std::any_of(mesh.colors.begin(), mesh.colors.end(), [](const glm::vec4& c) { return c.a < 1.0f; });
    }
    if (layout & kHasTangents) {
        uploadRange(names.tangents, base, mesh.tangents, statistics.gpuBytes.tangents, statistics);
        gpu->hasTangents = true;
        ++statistics.tangentBuffers;
    }
    for (std::size_t set = 0; set < kMaxTexCoordSets; ++set) {
        if (!(layout & texCoordBit(set))) continue;
        uploadRange(names.texCoords[set], base, mesh.texCoords[set], statistics.gpuBytes.texCoords, statistics);
        gpu->texCoordSets = static_cast<int>(set) + 1;
    }
    if (const std::size_t bands = bandCountFor(mesh); bands >= 2)
        uploadRange(names.indices, block.indicesUsed,
                    geometry::bandedTriangleOrder(mesh.positions, mesh.indices,
                                                  geometry::sweepAxis(mesh.positions, mesh.indices), bands),
                    statistics.gpuBytes.indices, statistics);
    else
        uploadRange(names.indices, block.indicesUsed, mesh.indices, statistics.gpuBytes.indices, statistics);
    block.verticesUsed += mesh.positions.size();
    block.indicesUsed += mesh.indices.size();
    gpu->solid = mesh.solid;
    gpu->triangles = mesh.triangleCount();
    ++statistics.meshesUploaded;

    GpuMesh& result = *gpu;
    entries_.push_back({geometry, requirements, std::move(gpu)});
    byNode_.emplace(geometry, entries_.size() - 1);
    return result;
}

}  // namespace bumpview::renderer
