#include "renderer/camera.h"

#include <cmath>

#include <gtest/gtest.h>

namespace bumpview::renderer {
namespace {

TEST(Camera, FieldOfViewAppliesToTheSmallerDimension) {
    Camera wide;
    wide.fieldOfView = 1.0f;
    wide.width = 800;
    wide.height = 400;
    // Landscape: the vertical angle is the field of view: P[1][1] = 1 / tan(fov / 2).
    EXPECT_NEAR(wide.clipFromEye()[1][1], 1.0f / std::tan(0.5f), 1e-5f);
    Camera tall = wide;
    tall.width = 400;
    tall.height = 800;
    // Portrait: the horizontal angle is the field of view: P[0][0] = 1 / tan(fov / 2).
    EXPECT_NEAR(tall.clipFromEye()[0][0], 1.0f / std::tan(0.5f), 1e-5f);
}

TEST(Camera, FitCameraStandsTwiceTheAverageSizeInFrontOfTheBox) {
    scene::Bounds bounds;
    bounds.add(glm::vec3(-1.0f, -2.0f, -3.0f));
    bounds.add(glm::vec3(5.0f, 2.0f, 1.0f));
    const Camera camera = fitCamera(bounds, 640, 480);
    // Castle's rule: the centre's x and y, z = max.z + 2 x (6 + 4 + 4) / 3.
    EXPECT_NEAR(camera.position.x, 2.0f, 1e-5f);
    EXPECT_NEAR(camera.position.y, 0.0f, 1e-5f);
    EXPECT_NEAR(camera.position.z, 1.0f + 2.0f * 14.0f / 3.0f, 1e-4f);
    // Looking down -Z with +Y up: the box's centre is straight ahead.
    const glm::vec4 centre = camera.eyeFromWorld() * glm::vec4(2.0f, 0.0f, -1.0f, 1.0f);
    EXPECT_NEAR(centre.x, 0.0f, 1e-5f);
    EXPECT_NEAR(centre.y, 0.0f, 1e-5f);
    EXPECT_LT(centre.z, 0.0f);
    EXPECT_FLOAT_EQ(camera.fieldOfView, 0.785398f);
    // Near stops short of the box's front face, far reaches beyond its farthest corner.
    EXPECT_LT(camera.nearDistance, camera.position.z - bounds.max.z);
    EXPECT_GT(camera.farDistance, glm::length(camera.position - bounds.min));
}

TEST(Camera, NearPlaneKeepsAWorldOffToTheSide) {
    // A flat world 10 in front of the eye (depth) but 11.9 away: near = 0.9 x the distance
    // (10.7) cut it away entirely.
    Camera camera;
    camera.position = glm::vec3(0.0f, 0.0f, 10.0f);
    camera.width = 800;
    camera.height = 450;
    scene::Bounds bounds;
    bounds.add(glm::vec3(-7.5f, -0.5f, 0.0f));
    bounds.add(glm::vec3(-6.5f, 0.5f, 0.0f));
    fitClipPlanes(camera, bounds);
    // Its nearest corner (x = -6.5) is inside the 800x450 view of the default 45 degrees.
    const glm::vec4 clip = camera.clipFromEye() * camera.eyeFromWorld() * glm::vec4(-6.5f, 0.5f, 0.0f, 1.0f);
    EXPECT_LT(std::abs(clip.x / clip.w), 1.0f);
    EXPECT_LT(camera.nearDistance, 10.0f);
    EXPECT_LT(std::abs(clip.z / clip.w), 1.0f);
}

TEST(Camera, FitCameraOfAnEmptyOrPointBox) {
    // No shapes: the X3D default viewpoint position.
    const Camera empty = fitCamera(scene::Bounds{}, 64, 64);
    EXPECT_EQ(empty.position, glm::vec3(0.0f, 0.0f, 10.0f));
    // A box of no extent counts as size 1, so the eye does not sit on the point.
    scene::Bounds point;
    point.add(glm::vec3(1.0f, 2.0f, 3.0f));
    const Camera camera = fitCamera(point, 64, 64);
    EXPECT_EQ(camera.position, glm::vec3(1.0f, 2.0f, 5.0f));
    EXPECT_LT(camera.nearDistance, 2.0f);
    EXPECT_GT(camera.farDistance, 2.0f);
}

TEST(Camera, ViewpointGivesPositionAndOrientation) {
    scene::ViewpointInstance viewpoint;
    viewpoint.position = glm::vec3(0.0f, 0.0f, 5.0f);
    viewpoint.orientation = glm::angleAxis(1.5707963f, glm::vec3(0.0f, 1.0f, 0.0f));
    scene::Bounds bounds;
    bounds.add(glm::vec3(-1.0f));
    bounds.add(glm::vec3(1.0f));
    const Camera camera = viewpointCamera(viewpoint, bounds, 100, 100);
    // Turned 90 degrees left about +Y, the camera looks down world -X.
    const glm::vec4 ahead = camera.eyeFromWorld() * glm::vec4(-1.0f, 0.0f, 5.0f, 1.0f);
    EXPECT_NEAR(ahead.x, 0.0f, 1e-5f);
    EXPECT_NEAR(ahead.z, -1.0f, 1e-5f);
}

TEST(Camera, FindViewpointByIndexDescriptionOrMissing) {
    scene::WorldView world;
    world.viewpoints.resize(2);
    world.viewpoints[1].description = "Top";
    EXPECT_EQ(findViewpoint(world, "0"), 0);
    EXPECT_EQ(findViewpoint(world, "1"), 1);
    EXPECT_EQ(findViewpoint(world, "Top"), 1);
    EXPECT_EQ(findViewpoint(world, "2"), -1);
    EXPECT_EQ(findViewpoint(world, "Side"), -1);
    EXPECT_EQ(findViewpoint(world, "99999999999999999999"), -1);
}

}  // namespace
}  // namespace bumpview::renderer
