#include "internal/text_cache.h"

#include <cmath>
#include <string>

#include "core/assert.h"
#include "core/diagnostics.h"
#include "core/shortest_decimal.h"
#include "imaging/font.h"
#include "nodes/node.h"
#include "scene/appearance.h"
#include "scene/text_layout.h"

namespace bumpview::renderer {

namespace {

std::string quotedList(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& name : names) out += (out.empty() ? "'" : ", '") + name + "'";
    return out;
}

/// Text.length with negative or non-finite entries replaced by 0 (no length), warned once.
std::vector<float> checkedLengths(const nodes::Node& text, core::DiagnosticSink& sink) {
    std::vector<float> lengths = text.get<nodes::MFFloat>("length");
    for (std::size_t i = 0; i < lengths.size(); ++i) {
        if (std::isfinite(lengths[i]) && lengths[i] >= 0.0f) continue;
        sink.warning(text.loc(), "'Text': 'length' values must be numbers >= 0, found " + core::shortestDecimal(lengths[i]) +
                                     " for line " + std::to_string(i) + "; that line keeps its natural length");
        lengths[i] = 0.0f;
    }
    return lengths;
}

}  // namespace

const TextCache::Entry& TextCache::get(const nodes::Node& text, core::DiagnosticSink& sink) {
    BUMPVIEW_ASSERT(text.type().isA("Text"), "renderer::TextCache::get(): not a Text node");
    std::unique_ptr<Entry>& slot = entries_[&text];
    if (slot != nullptr) return *slot;
    slot = std::make_unique<Entry>();
    Entry& entry = *slot;
    entry.solid = text.get<nodes::SFBool>("solid");

    const scene::TextStyle style = scene::textStyle(text, sink);
    const nodes::SFNode& fontStyle = text.get<nodes::SFNode>("fontStyle");
    const core::SourceLoc styleLoc = fontStyle != nullptr ? fontStyle->loc() : text.loc();
    const imaging::FontChoice font = imaging::chooseFont({style.families, style.bold, style.italic});
    if (!font.matched)
        sink.warning(styleLoc, "'FontStyle': no installed font for 'family' " + quotedList(style.families) +
                                   "; using 'SERIF'");

    const nodes::MFString& lines = text.get<nodes::MFString>("string");
    std::string error;
    std::optional<imaging::TextRaster> raster = imaging::rasterizeText(lines, font.path, !style.leftToRight, {}, error);
    if (!raster) {
        sink.warning(text.loc(), "'Text': cannot draw it with font '" + font.family + "': " + error);
        return entry;
    }

    float maxExtent = text.get<nodes::SFFloat>("maxExtent");
    if (!std::isfinite(maxExtent) || maxExtent < 0.0f) {
        sink.warning(text.loc(), "'Text': 'maxExtent' must be a number >= 0, found " + core::shortestDecimal(maxExtent) +
                                     "; using 0 (no limit)");
        maxExtent = 0.0f;
    }
    scene::TextMetrics metrics;
    metrics.ascent = raster->rowAscent;
    metrics.descent = raster->rowDescent;
    for (const imaging::TextRaster::Line& line : raster->lines) metrics.advances.push_back(line.advance);
    const scene::TextLayout layout = scene::layoutText(style, metrics, checkedLengths(text, sink), maxExtent);

    // Each line's band of the image around its pen origin: the band's rows run from the
    // ascent (plus padding) above the baseline to the descent below it.
    const float perEm = static_cast<float>(raster->pixelsPerEm);
    const float width = static_cast<float>(raster->image.width());
    const float height = static_cast<float>(raster->image.height());
    const float pad = static_cast<float>(raster->padding);
    for (std::size_t i = 0; i < raster->lines.size(); ++i) {
        const imaging::TextRaster::Line& line = raster->lines[i];
        if (line.advance <= 0.0f) continue;  // an empty line: nothing to draw
        const scene::TextLine& placed = layout.lines[i];
        const glm::vec2 scale{placed.xScale / perEm, placed.yScale / perEm};
        geometry::TexturedQuad& quad = entry.quads.emplace_back();
        quad.min = placed.origin + glm::vec2{-pad, -static_cast<float>(raster->descentPixels) - pad} * scale;
        quad.max = placed.origin +
                   glm::vec2{static_cast<float>(line.width) - pad, static_cast<float>(raster->ascentPixels) + pad} * scale;
        // Texture t = 0 is the image's bottom row.
        quad.uvMin = {0.0f, 1.0f - static_cast<float>(line.y + line.height) / height};
        quad.uvMax = {static_cast<float>(line.width) / width, 1.0f - static_cast<float>(line.y) / height};
    }
    entry.image = std::move(raster->image);
    return entry;
}

geometry::MeshData TextCache::mesh(const nodes::Node& text, const geometry::Requirements& requirements,
                                   core::DiagnosticSink& sink) {
    const Entry& entry = get(text, sink);
    return geometry::texturedQuadMesh(entry.quads, requirements, entry.solid);
}

}  // namespace bumpview::renderer
