#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "geometry/triangle_order.h"

namespace bumpview::geometry {
namespace {

// A grid of `columns` x `rows` quads in the XZ plane, listed row by row (rows along +Z), each
// quad as the two triangles the IndexedFaceSet of bench/world_generator.cpp gives.
struct Grid {
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> indices;
};

Grid rowOrderGrid(std::uint32_t columns, std::uint32_t rows) {
    Grid grid;
    for (std::uint32_t j = 0; j <= rows; ++j)
        for (std::uint32_t i = 0; i <= columns; ++i)
            grid.positions.emplace_back(static_cast<float>(i), 0.0f, static_cast<float>(j));
    const std::uint32_t side = columns + 1;
    for (std::uint32_t j = 0; j < rows; ++j)
        for (std::uint32_t i = 0; i < columns; ++i) {
            const std::uint32_t a = j * side + i;
            grid.indices.insert(grid.indices.end(), {a, a + side, a + side + 1, a, a + side + 1, a + 1});
        }
    return grid;
}

// The six indices of quad (i, j) of a row-order grid `columns` quads wide.
std::vector<std::uint32_t> quadIndices(const Grid& grid, std::uint32_t columns, std::uint32_t i, std::uint32_t j) {
    const auto first = grid.indices.begin() + 6 * (j * columns + i);
    return {first, first + 6};
}

using Triangle = std::array<std::uint32_t, 3>;

// Each triangle rotated so that its smallest index comes first: equal when the vertices are
// in the same cyclic order (same winding).
std::vector<Triangle> canonicalTriangles(const std::vector<std::uint32_t>& indices) {
    std::vector<Triangle> triangles;
    for (std::size_t t = 0; t < indices.size(); t += 3) {
        Triangle triangle{indices[t], indices[t + 1], indices[t + 2]};
        std::rotate(triangle.begin(), std::min_element(triangle.begin(), triangle.end()), triangle.end());
        triangles.push_back(triangle);
    }
    std::sort(triangles.begin(), triangles.end());
    return triangles;
}

TEST(TriangleOrder, SweepAxisOfARowOrderGridIsTheRowDirection) {
    const Grid grid = rowOrderGrid(8, 3);
    EXPECT_EQ(sweepAxis(grid.positions, grid.indices), 0);
    // The same grid with X and Z swapped runs its rows along Z.
    std::vector<glm::vec3> swapped = grid.positions;
    for (glm::vec3& p : swapped) std::swap(p.x, p.z);
    EXPECT_EQ(sweepAxis(swapped, grid.indices), 2);
}

TEST(TriangleOrder, SweepAxisOfOneTriangleIsX) {
    EXPECT_EQ(sweepAxis({{0, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {0, 1, 2}), 0);
}

TEST(TriangleOrder, BandsOfARowOrderGridAreColumnsOfRowPieces) {
    const std::uint32_t columns = 8, rows = 3;
    const Grid grid = rowOrderGrid(columns, rows);
    const std::vector<std::uint32_t> banded = bandedTriangleOrder(grid.positions, grid.indices, 0, 2);
    // Two slabs of x in [0, 8]: quads 0-3 have centroids below 4, quads 4-7 above.
    std::vector<std::uint32_t> expected;
    for (std::uint32_t band = 0; band < 2; ++band)
        for (std::uint32_t j = 0; j < rows; ++j)
            for (std::uint32_t i = 4 * band; i < 4 * band + 4; ++i) {
                const std::vector<std::uint32_t> quad = quadIndices(grid, columns, i, j);
                expected.insert(expected.end(), quad.begin(), quad.end());
            }
    EXPECT_EQ(banded, expected);
}

TEST(TriangleOrder, BandingKeepsEveryTriangleAndItsWinding) {
    const Grid grid = rowOrderGrid(13, 7);
    for (const std::size_t bands : {1u, 2u, 5u, 13u, 40u}) {
        const std::vector<std::uint32_t> banded = bandedTriangleOrder(grid.positions, grid.indices, 0, bands);
        EXPECT_EQ(canonicalTriangles(banded), canonicalTriangles(grid.indices)) << bands << " bands";
    }
}

TEST(TriangleOrder, OneBandOrAFlatExtentKeepsTheOrder) {
    const Grid grid = rowOrderGrid(6, 4);
    EXPECT_EQ(bandedTriangleOrder(grid.positions, grid.indices, 0, 1), grid.indices);
    // Every vertex at y = 0: nothing to cut along Y.
    EXPECT_EQ(bandedTriangleOrder(grid.positions, grid.indices, 1, 4), grid.indices);
}

TEST(TriangleOrder, NoTrianglesGiveNoIndices) {
    EXPECT_TRUE(bandedTriangleOrder({{0, 0, 0}}, {}, 2, 3).empty());
}

}  // namespace
}  // namespace bumpview::geometry
