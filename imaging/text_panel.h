#pragma once

#include <string>
#include <vector>

#include "core/fwd.h"
#include "imaging/image.h"

namespace bumpview::imaging {

struct TextPanelOptions {
    int fontSize = 16;          ///< pixels
    int padding = 6;            ///< pixels around the text
    float backgroundAlpha = 0.6f;  ///< of the black panel behind the text
    /// TrueType font found by OpenImageIO's font search (Debian: fonts-dejavu-core), or a path to a .ttf file.
    std::string font = "DejaVuSans";
};

/// White `lines` of text, left-aligned, one under the other, on a translucent black panel just large
/// enough for them: RGBA, sRGB-encoded, straight (not premultiplied) alpha. For overlays drawn over a
/// frame. When the font cannot be used, reports one warning to `sink` (when given) and returns an empty
/// image. Expects: fontSize >= 1, padding >= 0.
Image textPanel(const std::vector<std::string>& lines, const TextPanelOptions& options = {},
                core::DiagnosticSink* sink = nullptr);

}  // namespace bumpview::imaging
