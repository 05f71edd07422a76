#pragma once

#include "parser/lexer.h"
#include "parser/scene_builder.h"

namespace bumpview::parser {

/// Reads the classic encodings (VRML 2.0, ISO/IEC 14772-1, and X3D classic, ISO/IEC 19776-2)
/// after the header line, driving `builder`. Recursive descent; the builder enforces the
/// nesting limit, so recursion stays within LoadOptions::maxNestingDepth levels.
///
/// A long text is cut into parts at likely top-level statement boundaries, and the parts after
/// the first are read on their own threads into their own scenes (LoadOptions::parallelPartBytes,
/// spec/limits.md "Top-level statements in parallel"). The file's own parse takes a part in when
/// it ends exactly where the part begins and the part read without a diagnostic and without
/// needing what came before it (a DEF, a PROTO, the header); otherwise it reads on from there
/// itself. Either way the scene and the diagnostics are those of the serial parse.
void parseClassic(LoadContext& context, Lexer& lexer, SceneBuilder& builder);

}  // namespace bumpview::parser
