#pragma once

// Shared by technique_{emboss,dot3,displace}_gltest.cpp: rendering with renderer
// options, golden comparison against tests/data/techniques_ff, and image regions.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "gl_test_context.h"
#include "imaging/image.h"
#include "renderer/renderer.h"

namespace bumpview::testing {

constexpr int kFixedWidth = 320;
constexpr int kFixedHeight = 240;

/// The goldens' world: tests/data/techniques_ff/quads.x3dv.
extern const std::string kQuads;

/// Height 1 everywhere and the normal (0.004, 0.004, 1): nothing to bump.
extern const std::string kFlatMap;

/// Default renderer options with `method`.
renderer::RendererOptions withMethod(renderer::BumpMethod method);

/// Renders `frames` frames of the world's first viewpoint with `options`; with
/// `rotations`, frame i (i ≥ 1) rotates the lights by rotations[i - 1] first.
RenderResult renderWithOptions(LoadedWorld& world, const renderer::RendererOptions& options, int frames = 1,
                               const std::vector<glm::quat>& rotations = {});

imaging::Image toImage(const std::vector<std::uint8_t>& rgba, int width = kFixedWidth, int height = kFixedHeight);

/// Compares with tests/data/techniques_ff/<name>.png using the thresholds of golden.tsv
/// (BUMPVIEW_UPDATE_GOLDEN=1 rewrites the golden instead).
void expectMatchesGolden(const std::string& name, const imaging::Image& actual);

/// Mean of (r + g + b)/3 over the pixel rectangle [x0, x1) × [y0, y1), row 0 at the top, in [0, 255].
double meanBrightness(const std::vector<std::uint8_t>& rgba, int x0, int x1, int y0, int y1, int width = kFixedWidth);

/// Largest per-channel difference between two RGBA8 images (RGB only), and the mean one.
struct Difference {
    int max = 0;
    double mean = 0.0;
};
Difference difference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b);

/// A 2×2 quad facing the camera, lit only by a DirectionalLight travelling along
/// `lightDirection`, whose normal map (PixelTexture, height in alpha) is `normalMap`.
std::string quadWorld(const std::string& normalMap, const glm::vec3& lightDirection,
                      const std::string& extraAppearance = "");

/// A 16×16 PixelTexture holding a ridge running along T through the middle of S:
/// height 1 − |s − ½|·2 in alpha, its normals in RGB (the left half tilts to −S).
std::string ridgeNormalMap();

}  // namespace bumpview::testing
