#include "imaging/text_panel.h"

#include <algorithm>

#include "core/assert.h"
#include "core/diagnostics.h"
#include "imaging/oiio_api.h"

namespace bumpview::imaging {

Image textPanel(const std::vector<std::string>& lines, const TextPanelOptions& options, core::DiagnosticSink* sink) {
    BUMPVIEW_ASSERT(options.fontSize >= 1 && options.padding >= 0, "imaging::textPanel(): bad options");
    auto fail = [&](const std::string& reason) {
        if (sink) sink->warning({}, "cannot render overlay text with font '" + options.font + "': " + reason);
        return Image{};
    };
    std::string unavailable;
    const oiio::Api* module = oiio::api(&unavailable);
    if (module == nullptr) return fail(unavailable);
    // Lines are a fixed pitch apart so the panel does not jump as digits change.
    const int pitch = options.fontSize * 5 / 4;
    int width = 0;
    for (const std::string& line : lines) {
        if (line.empty()) continue;
        const int end = module->textWidth(line, options.fontSize, options.font);
        if (end < 0) return fail("the font was not found");
        width = std::max(width, end);
    }
    if (width == 0) return Image{};
    width += 2 * options.padding;
    const int height = pitch * static_cast<int>(lines.size()) + 2 * options.padding;
    Image panel{width, height, 4, ColorEncoding::Srgb};
    for (std::size_t i = 3; i < panel.pixels().size(); i += 4) panel.pixels()[i] = options.backgroundAlpha;
    const float white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (lines[i].empty()) continue;
        // The baseline; the ascent is about 0.8 of the size for DejaVu.
        const int baseline = options.padding + static_cast<int>(i) * pitch + options.fontSize * 4 / 5;
        const std::string reason =
            module->drawText({panel.pixels().data(), width, height, 4}, options.padding, baseline, lines[i],
                             options.fontSize, options.font, white, oiio::Align::Start, oiio::Align::Start, 0, width,
                             0, height);
        if (!reason.empty()) return fail(reason);
    }
    return panel;
}

}  // namespace bumpview::imaging
