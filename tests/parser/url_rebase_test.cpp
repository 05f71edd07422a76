// Relative URLs written into another folder (bumpview convert, spec/nodes.md "Conversion"):
// exact rewritten text, and the property that every URL field resolves to the same file from
// the new folder as it did from the old one.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <unordered_set>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "core/diagnostics.h"
#include "core/source_file.h"
#include "nodes/scene.h"
#include "parser/load.h"
#include "parser/load_context.h"
#include "parser/url_rebase.h"
#include "parser/writer.h"
#include "tests/corpus_manifest.h"

namespace bumpview::parser {
namespace {

namespace fs = std::filesystem;

struct RebaseCase {
    const char* name;
    const char* url;
    const char* from;
    const char* to;
    const char* expected;
};
constexpr RebaseCase kRebaseCases[] = {
    {"sibling", "tex/a.png", "/w/in", "/w/out", "../in/tex/a.png"},
    {"parent", "tex/a.png", "/w/in", "/w", "in/tex/a.png"},
    {"child", "tex/a.png", "/w/in", "/w/in/deep/er", "../../tex/a.png"},
    {"up and over", "../shared/x.png", "/w/in/a", "/tmp/x", "../../w/in/shared/x.png"},
    {"into the target's own subtree", "../out/t.png", "/w/in", "/w/out", "t.png"},
    {"normalised", "./tex/../tex//a.png", "/w/in", "/w/out", "../in/tex/a.png"},
    {"fragment kept", "lib.wrl#Proto", "/w/in", "/w/out", "../in/lib.wrl#Proto"},
    {"query kept", "a.png?v=2#f", "/w/in", "/w", "in/a.png?v=2#f"},
    {"colon after the path", "a.png#b:c", "/w/in", "/w", "in/a.png#b:c"},
    {"fragment only", "#Viewpoint", "/w/in", "/w/out", "#Viewpoint"},
    {"empty", "", "/w/in", "/w/out", ""},
    {"absolute", "/abs/a.png", "/w/in", "/w/out", "/abs/a.png"},
    {"http", "http://example.com/a.png", "/w/in", "/w/out", "http://example.com/a.png"},
    {"https", "HTTPS://example.com/a.png", "/w/in", "/w/out", "HTTPS://example.com/a.png"},
    {"file", "file:a.png", "/w/in", "/w/out", "file:a.png"},
    {"data", "data:image/png;base64,AAAA", "/w/in", "/w/out", "data:image/png;base64,AAAA"},
    {"urn", "urn:castle-engine.sourceforge.net:node:KambiAppearance", "/w/in", "/w/out",
     "urn:castle-engine.sourceforge.net:node:KambiAppearance"},
    {"script", "ecmascript: function f() {}", "/w/in", "/w/out", "ecmascript: function f() {}"},
    {"drive letter", "C:/textures/a.png", "/w/in", "/w/out", "C:/textures/a.png"},
};

TEST(RebaseUrl, RewritesOnlyRelativePaths) {
    for (const RebaseCase& c : kRebaseCases) {
        SCOPED_TRACE(c.name);
        EXPECT_EQ(rebaseUrl(c.url, c.from, c.to), c.expected);
    }
}

void writeText(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream{path, std::ios::binary} << text;
}

// A world that uses every kind of URL field: node fields, a local PROTO (interface default, body,
// an instance's value, an MFString that is no URL), an EXTERNPROTO (its url, an instance's value,
// which resolves in the library file) and URLs that must stay.
constexpr const char* kWorld = R"(#X3D V3.3 utf8
PROFILE Immersive
EXTERNPROTO Lib [ inputOutput MFString tex ] [ "lib/lib.x3dv#Lib" "http://example.com/lib.x3dv#Lib" ]
PROTO Local [
  inputOutput MFString tex "tex/default.png"
  inputOutput MFString label "not/a/url.png"
] {
  Group {
    children [
      Shape { appearance Appearance { texture ImageTexture { url IS tex } } geometry Text { string IS label } }
      Shape { appearance Appearance { texture ImageTexture { url "tex/body.png" } } }
    ]
  }
}
Shape {
  appearance Appearance {
    texture ImageTexture { url [ "tex/a.png" "/abs/a.png" "https://example.com/a.png" "urn:x:y" ] }
  }
}
Anchor { url [ "#Start" "other.wrl#Start" "tex/a.png?v=2" ] }
Inline { url "inl/inline.wrl" }
Background { frontUrl "tex/../tex/sky.png" }
Local { tex "tex/instance.png" label "not/a/url.png" }
Lib { tex "t.png" }
)";
constexpr const char* kLibrary = R"(#X3D V3.3 utf8
PROFILE Immersive
PROTO Lib [ inputOutput MFString tex [] ] {
  Shape { appearance Appearance { texture ImageTexture { url IS tex } } }
}
)";

// Every URL of the scene's URL fields in written order (EXTERNPROTO urls, PROTO defaults and
// bodies, then the nodes), each as the loader resolves it: against the file of the field's
// owner (nodes::urlFieldOwner), normalised; URLs that name no local file as they are.
struct ResolvedUrls {
    const core::SourceManager& sources;
    std::vector<std::string> urls;
    std::unordered_set<const nodes::Node*> seen;

    void add(const nodes::MFString& values, core::SourceLoc owner) {
        const std::string& file = sources.file(owner.file).path();
        for (const std::string& url : values) {
            const std::size_t hash = std::min(url.find('#'), url.size());
            const std::string path = resolveLocalUrl(file, url.substr(0, hash));
            urls.push_back(path.empty() ? url : fs::path{path}.lexically_normal().string() + url.substr(hash));
        }
    }
    void node(const nodes::Node* n) {
        if (n == nullptr || !seen.insert(n).second) return;
        for (const nodes::FieldSpec& spec : n->type().fields()) {
            const nodes::FieldValue& value = n->value(spec.index);
            if (const auto* single = std::get_if<nodes::SFNode>(&value)) node(*single);
            if (const auto* multi = std::get_if<nodes::MFNode>(&value))
                for (const nodes::Node* child : *multi) node(child);
            const nodes::Node* owner = nodes::urlFieldOwner(*n, spec.index);
            if (owner != nullptr && n->isSet(spec.index)) add(std::get<nodes::MFString>(value), owner->loc());
        }
    }
    void proto(const nodes::ProtoDeclaration& p) {
        if (p.external) {
            add(p.urls, p.loc);
            return;
        }
        for (const nodes::FieldSpec& spec : p.type->fields())
            if (const nodes::Node* owner = nodes::urlFieldOwner(p, spec.index))
                add(std::get<nodes::MFString>(spec.defaultValue), owner->loc());
        for (const auto& nested : p.nested) proto(*nested);
        for (const nodes::Node* n : p.body) node(n);
    }
    void scene(const nodes::Scene& s) {
        for (const auto& p : s.protos()) proto(*p);
        for (const nodes::Node* n : s.roots()) node(n);
    }
};

std::vector<std::string> resolvedUrlsOf(const nodes::Scene& scene, const core::SourceManager& sources) {
    ResolvedUrls collector{sources, {}, {}};
    collector.scene(scene);
    return collector.urls;
}

std::string warningsOf(const core::DiagnosticList& list, const core::SourceManager& sources) {
    std::string text;
    for (const core::Diagnostic& d : list.all()) text += core::formatDiagnostic(d, sources) + '\n';
    return text;
}

class UrlRebaseTest : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = fs::temp_directory_path() / ("bumpview_url_rebase_" + std::to_string(::getpid()));
        fs::remove_all(root_);
        writeText(root_ / "in/world.x3dv", kWorld);
        writeText(root_ / "in/lib/lib.x3dv", kLibrary);
        for (const char* folder : {"in/child", "other"}) fs::create_directories(root_ / folder);
        options_.loadInlines = false;
        scene_ = loadFile(world(), sources_, diagnostics_, options_);
    }
    void TearDown() override { fs::remove_all(root_); }

    std::string world() const { return (root_ / "in/world.x3dv").string(); }
    std::string write(const fs::path& out, nodes::Encoding encoding) const {
        return writeScene(*scene_, encoding, UrlRebase{sources_, scene_->url(), out.string()});
    }

    fs::path root_;
    LoadOptions options_;
    core::SourceManager sources_;
    core::DiagnosticList diagnostics_;
    std::unique_ptr<nodes::Scene> scene_;
};

TEST_F(UrlRebaseTest, ClassicOutputInASiblingFolderNamesTheSameFiles) {
    ASSERT_EQ(warningsOf(diagnostics_, sources_), "");
    const std::string text = write(root_ / "other/w.x3dv", nodes::Encoding::X3dClassic);
    for (const char* expected : {
             "] [\n  \"../in/lib/lib.x3dv#Lib\"\n  \"http://example.com/lib.x3dv#Lib\"\n]",
             R"(inputOutput MFString tex [ "../in/tex/default.png" ])",
             R"(inputOutput MFString label [ "not/a/url.png" ])",
             R"(url [ "../in/tex/body.png" ])",
             R"("../in/tex/a.png")", R"("/abs/a.png")", R"("https://example.com/a.png")", R"("urn:x:y")",
             R"("#Start")", R"("../in/other.wrl#Start")", R"("../in/tex/a.png?v=2")",
             R"(url [ "../in/inl/inline.wrl" ])",
             R"(frontUrl [ "../in/tex/sky.png" ])",
             R"(tex [ "../in/tex/instance.png" ])",
             R"(label [ "not/a/url.png" ])",
             R"(tex [ "t.png" ])",  // an EXTERNPROTO instance's value resolves in the library, which stays
         }) {
        EXPECT_NE(text.find(expected), std::string::npos) << expected << "\n" << text;
    }
}

TEST_F(UrlRebaseTest, XmlOutputRebasesAttributesFieldValuesAndInterfaceDefaults) {
    const std::string text = write(root_ / "w.x3d", nodes::Encoding::X3dXml);
    for (const char* expected : {
             R"(<ExternProtoDeclare name='Lib' url='"in/lib/lib.x3dv#Lib" "http://example.com/lib.x3dv#Lib"'>)",
             R"(name='tex' value='"in/tex/default.png"'/>)",
             R"(name='label' value='"not/a/url.png"'/>)",
             R"(<ImageTexture url='"in/tex/body.png"'/>)",
             R"(<Background frontUrl='"in/tex/sky.png"'/>)",
             R"(<fieldValue name='tex' value='"in/tex/instance.png"'/>)",
             R"(<fieldValue name='tex' value='"t.png"'/>)",
         }) {
        EXPECT_NE(text.find(expected), std::string::npos) << expected << "\n" << text;
    }
}

TEST_F(UrlRebaseTest, EveryUrlResolvesToTheSameFileFromTheNewFolder) {
    const std::vector<std::string> before = resolvedUrlsOf(*scene_, sources_);
    ASSERT_EQ(before.size(), 15u);
    EXPECT_EQ(before.front(), (root_ / "in/lib/lib.x3dv#Lib").string());
    EXPECT_EQ(before.back(), (root_ / "in/lib/t.png").string());
    for (const char* out : {"other/w", "w", "in/child/w"}) {
        for (nodes::Encoding encoding : {nodes::Encoding::Vrml2, nodes::Encoding::X3dClassic, nodes::Encoding::X3dXml}) {
            SCOPED_TRACE(std::string{out} + " encoding " + std::to_string(static_cast<int>(encoding)));
            const fs::path path = root_ / (std::string{out} + (encoding == nodes::Encoding::X3dXml ? ".x3d" : ".x3dv"));
            const std::string text = write(path, encoding);
            core::DiagnosticList reread;
            const auto again = loadString(text, path.string(), sources_, reread, options_);
            EXPECT_EQ(warningsOf(reread, sources_), "") << text;
            EXPECT_EQ(resolvedUrlsOf(*again, sources_), before) << text;
        }
    }
}

TEST_F(UrlRebaseTest, SameFolderOrKeptUrlsWriteTheTextAsRead) {
    for (nodes::Encoding encoding : {nodes::Encoding::Vrml2, nodes::Encoding::X3dClassic, nodes::Encoding::X3dXml}) {
        const std::string asRead = writeScene(*scene_, encoding);
        EXPECT_NE(asRead.find(R"("tex/a.png")"), std::string::npos);
        EXPECT_EQ(write(root_ / "in/renamed.x3d", encoding), asRead);
        EXPECT_EQ(write(root_ / "in/child/../w.wrl", encoding), asRead);  // the same folder, spelled otherwise
        EXPECT_EQ(writeScene(*scene_, encoding, UrlRebase{}), asRead);
    }
}

TEST_F(UrlRebaseTest, AFolderReachedThroughASymbolicLinkIsClimbedFromWhereItReallyIs) {
    // root/link -> root/in/child: from root/link/, "../tex" names root/in/tex, because the system
    // climbs out of root/in/child; the lexical "../in/tex" would name root/in/in/tex.
    fs::create_directory_symlink(root_ / "in/child", root_ / "link");
    const fs::path out = root_ / "link/w.x3dv";
    const std::string text = write(out, nodes::Encoding::X3dClassic);
    EXPECT_NE(text.find(R"(url [ "../tex/body.png" ])"), std::string::npos) << text;
    core::DiagnosticList reread;
    const auto again = loadString(text, out.string(), sources_, reread, options_);
    EXPECT_EQ(warningsOf(reread, sources_), "") << text;  // the EXTERNPROTO library opens
}

// Every corpus world, written into a folder outside the corpus in each encoding, keeps naming
// the same files; loading the output opens no fewer files than loading the world did.
TEST(UrlRebaseCorpus, EveryWorldKeepsItsFilesFromAnotherFolder) {
    const fs::path outFolder = fs::temp_directory_path() / ("bumpview_url_rebase_corpus_" + std::to_string(::getpid()));
    fs::create_directories(outFolder);
    LoadOptions options;
    options.loadInlines = false;
    std::size_t relativeUrls = 0;
    // The resolved URLs are normalised; the configured corpus folder may not be ("a/../shared/corpus").
    const std::string corpus = fs::path{BUMPVIEW_CORPUS_DIR}.lexically_normal().string();
    for (const std::string& relative : bumpview::testing::corpusManifestPaths()) {
        const std::string path = std::string{BUMPVIEW_CORPUS_DIR} + '/' + relative;
        core::SourceManager sources;
        core::DiagnosticList original;
        const auto scene = loadFile(path, sources, original, options);
        const std::vector<std::string> before = resolvedUrlsOf(*scene, sources);
        for (const std::string& url : before) relativeUrls += url.starts_with(corpus) ? 1 : 0;
        for (nodes::Encoding encoding : {nodes::Encoding::Vrml2, nodes::Encoding::X3dClassic, nodes::Encoding::X3dXml}) {
            SCOPED_TRACE(relative + " encoding " + std::to_string(static_cast<int>(encoding)));
            const fs::path out = outFolder / (encoding == nodes::Encoding::X3dXml ? "w.x3d" : "w.x3dv");
            const std::string text = writeScene(*scene, encoding, UrlRebase{sources, scene->url(), out.string()});
            core::DiagnosticList reread;
            const auto again = loadString(text, out.string(), sources, reread, options);
            EXPECT_EQ(resolvedUrlsOf(*again, sources), before);
            const auto cannotOpen = [](const core::DiagnosticList& list) {
                std::size_t count = 0;
                for (const core::Diagnostic& d : list.all()) count += d.message.starts_with("cannot open") ? 1 : 0;
                return count;
            };
            EXPECT_EQ(cannotOpen(reread), cannotOpen(original)) << warningsOf(reread, sources);
        }
    }
    fs::remove_all(outFolder);
    EXPECT_GT(relativeUrls, 50u);  // the corpus exercises the rewrite, not only URLs that stay
}

}  // namespace
}  // namespace bumpview::parser
