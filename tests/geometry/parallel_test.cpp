// The geometry loops that run on several threads (geometry/parallel.h) must give
// bitwise the same mesh whatever the thread count.

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "geometry/parallel.h"
#include "geometry_test_util.h"

namespace bumpview::geometry {
namespace {

using testing::NodeFactory;

/// Restores the default thread limit when a test ends.
struct ThreadLimit {
    explicit ThreadLimit(std::size_t limit) { detail::setThreadLimit(limit); }
    ~ThreadLimit() { detail::setThreadLimit(0); }
    ThreadLimit(const ThreadLimit&) = delete;
    ThreadLimit& operator=(const ThreadLimit&) = delete;
};

template <class T>
bool bitwiseEqual(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expectSameMesh(const MeshData& a, const MeshData& b) {
    EXPECT_TRUE(bitwiseEqual(a.positions, b.positions));
    EXPECT_TRUE(bitwiseEqual(a.normals, b.normals));
    ASSERT_EQ(a.texCoords.size(), b.texCoords.size());
    for (std::size_t s = 0; s < a.texCoords.size(); ++s) EXPECT_TRUE(bitwiseEqual(a.texCoords[s], b.texCoords[s]));
    EXPECT_TRUE(bitwiseEqual(a.tangents, b.tangents));
    EXPECT_TRUE(bitwiseEqual(a.indices, b.indices));
    EXPECT_EQ(std::memcmp(&a.boundsMin, &b.boundsMin, sizeof(glm::vec3)), 0);
    EXPECT_EQ(std::memcmp(&a.boundsMax, &b.boundsMax, sizeof(glm::vec3)), 0);
}

/// A wavy side × side grid as an IndexedTriangleSet with irregular diagonals and
/// texture coordinates mirrored on the right half (so vertices on the mirror line
/// are split by handedness), smooth computed normals.
nodes::Node& wavyGrid(NodeFactory& f, int side) {
    nodes::MFVec3f points;
    nodes::MFVec2f uvs;
    for (int j = 0; j < side; ++j) {
        for (int i = 0; i < side; ++i) {
            const float u = float(i) / float(side - 1), v = float(j) / float(side - 1);
            points.emplace_back(u, 0.1f * std::sin(9.0f * u) * std::cos(7.0f * v), v);
            uvs.emplace_back(u < 0.5f ? u : 1.0f - u, v);
        }
    }
    nodes::MFInt32 index;
    for (int j = 0; j + 1 < side; ++j) {
        for (int i = 0; i + 1 < side; ++i) {
            const int a = j * side + i, b = a + 1, c = a + side, d = c + 1;
            if ((i * 7 + j * 3) % 5 < 2) index.insert(index.end(), {a, c, d, a, d, b});
            else index.insert(index.end(), {a, c, b, b, c, d});
        }
    }
    nodes::Node& set = f.make("IndexedTriangleSet");
    set.set("coord", &testing::coordinate(f, std::move(points)));
    nodes::Node& texCoord = f.make("TextureCoordinate");
    texCoord.set("point", std::move(uvs));
    set.set("texCoord", &texCoord);
    set.set("index", std::move(index));
    return set;
}

TEST(ParallelGeometry, MeshesAreBitwiseEqualForEveryThreadCount) {
    NodeFactory f;
    // 2·299² ≈ 179 k triangles: enough for two parts of kMinItemsPerThread.
    const nodes::Node& set = wavyGrid(f, 300);
    MeshData serial;
    {
        const ThreadLimit one{1};
        core::DiagnosticList diagnostics;
        serial = buildMesh(set, testing::allOf(true), diagnostics);
        EXPECT_TRUE(diagnostics.all().empty());
    }
    ASSERT_GT(serial.triangleCount(), 2 * detail::kMinItemsPerThread);
    ASSERT_GT(serial.vertexCount(), std::size_t{300 * 300});  // the mirror line was split
    for (std::size_t threads : {2u, 3u, 5u}) {
        SCOPED_TRACE(threads);
        const ThreadLimit limit{threads};
        core::DiagnosticList diagnostics;
        expectSameMesh(buildMesh(set, testing::allOf(true), diagnostics), serial);
    }
}

TEST(ParallelGeometry, RangesCoverEveryItemOnce) {
    const ThreadLimit limit{3};
    const std::size_t count = 3 * detail::kMinItemsPerThread + 7;
    ASSERT_EQ(detail::partCount(count), 3u);
    std::vector<int> visits(count, 0);
    std::vector<std::size_t> parts(3, 0);
    detail::parallelRanges(count, 3, [&](std::size_t part, std::size_t begin, std::size_t end) {
        parts[part] = end - begin;
        for (std::size_t i = begin; i < end; ++i) ++visits[i];
    });
    for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(visits[i], 1) << i;
    EXPECT_EQ(parts[0] + parts[1] + parts[2], count);
}

}  // namespace
}  // namespace bumpview::geometry
