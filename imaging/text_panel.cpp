#include "imaging/text_panel.h"

#include <algorithm>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "core/assert.h"
#include "core/diagnostics.h"

namespace bumpview::imaging {

Image textPanel(const std::vector<std::string>& lines, const TextPanelOptions& options, core::DiagnosticSink* sink) {
    BUMPVIEW_ASSERT(options.fontSize >= 1 && options.padding >= 0, "imaging::textPanel(): bad options");
    auto fail = [&](const std::string& reason) {
        if (sink) sink->warning({}, "cannot render overlay text with font '" + options.font + "': " + reason);
        return Image{};
    };
    // Lines are a fixed pitch apart so the panel does not jump as digits change.
    const int pitch = options.fontSize * 5 / 4;
    int width = 0;
    for (const std::string& line : lines) {
        if (line.empty()) continue;
        const OIIO::ROI extent = OIIO::ImageBufAlgo::text_size(line, options.fontSize, options.font);
        if (!extent.defined()) return fail("the font was not found");
        width = std::max(width, extent.xend);
    }
    if (width == 0) return Image{};
    width += 2 * options.padding;
    const int height = pitch * static_cast<int>(lines.size()) + 2 * options.padding;
    OIIO::ImageBuf panel{OIIO::ImageSpec{width, height, 4, OIIO::TypeDesc::FLOAT}};
    const float background[4] = {0.0f, 0.0f, 0.0f, options.backgroundAlpha};
    OIIO::ImageBufAlgo::fill(panel, background);
    const float white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (lines[i].empty()) continue;
        // render_text's y is the baseline; the ascent is about 0.8 of the size for DejaVu.
        const int baseline = options.padding + static_cast<int>(i) * pitch + options.fontSize * 4 / 5;
        if (!OIIO::ImageBufAlgo::render_text(panel, options.padding, baseline, lines[i], options.fontSize,
                                             options.font, white)) {
            std::string reason = panel.geterror();
            while (!reason.empty() && (reason.back() == '\n' || reason.back() == '.')) reason.pop_back();
            return fail(reason);
        }
    }
    Image result{width, height, 4, ColorEncoding::Srgb};
    panel.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, result.pixels().data());
    return result;
}

}  // namespace bumpview::imaging
