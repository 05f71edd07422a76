#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "renderer/shader_key.h"
#include "scene/world_view.h"

namespace bumpview::renderer {

/// One row of the measured trade-off table (bench/results/tradeoff.csv, spec/tradeoff.md).
struct MeasuredConfig {
    BumpMethod method = BumpMethod::Normal;
    int steps = 0;            ///< Layers at grazing incidence; 0 for unlayered methods.
    double angleDegrees = 0.0;
    double heightScale = 0.0;
    std::string heightMap;
    double uvErrorP95 = 0.0;  ///< Texels of the height map.
    double taps = 0.0;        ///< Counted texture fetches per pixel.
};

/// What `--method auto` picked for one shape and frame.
struct AutoChoice {
    BumpMethod method = BumpMethod::Normal;
    float layerScale = 1.0f;    ///< TechniqueOptions::layerScale for it.
    int steps = 0;
    double expectedError = 0.0; ///< Measured uv error p95 (texels), worst height map, at the table's next larger angle and scale.
    double taps = 0.0;
    bool withinBound = false;   ///< False: nothing met the bound; the most accurate configuration was taken.
};

/// The table `--method auto` chooses from: the measured trade-off CSV, embedded at build time
/// from bench/results/tradeoff.csv (renderer/embed_tradeoff.cmake).
class AutoMethodTable {
public:
    /// The embedded table. Empty (choose() gives `normal`) when the project was built without one.
    static const AutoMethodTable& builtIn();
    /// Parses a tradeoff.csv (header row with at least method, steps, angle_deg, height_scale,
    /// heightmap, uv_err_p95, taps_per_pixel). Rows without a uv error are skipped; nullopt when
    /// a column is missing or a value does not parse.
    static std::optional<AutoMethodTable> fromCsv(std::string_view text);

    /// The cheapest configuration (fewest taps; then lowest error) whose measured error at the
    /// next larger measured angle and height scale (the largest measured, beyond the table)
    /// stays at or under `maxError` texels on every height map. Candidates: normal, parallax,
    /// parallax-limited, steep, steep-shadow and relief at every measured step count.
    AutoChoice choose(double angleDegrees, double heightScale, double maxError) const;

    /// The smallest measured view angle ≥ `angleDegrees`, else the largest measured (0 when empty).
    double measuredAngle(double angleDegrees) const;
    /// The smallest measured heightMapScale ≥ `heightScale`, else the largest measured (0 when empty).
    double measuredScale(double heightScale) const;

    bool empty() const { return rows_.empty(); }
    const std::vector<MeasuredConfig>& rows() const { return rows_; }

private:
    std::vector<MeasuredConfig> rows_;
    std::vector<double> angles_;  ///< Measured angles, sorted, unique.
    std::vector<double> scales_;  ///< Measured heightMapScale values, sorted, unique.
};

/// What auto mode gave one bump-mapped shape in a frame (Renderer::autoChoicesLastFrame()).
struct AutoShapeChoice {
    const scene::ShapeInstance* shape = nullptr;
    double viewAngleDegrees = 0.0;  ///< shapeViewAngleDegrees() from the frame's camera.
    AutoChoice choice;
};

/// The angle (degrees, 0 = head-on) between the view from `eye` (world space) to the centre of a
/// flat shape and its normal: the axis of the smallest extent of its local bounds, when that is
/// at most 5 % of the largest, taken to world space. Other shapes face every way: 89 (the worst
/// measured case).
double shapeViewAngleDegrees(const scene::ShapeInstance& shape, const glm::vec3& eye);

}  // namespace bumpview::renderer
