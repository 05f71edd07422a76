#pragma once

#include <string>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "scene/world_view.h"

namespace bumpview::renderer {

/// Where the eye is and how it projects. eyeFromWorld has no scale (a rigid
/// transform), so eye-space distances are world distances.
struct Camera {
    glm::vec3 position{0.0f, 0.0f, 10.0f};           ///< World space.
    glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};   ///< World space; looks down local -Z, up is local +Y.
    float fieldOfView = 0.785398f;  ///< Radians, across the smaller viewport dimension (X3D §23.4.5).
    float nearDistance = 0.1f;
    float farDistance = 1000.0f;
    int width = 800;
    int height = 600;

    glm::mat4 eyeFromWorld() const;
    /// The same rigid transform in double precision: the renderer composes eyeFromLocal with it
    /// on the CPU, so that coordinates around 1e7 cancel before anything is rounded to float.
    glm::dmat4 eyeFromWorldPrecise() const;
    /// Perspective projection; the field of view applies to the smaller dimension.
    glm::mat4 clipFromEye() const;
};

/// The camera of a Viewpoint (its world position and orientation) with near/far
/// planes fitted to `worldBounds` (unless the viewpoint gives them).
Camera viewpointCamera(const scene::ViewpointInstance& viewpoint, const scene::Bounds& worldBounds, int width,
                       int height);

/// Without a Viewpoint: looks down -Z with +Y up, from the centre of `worldBounds` moved to
/// z = max.z + 2 x the average of its three sizes, as Castle Game Engine's view3dscene does
/// (spec/rendering.md "Viewpoint and default view"). An empty box gives the X3D default (0, 0, 10).
Camera fitCamera(const scene::Bounds& worldBounds, int width, int height, float fieldOfView = 0.785398f);

/// Near and far planes that enclose `worldBounds` from `camera`'s position: far is 1.5x the
/// farthest corner, near is 0.9x the nearest point's distance times the cosine of half the
/// diagonal field of view, so no orientation cuts the world (at least far / 10000).
void fitClipPlanes(Camera& camera, const scene::Bounds& worldBounds);

}  // namespace bumpview::renderer

namespace bumpview::renderer {

/// The index in world.viewpoints named by `spec`: a 0-based number, or a
/// description / DEF name (exact match). -1 when nothing matches.
int findViewpoint(const scene::WorldView& world, const std::string& spec);

/// The camera a world starts with: viewpoints[index] when it exists, else fitCamera().
Camera initialCamera(const scene::WorldView& world, int viewpointIndex, int width, int height);

}  // namespace bumpview::renderer
