#pragma once

// Internal: what every geometry front end gets, and the readers of the
// geometric property nodes they share.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/diagnostics.h"
#include "geometry/build_mesh.h"
#include "geometry/mesh.h"
#include "geometry/polygon_soup.h"
#include "nodes/node.h"

namespace bumpview::geometry::detail {

struct BuildContext {
    const nodes::Node& node;  ///< The effective geometry node.
    const Requirements& requirements;
    core::DiagnosticSink& sink;
    const Tessellation& tessellation;
    bool normals = true;           ///< Compute normals (asked for, or needed by tangents).
    std::size_t texCoordSets = 0;  ///< Sets to compute (asked for, or needed by tangents).

    const std::string& name() const { return node.type().name(); }
    /// "'Name': message" at the node.
    void warning(const std::string& message) const { sink.warning(node.loc(), "'" + name() + "': " + message); }
    void error(const std::string& message) const { sink.error(node.loc(), "'" + name() + "': " + message); }

    template <class T>
    T field(std::string_view name, T fallback) const {
        const T* value = node.find<T>(name);
        return value != nullptr ? *value : fallback;
    }
    template <class T>
    const T& list(std::string_view name) const {
        static const T empty{};
        const T* value = node.find<T>(name);
        return value != nullptr ? *value : empty;
    }
    /// The effective node in an SFNode field, or nullptr.
    const nodes::Node* child(std::string_view name) const;
};

/// Coordinate or CoordinateDouble points; `valid[i]` is false for a non-finite
/// point (reported once).
struct Points {
    std::span<const glm::vec3> values;  ///< The Coordinate node's own array, or `storage`.
    std::vector<glm::vec3> storage;     ///< CoordinateDouble points converted to float.
    std::vector<bool> valid;  ///< Empty when every point is finite.
    bool isValid(std::size_t i) const { return valid.empty() || valid[i]; }
};
Points readPoints(const BuildContext& context, const nodes::Node* coord);

/// Normal.vector (a view of the node's array), or empty.
std::span<const glm::vec3> readNormals(const nodes::Node* normal);
/// Tangent.vector (a view of the node's array), or empty.
std::span<const glm::vec4> readTangents(const nodes::Node* tangent);
/// Color (alpha 1) or ColorRGBA values, or empty.
std::vector<glm::vec4> readColors(const nodes::Node* color);

/// The texture-coordinate sets of a texCoord node (TextureCoordinate,
/// TextureCoordinateGenerator, MultiTextureCoordinate). Explicit points are
/// indexed by point when `explicitByPoint`, else through the soup's
/// cornerTexCoord. An unsupported generator mode falls back to `fallback()` (which
/// is indexed by point; called only then) with a warning. Empty when `texCoord` is
/// null or has no sets.
std::vector<TexCoordSet> readTexCoordSets(const BuildContext& context, const nodes::Node* texCoord,
                                          std::span<const glm::vec3> points, bool explicitByPoint,
                                          const std::function<std::vector<glm::vec2>()>& fallback);

/// True when a set of `texCoord` (a texture-coordinate node's effective node, or null) is
/// made from the vertex normals (TextureCoordinateGenerator "SPHERE-LOCAL"), so normals
/// must be computed even when not asked for.
bool generatesFromNormals(const nodes::Node* texCoord);

/// The default texture mapping of IndexedFaceSet and the composed sets
/// (ISO/IEC 19775-1 §13.3.6): S along the longest bounding-box side, T along the
/// second longest, both scaled by the longest. Only finite points count.
std::vector<glm::vec2> boundingBoxTexCoords(std::span<const glm::vec3> points);

/// True when `value` is positive and finite; otherwise warns "'field' must be positive and
/// finite, found …; nothing is drawn".
bool positiveField(const BuildContext& context, const char* field, float value);

/// Front ends, one per node family.
MeshData buildBox(const BuildContext& context);
MeshData buildSphere(const BuildContext& context);
MeshData buildCone(const BuildContext& context);
MeshData buildCylinder(const BuildContext& context);
MeshData buildIndexedFaceSet(const BuildContext& context);
MeshData buildComposedSet(const BuildContext& context);
MeshData buildElevationGrid(const BuildContext& context);
MeshData buildExtrusion(const BuildContext& context);
MeshData buildLineSet(const BuildContext& context);
MeshData buildIndexedLineSet(const BuildContext& context);
MeshData buildPointSet(const BuildContext& context);
MeshData buildTeapot(const BuildContext& context);

}  // namespace bumpview::geometry::detail
