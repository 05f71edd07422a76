// Round trips over the whole public corpus: load, write, load the written text,
// write again; both written texts must be byte-identical, in every encoding.
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/diagnostics.h"
#include "core/source_file.h"
#include "parser/load.h"
#include "parser/writer.h"

namespace bumpview::parser {
namespace {

std::vector<std::string> corpusWorlds() {
    std::ifstream manifest(std::string{BUMPVIEW_CORPUS_DIR} + "/MANIFEST.tsv");
    std::vector<std::string> paths;
    std::string line;
    std::getline(manifest, line);  // header: id, path, ...
    while (std::getline(manifest, line)) {
        std::istringstream columns(line);
        std::string id, path;
        if (std::getline(columns, id, '\t') && std::getline(columns, path, '\t')) paths.push_back(path);
    }
    return paths;
}

std::string diagnosticsOf(const core::DiagnosticList& list, const core::SourceManager& sources, bool errorsOnly) {
    std::string text;
    for (const core::Diagnostic& d : list.all())
        if (!errorsOnly || d.severity == core::Severity::Error) text += core::formatDiagnostic(d, sources) + '\n';
    return text;
}

const char* encodingName(nodes::Encoding encoding) {
    switch (encoding) {
        case nodes::Encoding::Vrml2: return "VRML 2.0";
        case nodes::Encoding::X3dClassic: return "X3D classic";
        case nodes::Encoding::X3dXml: return "X3D XML";
    }
    return "?";
}

TEST(RoundTrip, CorpusHasAllWorlds) { EXPECT_EQ(corpusWorlds().size(), 34u); }

TEST(RoundTrip, WritingAWrittenWorldGivesTheSameText) {
    LoadOptions options;
    options.loadInlines = false;  // Inlines are written as Inline nodes; their files are not needed
    for (const std::string& relative : corpusWorlds()) {
        const std::string path = std::string{BUMPVIEW_CORPUS_DIR} + '/' + relative;
        core::SourceManager sources;
        core::DiagnosticList original;
        const auto scene = loadFile(path, sources, original, options);
        for (nodes::Encoding encoding :
             {nodes::Encoding::Vrml2, nodes::Encoding::X3dClassic, nodes::Encoding::X3dXml}) {
            SCOPED_TRACE(relative + " as " + encodingName(encoding));
            const std::string first = writeScene(*scene, encoding);
            // Relative URLs (EXTERNPROTO) resolve against the original file's directory.
            core::DiagnosticList reread;
            const auto again = loadString(first, path, sources, reread, options);
            EXPECT_EQ(diagnosticsOf(reread, sources, true), "") << first;
            EXPECT_EQ(again->roots().size(), scene->roots().size());
            EXPECT_EQ(again->protos().size(), scene->protos().size());
            EXPECT_EQ(again->routes().size(), scene->routes().size());
            const std::string second = writeScene(*again, encoding);
            EXPECT_EQ(second, first) << diagnosticsOf(reread, sources, false);
        }
    }
}

TEST(RoundTrip, ConversionKeepsTheBumpMappingFields) {
    LoadOptions options;
    options.loadInlines = false;
    const std::string path =
        std::string{BUMPVIEW_CORPUS_DIR} + "/cge-demo-models-2011/bump_mapping/bump_mapping_on_primitives.wrl";
    core::SourceManager sources;
    core::DiagnosticList diagnostics;
    const auto scene = loadFile(path, sources, diagnostics, options);
    for (nodes::Encoding encoding : {nodes::Encoding::Vrml2, nodes::Encoding::X3dClassic, nodes::Encoding::X3dXml}) {
        SCOPED_TRACE(encodingName(encoding));
        const std::string text = writeScene(*scene, encoding);
        EXPECT_NE(text.find("KambiAppearance"), std::string::npos);
        EXPECT_NE(text.find("normalMap"), std::string::npos);
        EXPECT_NE(text.find("heightMap"), std::string::npos);
        EXPECT_NE(text.find("rock_d01_heightmap.png"), std::string::npos);
        EXPECT_NE(text.find("Teapot"), std::string::npos);
    }
}

// MFBool is stored boxed (nodes/field_types.h): it reads and writes like any other MF value.
TEST(RoundTrip, MFBoolValuesSurviveEveryEncoding) {
    const std::string world = "#X3D V3.3 utf8\nPROFILE Full\nBooleanSequencer { key [ 0 0.5 1 ] keyValue [ TRUE FALSE TRUE ] }\n";
    core::SourceManager sources;
    core::DiagnosticList diagnostics;
    const auto scene = loadString(world, "<in>", sources, diagnostics);
    ASSERT_EQ(diagnosticsOf(diagnostics, sources, false), "");
    ASSERT_EQ(scene->roots().size(), 1u);
    EXPECT_EQ(scene->roots()[0]->get<nodes::MFBool>("keyValue"), (nodes::MFBool{true, false, true}));
    for (nodes::Encoding encoding : {nodes::Encoding::Vrml2, nodes::Encoding::X3dClassic, nodes::Encoding::X3dXml}) {
        SCOPED_TRACE(encodingName(encoding));
        const std::string text = writeScene(*scene, encoding);
        core::SourceManager again;
        core::DiagnosticList againDiagnostics;
        const auto reread = loadString(text, encoding == nodes::Encoding::X3dXml ? "<in>.x3d" : "<in>.wrl", again,
                                       againDiagnostics);
        ASSERT_EQ(diagnosticsOf(againDiagnostics, again, false), "") << text;
        ASSERT_EQ(reread->roots().size(), 1u) << text;
        EXPECT_EQ(reread->roots()[0]->get<nodes::MFBool>("keyValue"), (nodes::MFBool{true, false, true})) << text;
    }
}

}  // namespace
}  // namespace bumpview::parser
