#include "renderer/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "nodes/node.h"

namespace bumpview::renderer {
namespace {

// X3D: fieldOfView is the angle across the smaller of the two dimensions.
float verticalFieldOfView(const Camera& camera, float aspect) {
    const float fov = std::clamp(camera.fieldOfView, 1e-4f, 3.14f);
    return aspect >= 1.0f ? fov : 2.0f * std::atan(std::tan(fov * 0.5f) / aspect);
}

float aspectRatio(const Camera& camera) {
    return static_cast<float>(std::max(camera.width, 1)) / static_cast<float>(std::max(camera.height, 1));
}

}  // namespace

glm::mat4 Camera::eyeFromWorld() const {
    const glm::mat4 worldFromEye = glm::translate(glm::mat4(1.0f), position) * glm::mat4_cast(orientation);
    return glm::inverse(worldFromEye);
}

glm::dmat4 Camera::eyeFromWorldPrecise() const {
    // Inverse of translate(position)·rotation: the transposed rotation, then −Rᵀ·position.
    const glm::dmat3 eyeFromWorldRotation = glm::transpose(glm::mat3_cast(glm::normalize(glm::dquat(orientation))));
    glm::dmat4 out(eyeFromWorldRotation);
    out[3] = glm::dvec4(-(eyeFromWorldRotation * glm::dvec3(position)), 1.0);
    return out;
}

glm::mat4 Camera::clipFromEye() const {
    const float aspect = aspectRatio(*this);
    return glm::perspective(verticalFieldOfView(*this, aspect), aspect, nearDistance, farDistance);
}

void fitClipPlanes(Camera& camera, const scene::Bounds& worldBounds) {
    if (worldBounds.empty()) {
        camera.nearDistance = 0.1f;
        camera.farDistance = 1000.0f;
        return;
    }
    float farthest = 0.0f;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p((corner & 1) ? worldBounds.max.x : worldBounds.min.x,
                          (corner & 2) ? worldBounds.max.y : worldBounds.min.y,
                          (corner & 4) ? worldBounds.max.z : worldBounds.min.z);
        farthest = std::max(farthest, glm::length(p - camera.position));
    }
    const glm::vec3 nearestPoint = glm::clamp(camera.position, worldBounds.min, worldBounds.max);
    const float nearest = glm::length(nearestPoint - camera.position);
    // The near plane cuts by depth along the view axis, not by distance: a point at distance d
    // inside the view is at least d · cos(half the diagonal field of view) in front of the eye.
    // So whatever the camera's orientation (navigation turns it without refitting), nothing of
    // the world in view is cut, off-axis worlds included.
    const float aspect = aspectRatio(camera);
    const float tanVertical = std::tan(verticalFieldOfView(camera, aspect) * 0.5f);
    const float tanHorizontal = tanVertical * aspect;
    const float cosCorner = 1.0f / std::sqrt(1.0f + tanVertical * tanVertical + tanHorizontal * tanHorizontal);
    camera.farDistance = std::max(farthest * 1.5f, 1e-3f);
    camera.nearDistance = std::max(nearest * 0.9f * cosCorner, camera.farDistance / 10000.0f);
}

Camera viewpointCamera(const scene::ViewpointInstance& viewpoint, const scene::Bounds& worldBounds, int width,
                       int height) {
    Camera camera;
    camera.position = viewpoint.position;
    camera.orientation = glm::normalize(viewpoint.orientation);
    camera.fieldOfView = viewpoint.fieldOfView;
    camera.width = width;
    camera.height = height;
    fitClipPlanes(camera, worldBounds);
    if (viewpoint.nearDistance > 0.0f) camera.nearDistance = viewpoint.nearDistance;
    if (viewpoint.farDistance > 0.0f && viewpoint.farDistance > camera.nearDistance)
        camera.farDistance = viewpoint.farDistance;
    return camera;
}

Camera fitCamera(const scene::Bounds& worldBounds, int width, int height, float fieldOfView) {
    Camera camera;
    camera.fieldOfView = fieldOfView;
    camera.width = width;
    camera.height = height;
    if (worldBounds.empty()) return camera;
    // Castle Game Engine's CameraViewpointForWholeScene (view3dscene, which made the corpus
    // screenshots): from the centre of the box moved to 2 x its average size in front of the
    // front face. A box of no extent (one point) counts as size 1, so the eye is not on it.
    const glm::vec3 size = worldBounds.max - worldBounds.min;
    const float averageSize = (size.x + size.y + size.z) / 3.0f;
    const float offset = 2.0f * (averageSize > 0.0f ? averageSize : 1.0f);
    const glm::vec3 center = (worldBounds.min + worldBounds.max) * 0.5f;
    camera.position = glm::vec3(center.x, center.y, worldBounds.max.z + offset);
    fitClipPlanes(camera, worldBounds);
    return camera;
}

}  // namespace bumpview::renderer

namespace bumpview::renderer {

int findViewpoint(const scene::WorldView& world, const std::string& spec) {
    if (!spec.empty() && std::all_of(spec.begin(), spec.end(), [](char c) { return c >= '0' && c <= '9'; })) {
        const unsigned long index = std::stoul(spec.size() > 9 ? std::string("999999999") : spec);
        return index < world.viewpoints.size() ? static_cast<int>(index) : -1;
    }
    for (std::size_t i = 0; i < world.viewpoints.size(); ++i) {
        const scene::ViewpointInstance& viewpoint = world.viewpoints[i];
        if (viewpoint.description == spec || (viewpoint.node != nullptr && viewpoint.node->defName() == spec))
            return static_cast<int>(i);
    }
    return -1;
}

Camera initialCamera(const scene::WorldView& world, int viewpointIndex, int width, int height) {
    if (viewpointIndex >= 0 && static_cast<std::size_t>(viewpointIndex) < world.viewpoints.size())
        return viewpointCamera(world.viewpoints[static_cast<std::size_t>(viewpointIndex)], world.bounds, width, height);
    return fitCamera(world.bounds, width, height);
}

}  // namespace bumpview::renderer
