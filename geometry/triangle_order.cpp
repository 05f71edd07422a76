#include "geometry/triangle_order.h"

#include <algorithm>
#include <cmath>

#include "core/assert.h"

namespace bumpview::geometry {

namespace {

// Three times the centroid along `axis` (the division cancels in every comparison).
float centroidTimesThree(const std::vector<glm::vec3>& positions, const std::uint32_t* triangle, int axis) {
    return positions[triangle[0]][axis] + positions[triangle[1]][axis] + positions[triangle[2]][axis];
}

void checkTriangles(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& indices,
                    const char* message) {
    BUMPVIEW_ASSERT(indices.size() % 3 == 0, message);
    BUMPVIEW_ASSERT(std::all_of(indices.begin(), indices.end(),
                                [&](std::uint32_t i) { return i < positions.size(); }),
                    message);
}

}  // namespace

int sweepAxis(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& indices) {
    checkTriangles(positions, indices, "geometry::sweepAxis(): expected whole triangles of valid indices");
    double travel[3] = {0.0, 0.0, 0.0};
    for (std::size_t t = 3; t < indices.size(); t += 3)
        for (int axis = 0; axis < 3; ++axis)
            travel[axis] += std::abs(static_cast<double>(centroidTimesThree(positions, &indices[t], axis)) -
                                     centroidTimesThree(positions, &indices[t - 3], axis));
    return static_cast<int>(std::max_element(travel, travel + 3) - travel);
}

std::vector<std::uint32_t> bandedTriangleOrder(const std::vector<glm::vec3>& positions,
                                               const std::vector<std::uint32_t>& indices, int axis,
                                               std::size_t bandCount) {
    checkTriangles(positions, indices, "geometry::bandedTriangleOrder(): expected whole triangles of valid indices");
    BUMPVIEW_ASSERT(axis >= 0 && axis < 3, "geometry::bandedTriangleOrder(): expected an axis 0, 1 or 2");
    BUMPVIEW_ASSERT(bandCount >= 1, "geometry::bandedTriangleOrder(): expected at least one band");
    const std::size_t triangleCount = indices.size() / 3;
    if (triangleCount == 0) return {};

    // Slabs of the vertices' extent (it contains every centroid): one pass over the vertices
    // instead of three reads per triangle.
    float low = positions.empty() ? 0.0f : positions[0][axis], high = low;
    for (const glm::vec3& p : positions) {
        low = std::min(low, p[axis]);
        high = std::max(high, p[axis]);
    }
    // Non-finite coordinates put their triangles in the last band; a flat extent, all in the first.
    const double scale = high > low ? static_cast<double>(bandCount) / (3.0 * (static_cast<double>(high) - low)) : 0.0;
    const auto bandOf = [&](std::size_t t) {
        const double offset =
            (static_cast<double>(centroidTimesThree(positions, &indices[3 * t], axis)) - 3.0 * low) * scale;
        return offset >= 0.0 && offset < static_cast<double>(bandCount) ? static_cast<std::size_t>(offset)
                                                                         : bandCount - 1;
    };

    // A counting sort, stable: the first index of each band's run, then the triangles in order.
    std::vector<std::uint32_t> bands(triangleCount);
    std::vector<std::size_t> start(bandCount + 1, 0);
    for (std::size_t t = 0; t < triangleCount; ++t) {
        bands[t] = static_cast<std::uint32_t>(bandOf(t));
        ++start[bands[t] + 1];
    }
    for (std::size_t band = 0; band < bandCount; ++band) start[band + 1] += start[band];
    std::vector<std::uint32_t> result(indices.size());
    for (std::size_t t = 0; t < triangleCount; ++t)
        std::copy_n(&indices[3 * t], 3, &result[3 * start[bands[t]]++]);
    return result;
}

}  // namespace bumpview::geometry
