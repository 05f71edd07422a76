#pragma once

// Private to the renderer: Text nodes as a glyph texture plus one quad per line
// (spec/rendering.md "Text").

#include <memory>
#include <unordered_map>
#include <vector>

#include "core/fwd.h"
#include "geometry/mesh.h"
#include "geometry/textured_quads.h"
#include "imaging/image.h"

namespace bumpview::nodes {
class Node;
}

namespace bumpview::renderer {

/// Each Text node's lines drawn once (imaging::rasterizeText) and laid out once
/// (scene::layoutText); warnings about its FontStyle and font go out the first time.
class TextCache {
public:
    struct Entry {
        imaging::Image image;  ///< Intensity + alpha; empty when nothing can be drawn.
        std::vector<geometry::TexturedQuad> quads;  ///< One per line, in the Text's local coordinates.
        bool solid = false;
    };
    /// Expects: text.type().isA("Text").
    const Entry& get(const nodes::Node& text, core::DiagnosticSink& sink);
    /// The quads of `text` as a mesh with what `requirements` asks for.
    geometry::MeshData mesh(const nodes::Node& text, const geometry::Requirements& requirements,
                            core::DiagnosticSink& sink);

private:
    std::unordered_map<const nodes::Node*, std::unique_ptr<Entry>> entries_;
};

}  // namespace bumpview::renderer
