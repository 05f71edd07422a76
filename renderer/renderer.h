#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "core/fwd.h"
#include "renderer/auto_method.h"
#include "renderer/camera.h"
#include "renderer/shader_key.h"
#include "renderer/statistics.h"
#include "renderer/technique_options.h"
#include "scene/world_view.h"

namespace bumpview::renderer {

struct RendererOptions {
    BumpMethod method = BumpMethod::None;
    /// Per-run settings of the techniques (e.g. the emboss variant).
    TechniqueOptions technique{};
    /// For bench/: every lit surface writes the number of texture fetches its pixel made
    /// (red, a whole number; green/blue 0, alpha 1) instead of its colour. Read it from an
    /// Rgba32F target. spec/techniques.md "Cost" has each technique's formula.
    bool countTaps = false;
    /// For bench/: every lit surface writes its shifted bump texture coordinate instead of its
    /// colour: (u', v', shadow factor of light 0 or −1 where its bumpShadow hook did not run, 1).
    /// Read it from an Rgba32F target. spec/tradeoff.md "Debug output".
    bool outputShiftedUV = false;
    /// `--flip-green`: every normal map is read as DirectX-style (green = down): n.y is
    /// negated after decoding (spec/extension.md §2), done once when the map is uploaded.
    bool flipGreen = false;
    /// `--method auto`: when set, every bump-mapped shape gets, each frame, the cheapest measured
    /// configuration whose uv error (texels, 95th percentile) at its view angle and
    /// heightMapScale stays at or under this bound (AutoMethodTable::choose, spec/tradeoff.md
    /// "Auto"); `method` and `technique.layerScale` are then ignored for bump-mapped shapes.
    /// Expects: > 0.
    std::optional<double> autoMaxError;
    /// The table auto mode chooses from; nullptr = AutoMethodTable::builtIn(). Must outlive the renderer.
    const AutoMethodTable* autoTable = nullptr;
};

/// Draws a scene::WorldView with the X3D lighting model (spec/rendering.md) into
/// the currently bound framebuffer. Owns every GPU cache (meshes, textures,
/// programs); setWorld() does all geometry work and uploads, drawFrame() only
/// sets uniforms and draws.
///
/// Expects: created, used and destroyed while the same context is current, after
/// loadGl() succeeded for it. The WorldView and the Scene it points into must
/// outlive the renderer's use of them (until the next setWorld or destruction).
class Renderer {
public:
    /// Bad input found while preparing (missing textures, shader errors) goes to `sink`.
    explicit Renderer(core::DiagnosticSink& sink, RendererOptions options = {});
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    /// Prepares `world` for drawing: meshes built and uploaded, textures uploaded,
    /// programs compiled for the variants used. `sources` resolves texture URLs
    /// relative to the file that contains each texture node.
    void setWorld(const scene::WorldView& world, const core::SourceManager& sources);
    /// Changes the bump technique and leaves auto mode; shapes are prepared again (cached
    /// meshes and textures are reused). Returns false, changing nothing, when the method is
    /// not implemented (isImplemented()).
    bool setMethod(BumpMethod method);
    /// The global technique (in auto mode: the one shapes start with before their first frame).
    BumpMethod method() const;
    /// Auto mode (RendererOptions::autoMaxError): each bump-mapped shape's choice in the last
    /// frame, in the world's shape order. Empty outside auto mode.
    const std::vector<AutoShapeChoice>& autoChoicesLastFrame() const;
    /// Rotates every light (directions, and locations about the world's centre) and the
    /// headlight by `rotation` (world space); for interactive light moving.
    void setLightRotation(const glm::quat& rotation);

    /// Draws one frame with `camera` into the bound framebuffer (viewport camera.width × camera.height).
    void drawFrame(const Camera& camera);

    const Statistics& statistics() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace bumpview::renderer
