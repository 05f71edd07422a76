#include "bake_test_util.h"

#include "parser/load.h"
#include "parser/writer.h"

namespace bumpview::testing {

std::unique_ptr<BakedWorld> bakeWorld(const std::string& path, const std::string& text, renderer::BumpMethod method) {
    auto baked = std::make_unique<BakedWorld>();
    parser::LoadOptions load;
    load.loadInlines = false;  // as `bumpview convert`
    const auto read = [&](core::DiagnosticList& diagnostics) {
        return text.empty() ? parser::loadFile(path, baked->sources, diagnostics, load)
                            : parser::loadString(text, path, baked->sources, diagnostics, load);
    };
    baked->original = read(baked->originalDiagnostics);
    const std::unique_ptr<nodes::Scene> copy = read(baked->bakeDiagnostics);
    renderer::BakeOptions options;
    options.method = method;
    baked->statistics = renderer::bakeGeometryInto(*copy, options, baked->bakeDiagnostics);
    baked->text = parser::writeClassic(*copy, nodes::Encoding::X3dClassic);
    baked->reloaded = parser::loadString(baked->text, path, baked->sources, baked->reloadDiagnostics, load);
    return baked;
}

}  // namespace bumpview::testing
