#pragma once

#include <cstdint>

namespace bumpview::geometry {

/// Most triangles (or line segments, or points) one geometry node may produce;
/// the rest is dropped with an error. Documented in spec/limits.md.
inline constexpr std::uint32_t kMaxPrimitivesPerShape = 1u << 24;

/// Most triangles Requirements::maxPatchTexCoordLength may split one mesh into; a
/// mesh that would need more is split less (spec/limits.md).
inline constexpr std::uint32_t kMaxSubdividedTriangles = 1u << 20;

/// Upper bound for Tessellation's slice and stack counts.
inline constexpr std::uint32_t kMaxSlices = 4096;

}  // namespace bumpview::geometry
