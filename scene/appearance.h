#pragma once

#include <set>
#include <string_view>
#include <utility>

#include "core/fwd.h"
#include "nodes/fwd.h"
#include "scene/world_view.h"

namespace bumpview::scene {

/// Sends a warning about a node at most once per (node, message kind), so that a USEd
/// Appearance reached many times reports once (spec/extension.md "once per Appearance node").
class OnceReporter {
public:
    explicit OnceReporter(core::DiagnosticSink& sink) : sink_{sink} {}
    void warning(const nodes::Node& node, std::string_view kind, std::string message);
    void error(const nodes::Node& node, std::string_view kind, std::string message);
    core::DiagnosticSink& sink() { return sink_; }

private:
    bool first(const nodes::Node& node, std::string_view kind);
    core::DiagnosticSink& sink_;
    std::set<std::pair<const nodes::Node*, std::string>> reported_;
};

/// Field `name` of `node` (an SFFloat), clamped to [low, high]; `high` may be infinity. A value
/// outside is reported once per node and field: "'shininess' must be in [0, 1], found -5; using 0"
/// or "'intensity' must be >= 0, found -1; using 0" (spec/scene.md "Ranges").
float rangedFloat(const nodes::Node& node, std::string_view name, float fallback, float low, float high,
                  OnceReporter& reporter);
/// The same for an SFColor (each component in [0, 1]) or an SFVec3f (each in [low, high]).
glm::vec3 rangedColor(const nodes::Node& node, std::string_view name, glm::vec3 fallback, OnceReporter& reporter);
glm::vec3 rangedVec3(const nodes::Node& node, std::string_view name, glm::vec3 fallback, float low, float high,
                     OnceReporter& reporter);

/// Fills material, textures, bump, requirements, alphaMode and transparent of `shape` from
/// shape.appearance and shape.geometry (both already set). Rules: spec/scene.md §4 and
/// spec/extension.md §3-§4.
void resolveAppearanceInto(ShapeInstance& shape, OnceReporter& reporter);

}  // namespace bumpview::scene
