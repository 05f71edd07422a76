// Classic files read in parts on several threads (parser/classic_parser.cpp, spec/limits.md
// "Top-level statements in parallel") must give exactly the serial parse's scene and diagnostics,
// whether a part is taken in or read again by the file's own parse.
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "parser/writer.h"
#include "tests/corpus_manifest.h"
#include "tests/parser/parser_test_util.h"

namespace bumpview::parser::test {
namespace {

// Small parts, so a few kilobytes already take four threads.
constexpr std::size_t kPartBytes = 64;

LoadOptions serialOptions() {
    LoadOptions options;
    options.parseThreads = 1;
    return options;
}

LoadOptions partOptions() {
    LoadOptions options;
    options.parallelPartBytes = kPartBytes;
    options.parseThreads = 4;
    return options;
}

// Loaded serially and in parts; the checks below compare the two.
struct Both {
    std::unique_ptr<Loaded> serial;
    std::unique_ptr<Loaded> parts;
};

Both loadBoth(const std::string& text) { return {loadText(text, serialOptions()), loadText(text, partOptions())}; }

std::set<std::string> defNames(const nodes::Scene& scene) {
    std::set<std::string> names;
    for (const auto& entry : scene.defs()) names.insert(entry.first);
    return names;
}

void expectSame(const Loaded& serial, const Loaded& parts) {
    EXPECT_EQ(parts.text(), serial.text());
    EXPECT_EQ(parts.scene->nodeCount(), serial.scene->nodeCount());
    EXPECT_EQ(parts.scene->roots().size(), serial.scene->roots().size());
    EXPECT_EQ(parts.scene->routes().size(), serial.scene->routes().size());
    EXPECT_EQ(defNames(*parts.scene), defNames(*serial.scene));
    // The DEF table names the same node: the one at the same place in the file.
    for (const auto& [name, node] : serial.scene->defs()) {
        const nodes::Node* other = parts.scene->findDef(name);
        ASSERT_NE(other, nullptr) << name;
        EXPECT_EQ(other->loc().offset, node->loc().offset) << name;
    }
    const nodes::Encoding encoding = serial.scene->header().encoding == nodes::Encoding::Vrml2
                                         ? nodes::Encoding::Vrml2
                                         : nodes::Encoding::X3dClassic;
    EXPECT_EQ(writeClassic(*parts.scene, encoding), writeClassic(*serial.scene, encoding));
}

void expectSame(const Both& both) { expectSame(*both.serial, *both.parts); }

// A top-level node laid out as writers do: its closing '}' alone at the left margin.
std::string transform(int i, const std::string& inner = "Shape { geometry Box { } }") {
    return "Transform {\n  translation " + std::to_string(i) + " 0 0\n  children " + inner + "\n}\n";
}

std::string transforms(int first, int count) {
    std::string text;
    for (int i = first; i < first + count; ++i) text += transform(i);
    return text;
}

const std::string kHeader = "#VRML V2.0 utf8\n";

TEST(ParallelParts, IndependentPartsAreTakenIn) {
    const Both both = loadBoth(kHeader + transforms(0, 60));
    expectSame(both);
    EXPECT_EQ(both.serial->text(), "");
    EXPECT_EQ(both.serial->scene->absorbedParts(), 0u);
    EXPECT_EQ(both.parts->scene->absorbedParts(), 3u);
    EXPECT_EQ(both.parts->scene->roots().size(), 60u);
    EXPECT_EQ(both.parts->scene->nodeCount(), 180u);
}

TEST(ParallelParts, SmallFilesAndOneThreadStaySerial) {
    LoadOptions options = partOptions();
    options.parseThreads = 1;
    EXPECT_EQ(loadText(kHeader + transforms(0, 60), options)->scene->absorbedParts(), 0u);
    // Under two parts' worth of statements.
    EXPECT_EQ(loadText(kHeader + transform(0), partOptions())->scene->absorbedParts(), 0u);
}

TEST(ParallelParts, ACutFarFromAStatementBoundaryGivesNoPart) {
    // One 4 MB statement, then a few small ones: every cut falls inside the big one, more than
    // 16 KiB before the next boundary, so nothing is scanned ahead and nothing is split.
    std::string text = kHeader + "Shape { geometry PointSet { coord Coordinate { point [\n";
    while (text.size() < (std::size_t{4} << 20)) text += "  0.25 0.5 0.75, 1 2 3, 4 5 6, 7 8 9,\n";
    text += "] } } }\n" + transforms(0, 5);
    const Both both = loadBoth(text);
    expectSame(both);
    EXPECT_EQ(both.serial->text(), "");
    EXPECT_EQ(both.parts->scene->absorbedParts(), 0u);
}

TEST(ParallelParts, AUseOfAnEarlierDefReadsThePartAgain) {
    // The last transform USEs a DEF of the first; every part from the one holding the USE on is
    // read by the file's own parse.
    const std::string text = kHeader + transform(0, "DEF S Shape { geometry Box { } }") + transforms(1, 58) +
                             transform(59, "USE S");
    const Both both = loadBoth(text);
    expectSame(both);
    EXPECT_EQ(both.serial->text(), "");
    EXPECT_EQ(both.parts->scene->absorbedParts(), 2u);
    const nodes::Node* last = both.parts->scene->roots().back();
    EXPECT_EQ(last->get<nodes::MFNode>("children").front(), both.parts->scene->findDef("S"));
}

TEST(ParallelParts, DefsOfATakenPartAreInScopeForWhatIsReadAfterIt) {
    // A DEF in the second part and its USE in the last: the second part is taken in, the last is
    // read again, and its USE finds the second part's node.
    const std::string text = kHeader + transforms(0, 25) + transform(25, "DEF Middle Shape { geometry Box { } }") +
                             transforms(26, 33) + transform(59, "USE Middle");
    const Both both = loadBoth(text);
    expectSame(both);
    EXPECT_EQ(both.serial->text(), "");
    EXPECT_EQ(both.parts->scene->absorbedParts(), 2u);
    const nodes::Node* middle = both.parts->scene->findDef("Middle");
    ASSERT_NE(middle, nullptr);
    EXPECT_EQ(both.parts->scene->roots().back()->get<nodes::MFNode>("children").front(), middle);
}

TEST(ParallelParts, ALaterDefReplacesAnEarlierOneOfTheSameName) {
    const std::string text = kHeader + transform(0, "DEF S Shape { }") + transforms(1, 58) +
                             transform(59, "DEF S Shape { geometry Box { } }");
    const Both both = loadBoth(text);
    expectSame(both);
    EXPECT_EQ(both.parts->scene->absorbedParts(), 3u);
    EXPECT_EQ(both.parts->scene->findDef("S"), both.parts->scene->roots().back()->get<nodes::MFNode>("children").front());
}

TEST(ParallelParts, RoutesBetweenNodesOfOnePartAreKeptInOrder) {
    std::string text = kHeader;
    for (int i = 0; i < 30; ++i) {
        const std::string n = std::to_string(i);
        text += "DEF T" + n + " TimeSensor { }\nDEF I" + n + " PositionInterpolator { }\nROUTE T" + n +
                ".fraction_changed TO I" + n + ".set_fraction\n" + transform(i);
    }
    const Both both = loadBoth(text);
    expectSame(both);
    EXPECT_EQ(both.serial->text(), "");
    EXPECT_GT(both.parts->scene->absorbedParts(), 0u);
    ASSERT_EQ(both.parts->scene->routes().size(), 30u);
    for (std::size_t i = 0; i < 30; ++i)
        EXPECT_EQ(both.parts->scene->routes()[i].fromNode->defName(), "T" + std::to_string(i));
}

TEST(ParallelParts, AProtoOfTheFileKeepsEveryPartOut) {
    // A later part would read the instances as unknown nodes, or (for a PROTO named like a built-in
    // node) as the built-in node.
    const std::string text = kHeader + "PROTO Box [ field SFVec3f size 1 1 1 ] { Sphere { } }\n" + transforms(0, 60);
    const Both both = loadBoth(text);
    expectSame(both);
    EXPECT_EQ(both.serial->text(), "");
    EXPECT_EQ(both.parts->scene->absorbedParts(), 0u);
    const nodes::Node* box = *both.parts->scene->roots().back()->get<nodes::MFNode>("children").front()->find<nodes::SFNode>("geometry");
    ASSERT_NE(box, nullptr);
    EXPECT_NE(box->proto(), nullptr);
}

TEST(ParallelParts, StatementsOfTheFileInALaterPartAreReadByTheFile) {
    for (const std::string statement :
         {"PROTO P [ ] { Group { } }\nP { }\n", "EXTERNPROTO E [ ] \"missing.wrl\"\n", "EXPORT D AS X\n",
          "IMPORT D.x AS Y\n", "PROFILE Interchange\n", "META \"a\" \"b\"\n", "UNIT length km 1000\n",
          "ROUTE D.translation_changed TO D.set_translation\n"}) {
        SCOPED_TRACE(statement);
        const std::string text = "#X3D V3.3 utf8\nDEF D Transform { }\n" + transforms(0, 40) + statement +
                                 transforms(40, 20);
        expectSame(loadBoth(text));
    }
}

TEST(ParallelParts, DiagnosticsOfLaterPartsComeInFileOrder) {
    const std::string text = kHeader + transforms(0, 30) + transform(30, "Shape { bogus 1 }") + transforms(31, 14) +
                             "Transform { translation 1 x 3 }\n}\n" + transforms(45, 14) + "Cube { }\n" +
                             transform(59);
    const Both both = loadBoth(text);
    expectSame(both);
    const std::string messages = both.serial->text();
    EXPECT_NE(messages.find("'bogus'"), std::string::npos) << messages;
    EXPECT_NE(messages.find("'Cube'"), std::string::npos) << messages;
    EXPECT_NE(messages.find("error"), std::string::npos) << messages;
}

TEST(ParallelParts, TooManyErrorsStopTheFileWhereverTheyAre) {
    std::string text = kHeader + transforms(0, 20);
    for (int i = 0; i < 150; ++i) text += "}\n" + transform(20 + i);
    const Both both = loadBoth(text);
    expectSame(both);
    EXPECT_NE(both.serial->text().find("too many errors"), std::string::npos);
}

TEST(ParallelParts, GuessedStartsInsideANodeOrAStringAreNotTakenIn) {
    // Lines that look like the start of a top-level node after a '}' at the left margin, inside a
    // Group and inside a multi-line string.
    std::string group = "Group { children [\n";
    for (int i = 0; i < 30; ++i) group += "Shape {\n}\n";
    group += "] }\n";
    std::string strings = "WorldInfo { info [ \"";
    for (int i = 0; i < 30; ++i) strings += "x\n}\nShape { }\n";
    strings += "\" ] }\n";
    for (const std::string& middle : {group, strings}) {
        const Both both = loadBoth(kHeader + transforms(0, 10) + middle + transforms(10, 10));
        expectSame(both);
        EXPECT_EQ(both.serial->text(), "");
    }
}

TEST(ParallelParts, AnUnclosedLastNodeIsReportedOnce) {
    const Both both = loadBoth(kHeader + transforms(0, 60) + "Transform {\n children [ Shape { }\n");
    expectSame(both);
    EXPECT_NE(both.serial->text().find("end of file"), std::string::npos) << both.serial->text();
}

TEST(ParallelParts, InlinesOfATakenPartLoadIntoTheFile) {
    const std::filesystem::path folder = std::filesystem::temp_directory_path() / "bumpview_parallel_parts";
    std::filesystem::create_directories(folder);
    std::ofstream{folder / "child.wrl"} << kHeader << "Shape { geometry Sphere { } }\n";
    std::ofstream{folder / "world.wrl"} << kHeader << transforms(0, 40) << transform(40, "Inline { url \"child.wrl\" }")
                                        << transforms(41, 19);
    const auto serial = loadPath((folder / "world.wrl").string(), serialOptions());
    const auto parts = loadPath((folder / "world.wrl").string(), partOptions());
    expectSame(*serial, *parts);
    EXPECT_EQ(serial->text(), "");
    EXPECT_GT(parts->scene->absorbedParts(), 0u);
    ASSERT_EQ(parts->scene->inlineScenes().size(), 1u);
    const nodes::Node* inlineNode = parts->scene->roots()[40]->get<nodes::MFNode>("children").front();
    ASSERT_EQ(inlineNode->expansion().size(), 1u);
    EXPECT_EQ(inlineNode->expansion().front(), parts->scene->inlineScenes().front()->roots().front());
    std::filesystem::remove_all(folder);
}

TEST(ParallelParts, EveryCorpusWorldLoadsAsItDoesSerially) {
    const std::vector<std::string> paths = bumpview::testing::corpusManifestPaths();
    ASSERT_EQ(paths.size(), 34u);
    std::size_t taken = 0;
    for (const std::string& path : paths) {
        SCOPED_TRACE(path);
        const std::string file = BUMPVIEW_CORPUS_DIR "/" + path;
        const auto serial = loadPath(file, serialOptions());
        const auto parts = loadPath(file, partOptions());
        if (serial->scene->header().encoding == nodes::Encoding::X3dXml) continue;
        expectSame(*serial, *parts);
        taken += parts->scene->absorbedParts();
    }
    EXPECT_GT(taken, 0u);  // the corpus does take parts in, so the comparison covers that path
}

}  // namespace
}  // namespace bumpview::parser::test
