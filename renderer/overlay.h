#pragma once

#include <memory>

#include "core/fwd.h"
#include "imaging/fwd.h"

namespace bumpview::renderer {

/// A screen-space image drawn over a finished frame: the viewer's text overlay (method,
/// navigation mode, frame time; imaging::textPanel). It is not part of the scene: it has
/// its own program and texture, and its uploads are not counted in the Renderer's
/// Statistics. Expects: a current context for every call, including destruction.
class Overlay {
public:
    explicit Overlay(core::DiagnosticSink& sink);
    ~Overlay();
    Overlay(const Overlay&) = delete;
    Overlay& operator=(const Overlay&) = delete;

    /// Replaces the image (1-4 channels, stored values, row 0 at the top) and uploads it
    /// once; an empty image hides the overlay.
    void setImage(const imaging::Image& image);
    /// Draws the image unscaled, its top-left corner `margin` pixels in from the top-left of
    /// a `viewportWidth` x `viewportHeight` viewport, blended by its alpha, without depth test.
    void draw(int viewportWidth, int viewportHeight, int margin) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace bumpview::renderer
