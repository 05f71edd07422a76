#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "core/fwd.h"
#include "nodes/fwd.h"

namespace bumpview::scene {

/// FontStyle.justify values (ISO/IEC 19775-1 §15.4.1).
enum class TextJustify : std::uint8_t { First, Begin, Middle, End };

/// A Text node's FontStyle after validation (spec/geometry.md "Text").
struct TextStyle {
    /// FontStyle.family in preference order: "SERIF", "SANS", "TYPEWRITER" or font names.
    std::vector<std::string> families{"SERIF"};
    bool bold = false;
    bool italic = false;
    float size = 1.0f;     ///< Local units per em (> 0).
    float spacing = 1.0f;  ///< Baselines are size·spacing apart (>= 0).
    TextJustify major = TextJustify::Begin;
    TextJustify minor = TextJustify::First;
    bool leftToRight = true;
    bool topToBottom = true;
};

/// The style of `text` (a Text node) from its fontStyle, the defaults without one. Bad
/// values are warned at the FontStyle node and replaced by their defaults.
TextStyle textStyle(const nodes::Node& text, core::DiagnosticSink& sink);

/// What the font says about one Text node's lines, in em. The line box, from `descent` below
/// the baseline to `ascent` above it, is FontStyle.size tall: 1 em = size / (ascent + descent)
/// local units (spec/rendering.md "Text"; 1 em = size when the box is 1 em).
struct TextMetrics {
    std::vector<float> advances;  ///< Pen advance of each line (the sum of its glyph advances).
    float ascent = 0.8f;          ///< The line box above the baseline.
    float descent = 0.2f;         ///< The line box below the baseline (positive).
};

/// One line placed in the Text node's local coordinates.
struct TextLine {
    glm::vec2 origin{0.0f};  ///< Pen origin on the baseline: the line's left end.
    float xScale = 1.0f;     ///< Local units per em along x (as yScale, times a length/maxExtent squeeze).
    float yScale = 1.0f;     ///< Local units per em along y: size / (ascent + descent).
};

struct TextLayout {
    std::vector<TextLine> lines;
    glm::vec2 min{0.0f};  ///< The box of every line's line box; min = max = 0 without lines.
    glm::vec2 max{0.0f};
};

/// Places the lines of a Text node (ISO/IEC 19775-1 §15.2.2): glyphs scaled so that the line
/// box is size tall, baselines size·spacing apart, the first at y = 0 for minor FIRST; major
/// justification along x; line i squeezed or
/// stretched to lengths[i] when > 0; all lines squeezed to maxExtent when the longest is
/// longer (0: no limit). Expects: style from textStyle() (size > 0).
TextLayout layoutText(const TextStyle& style, const TextMetrics& metrics, std::span<const float> lengths,
                      float maxExtent);

/// Metrics that stand in for a font's where none is read (scene bounds, spec/scene.md):
/// every character advances 0.6 em, ascent 0.8 em, descent 0.2 em.
TextMetrics estimatedTextMetrics(const nodes::Node& text);

}  // namespace bumpview::scene
