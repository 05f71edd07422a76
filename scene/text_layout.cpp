#include "scene/text_layout.h"

#include <algorithm>
#include <cmath>

#include "core/assert.h"
#include "core/diagnostics.h"
#include "core/shortest_decimal.h"
#include "nodes/node.h"
#include "scene/appearance.h"

namespace bumpview::scene {

namespace {

struct JustifyName {
    const char* name;
    TextJustify value;
};
constexpr JustifyName kJustifyNames[] = {
    {"FIRST", TextJustify::First}, {"BEGIN", TextJustify::Begin}, {"MIDDLE", TextJustify::Middle}, {"END", TextJustify::End}};

/// Entry `index` of FontStyle.justify; an absent or empty entry is the default (§15.4.1: major
/// BEGIN, minor FIRST).
TextJustify justifyEntry(const nodes::Node& fontStyle, const nodes::MFString& justify, std::size_t index,
                         core::DiagnosticSink& sink) {
    const TextJustify fallback = index == 0 ? TextJustify::Begin : TextJustify::First;
    if (index >= justify.size() || justify[index].empty()) return fallback;
    for (const JustifyName& entry : kJustifyNames)
        if (justify[index] == entry.name) return entry.value;
    sink.warning(fontStyle.loc(), std::string{"'FontStyle': 'justify' "} + (index == 0 ? "major" : "minor") +
                                      " value '" + justify[index] +
                                      "' is not 'FIRST', 'BEGIN', 'MIDDLE' or 'END'; using '" +
                                      (index == 0 ? "BEGIN" : "FIRST") + "'");
    return fallback;
}

}  // namespace

TextStyle textStyle(const nodes::Node& text, core::DiagnosticSink& sink) {
    TextStyle style;
    const nodes::SFNode* field = text.find<nodes::SFNode>("fontStyle");
    const nodes::Node* fontStyle = field != nullptr && *field != nullptr ? (*field)->effective() : nullptr;
    if (fontStyle == nullptr || !fontStyle->type().isA("FontStyle")) return style;
    auto warn = [&](const std::string& message) { sink.warning(fontStyle->loc(), "'FontStyle': " + message); };

    if (const auto* family = fontStyle->find<nodes::MFString>("family"); family != nullptr && !family->empty())
        style.families = *family;
    const std::string& name = fontStyle->get<nodes::SFString>("style");
    if (name == "BOLD" || name == "BOLDITALIC") style.bold = true;
    if (name == "ITALIC" || name == "BOLDITALIC") style.italic = true;
    if (name != "PLAIN" && name != "BOLD" && name != "ITALIC" && name != "BOLDITALIC" && !name.empty())
        warn("'style' is '" + name + "', expected 'PLAIN', 'BOLD', 'ITALIC' or 'BOLDITALIC'; using 'PLAIN'");

    const float size = fontStyle->get<nodes::SFFloat>("size");
    if (std::isfinite(size) && size > 0.0f) style.size = size;
    else warn("'size' must be a number > 0, found " + core::shortestDecimal(size) + "; using 1");
    const float spacing = fontStyle->get<nodes::SFFloat>("spacing");
    if (std::isfinite(spacing) && spacing >= 0.0f) style.spacing = spacing;
    else warn("'spacing' must be a number >= 0, found " + core::shortestDecimal(spacing) + "; using 1");

    const nodes::MFString& justify = fontStyle->get<nodes::MFString>("justify");
    style.major = justifyEntry(*fontStyle, justify, 0, sink);
    style.minor = justifyEntry(*fontStyle, justify, 1, sink);
    if (style.major == TextJustify::First) style.major = TextJustify::Begin;  // §15.2.2.3: FIRST is BEGIN on the major axis
    if (!fontStyle->get<nodes::SFBool>("horizontal"))
        warn("vertical text ('horizontal' FALSE) is not supported; the lines are drawn horizontally");
    style.leftToRight = fontStyle->get<nodes::SFBool>("leftToRight");
    style.topToBottom = fontStyle->get<nodes::SFBool>("topToBottom");
    return style;
}

TextLayout layoutText(const TextStyle& style, const TextMetrics& metrics, std::span<const float> lengths,
                      float maxExtent) {
    BUMPVIEW_ASSERT(style.size > 0.0f, "scene::layoutText(): size must be > 0");
    TextLayout layout;
    const std::size_t count = metrics.advances.size();
    if (count == 0) return layout;

    // The line box is size tall (Castle Game Engine's rule, spec/rendering.md "Text"); a font
    // without one (a zero box) falls back to 1 em = size.
    const float box = metrics.ascent + metrics.descent;
    const float perEm = std::isfinite(box) && box > 0.0f ? style.size / box : style.size;

    // Widths in local units, after Text.length (per line) and then Text.maxExtent (all lines).
    std::vector<float> widths(count);
    std::vector<float> xScales(count, perEm);
    for (std::size_t i = 0; i < count; ++i) {
        const float natural = std::max(0.0f, metrics.advances[i]) * perEm;
        widths[i] = natural;
        if (i < lengths.size() && std::isfinite(lengths[i]) && lengths[i] > 0.0f && natural > 0.0f) {
            xScales[i] *= lengths[i] / natural;
            widths[i] = lengths[i];
        }
    }
    const float longest = *std::max_element(widths.begin(), widths.end());
    if (maxExtent > 0.0f && longest > maxExtent) {
        const float squeeze = maxExtent / longest;
        for (std::size_t i = 0; i < count; ++i) {
            widths[i] *= squeeze;
            xScales[i] *= squeeze;
        }
    }

    // Baselines: line i is i·size·spacing below (topToBottom) or above the first.
    const float step = style.size * style.spacing * (style.topToBottom ? -1.0f : 1.0f);
    const float ascent = metrics.ascent * perEm;
    const float descent = metrics.descent * perEm;
    const float lastBaseline = step * static_cast<float>(count - 1);
    const float top = std::max(0.0f, lastBaseline) + ascent;
    const float bottom = std::min(0.0f, lastBaseline) - descent;
    // Minor justification moves the whole block; BEGIN is the first line's outer edge,
    // END the last line's (for topToBottom the top and the bottom of the block).
    float shiftY = 0.0f;
    switch (style.minor) {
        case TextJustify::First: shiftY = 0.0f; break;
        case TextJustify::Begin: shiftY = style.topToBottom ? -top : -bottom; break;
        case TextJustify::Middle: shiftY = -(top + bottom) * 0.5f; break;
        case TextJustify::End: shiftY = style.topToBottom ? -bottom : -top; break;
    }

    layout.lines.resize(count);
    layout.min = glm::vec2{0.0f, bottom + shiftY};
    layout.max = glm::vec2{0.0f, top + shiftY};
    bool first = true;
    for (std::size_t i = 0; i < count; ++i) {
        // Major justification per line; right-to-left text begins at x = 0 and runs to -x.
        float left = 0.0f;
        switch (style.major) {
            case TextJustify::First:
            case TextJustify::Begin: left = style.leftToRight ? 0.0f : -widths[i]; break;
            case TextJustify::Middle: left = -widths[i] * 0.5f; break;
            case TextJustify::End: left = style.leftToRight ? -widths[i] : 0.0f; break;
        }
        TextLine& line = layout.lines[i];
        line.origin = glm::vec2{left, step * static_cast<float>(i) + shiftY};
        line.xScale = xScales[i];
        line.yScale = perEm;
        layout.min.x = first ? left : std::min(layout.min.x, left);
        layout.max.x = first ? left + widths[i] : std::max(layout.max.x, left + widths[i]);
        first = false;
    }
    return layout;
}

TextMetrics estimatedTextMetrics(const nodes::Node& text) {
    TextMetrics metrics;
    for (const std::string& line : text.get<nodes::MFString>("string")) {
        // Characters are counted as UTF-8 lead bytes (continuation bytes are 10xxxxxx).
        const auto characters = std::count_if(line.begin(), line.end(), [](char c) {
            return (static_cast<unsigned char>(c) & 0xc0u) != 0x80u;
        });
        metrics.advances.push_back(0.6f * static_cast<float>(characters));
    }
    return metrics;
}

}  // namespace bumpview::scene
