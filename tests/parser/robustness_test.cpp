// Hostile input: depth, truncation at every byte, gzip damage, Inline cycles.
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "parser/mapped_file.h"
#include "tests/parser/parser_test_util.h"

namespace bumpview::parser::test {
namespace {

constexpr const char* kSmallWorld = R"(#X3D V3.3 utf8
PROFILE Interchange
COMPONENT Texturing:2
META "title" "small \"world\""
PROTO Ball [ inputOutput SFFloat size 1 inputOutput SFNode look NULL ] {
  Shape { appearance IS look geometry Sphere { radius IS size } }
}
DEF T Transform {
  translation 1 2 3 rotation 0 1 0 1.57
  children [
    Ball { size 2 look Appearance { material Material { diffuseColor 1 0 0 } } }
    Shape { geometry IndexedFaceSet { coord Coordinate { point [ 0 0 0, 1 0 0, 0 1 0 ] } coordIndex [ 0 1 2 -1 ] } }
    Shape { appearance Appearance { texture PixelTexture { image 2 1 3 0xFF0000 0x00FF00 } } }
  ]
}
DEF S TimeSensor { loop TRUE }
ROUTE S.fraction_changed TO T.set_scale
)";

constexpr const char* kSmallXml = R"(<?xml version="1.0"?>
<X3D profile="Interchange" version="3.3"><head><meta name="title" content="x"/></head><Scene>
<ProtoDeclare name="Ball"><ProtoInterface><field accessType="inputOutput" type="SFFloat" name="size" value="1"/>
</ProtoInterface><ProtoBody><Shape><Sphere><IS><connect nodeField="radius" protoField="size"/></IS></Sphere></Shape>
</ProtoBody></ProtoDeclare>
<Transform DEF="T" translation="1 2 3"><ProtoInstance name="Ball"><fieldValue name="size" value="2"/></ProtoInstance>
<Shape><Appearance><ImageTexture url='"a.png" "b.png"'/></Appearance><Box size="1 1 1"/></Shape></Transform>
<ROUTE fromNode="T" fromField="translation_changed" toNode="T" toField="set_translation"/>
</Scene></X3D>
)";

TEST(Robustness, SmallWorldsLoadCleanly) {
    EXPECT_EQ(loadText(kSmallWorld)->text(), "");
    EXPECT_EQ(loadText(kSmallXml)->text(), "");
}

TEST(Robustness, EveryPrefixOfAValidWorldLoadsWithoutCrashing) {
    for (const std::string_view world : {std::string_view{kSmallWorld}, std::string_view{kSmallXml}}) {
        for (std::size_t n = 0; n <= world.size(); ++n) {
            const auto loaded = loadText(world.substr(0, n));
            ASSERT_NE(loaded->scene, nullptr);
        }
    }
}

TEST(Robustness, TruncatedPrefixesReportAnError) {
    // Cuts inside the first node's body (which spans these bytes) must always leave an error.
    const std::string_view world{kSmallWorld};
    const std::size_t begin = world.find("DEF T") + 20;
    const std::size_t end = world.find("DEF S") - 3;
    for (std::size_t n = begin; n < end; n += 7) {
        SCOPED_TRACE(n);
        EXPECT_TRUE(loadText(world.substr(0, n))->diagnostics.hasErrors());
    }
}

std::string nestedGroups(int depth) {
    std::string text = "#VRML V2.0 utf8\n";
    text.reserve(static_cast<std::size_t>(depth) * 20 + 32);
    for (int i = 0; i < depth; ++i) text += "Group { children [ ";
    for (int i = 0; i < depth; ++i) text += "] } ";
    return text;
}

TEST(Robustness, HundredThousandNestedGroupsStopAtTheDepthLimit) {
    const auto loaded = loadText(nestedGroups(100000));
    EXPECT_EQ(loaded->text(), "<in>:2:19001: error: nesting deeper than the limit of 1000 levels");
}

TEST(Robustness, NestingAtTheLimitLoads) {
    // Each Group is one level (its field adds none): 1000 nested Groups are allowed by default.
    // The stack budget is sized for this limit (spec/limits.md): the default 8 MiB stack, and
    // the 32 MiB scripts/sanitize.sh sets for the ASan build.
    const auto loaded = loadText(nestedGroups(1000));
    EXPECT_EQ(loaded->text(), "");
    EXPECT_EQ(loaded->scene->roots().size(), 1u);
}

TEST(Robustness, HundredThousandNestedXmlGroupsStopAtTheDepthLimit) {
    std::string text = "<X3D><Scene>";
    for (int i = 0; i < 100000; ++i) text += "<Group>";
    for (int i = 0; i < 100000; ++i) text += "</Group>";
    text += "</Scene></X3D>";
    EXPECT_EQ(loadText(text)->text(), "<in>:1:7014: error: nesting deeper than the limit of 1000 levels");
}

TEST(Robustness, GzipIsDetectedByContent) {
    const auto loaded = loadText(gzipped(kSmallWorld));
    EXPECT_EQ(loaded->text(), "");
    EXPECT_EQ(loaded->scene->roots().size(), 2u);
}

TEST(Robustness, TruncatedGzipIsAnError) {
    const std::string compressed = gzipped(kSmallWorld);
    for (std::size_t n : {std::size_t{2}, std::size_t{10}, compressed.size() / 2, compressed.size() - 1}) {
        SCOPED_TRACE(n);
        EXPECT_EQ(loadText(compressed.substr(0, n))->text(), "<in>:1:1: error: truncated gzip data");
    }
}

TEST(Robustness, GzipBombStopsAtTheLimit) {
    const std::string compressed = gzipped(std::string(8u << 20, ' '));
    LoadOptions options;
    options.maxDecompressionRatio = 100;
    EXPECT_EQ(loadText(compressed, options)->text(),
              "<in>:1:1: error: decompression ratio exceeds the limit of 100:1");
    options.maxDecompressionRatio = 100000;
    options.maxDecompressedBytes = 1u << 20;
    EXPECT_EQ(loadText(compressed, options)->text(),
              "<in>:1:1: error: decompressed size exceeds the limit of 1048576 bytes");
}

// Another program truncating a loaded file (an editor saving over it) must not change the
// loaded text: diagnostics formatted afterwards still read it, where a mapping would SIGBUS.
TEST(Robustness, FileTruncatedAfterLoadingKeepsItsText) {
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("bumpview-truncated-" + std::to_string(::getpid()) + ".wrl");
    std::string text = "#VRML V2.0 utf8\n";
    for (int i = 0; i < 4000; ++i) text += "Group { }  # padding\n";
    text += "Sphere { radius NaN }\n";
    std::ofstream{path, std::ios::binary} << text;
    ASSERT_LE(text.size(), MappedFile::kMaxReadBytes);
    const auto loaded = loadPath(path.string());
    std::filesystem::resize_file(path, 0);
    EXPECT_EQ(loaded->text(), path.string() + ":4002:17: error: non-finite number 'NaN' in field 'radius' (SFFloat)");
    EXPECT_EQ(loaded->sources.file(1).text(), text);
    std::filesystem::remove(path);
}

// A big file read in two halves on two threads is the same text, byte for byte.
TEST(Robustness, BigFileReadInHalvesIsTheWholeText) {
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("bumpview-halves-" + std::to_string(::getpid()) + ".bin");
    std::string bytes(std::size_t{17} << 20, '\0');
    for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i % 251);  // no period of 2^k bytes
    std::ofstream{path, std::ios::binary} << bytes;
    ASSERT_LE(bytes.size(), MappedFile::kMaxReadBytes);
    for (const std::size_t threads : {std::size_t{1}, std::size_t{2}}) {
        const auto file = MappedFile::open(path.string(), threads);
        ASSERT_NE(file, nullptr);
        EXPECT_FALSE(file->mapped());
        EXPECT_TRUE(file->text() == bytes) << threads << " threads";
    }
    std::filesystem::remove(path);
}

// What copy() reads from a mapped file is its text; a range it does not hold is refused, and a
// file that was read has nothing to copy.
TEST(Robustness, CopiesOfAMappedFileAreItsText) {
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("bumpview-copies-" + std::to_string(::getpid()) + ".bin");
    std::string bytes(std::size_t{3} << 20, '\0');
    for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i % 251);
    std::ofstream{path, std::ios::binary} << bytes;
    const auto mapped = MappedFile::open(path.string(), 1, 0);
    ASSERT_NE(mapped, nullptr);
    ASSERT_TRUE(mapped->mapped());
    std::string copied(bytes.size(), 'x');
    for (const auto& [offset, size] : std::vector<std::pair<std::size_t, std::size_t>>{
             {0, 1}, {0, bytes.size()}, {12345, 1u << 20}, {bytes.size() - 7, 7}, {bytes.size(), 0}}) {
        SCOPED_TRACE(std::to_string(offset) + "+" + std::to_string(size));
        ASSERT_TRUE(mapped->copy(offset, size, copied.data()));
        EXPECT_EQ(std::string_view(copied.data(), size), std::string_view(bytes).substr(offset, size));
    }
    EXPECT_FALSE(mapped->copy(bytes.size() - 7, 8, copied.data()));
    EXPECT_FALSE(mapped->copy(bytes.size() + 1, 0, copied.data()));
    EXPECT_FALSE(mapped->copy(1, std::size_t(-1), copied.data()));
    const auto read = MappedFile::open(path.string());
    ASSERT_NE(read, nullptr);
    EXPECT_FALSE(read->mapped());
    EXPECT_FALSE(read->copy(0, 1, copied.data()));
    std::filesystem::remove(path);
}

TEST(Robustness, SelfIncludingInlineStopsWithAWarning) {
    const std::string path = BUMPVIEW_SOURCE_DIR "/tests/data/self_inline.wrl";
    const auto loaded = loadPath(path);
    EXPECT_EQ(loaded->text(), path + ":3:1: warning: inline 'self_inline.wrl' includes itself; not loaded");
}

TEST(Robustness, MutuallyIncludingInlinesStopWithAWarning) {
    const std::string path = BUMPVIEW_SOURCE_DIR "/tests/data/mutual_a.wrl";
    const auto loaded = loadPath(path);
    EXPECT_EQ(loaded->text(), std::string{BUMPVIEW_SOURCE_DIR} +
                                  "/tests/data/mutual_b.wrl:3:1: warning: inline 'mutual_a.wrl' includes itself; "
                                  "not loaded");
    ASSERT_EQ(loaded->scene->inlineScenes().size(), 1u);
    EXPECT_EQ(loaded->scene->roots()[0]->expansion().size(), 2u);
}

TEST(Robustness, ExponentialProtoExpansionStopsAtTheLimit) {
    std::string text = "#VRML V2.0 utf8\nPROTO P0 [ ] { Group { } }\n";
    for (int i = 1; i <= 30; ++i) {
        const std::string prev = "P" + std::to_string(i - 1);
        text += "PROTO P" + std::to_string(i) + " [ ] { Group { children [ " + prev + " { } " + prev + " { } ] } }\n";
    }
    text += "P30 { }\n";
    LoadOptions options;
    options.maxProtoExpansionNodes = 100000;
    const auto loaded = loadText(text, options);
    EXPECT_EQ(loaded->text(), "<in>:2:16: error: PROTO expansion exceeds the limit of 100000 nodes");
}

}  // namespace
}  // namespace bumpview::parser::test
