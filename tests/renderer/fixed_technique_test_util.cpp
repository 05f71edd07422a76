#include "fixed_technique_test_util.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "imaging/compare.h"
#include "imaging/image_io.h"
#include "renderer/camera.h"
#include "renderer/gl_loader.h"
#include "renderer/offscreen_target.h"

namespace bumpview::testing {

namespace {

const std::filesystem::path kDataDir = std::filesystem::path(BUMPVIEW_SOURCE_DIR) / "tests/data/techniques_ff";
const std::filesystem::path kOutputDir = BUMPVIEW_TEST_OUTPUT_DIR;

}  // namespace

const std::string kQuads = (kDataDir / "quads.x3dv").string();
const std::string kFlatMap = "PixelTexture { image 1 1 4 0x8080FFFF }";

renderer::RendererOptions withMethod(renderer::BumpMethod method) {
    renderer::RendererOptions options;
    options.method = method;
    return options;
}

RenderResult renderWithOptions(LoadedWorld& world, const renderer::RendererOptions& options, int frames,
                               const std::vector<glm::quat>& rotations) {
    RenderResult result;
    renderer::Renderer renderer(world.diagnostics, options);
    renderer.setWorld(world.world, world.sources);
    renderer::OffscreenTarget target(kFixedWidth, kFixedHeight);
    const int viewpoint = world.world.viewpoints.empty() ? -1 : 0;
    const renderer::Camera camera = renderer::initialCamera(world.world, viewpoint, kFixedWidth, kFixedHeight);
    for (int frame = 0; frame < frames; ++frame) {
        if (frame >= 1 && static_cast<std::size_t>(frame - 1) < rotations.size())
            renderer.setLightRotation(rotations[static_cast<std::size_t>(frame - 1)]);
        target.bind();
        renderer.drawFrame(camera);
    }
    result.rgba8 = target.readRgba8();
    result.statistics = renderer.statistics();
    result.glErrors = renderer::takeGlErrors();
    return result;
}

imaging::Image toImage(const std::vector<std::uint8_t>& rgba, int width, int height) {
    return imaging::imageFromRgba8(rgba, width, height, 3);
}

void expectMatchesGolden(const std::string& name, const imaging::Image& actual) {
    double maxThreshold = -1.0, meanThreshold = -1.0;
    std::ifstream in(kDataDir / "golden.tsv");
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream fields(line);
        std::string entry;
        double max = 0.0, mean = 0.0;
        if (fields >> entry >> max >> mean && entry == name) {
            maxThreshold = max;
            meanThreshold = mean;
        }
    }
    ASSERT_GE(maxThreshold, 0.0) << "no threshold for '" << name << "' in golden.tsv";
    std::filesystem::create_directories(kOutputDir);
    core::DiagnosticList list;
    const std::filesystem::path goldenPath = kDataDir / (name + ".png");
    if (std::getenv("BUMPVIEW_UPDATE_GOLDEN") != nullptr) {
        ASSERT_TRUE(imaging::savePng(actual, goldenPath, list));
        return;
    }
    const std::filesystem::path actualPath = kOutputDir / (name + ".actual.png");
    const auto golden = imaging::loadImage(goldenPath, list, {});
    if (!golden) {
        imaging::savePng(actual, actualPath, list);
        FAIL() << "no golden image " << goldenPath << "; actual written to " << actualPath;
    }
    ASSERT_EQ(golden->width(), actual.width());
    ASSERT_EQ(golden->height(), actual.height());
    const imaging::CompareResult compared = imaging::compare(*golden, actual);
    if (compared.maxAbsDifference > maxThreshold || compared.meanDeltaE > meanThreshold) {
        imaging::savePng(actual, actualPath, list);
        imaging::savePng(compared.heatMap, kOutputDir / (name + ".diff.png"), list);
    }
    EXPECT_LE(compared.maxAbsDifference, maxThreshold) << name << ": actual and diff written to " << kOutputDir;
    EXPECT_LE(compared.meanDeltaE, meanThreshold) << name << ": actual and diff written to " << kOutputDir;
}

double meanBrightness(const std::vector<std::uint8_t>& rgba, int x0, int x1, int y0, int y1, int width) {
    double sum = 0.0;
    int count = 0;
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
            sum += (rgba[i] + rgba[i + 1] + rgba[i + 2]) / 3.0;
            ++count;
        }
    }
    return count > 0 ? sum / count : 0.0;
}

Difference difference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    Difference d;
    if (a.size() != b.size() || a.empty()) {
        d.max = 255;
        d.mean = 255.0;
        return d;
    }
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < a.size(); i += 4) {
        for (std::size_t c = 0; c < 3; ++c) {
            const int delta = std::abs(static_cast<int>(a[i + c]) - static_cast<int>(b[i + c]));
            d.max = std::max(d.max, delta);
            sum += delta;
            ++count;
        }
    }
    d.mean = sum / static_cast<double>(count);
    return d;
}

std::string quadWorld(const std::string& normalMap, const glm::vec3& lightDirection,
                      const std::string& extraAppearance) {
    std::ostringstream out;
    out << "#X3D V3.3 utf8\nPROFILE Interchange\n"
        << "NavigationInfo { headlight FALSE }\n"
        << "Viewpoint { position 0 0 2.6 fieldOfView 0.8 }\n"
        << "DirectionalLight { direction " << lightDirection.x << ' ' << lightDirection.y << ' ' << lightDirection.z
        << " intensity 0.9 ambientIntensity 0.2 }\n"
        << "Shape {\n  appearance Appearance {\n"
        << "    material Material { diffuseColor 0.8 0.8 0.8 ambientIntensity 0.3 emissiveColor 0.05 0.1 0 }\n"
        << "    normalMap " << normalMap << "\n"
        << extraAppearance << "  }\n"
        << "  geometry IndexedFaceSet {\n    coordIndex [ 0 1 2 3 -1 ]\n"
        << "    coord Coordinate { point [ -1 -1 0, 1 -1 0, 1 1 0, -1 1 0 ] }\n"
        << "    texCoord TextureCoordinate { point [ 0 0, 1 0, 1 1, 0 1 ] }\n  }\n}\n";
    return out.str();
}

std::string ridgeNormalMap() {
    constexpr int kSize = 16;
    std::ostringstream out;
    out << "PixelTexture { image " << kSize << ' ' << kSize << " 4";
    for (int row = 0; row < kSize; ++row) {
        for (int column = 0; column < kSize; ++column) {
            const float s = (static_cast<float>(column) + 0.5f) / kSize;
            const float height = 1.0f - std::abs(s - 0.5f) * 2.0f;
            // dh/ds = ±2; a moderate relief: n ∝ (−0.5·dh/ds, 0, 1).
            const float slope = s < 0.5f ? 2.0f : -2.0f;
            const glm::vec3 n = glm::normalize(glm::vec3(-0.5f * slope, 0.0f, 1.0f));
            auto byte = [](float v) { return static_cast<unsigned>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
            char texel[16];
            std::snprintf(texel, sizeof texel, " 0x%02X%02X%02X%02X", byte(n.x * 0.5f + 0.5f), byte(n.y * 0.5f + 0.5f),
                          byte(n.z * 0.5f + 0.5f), byte(height));
            out << texel;
        }
    }
    out << " repeatS FALSE repeatT FALSE }";
    return out.str();
}

}  // namespace bumpview::testing
