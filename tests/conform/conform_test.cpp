#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "conform/discovery.h"
#include "conform/expectations.h"
#include "conform/runner.h"
#include "core/diagnostics.h"

namespace bumpview::conform {
namespace {

namespace fs = std::filesystem;
const fs::path kCorpus = fs::path(BUMPVIEW_CORPUS_DIR).lexically_normal();
const fs::path kSource = BUMPVIEW_SOURCE_DIR;

fs::path writeTemporary(const std::string& name, const std::string& text) {
    const fs::path path = fs::temp_directory_path() / ("bumpview_conform_test_" + name);
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

TEST(Discovery, RecognisesEveryWorldExtension) {
    for (const char* name : {"a.wrl", "a.WRL", "a.wrl.gz", "a.x3dv", "a.x3dv.gz", "a.x3d", "a.x3dz"})
        EXPECT_TRUE(isWorldFileName(name)) << name;
    for (const char* name : {"a.png", "a.x3d.png", "wrl", "a.gz", "a.x3dz.txt", "a_screenshot.png"})
        EXPECT_FALSE(isWorldFileName(name)) << name;
}

std::vector<std::string> splitOn(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (std::size_t end; (end = text.find(separator, start)) != std::string::npos; start = end + 1)
        parts.push_back(text.substr(start, end - start));
    parts.push_back(text.substr(start));
    return parts;
}

// Discovery finds every world file, not only the MANIFEST's rows: the others are the Inline and
// EXTERNPROTO files of those rows (its 'dependencies' column), and they are worlds too (rendered,
// reported as 'no reference'; spec/conformance.md "Worlds").
TEST(Discovery, FindsEveryCorpusWorldOfTheManifestAndTheirParts) {
    core::DiagnosticList diagnostics;
    const std::vector<WorldFile> worlds = findWorlds({kCorpus}, diagnostics);
    EXPECT_TRUE(diagnostics.all().empty());
    std::ifstream manifest(kCorpus / "MANIFEST.tsv");
    std::string line;
    std::getline(manifest, line);
    const std::vector<std::string> header = splitOn(line, '\t');
    const auto column = [&](const std::string& name) {
        return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
    };
    const std::size_t pathColumn = column("path");
    const std::size_t dependenciesColumn = column("dependencies");
    ASSERT_LT(dependenciesColumn, header.size());
    std::set<std::string> rows;
    std::set<std::string> dependencies;
    while (std::getline(manifest, line)) {
        if (line.empty()) continue;
        const std::vector<std::string> cells = splitOn(line, '\t');
        ASSERT_EQ(cells.size(), header.size()) << line;
        rows.insert(cells[pathColumn]);
        for (const std::string& dependency : splitOn(cells[dependenciesColumn], ';')) dependencies.insert(dependency);
    }
    std::set<std::string> found;
    for (const WorldFile& world : worlds) found.insert(world.relativePath);
    for (const std::string& row : rows) EXPECT_TRUE(found.count(row)) << "not found: " << row;
    std::size_t parts = 0;
    for (const std::string& world : found) {
        if (rows.count(world)) continue;
        EXPECT_TRUE(dependencies.count(world)) << "neither a MANIFEST row nor a dependency of one: " << world;
        ++parts;
    }
    EXPECT_EQ(worlds.size(), found.size());  // no world twice
    EXPECT_EQ(rows.size(), 34u);
    EXPECT_EQ(parts, 13u);
}

TEST(Discovery, TakesAFileAsItIsAndReportsAMissingPath) {
    core::DiagnosticList diagnostics;
    const fs::path file = kCorpus / "cge-demo-models/x3d/axis.x3dz";
    const std::vector<WorldFile> worlds = findWorlds({file, file, kCorpus / "no_such_dir"}, diagnostics);
    ASSERT_EQ(worlds.size(), 1u);
    EXPECT_EQ(worlds[0].relativePath, "axis.x3dz");
    ASSERT_EQ(diagnostics.all().size(), 1u);
    EXPECT_EQ(diagnostics.all()[0].message, "path '" + (kCorpus / "no_such_dir").string() + "' does not exist");
}

struct BadRow {
    const char* name;
    const char* row;
    const char* expected;
};
constexpr BadRow kBadRows[] = {
    {"too few columns", "a.wrl\t*\tpass", ":3:1: error: expected 7 tab-separated columns (world, method, expect, "
                                          "reference_world, ssim_min, share_max, reason), found 3"},
    {"unknown method", "a.wrl\tnormals\tpass\t-\t-\t-\t-",
     ":3:7: error: unknown method 'normals'; expected a --method name or '*'"},
    {"bad outcome", "a.wrl\t*\tfails\t-\t-\t-\tr", ":3:9: error: expected 'pass' or 'differs', found 'fails'"},
    {"bad ssim", "a.wrl\t*\tpass\t-\t1.5\t-\tr", ":3:16: error: expected '-' or a number in [-1, 1], found '1.5'"},
    {"bad share", "a.wrl\t*\tpass\t-\t-\tx\tr", ":3:18: error: expected '-' or a number in [0, 1], found 'x'"},
    {"differs without reason", "a.wrl\t*\tdiffers\t-\t-\t-\t-", ":3:23: error: expected a reason for this entry, found none"},
    {"no world", "-\t*\tpass\t-\t-\t-\t-", ":3:1: error: expected a world path suffix, found nothing"},
};

TEST(Expectations, ReportsBadRowsWithLocation) {
    for (const BadRow& c : kBadRows) {
        SCOPED_TRACE(c.name);
        const fs::path path = writeTemporary(
            "bad.tsv", std::string("# comment\nworld\tmethod\texpect\treference_world\tssim_min\tshare_max\treason\n") +
                           c.row + "\n");
        core::SourceManager sources;
        core::DiagnosticList diagnostics;
        const Expectations expectations = Expectations::load(path, sources, diagnostics);
        EXPECT_TRUE(expectations.entries().empty());
        ASSERT_EQ(diagnostics.all().size(), 1u);
        EXPECT_EQ(core::formatDiagnostic(diagnostics.all()[0], sources), path.string() + c.expected);
    }
}

TEST(Expectations, ReportsASecondRowForTheSameWorldAndMethod) {
    const fs::path path = writeTemporary("twice.tsv",
                                         "a.wrl\t*\tpass\t-\t0.5\t-\tloose\n"
                                         "b.wrl\t*\tpass\t-\t0.5\t-\tloose\n"
                                         "a.wrl\t*\tdiffers\t-\t-\t-\tknown\n");
    core::SourceManager sources;
    core::DiagnosticList diagnostics;
    const Expectations expectations = Expectations::load(path, sources, diagnostics);
    EXPECT_EQ(expectations.entries().size(), 2u);
    ASSERT_EQ(diagnostics.all().size(), 2u);
    EXPECT_EQ(core::formatDiagnostic(diagnostics.all()[0], sources),
              path.string() + ":3:1: error: a second row for 'a.wrl' and method '*'");
    EXPECT_EQ(core::formatDiagnostic(diagnostics.all()[1], sources), path.string() + ":1:1: note: the first row is here");
}

TEST(Expectations, LongestSuffixThenExactMethodWins) {
    const fs::path path = writeTemporary("good.tsv",
                                         "world\tmethod\texpect\treference_world\tssim_min\tshare_max\treason\n"
                                         "a.wrl\t*\tpass\t-\t0.5\t-\tloose\n"
                                         "x/a.wrl\t*\tdiffers\t-\t-\t-\tknown\n"
                                         "x/a.wrl\tnormal\tpass\t-\t-\t0.2\tnormal only\n");
    core::SourceManager sources;
    core::DiagnosticList diagnostics;
    const Expectations expectations = Expectations::load(path, sources, diagnostics);
    EXPECT_TRUE(diagnostics.all().empty());
    ASSERT_EQ(expectations.entries().size(), 3u);
    const auto reasonOf = [&](const char* world, const char* method) {
        const Expectation* entry = expectations.find(world, method);
        return entry ? entry->reason : std::string("no entry");
    };
    EXPECT_EQ(reasonOf("/r/y/a.wrl", "none"), "loose");
    EXPECT_EQ(reasonOf("/r/x/a.wrl", "none"), "known");
    EXPECT_EQ(reasonOf("/r/x/a.wrl", "normal"), "normal only");
    // Whole components: 'xa.wrl' is neither 'x/a.wrl' nor 'a.wrl'.
    EXPECT_EQ(expectations.find("/r/xa.wrl", "none"), nullptr);
    EXPECT_EQ(expectations.find("/r/b.wrl", "none"), nullptr);
    EXPECT_EQ(expectations.find("/r/a.wrl.gz", "none"), nullptr);
    const Thresholds t = thresholdsFor({}, expectations.find("/r/x/a.wrl", "normal"));
    EXPECT_EQ(t.minSsim, Thresholds{}.minSsim);
    EXPECT_EQ(t.maxShare, 0.2);
}

TEST(Expectations, TheCheckedInFileIsValidAndEveryRowMatchesAWorld) {
    const fs::path file = kSource / "tests/conform/expected_differences.tsv";
    core::SourceManager sources;
    core::DiagnosticList diagnostics;
    const Expectations expectations = Expectations::load(file, sources, diagnostics);
    for (const core::Diagnostic& d : diagnostics.all()) ADD_FAILURE() << core::formatDiagnostic(d, sources);
    std::vector<WorldFile> worlds = findWorlds({kCorpus, kSource / "tests/data/conform"}, diagnostics);
    for (const Expectation& entry : expectations.entries()) {
        bool matched = false;
        for (const WorldFile& world : worlds) matched = matched || pathHasSuffix(world.path, entry.world);
        EXPECT_TRUE(matched) << "stale row: " << entry.world;
    }
}

TEST(References, FollowTheCorpusNaming) {
    std::string kind;
    const auto find = [&](const std::string& relative, const Expectation* expectation = nullptr) {
        const WorldFile world{kCorpus / relative, relative};
        const auto path = findReference(world, renderer::BumpMethod::None, {}, expectation, kind);
        return path ? path->lexically_relative(kCorpus).generic_string() : std::string("none");
    };
    EXPECT_EQ(find("cge-demo-models/bump_mapping/bump_mapping_leaf_test.wrl"),
              "cge-demo-models/bump_mapping/bump_mapping_leaf_test.wrl_screenshot.png");
    EXPECT_EQ(kind, "screenshot");
    EXPECT_EQ(find("cge-demo-models/multi_texturing/dot_product.x3d"), "cge-demo-models/multi_texturing/dot_product_screen.png");
    EXPECT_EQ(find("cge-demo-models/bump_mapping/cloth/cloth_anim.x3dv.gz"),
              "cge-demo-models/bump_mapping/cloth/cloth_anim.x3dv.gz_screenshot.png");
    EXPECT_EQ(find("xj3d/parsetest/lights/spotlight.wrl"), "none");
    Expectation twin;
    twin.referenceWorld = "../../cge-demo-models-pre-x3d4/bump_mapping/bump_mapping_on_primitives.wrl";
    EXPECT_EQ(find("cge-demo-models-2011/bump_mapping/bump_mapping_on_primitives.wrl", &twin),
              "cge-demo-models-pre-x3d4/bump_mapping/bump_mapping_on_primitives.wrl_screenshot.png");
    EXPECT_EQ(kind, "twin's screenshot");
}

TEST(References, GoldenByRelativePathAndMethodComesFirst) {
    std::string kind;
    const fs::path data = kSource / "tests/data/conform";
    const WorldFile world{data / "stones.x3dv", "stones.x3dv"};
    const auto golden = findReference(world, renderer::BumpMethod::Normal, kSource / "tests/conform", nullptr, kind);
    ASSERT_TRUE(golden);
    EXPECT_EQ(*golden, kSource / "tests/conform/stones.x3dv.normal.png");
    EXPECT_EQ(kind, "golden");
    EXPECT_FALSE(findReference(world, renderer::BumpMethod::Parallax, kSource / "tests/conform", nullptr, kind));
}

}  // namespace
}  // namespace bumpview::conform
