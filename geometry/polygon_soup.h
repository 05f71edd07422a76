#pragma once

// Internal: the common back end of every face-based geometry node. Front ends
// (IndexedFaceSet, the triangle and quad sets, ElevationGrid, Extrusion) turn
// their fields into faces of corners; assembleSoup triangulates, computes
// normals and merges equal corners into vertices.

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/fwd.h"
#include "core/source_file.h"
#include "geometry/mesh.h"

namespace bumpview::geometry::detail {

/// One texture-coordinate set of a soup. Move-only: `values` may view `storage`.
struct TexCoordSet {
    /// Values computed here.
    TexCoordSet(std::vector<glm::vec2> computed, bool byPoint, bool fromNormals = false)
        : storage{std::move(computed)}, values{storage}, byPoint{byPoint}, fromNormals{fromNormals} {}
    /// A view of a TextureCoordinate node's array (no copy).
    TexCoordSet(std::span<const glm::vec2> viewed, bool byPoint) : values{viewed}, byPoint{byPoint} {}
    TexCoordSet(TexCoordSet&&) noexcept = default;
    TexCoordSet& operator=(TexCoordSet&&) noexcept = default;
    TexCoordSet(const TexCoordSet&) = delete;
    TexCoordSet& operator=(const TexCoordSet&) = delete;

    std::vector<glm::vec2> storage;
    std::span<const glm::vec2> values;  ///< `storage` or the node's array.
    /// True: indexed by the corner's point; false: by PolygonSoup::cornerTexCoord.
    bool byPoint = true;
    /// TextureCoordinateGenerator "SPHERE-LOCAL": each vertex gets 0.5 + n.xy / 2 from its
    /// unit normal n, set once normals are known (SoupOutput::normals must be on);
    /// `values` only hold placeholders.
    bool fromNormals = false;
};

/// How computed normals are made.
enum class NormalMode : std::uint8_t {
    Flat,    ///< The face normal.
    Crease,  ///< Angle-weighted average over faces within creaseAngle of this face.
    Smooth,  ///< Angle-weighted average over all faces at the point.
};

struct PolygonSoup {
    /// Finite; front ends skip faces using bad points. A view of the Coordinate node's
    /// array (no copy) or of `pointStorage`, which front ends that compute points fill.
    std::span<const glm::vec3> points;
    std::vector<glm::vec3> pointStorage;
    std::vector<std::uint32_t> faceStart{0};
    std::vector<std::uint32_t> cornerPoint;
    /// Explicit attributes, per corner an index into the values or -1 (missing).
    /// An empty index list means the attribute is absent (normals: computed).
    std::span<const glm::vec3> normals;  ///< The Normal node's array.
    std::vector<std::int32_t> cornerNormal;
    std::span<const glm::vec4> tangents;  ///< The Tangent node's array.
    std::vector<std::int32_t> cornerTangent;
    std::vector<glm::vec4> colors;
    std::vector<std::int32_t> cornerColor;
    std::vector<TexCoordSet> texCoordSets;
    std::vector<std::int32_t> cornerTexCoord;
    /// True: that attribute's corner list is left empty because each corner's point indexes
    /// its values (per-vertex attributes without their own index field); saves a list as
    /// long as cornerPoint.
    bool normalsByPoint = false;
    bool tangentsByPoint = false;
    bool colorsByPoint = false;

    bool convex = true;
    bool ccw = true;
    bool solid = true;
    NormalMode normalMode = NormalMode::Crease;
    float creaseAngle = 0.0f;

    std::size_t faceCount() const { return faceStart.size() - 1; }
    /// Reserves room for up to `corners` corners (and as many faces as they can make).
    void reserveCorners(std::size_t corners);
    void endFace() { faceStart.push_back(static_cast<std::uint32_t>(cornerPoint.size())); }
};

/// What the caller wants out of assembleSoup.
struct SoupOutput {
    bool normals = true;
    bool colors = true;
    std::size_t texCoordSets = 0;  ///< Set k uses the soup's set min(k, last); none: (0, 0).
};

/// Triangulates and builds the mesh. Reports missing attribute values (once per
/// attribute) and the triangle limit at `loc`; `nodeName` names the node.
MeshData assembleSoup(const PolygonSoup& soup, const SoupOutput& output, core::SourceLoc loc,
                      std::string_view nodeName, core::DiagnosticSink& sink);

}  // namespace bumpview::geometry::detail
