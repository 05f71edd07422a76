// The speed/accuracy trade of every bump technique (spec/tradeoff.md). Per frame (view angle,
// heightMapScale, height map) it renders
//  - the ground truth: the same height field as real geometry, one vertex per height texel
//    (at the texel centres, so its linear interpolation is the GPU's bilinear filter),
//    displaced by −(1 − A)·s along the normal (spec/techniques.md's convention), shaded by
//    the `normal` technique with the same normal map, light and material;
//  - each technique's colour, its shifted uv (RendererOptions::outputShiftedUV) and its
//    texture fetches (RendererOptions::countTaps), and its glFinish-timed frame time;
// and computes on the CPU, per pixel, the exact first intersection of the view ray with the
// bilinear height field (a march of ¼ texel then bisection) and, from there, whether the
// light ray leaves the height field unblocked (the reference shadow).
#include "bench/tradeoff/tradeoff.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>

#include "core/diagnostics.h"
#include "core/source_file.h"
#include "imaging/image.h"
#include "imaging/image_io.h"
#include "parser/load.h"
#include "platform/osmesa_context.h"
#include "renderer/camera.h"
#include "renderer/gl_loader.h"
#include "renderer/offscreen_target.h"
#include "renderer/renderer.h"
#include "renderer/technique.h"
#include "scene/world_view.h"

namespace bumpview::bench {
namespace {

using renderer::BumpMethod;
using Clock = std::chrono::steady_clock;

const std::filesystem::path kSourceDir = BUMPVIEW_SOURCE_DIR;

/// A pixel's colour "differs" when a linear RGB channel is off by more than this (spec/tradeoff.md).
constexpr double kPixelErrorThreshold = 0.05;
/// Plane-entry and hit uv must lie this far inside [0, 1]: the ground-truth grid covers one tile
/// of the map and has no side walls, while the techniques read the repeated texture.
constexpr double kUvMargin = 0.02;
/// Camera azimuth in the plane (degrees from +u): off the brick rows' axes.
constexpr double kAzimuthDegrees = 30.0;
/// Direction towards the light, tangent space: elevation 40°, azimuth −120°.
const glm::dvec3 kToLight = glm::normalize(glm::dvec3(std::cos(glm::radians(40.0)) * std::cos(glm::radians(-120.0)),
                                                      std::cos(glm::radians(40.0)) * std::sin(glm::radians(-120.0)),
                                                      std::sin(glm::radians(40.0))));

/// Heights A in [0, 1] of a map, sampled as OpenGL does with GL_REPEAT and GL_LINEAR at level 0.
struct HeightField {
    int width = 0;
    int height = 0;
    std::vector<float> texels;  ///< Row 0 at the top (texture t = 1), as imaging::Image.

    float texel(int x, int y) const {
        x = ((x % width) + width) % width;
        y = ((y % height) + height) % height;
        return texels[static_cast<std::size_t>(y) * width + x];
    }
    /// Bilinear A(u, v); texel centres at ((i + ½)/W, 1 − (j + ½)/H).
    double sample(double u, double v) const {
        const double x = u * width - 0.5;
        const double y = (1.0 - v) * height - 0.5;
        const double x0 = std::floor(x), y0 = std::floor(y);
        const double fx = x - x0, fy = y - y0;
        const int ix = static_cast<int>(x0), iy = static_cast<int>(y0);
        const double top = texel(ix, iy) * (1.0 - fx) + texel(ix + 1, iy) * fx;
        const double bottom = texel(ix, iy + 1) * (1.0 - fx) + texel(ix + 1, iy + 1) * fx;
        return top * (1.0 - fy) + bottom * fy;
    }
};

struct HeightMap {
    std::string name;
    std::filesystem::path normalMap;  ///< RGBA: normal in RGB, height in alpha.
    std::filesystem::path color;
    HeightField field;
};

/// One technique set-up of the sweep.
struct Config {
    BumpMethod method;
    float layerScale = 1.0f;
    /// The march's layer count at grazing incidence, the "steps" column; 0 = not a layered method.
    int steps = 0;
    bool glsl = true;          ///< Has a program, hence uv output and counted taps.
    bool shadows = false;      ///< Its bumpShadow hook can return 0.
    renderer::ShadowMethod shadow = renderer::ShadowMethod::Horizon;  ///< steep-shadow's, the "shadow" column.
};

int scaledLayers(int layers, float scale) {
    return std::clamp(static_cast<int>(std::floor(layers * scale + 0.5f)), 1, 64);
}

std::vector<Config> sweepConfigs(bool quick) {
    std::vector<Config> out;
    out.push_back({BumpMethod::None, 1.0f, 0, true, false});
    out.push_back({BumpMethod::Normal, 1.0f, 0, true, false});
    out.push_back({BumpMethod::Parallax, 1.0f, 0, true, false});
    out.push_back({BumpMethod::ParallaxLimited, 1.0f, 0, true, false});
    const std::vector<float> layerScales =
        quick ? std::vector<float>{0.25f, 1.0f} : std::vector<float>{0.125f, 0.25f, 0.5f, 1.0f, 2.0f};
    for (float scale : layerScales) {
        out.push_back({BumpMethod::Steep, scale, scaledLayers(30, scale), true, false});
        out.push_back({BumpMethod::SteepShadow, scale, scaledLayers(30, scale), true, true});
        out.push_back({BumpMethod::SteepShadow, scale, scaledLayers(30, scale), true, true, renderer::ShadowMethod::March});
        out.push_back({BumpMethod::Relief, scale, scaledLayers(24, scale), true, false});
    }
    out.push_back({BumpMethod::CastleSteep, 1.0f, 30, true, false});
    out.push_back({BumpMethod::Displace, 1.0f, 0, true, false});
    out.push_back({BumpMethod::Emboss, 1.0f, 0, false, false});
    out.push_back({BumpMethod::Dot3, 1.0f, 0, false, false});
    out.push_back({BumpMethod::Dot3CubeMap, 1.0f, 0, false, false});
    return out;
}

/// Texture fetches per pixel of the fixed-function techniques, from their combiner set-ups
/// (spec/techniques.md): every enabled unit samples once per pixel. C = 1 (a colour texture).
double fixedFunctionTaps(BumpMethod method) {
    switch (method) {
        case BumpMethod::Emboss: return 2 + 1;       // h(uv + δ), h(uv), colour (modulate3)
        case BumpMethod::Dot3: return 1 + 1;         // normal map, colour
        case BumpMethod::Dot3CubeMap: return 2 + 1;  // cube map, normal map, colour
        default: return 0;
    }
}

void appendNumber(std::string& out, double value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, static_cast<float>(value));
    out.append(buffer, result.ptr);
}

std::string worldHeader() {
    std::string out = "#X3D V3.3 utf8\nPROFILE Interchange\nNavigationInfo { headlight FALSE }\n";
    out += "DirectionalLight { ambientIntensity 0 intensity 1 direction ";
    appendNumber(out, -kToLight.x);
    out += ' ';
    appendNumber(out, -kToLight.y);
    out += ' ';
    appendNumber(out, -kToLight.z);
    out += " }\n";
    return out;
}

std::string appearance(const HeightMap& map, float scale) {
    std::string out = "appearance Appearance {\n  material Material { diffuseColor 1 1 1 specularColor 0.3 0.3 0.3 shininess 0.3 }\n";
    out += "  texture ImageTexture { url \"" + map.color.string() + "\" }\n";
    out += "  normalMap ImageTexture { url \"" + map.normalMap.string() + "\" }\n  heightMapScale ";
    appendNumber(out, scale);
    out += "\n}\n";
    return out;
}

/// The techniques' world: the 2×2 quad z = 0 facing +z, u = (x + 1)/2, v = (y + 1)/2.
std::string techniqueWorld(const HeightMap& map, float scale) {
    return worldHeader() + "Shape {\n" + appearance(map, scale) +
           "geometry IndexedFaceSet { solid FALSE coordIndex [ 0 1 2 3 -1 ]\n"
           "  coord Coordinate { point [ -1 -1 0, 1 -1 0, 1 1 0, -1 1 0 ] }\n"
           "  texCoord TextureCoordinate { point [ 0 0, 1 0, 1 1, 0 1 ] } } }\n";
}

/// The ground truth: a vertex at every texel centre, z = −(1 − A)·s·2 (2 object units per
/// texture unit), the quad's normal (0 0 1) everywhere so that the normal map perturbs the
/// same frame as on the quad.
std::string groundTruthWorld(const HeightMap& map, float scale) {
    const HeightField& f = map.field;
    std::string out = worldHeader() + "Shape {\n" + appearance(map, scale);
    out.reserve(out.size() + static_cast<std::size_t>(f.width) * f.height * 90);
    out += "geometry IndexedFaceSet { solid FALSE\n coord Coordinate { point [\n";
    for (int j = 0; j < f.height; ++j) {
        for (int i = 0; i < f.width; ++i) {
            const double u = (i + 0.5) / f.width, v = (j + 0.5) / f.height;
            const double depth = (1.0 - f.texel(i, f.height - 1 - j)) * scale * 2.0;
            appendNumber(out, 2.0 * u - 1.0);
            out += ' ';
            appendNumber(out, 2.0 * v - 1.0);
            out += ' ';
            appendNumber(out, -depth);
            out += ",\n";
        }
    }
    out += "] }\n texCoord TextureCoordinate { point [\n";
    for (int j = 0; j < f.height; ++j) {
        for (int i = 0; i < f.width; ++i) {
            appendNumber(out, (i + 0.5) / f.width);
            out += ' ';
            appendNumber(out, (j + 0.5) / f.height);
            out += ",\n";
        }
    }
    out += "] }\n normal Normal { vector [\n";
    for (int k = 0; k < f.width * f.height; ++k) out += "0 0 1,";
    out += "] }\n coordIndex [\n";
    for (int j = 0; j + 1 < f.height; ++j) {
        for (int i = 0; i + 1 < f.width; ++i) {
            const int a = j * f.width + i;
            out += std::to_string(a) + ' ' + std::to_string(a + 1) + ' ' + std::to_string(a + 1 + f.width) + ' ' +
                   std::to_string(a + f.width) + " -1\n";
        }
    }
    out += "] } }\n";
    return out;
}

struct LoadedWorld {
    core::SourceManager sources;
    core::DiagnosticList diagnostics;
    std::unique_ptr<nodes::Scene> scene;
    scene::WorldView world;
};

std::unique_ptr<LoadedWorld> loadWorld(const std::string& text, const std::string& name, std::ostream& log) {
    auto loaded = std::make_unique<LoadedWorld>();
    loaded->scene = parser::loadString(text, name, loaded->sources, loaded->diagnostics);
    loaded->world = scene::buildWorldView(*loaded->scene, loaded->diagnostics);
    for (const core::Diagnostic& d : loaded->diagnostics.all()) log << core::formatDiagnostic(d, loaded->sources) << '\n';
    if (loaded->diagnostics.hasErrors()) return nullptr;
    return loaded;
}

/// The camera `angleDegrees` from the normal, 1 unit from the quad's centre, looking at it,
/// with the far side of the quad up in the image.
renderer::Camera frameCamera(double angleDegrees, int size) {
    const double theta = glm::radians(angleDegrees), phi = glm::radians(kAzimuthDegrees);
    const glm::dvec3 horizontal(std::cos(phi), std::sin(phi), 0.0);
    const glm::dvec3 toEye = std::sin(theta) * horizontal + std::cos(theta) * glm::dvec3(0, 0, 1);
    const glm::dvec3 up = -std::cos(theta) * horizontal + std::sin(theta) * glm::dvec3(0, 0, 1);
    renderer::Camera camera;
    camera.position = glm::vec3(toEye);
    camera.orientation = glm::quat(glm::quatLookAtRH(glm::vec3(-toEye), glm::vec3(up)));
    camera.fieldOfView = static_cast<float>(glm::radians(40.0));
    camera.nearDistance = 0.005f;
    camera.farDistance = 20.0f;
    camera.width = size;
    camera.height = size;
    return camera;
}

/// The CPU reference of one frame, per pixel (row 0 at the top).
struct Reference {
    std::vector<char> valid;       ///< Entry and hit inside the tile (with kUvMargin).
    std::vector<glm::dvec2> uv;    ///< Exact first hit of the view ray.
    std::vector<char> lit;         ///< The light ray from the hit leaves unblocked.
};

/// Depth below the polygon (object units) of the surface at uv.
double surfaceZ(const HeightField& f, double scale, double u, double v) { return -(1.0 - f.sample(u, v)) * scale * 2.0; }

bool insideTile(glm::dvec2 uv) {
    return uv.x >= kUvMargin && uv.x <= 1.0 - kUvMargin && uv.y >= kUvMargin && uv.y <= 1.0 - kUvMargin;
}

/// Whether the ray from `start` (on the surface) towards the light leaves the height field
/// (z reaches 0) without passing under it. ¼-texel steps; a bias of 1e-4·s·2 keeps the
/// start point from shadowing itself.
bool reachesLight(const HeightField& f, double scale, glm::dvec3 start) {
    const glm::dvec3 l = kToLight;
    const double end = -start.z / l.z;
    if (!(end > 0.0)) return true;
    const double uvSpeed = glm::length(glm::dvec2(l.x, l.y)) * 0.5 * std::max(f.width, f.height);
    const double step = uvSpeed > 0.0 ? 0.25 / uvSpeed : end;
    const double bias = 1e-4 * scale * 2.0;
    for (double t = step; t < end; t += step) {
        const glm::dvec3 p = start + t * l;
        if (surfaceZ(f, scale, (p.x + 1.0) * 0.5, (p.y + 1.0) * 0.5) > p.z + bias) return false;
    }
    return true;
}

Reference computeReference(const HeightField& f, double scale, const renderer::Camera& camera) {
    const int size = camera.width;
    const glm::dmat4 clipFromWorld = glm::dmat4(camera.clipFromEye()) * glm::dmat4(camera.eyeFromWorld());
    const glm::dmat4 worldFromClip = glm::inverse(clipFromWorld);
    Reference ref;
    const std::size_t count = static_cast<std::size_t>(size) * size;
    ref.valid.assign(count, 0);
    ref.uv.assign(count, glm::dvec2(0.0));
    ref.lit.assign(count, 0);
    const double depthMax = scale * 2.0;
    const double texelsPerObjectUnit = 0.5 * std::max(f.width, f.height);
    for (int row = 0; row < size; ++row) {
        for (int column = 0; column < size; ++column) {
            const double x = (column + 0.5) / size * 2.0 - 1.0;
            const double y = 1.0 - (row + 0.5) / size * 2.0;
            const glm::dvec4 nearPoint = worldFromClip * glm::dvec4(x, y, -1.0, 1.0);
            const glm::dvec4 farPoint = worldFromClip * glm::dvec4(x, y, 1.0, 1.0);
            const glm::dvec3 origin = glm::dvec3(nearPoint) / nearPoint.w;
            const glm::dvec3 direction = glm::normalize(glm::dvec3(farPoint) / farPoint.w - origin);
            if (!(direction.z < 0.0) || !(origin.z > 0.0)) continue;
            const glm::dvec3 entry = origin + (-origin.z / direction.z) * direction;
            const glm::dvec2 entryUV((entry.x + 1.0) * 0.5, (entry.y + 1.0) * 0.5);
            if (!insideTile(entryUV)) continue;
            auto gap = [&](double t) {
                const glm::dvec3 p = entry + t * direction;
                return p.z - surfaceZ(f, scale, (p.x + 1.0) * 0.5, (p.y + 1.0) * 0.5);
            };
            const double end = depthMax / -direction.z;
            const double texelSpeed = glm::length(glm::dvec2(direction.x, direction.y)) * texelsPerObjectUnit;
            const double step = texelSpeed > 0.0 ? std::min(0.25 / texelSpeed, end / 4.0) : end / 4.0;
            double hit = 0.0;
            if (gap(0.0) > 0.0) {
                double previous = 0.0;
                double t = 0.0;
                bool found = false;
                while (t < end) {
                    t = std::min(t + step, end);
                    if (gap(t) <= 0.0) {
                        found = true;
                        break;
                    }
                    previous = t;
                }
                // At t = end the ray is at depth s·2, where no surface is lower: gap ≤ 0.
                if (!found) t = end;
                double low = previous, high = t;
                for (int i = 0; i < 40; ++i) {
                    const double middle = 0.5 * (low + high);
                    if (gap(middle) > 0.0) low = middle;
                    else high = middle;
                }
                hit = high;
            }
            const glm::dvec3 p = entry + hit * direction;
            const glm::dvec2 hitUV((p.x + 1.0) * 0.5, (p.y + 1.0) * 0.5);
            if (!insideTile(hitUV)) continue;
            const std::size_t index = static_cast<std::size_t>(row) * size + column;
            ref.valid[index] = 1;
            ref.uv[index] = hitUV;
            ref.lit[index] = reachesLight(f, scale, glm::dvec3(p.x, p.y, surfaceZ(f, scale, hitUV.x, hitUV.y))) ? 1 : 0;
        }
    }
    return ref;
}

std::vector<float> renderFloat(renderer::Renderer& r, const renderer::Camera& camera) {
    renderer::OffscreenTarget target(camera.width, camera.height, renderer::TargetFormat::Rgba32F);
    target.bind();
    r.drawFrame(camera);
    return target.readRgbaFloat();
}

double medianFrameMs(renderer::Renderer& r, const renderer::Camera& camera, int frames) {
    renderer::OffscreenTarget target(camera.width, camera.height);
    target.bind();
    r.drawFrame(camera);  // warm-up: first-use costs (texture residency, shader JIT) stay out
    renderer::finishGl();
    std::vector<double> times;
    for (int i = 0; i < frames; ++i) {
        const auto start = Clock::now();
        r.drawFrame(camera);
        renderer::finishGl();
        times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    }
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

struct Row {
    std::string method;
    std::string shadow;  ///< steep-shadow's ShadowMethod name, empty for the other methods.
    int steps = 0;
    double angle = 0.0;
    double heightScale = 0.0;
    std::string heightMap;
    double rmse = 0.0;
    double shareAbove = 0.0;
    std::optional<double> uvMean, uvP95, shadowMismatch;
    double frameMs = 0.0;
    double timeRatio = 0.0;      ///< Against `normal`, same frame, same run.
    double timeRatioNone = 0.0;  ///< Against `none`.
    double taps = 0.0;
    std::size_t pixels = 0;
};

std::string formatOptional(const std::optional<double>& value) {
    if (!value) return "";
    std::ostringstream out;
    out << *value;
    return out.str();
}

struct FrameTruth {
    double angle;
    renderer::Camera camera;
    Reference ref;
    std::vector<float> truthColor;  ///< Shadowed by ref.lit (the light has no ambient part).
    std::vector<char> mask;         ///< ref.valid and covered by the ground truth.
    double truthUvAgreement = 0.0;  ///< Mean texel distance ground-truth geometry uv vs CPU reference.
};

void measure(const Config& config, FrameTruth& frame, const std::vector<float>& color, const std::vector<float>* uvs,
             const std::vector<float>* taps, const HeightField& field, Row& row) {
    double squared = 0.0;
    std::size_t above = 0, pixels = 0;
    std::vector<double> uvErrors;
    std::size_t shadowCount = 0, shadowWrong = 0;
    double tapSum = 0.0;
    for (std::size_t i = 0; i < frame.mask.size(); ++i) {
        if (!frame.mask[i]) continue;
        ++pixels;
        double worst = 0.0;
        for (int c = 0; c < 3; ++c) {
            const double a = imaging::srgbToLinear(std::clamp(frame.truthColor[i * 4 + c], 0.0f, 1.0f));
            const double b = imaging::srgbToLinear(std::clamp(color[i * 4 + c], 0.0f, 1.0f));
            squared += (a - b) * (a - b);
            worst = std::max(worst, std::abs(a - b));
        }
        if (worst > kPixelErrorThreshold) ++above;
        // Background pixels stay (0, 0, 0, 1); a covered pixel has uv inside the tile (mask), and
        // f₀ = 0 is a shadowed one, which counts like any other.
        const bool covered = uvs != nullptr && ((*uvs)[i * 4] != 0.0f || (*uvs)[i * 4 + 1] != 0.0f ||
                                                (*uvs)[i * 4 + 2] != 0.0f);
        if (covered) {
            const glm::dvec2 d((*uvs)[i * 4] - frame.ref.uv[i].x, (*uvs)[i * 4 + 1] - frame.ref.uv[i].y);
            uvErrors.push_back(std::hypot(d.x * field.width, d.y * field.height));
            if (config.shadows && (*uvs)[i * 4 + 2] >= 0.0f) {
                ++shadowCount;
                if (((*uvs)[i * 4 + 2] > 0.5f) != (frame.ref.lit[i] != 0)) ++shadowWrong;
            }
        }
        if (taps != nullptr) tapSum += (*taps)[i * 4];
    }
    row.pixels = pixels;
    row.rmse = pixels ? std::sqrt(squared / (3.0 * pixels)) : 0.0;
    row.shareAbove = pixels ? static_cast<double>(above) / pixels : 0.0;
    if (!uvErrors.empty()) {
        double sum = 0.0;
        for (double e : uvErrors) sum += e;
        row.uvMean = sum / uvErrors.size();
        std::sort(uvErrors.begin(), uvErrors.end());
        row.uvP95 = uvErrors[std::min(uvErrors.size() - 1, static_cast<std::size_t>(0.95 * uvErrors.size()))];
    }
    if (config.shadows && shadowCount > 0) row.shadowMismatch = static_cast<double>(shadowWrong) / shadowCount;
    row.taps = taps != nullptr && pixels ? tapSum / pixels : fixedFunctionTaps(config.method);
}

bool writeCsv(const std::vector<Row>& rows, const std::filesystem::path& path) {
    std::ofstream out(path);
    out << "method,shadow,steps,angle_deg,height_scale,heightmap,rmse,share_above,uv_err_mean,uv_err_p95,shadow_mismatch,"
           "frame_ms,time_ratio,time_ratio_none,taps_per_pixel,pixels\n";
    for (const Row& r : rows) {
        out << r.method << ',' << r.shadow << ',' << (r.steps ? std::to_string(r.steps) : "") << ',' << r.angle << ',' << r.heightScale
            << ',' << r.heightMap << ',' << r.rmse << ',' << r.shareAbove << ',' << formatOptional(r.uvMean) << ','
            << formatOptional(r.uvP95) << ',' << formatOptional(r.shadowMismatch) << ',' << r.frameMs << ','
            << r.timeRatio << ',' << r.timeRatioNone << ',' << r.taps << ',' << r.pixels << '\n';
    }
    return static_cast<bool>(out);
}

/// "steep-shadow/30", and "steep-shadow:march/30" for the classic light march.
std::string configName(const Row& r) {
    const std::string method = r.shadow == "march" ? r.method + ":march" : r.method;
    return r.steps ? method + "/" + std::to_string(r.steps) : method;
}

std::string fixed(double value, int digits) {
    std::ostringstream out;
    out.setf(std::ios::fixed);
    out.precision(digits);
    out << value;
    return out.str();
}

/// Means over frames of one configuration (optionally at one angle).
struct Summary {
    double rmse = 0, share = 0, uvMean = 0, uvP95 = 0, shadow = 0, ratio = 0, ratioNone = 0, taps = 0;
    int n = 0, uvN = 0, shadowN = 0;
    void add(const Row& r) {
        ++n;
        rmse += r.rmse;
        share += r.shareAbove;
        ratio += r.timeRatio;
        ratioNone += r.timeRatioNone;
        taps += r.taps;
        if (r.uvMean) {
            ++uvN;
            uvMean += *r.uvMean;
            uvP95 += *r.uvP95;
        }
        if (r.shadowMismatch) {
            ++shadowN;
            shadow += *r.shadowMismatch;
        }
    }
    double mean(double total, int count) const { return count ? total / count : 0.0; }
};

/// spec/tradeoff.md "Steep quality": the configurations (castle-steep and displace aside) whose mean
/// uv error, at every view angle on every height map (mean over heightMapScale), is no worse than
/// steep's at its default 30 layers.
std::vector<std::string> steepQualityConfigurations(const std::vector<Row>& rows) {
    std::map<std::string, std::map<std::pair<double, std::string>, Summary>> cells;
    for (const Row& r : rows)
        if (r.uvMean) cells[configName(r)][{r.angle, r.heightMap}].add(r);
    std::vector<std::string> out;
    const auto reference = cells.find("steep/30");
    if (reference == cells.end()) return out;
    for (auto& [name, byCell] : cells) {
        if (name.rfind("castle-steep", 0) == 0 || name.rfind("displace", 0) == 0) continue;
        bool noWorse = true;
        for (auto& [cell, steep] : reference->second) {
            const auto it = byCell.find(cell);
            noWorse = noWorse && it != byCell.end() &&
                      it->second.mean(it->second.uvMean, it->second.uvN) <= steep.mean(steep.uvMean, steep.uvN);
        }
        if (noWorse) out.push_back(name);
    }
    return out;
}

/// The median over a configuration's frames of its frame time against `none`'s.
double medianRatioToNone(const std::vector<Row>& rows, const std::string& name) {
    std::vector<double> ratios;
    for (const Row& r : rows)
        if (configName(r) == name) ratios.push_back(r.timeRatioNone);
    if (ratios.empty()) return 0.0;
    std::nth_element(ratios.begin(), ratios.begin() + ratios.size() / 2, ratios.end());
    return ratios[ratios.size() / 2];
}

bool writeMarkdown(const std::vector<Row>& rows, const std::vector<std::string>& truthNotes, bool quick,
                   const std::filesystem::path& path) {
    std::vector<std::string> order;
    std::map<std::string, Summary> overall;
    std::map<double, std::map<std::string, Summary>> byAngle;
    for (const Row& r : rows) {
        const std::string name = configName(r);
        if (!overall.count(name)) order.push_back(name);
        overall[name].add(r);
        byAngle[r.angle][name].add(r);
    }
    std::ofstream out(path);
    out << "# Technique trade-off" << (quick ? " (quick run)" : "") << "\n\n"
        << "Means over every frame of the sweep (view angles, heightMapScale values, height maps); "
           "spec/tradeoff.md defines each metric. uv errors in texels of the height map; taps counted per "
           "pixel (machine-independent); time ratios are glFinish-timed medians against `normal` and `none` "
           "on the same frame in the same run.\n\n";
    out << "| method/steps | rmse (linear) | px > " << kPixelErrorThreshold
        << " | uv err mean | uv err p95 | shadow mismatch | taps/px | time vs normal | time vs none |\n"
        << "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const std::string& name : order) {
        const Summary& s = overall[name];
        out << "| " << name << " | " << fixed(s.mean(s.rmse, s.n), 4) << " | " << fixed(100 * s.mean(s.share, s.n), 1)
            << "% | " << (s.uvN ? fixed(s.mean(s.uvMean, s.uvN), 2) : "") << " | "
            << (s.uvN ? fixed(s.mean(s.uvP95, s.uvN), 2) : "") << " | "
            << (s.shadowN ? fixed(100 * s.mean(s.shadow, s.shadowN), 1) + "%" : "") << " | "
            << fixed(s.mean(s.taps, s.n), 2) << " | " << fixed(s.mean(s.ratio, s.n), 2) << " | "
            << fixed(s.mean(s.ratioNone, s.n), 2) << " |\n";
    }
    out << "\n## uv error p95 (texels) by view angle\n\n| method/steps |";
    for (const auto& [angle, unused] : byAngle) out << ' ' << angle << "° |";
    out << "\n|---|";
    for (std::size_t i = 0; i < byAngle.size(); ++i) out << "---:|";
    out << '\n';
    for (const std::string& name : order) {
        if (!overall[name].uvN) continue;
        out << "| " << name << " |";
        for (auto& [angle, summaries] : byAngle) {
            const Summary& s = summaries[name];
            out << ' ' << (s.uvN ? fixed(s.mean(s.uvP95, s.uvN), 2) : "") << " |";
        }
        out << '\n';
    }

    // Targets (spec/tradeoff.md "Targets"), per view angle on the mean uv error over scales and maps.
    out << "\n## Targets\n\n| angle | castle-steep uv err / taps | best bumpview at ≤ ½ its taps | met? | best bumpview at ≤ its taps | lower? |\n"
           "|---:|---|---|---|---|---|\n";
    bool allHalf = true, allLower = true;
    for (auto& [angle, summaries] : byAngle) {
        const Summary& castle = summaries["castle-steep/30"];
        if (!castle.uvN) continue;
        const double castleError = castle.mean(castle.uvMean, castle.uvN), castleTaps = castle.mean(castle.taps, castle.n);
        std::string bestHalf, bestEqual;
        double bestHalfError = 1e300, bestEqualError = 1e300;
        for (auto& [name, s] : summaries) {
            if (!s.uvN || name.rfind("castle-steep", 0) == 0 || name.rfind("displace", 0) == 0) continue;
            const double error = s.mean(s.uvMean, s.uvN), taps = s.mean(s.taps, s.n);
            if (taps <= 0.5 * castleTaps && error < bestHalfError) bestHalfError = error, bestHalf = name;
            if (taps <= castleTaps && error < bestEqualError) bestEqualError = error, bestEqual = name;
        }
        const bool half = !bestHalf.empty() && bestHalfError <= castleError;
        const bool lower = !bestEqual.empty() && bestEqualError < castleError;
        allHalf = allHalf && half;
        allLower = allLower && lower;
        out << "| " << angle << "° | " << fixed(castleError, 2) << " / " << fixed(castleTaps, 1) << " | "
            << (bestHalf.empty() ? "-" : bestHalf + ": " + fixed(bestHalfError, 2) + " / " +
                                             fixed(summaries[bestHalf].mean(summaries[bestHalf].taps, summaries[bestHalf].n), 1))
            << " | " << (half ? "yes" : "**no**") << " | "
            << (bestEqual.empty() ? "-" : bestEqual + ": " + fixed(bestEqualError, 2) + " / " +
                                              fixed(summaries[bestEqual].mean(summaries[bestEqual].taps, summaries[bestEqual].n), 1))
            << " | " << (lower ? "yes" : "**no**") << " |\n";
    }
    std::string fastest;
    double fastestRatio = 1e300;
    for (const std::string& name : steepQualityConfigurations(rows)) {
        const double ratio = medianRatioToNone(rows, name);
        if (ratio < fastestRatio) fastestRatio = ratio, fastest = name;
    }
    out << "\nMatches castle-steep's uv error at ≤ ½ its taps at every angle: " << (allHalf ? "**met**" : "**not met**")
        << "; lower error at equal cost at every angle: " << (allLower ? "**met**" : "**not met**") << ".\n";
    out << "Steep quality (uv error no worse than steep/30 at every angle on both maps): ";
    if (fastest.empty()) {
        out << "no configuration.\n";
    } else {
        out << "fastest on these frames " << fastest << ", median " << fixed(fastestRatio, 2)
            << "× the `none` time, i.e. " << fixed(100.0 / fastestRatio, 0) << " % of its frame rate: "
            << (fastestRatio <= 2.0 ? "**met**" : "**not met**")
            << " (the 800×600 worlds: bench/RESULTS.md).\n";
    }
    out << "\n## Ground truth check\n\nMean texel distance between the uv the ground-truth geometry shows and the CPU "
           "ray/height-field intersection, per frame (row-major over map, scale, angle):\n\n";
    for (const std::string& note : truthNotes) out << "- " << note << '\n';
    return static_cast<bool>(out);
}

}  // namespace

bool runTradeoff(const TradeoffOptions& options, std::ostream& log) {
    const auto runStart = Clock::now();
    const int size = options.size > 0 ? options.size : (options.quick ? 96 : 192);
    const int timedFrames = options.quick ? 3 : 7;
    const std::vector<double> angles = options.quick ? std::vector<double>{0, 45, 80, 89}
                                                     : std::vector<double>{0, 20, 40, 60, 70, 80, 85, 89};
    const std::vector<float> scales = options.quick ? std::vector<float>{0.02f, 0.1f}
                                                    : std::vector<float>{0.005f, 0.02f, 0.05f, 0.1f};
    std::vector<HeightMap> maps = {
        {"bumps", kSourceDir / "worlds/textures/bumps_normal_height.png", kSourceDir / "worlds/textures/stones_color.png", {}},
        {"bricks", kSourceDir / "worlds/textures/bricks_normal_height.png", kSourceDir / "worlds/textures/bricks_color.png", {}},
    };
    core::DiagnosticList imageDiagnostics;
    for (HeightMap& map : maps) {
        std::optional<imaging::Image> image = imaging::loadImage(map.normalMap, imageDiagnostics, {});
        if (!image || image->channels() != 4) {
            log << "bumpview bench tradeoff: error: cannot read the RGBA height map '" << map.normalMap.string() << "'\n";
            return false;
        }
        map.field.width = image->width();
        map.field.height = image->height();
        map.field.texels.resize(static_cast<std::size_t>(image->width()) * image->height());
        for (int y = 0; y < image->height(); ++y)
            for (int x = 0; x < image->width(); ++x)
                map.field.texels[static_cast<std::size_t>(y) * image->width() + x] = image->at(x, y, 3);
    }

    std::string error;
    auto context = platform::OsMesaContext::create(size, size, error);
    renderer::GlInfo info;
    if (!context || !context->makeCurrent() ||
        !renderer::loadGl(&platform::OsMesaContext::procAddress, info, error)) {
        log << "bumpview bench tradeoff: error: " << (error.empty() ? "cannot make the OSMesa context current" : error) << '\n';
        return false;
    }
    log << "renderer: " << info.renderer << ", " << size << "x" << size << " px, " << timedFrames << " timed frames\n";

    const std::vector<Config> configs = sweepConfigs(options.quick);
    std::vector<Row> rows;
    std::vector<std::string> truthNotes;
    bool ok = true;
    for (const HeightMap& map : maps) {
        for (float scale : scales) {
            auto techniqueScene = loadWorld(techniqueWorld(map, scale), "<tradeoff-" + map.name + ">", log);
            auto truthScene = loadWorld(groundTruthWorld(map, scale), "<truth-" + map.name + ">", log);
            if (!techniqueScene || !truthScene) {
                log << "bumpview bench tradeoff: error: the generated worlds for '" << map.name << "' did not load\n";
                return false;
            }
            // Ground truth per angle.
            std::vector<FrameTruth> frames;
            {
                renderer::RendererOptions colorOptions;
                colorOptions.method = BumpMethod::Normal;
                renderer::Renderer truthColor(truthScene->diagnostics, colorOptions);
                truthColor.setWorld(truthScene->world, truthScene->sources);
                renderer::RendererOptions uvOptions = colorOptions;
                uvOptions.outputShiftedUV = true;
                renderer::Renderer truthUv(truthScene->diagnostics, uvOptions);
                truthUv.setWorld(truthScene->world, truthScene->sources);
                for (double angle : angles) {
                    FrameTruth frame{angle, frameCamera(angle, size), {}, {}, {}, 0.0};
                    frame.ref = computeReference(map.field, scale, frame.camera);
                    frame.truthColor = renderFloat(truthColor, frame.camera);
                    const std::vector<float> truthUvs = renderFloat(truthUv, frame.camera);
                    frame.mask.assign(frame.ref.valid.size(), 0);
                    double agreement = 0.0;
                    std::size_t agreed = 0;
                    for (std::size_t i = 0; i < frame.mask.size(); ++i) {
                        if (!frame.ref.valid[i] || truthUvs[i * 4 + 2] == 0.0f) continue;
                        frame.mask[i] = 1;
                        if (!frame.ref.lit[i])
                            for (int c = 0; c < 3; ++c) frame.truthColor[i * 4 + c] = 0.0f;
                        agreement += std::hypot((truthUvs[i * 4] - frame.ref.uv[i].x) * map.field.width,
                                                (truthUvs[i * 4 + 1] - frame.ref.uv[i].y) * map.field.height);
                        ++agreed;
                    }
                    frame.truthUvAgreement = agreed ? agreement / agreed : 0.0;
                    truthNotes.push_back(map.name + " s=" + fixed(scale, 3) + " " + fixed(angle, 0) + "°: " +
                                         fixed(frame.truthUvAgreement, 3) + " texels over " + std::to_string(agreed) + " px");
                    frames.push_back(std::move(frame));
                }
            }
            const std::size_t firstRow = rows.size();
            for (const Config& config : configs) {
                renderer::RendererOptions base;
                base.method = config.method;
                base.technique.layerScale = config.layerScale;
                base.technique.shadowMethod = config.shadow;
                renderer::Renderer colorRenderer(techniqueScene->diagnostics, base);
                colorRenderer.setWorld(techniqueScene->world, techniqueScene->sources);
                std::unique_ptr<renderer::Renderer> uvRenderer, tapRenderer;
                if (config.glsl) {
                    renderer::RendererOptions uvOptions = base;
                    uvOptions.outputShiftedUV = true;
                    uvRenderer = std::make_unique<renderer::Renderer>(techniqueScene->diagnostics, uvOptions);
                    uvRenderer->setWorld(techniqueScene->world, techniqueScene->sources);
                    renderer::RendererOptions tapOptions = base;
                    tapOptions.countTaps = true;
                    tapRenderer = std::make_unique<renderer::Renderer>(techniqueScene->diagnostics, tapOptions);
                    tapRenderer->setWorld(techniqueScene->world, techniqueScene->sources);
                }
                for (FrameTruth& frame : frames) {
                    Row row;
                    row.method = std::string(renderer::bumpMethodName(config.method));
                    if (config.method == BumpMethod::SteepShadow) row.shadow = renderer::shadowMethodName(config.shadow);
                    row.steps = config.steps;
                    row.angle = frame.angle;
                    row.heightScale = scale;
                    row.heightMap = map.name;
                    const std::vector<float> color = renderFloat(colorRenderer, frame.camera);
                    std::vector<float> uvs, taps;
                    if (config.glsl) {
                        uvs = renderFloat(*uvRenderer, frame.camera);
                        taps = renderFloat(*tapRenderer, frame.camera);
                    }
                    // `none` ignores the normal map, so its program has no bump uv to report.
                    const bool measuresUV = config.glsl && config.method != BumpMethod::None;
                    measure(config, frame, color, measuresUV ? &uvs : nullptr, config.glsl ? &taps : nullptr,
                            map.field, row);
                    row.frameMs = medianFrameMs(colorRenderer, frame.camera, timedFrames);
                    rows.push_back(row);
                }
                const std::string glErrors = renderer::takeGlErrors();
                if (!glErrors.empty()) {
                    log << "bumpview bench tradeoff: error: GL errors with '" << renderer::bumpMethodName(config.method)
                        << "': " << glErrors << '\n';
                    ok = false;
                }
                if (colorRenderer.statistics().programsFailed != 0) {
                    log << "bumpview bench tradeoff: error: '" << renderer::bumpMethodName(config.method)
                        << "' failed to compile\n";
                    ok = false;
                }
            }
            for (std::size_t i = firstRow; i < rows.size(); ++i) {
                for (std::size_t j = firstRow; j < rows.size(); ++j) {
                    if (rows[j].angle != rows[i].angle) continue;
                    if (rows[j].method == "normal") rows[i].timeRatio = rows[i].frameMs / rows[j].frameMs;
                    if (rows[j].method == "none") rows[i].timeRatioNone = rows[i].frameMs / rows[j].frameMs;
                }
            }
            for (const core::Diagnostic& d : techniqueScene->diagnostics.all())
                log << core::formatDiagnostic(d, techniqueScene->sources) << '\n';
            log << map.name << " s=" << scale << ": done after "
                << fixed(std::chrono::duration<double>(Clock::now() - runStart).count(), 1) << " s\n";
        }
    }

    std::filesystem::create_directories(options.outputDir);
    const std::filesystem::path csv = options.outputDir / "tradeoff.csv";
    if (!writeCsv(rows, csv) || !writeMarkdown(rows, truthNotes, options.quick, options.outputDir / "tradeoff.md")) {
        log << "bumpview bench tradeoff: error: cannot write into '" << options.outputDir.string() << "'\n";
        return false;
    }
    const std::string plot = "/usr/bin/python3 '" + (kSourceDir / "bench/tradeoff/plot_tradeoff.py").string() + "' '" +
                             csv.string() + "' '" + (options.outputDir / "tradeoff.png").string() + "'";
    if (std::system(plot.c_str()) != 0) {
        log << "bumpview bench tradeoff: error: the plot script failed: " << plot << '\n';
        ok = false;
    }
    log << "wrote " << csv.string() << ", tradeoff.md, tradeoff.png after "
        << fixed(std::chrono::duration<double>(Clock::now() - runStart).count(), 1) << " s\n";
    return ok;
}

}  // namespace bumpview::bench
