// Hostile inputs, driven by tests/hostile/cases.tsv (its header explains the columns).
// Each world goes through the library pipeline a viewer runs (load, traversal into a
// WorldView, a mesh for every geometry) and through `bumpview check`; each image through
// imaging::loadImage. Large or binary inputs are generated here, not stored.
#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include "core/diagnostics.h"
#include "core/source_file.h"
#include "geometry/build_mesh.h"
#include "geometry/mesh_cache.h"
#include "imaging/image_io.h"
#include "parser/load.h"
#include "scene/world_view.h"
#include "tests/parser/parser_test_util.h"

namespace bumpview {
namespace {

const std::filesystem::path kHere = BUMPVIEW_SOURCE_DIR "/tests/hostile";

struct Case {
    std::string name;
    std::string kind;  // world, prefixes, image
    std::string input;
    int exit = 0;
    std::string output;
    std::string pipeline;
    std::string shapes;
    std::string triangles;
};

std::vector<Case> readCases() {
    std::vector<Case> cases;
    std::ifstream in{kHere / "cases.tsv"};
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::vector<std::string> columns;
        std::stringstream stream{line};
        for (std::string column; std::getline(stream, column, '\t');) columns.push_back(column);
        if (columns.size() != 8) {
            ADD_FAILURE() << "cases.tsv: expected 8 tab-separated columns in: " << line;
            continue;
        }
        cases.push_back({columns[0], columns[1], columns[2], std::stoi(columns[3]), columns[4], columns[5], columns[6],
                         columns[7]});
    }
    return cases;
}

// Deterministic bytes (a 32-bit LCG), so a failure reproduces.
std::string garbage(std::size_t size) {
    std::string bytes(size, '\0');
    std::uint32_t state = 12345;
    for (char& c : bytes) {
        state = state * 1664525u + 1013904223u;
        c = static_cast<char>(state >> 24);
    }
    return bytes;
}

std::string pngChunk(const std::string& type, const std::string& data) {
    std::string chunk;
    const auto put32 = [&](std::uint32_t v) {
        for (int shift = 24; shift >= 0; shift -= 8) chunk.push_back(static_cast<char>(v >> shift));
    };
    put32(static_cast<std::uint32_t>(data.size()));
    chunk += type + data;
    const std::string crcInput = type + data;
    put32(static_cast<std::uint32_t>(
        crc32(0, reinterpret_cast<const Bytef*>(crcInput.data()), static_cast<uInt>(crcInput.size()))));
    return chunk;
}

// An 8-bit PNG (colour type 0 grey or 6 RGBA) whose header claims width x height, with
// `rows` rows of real data.
std::string png(std::uint32_t width, std::uint32_t height, std::uint32_t rows, int colorType = 0) {
    std::string header;
    for (const std::uint32_t v : {width, height})
        for (int shift = 24; shift >= 0; shift -= 8) header.push_back(static_cast<char>(v >> shift));
    header += std::string{"\x08", 1} + static_cast<char>(colorType) + std::string{"\x00\x00\x00", 3};
    const std::size_t rowBytes = std::size_t{width} * (colorType == 6 ? 4 : 1);
    std::string raw;
    for (std::uint32_t y = 0; y < rows; ++y) raw += '\0' + std::string(rowBytes, static_cast<char>(y * 7));
    uLongf size = compressBound(static_cast<uLong>(raw.size()));
    std::string compressed(size, '\0');
    compress(reinterpret_cast<Bytef*>(compressed.data()), &size, reinterpret_cast<const Bytef*>(raw.data()),
             static_cast<uLong>(raw.size()));
    compressed.resize(size);
    return std::string{"\x89PNG\r\n\x1a\n", 8} + pngChunk("IHDR", header) + pngChunk("IDAT", compressed) +
           pngChunk("IEND", "");
}

// `inner` inside n levels of open ... close.
std::string nested(const std::string& open, const std::string& inner, const std::string& close, std::size_t n) {
    std::string text;
    for (std::size_t i = 0; i < n; ++i) text += open;
    text += inner;
    for (std::size_t i = 0; i < n; ++i) text += close;
    return text;
}

// "gen:<what>:<n>" inputs; returns the file's extension and text.
std::pair<std::string, std::string> generate(const std::string& what, std::size_t n) {
    const std::string header = "#VRML V2.0 utf8\n";
    std::string text;
    if (what == "nested_groups")
        return {".wrl", header + nested("Group { children [\n", "Shape { geometry Box { } }\n", "] }\n", n)};
    if (what == "nested_groups_xml")
        return {".x3d", "<X3D><Scene>\n" + nested("<Group>\n", "<Shape><Box/></Shape>\n", "</Group>\n", n) +
                            "</Scene></X3D>\n"};
    if (what == "nested_transforms")
        return {".wrl", header + nested("Transform { translation 0 0.01 0 children [\n", "Shape { geometry Box { } }\n",
                                        "] }\n", n)};
    if (what == "proto_doubling") {
        // Level i instantiates level i-1 twice: 2^n Boxes if nothing stopped it.
        text = header + "PROTO P0 [ ] { Shape { geometry Box { } } }\n";
        for (std::size_t i = 1; i <= n; ++i) {
            const std::string previous = "P" + std::to_string(i - 1);
            text += "PROTO P" + std::to_string(i) + " [ ] { Group { children [ " + previous + " { } " + previous +
                    " { } ] } }\n";
        }
        return {".wrl", text + "P" + std::to_string(n) + " { }\n"};
    }
    if (what == "use_doubling") {
        // Each Group USEs the previous one twice: 2^n paths to one Box.
        text = header + "DEF G0 Group { children Shape { geometry Box { } } }\n";
        for (std::size_t i = 1; i <= n; ++i)
            text += "DEF G" + std::to_string(i) + " Group { children [ USE G" + std::to_string(i - 1) + " USE G" +
                    std::to_string(i - 1) + " ] }\n";
        return {".wrl", text};
    }
    if (what == "proto_fields") {
        // One PROTO interface field more than a node type holds; the instance sets the last one.
        text = header + "PROTO P [\n";
        for (std::size_t i = 0; i < n; ++i) text += "  field SFFloat f" + std::to_string(i) + " 1\n";
        return {".wrl", text + "] { Group { } }\nP { f" + std::to_string(n - 1) + " 2 }\n"};
    }
    if (what == "sparse_gib") return {".wrl", header + "Group { }\n"};  // materialize() extends it to n GiB
    if (what == "gzip_spaces") return {".wrl.gz", parser::test::gzipped(header + std::string(n << 20, ' '))};
    if (what == "gzip_truncated") {
        const std::string whole = parser::test::gzipped(header + "Shape { geometry Box { } }\n");
        return {".wrl.gz", whole.substr(0, whole.size() - n)};
    }
    if (what == "garbage") return {".wrl", garbage(n)};
    if (what == "header_garbage") return {".wrl", header + garbage(n)};
    if (what == "empty") return {".wrl", ""};
    if (what == "many_errors") {
        text = header;
        for (std::size_t i = 0; i < n; ++i) text += "Sphere { radius NaN }\n";
        return {".wrl", text};
    }
    if (what == "elevation_grid") {
        return {".wrl", header + "Shape { geometry ElevationGrid { xDimension " + std::to_string(n) + " zDimension " +
                            std::to_string(n) + " } }\n"};
    }
    if (what == "extrusion") {
        // n spine points by n cross-section points: about 2 n^2 triangles.
        text = header + "Shape { geometry Extrusion { spine [";
        for (std::size_t i = 0; i < n; ++i) text += " 0 " + std::to_string(i) + " 0,";
        text += " ] crossSection [";
        for (std::size_t i = 0; i < n; ++i) text += " " + std::to_string(i) + " " + std::to_string(i % 7) + ",";
        return {".wrl", text + " ] } }\n"};
    }
    if (what == "empty_png") return {".png", ""};
    if (what == "png_claims_rgba")
        return {".png", png(static_cast<std::uint32_t>(n), static_cast<std::uint32_t>(n), 1, 6)};
    if (what == "png_claims") return {".png", png(static_cast<std::uint32_t>(n), static_cast<std::uint32_t>(n), 1)};
    if (what == "png_truncated") {
        const std::string whole = png(64, 64, 64);
        return {".png", whole.substr(0, whole.size() / 2)};
    }
    if (what == "png_valid") return {".png", png(static_cast<std::uint32_t>(n), static_cast<std::uint32_t>(n), static_cast<std::uint32_t>(n))};
    ADD_FAILURE() << "unknown generator '" << what << "'";
    return {".txt", ""};
}

class Hostile : public ::testing::Test {
protected:
    void SetUp() override {
        temp_ = std::filesystem::temp_directory_path() /
                ("bumpview-hostile-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
                 std::to_string(reinterpret_cast<std::uintptr_t>(this)));
        std::filesystem::create_directories(temp_);
    }
    void TearDown() override { std::filesystem::remove_all(temp_); }

    // A data file (relative to tests/hostile/data), or a generated one written into the temp folder.
    std::filesystem::path materialize(const Case& c) {
        if (!c.input.starts_with("gen:")) return kHere / "data" / c.input;
        const std::size_t colon = c.input.find(':', 4);
        const std::string what = c.input.substr(4, colon == std::string::npos ? std::string::npos : colon - 4);
        const std::size_t n = colon == std::string::npos ? 0 : std::stoul(c.input.substr(colon + 1));
        const auto [extension, text] = generate(what, n);
        const std::filesystem::path path = temp_ / (c.name + extension);
        std::ofstream{path, std::ios::binary} << text;
        if (what == "sparse_gib") std::filesystem::resize_file(path, std::uintmax_t{n} << 30);  // a hole, no disk
        return path;
    }

    std::filesystem::path temp_;
};

struct PipelineResult {
    std::string diagnostics;  // one formatted diagnostic per line
    bool errors = false;
    std::size_t shapes = 0;
    std::size_t triangles = 0;
    bool locationsValid = true;
};

// What a viewer does before drawing: load, traverse, triangulate every shape (with tangents),
// each geometry once however often it is USEd (the renderer's MeshCache).
PipelineResult runPipeline(const std::string& path, const std::optional<std::string>& text = std::nullopt) {
    core::SourceManager sources;
    core::DiagnosticList list;
    const auto scene = text ? parser::loadString(*text, path, sources, list) : parser::loadFile(path, sources, list);
    const scene::WorldView view = scene::buildWorldView(*scene, list);
    geometry::MeshCache meshes;
    PipelineResult result;
    result.shapes = view.shapes.size();
    for (const scene::ShapeInstance& shape : view.shapes) {
        geometry::Requirements requirements;
        requirements.tangents = true;
        requirements.tangentSet = shape.requirements.tangentSet;
        requirements.texCoordSets = std::max<std::uint8_t>(shape.requirements.texCoordSets, 1);
        result.triangles += meshes.get(*shape.geometry, requirements, list).triangleCount();
    }
    for (const core::Diagnostic& d : list.all()) {
        result.diagnostics += core::formatDiagnostic(d, sources) + "\n";
        if (d.loc.valid() && d.loc.offset > sources.file(d.loc.file).text().size()) result.locationsValid = false;
    }
    result.errors = list.hasErrors();
    return result;
}

struct CheckResult {
    int exit = -1;
    std::string output;
};

CheckResult runCheck(const std::filesystem::path& path, const std::filesystem::path& temp) {
    const std::filesystem::path output = temp / "check_output.txt";
    const std::string command =
        std::string{"'"} + BUMPVIEW_EXECUTABLE + "' check '" + path.string() + "' >'" + output.string() + "' 2>&1";
    const int status = std::system(command.c_str());
    CheckResult result;
    result.exit = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::ifstream in{output};
    result.output.assign(std::istreambuf_iterator<char>{in}, std::istreambuf_iterator<char>{});
    return result;
}

void expectContains(const std::string& text, const std::string& expected, const char* what) {
    if (expected == "-") {
        EXPECT_EQ(text, "") << what;
    } else {
        EXPECT_NE(text.find(expected), std::string::npos) << what << ": expected '" << expected << "' in:\n" << text;
    }
}

void expectWorld(const Case& c, const std::filesystem::path& path, const std::filesystem::path& temp) {
    const CheckResult check = runCheck(path, temp);
    EXPECT_EQ(check.exit, c.exit) << "bumpview check exit status; output:\n" << check.output;
    const PipelineResult pipeline = runPipeline(path.string());
    EXPECT_TRUE(pipeline.locationsValid) << pipeline.diagnostics;
    // `bumpview check` prints what rendering would report: the pipeline's messages and the
    // texture and program problems that only the renderer finds.
    if (c.output == "-" && c.pipeline == "-") {
        EXPECT_EQ(check.output, "") << "bumpview check output";
        EXPECT_EQ(pipeline.diagnostics, "");
    }
    if (c.output != "-") expectContains(check.output, c.output, "bumpview check output");
    if (c.pipeline != "-") {
        expectContains(check.output, c.pipeline, "bumpview check output");
        EXPECT_NE(pipeline.diagnostics.find(c.pipeline), std::string::npos) << pipeline.diagnostics;
    }
    if (c.shapes != "-") {
        EXPECT_EQ(std::to_string(pipeline.shapes), c.shapes) << "shapes drawn";
    }
    if (c.triangles != "-") {
        EXPECT_EQ(std::to_string(pipeline.triangles), c.triangles) << "triangles drawn";
    }
}

// Every proper prefix of the file, through the whole pipeline: no crash or hang (ASan/UBSan
// in CI) and every location inside the text. A prefix may itself be a valid world (a cut
// just after a complete top-level node), so only most prefixes must give errors.
void expectPrefixes(const Case& c, const std::filesystem::path& path, const std::filesystem::path& temp) {
    std::ifstream in{path, std::ios::binary};
    const std::string text{std::istreambuf_iterator<char>{in}, std::istreambuf_iterator<char>{}};
    ASSERT_FALSE(text.empty());
    std::size_t withErrors = 0;
    for (std::size_t n = 0; n < text.size(); ++n) {
        const PipelineResult prefix = runPipeline(path.string(), text.substr(0, n));
        EXPECT_TRUE(prefix.locationsValid) << "prefix of " << n << " bytes:\n" << prefix.diagnostics;
        withErrors += prefix.errors ? 1 : 0;
    }
    // Most cuts land inside a node, a string or a tag; those must be errors, not silent.
    EXPECT_GT(withErrors, text.size() * 9 / 10) << withErrors << " of " << text.size() << " prefixes gave errors";
    expectWorld(c, path, temp);
}

void expectImage(const Case& c, const std::filesystem::path& path) {
    core::DiagnosticList list;
    const std::optional<imaging::Image> image = imaging::loadImage(path, list, {});
    std::string text;
    for (const core::Diagnostic& d : list.all()) text += d.message + "\n";
    EXPECT_EQ(image.has_value(), c.exit == 0) << text;
    expectContains(text, c.output, "loadImage diagnostics");
    if (image && c.shapes != "-") {
        EXPECT_EQ(std::to_string(image->width()) + "x" + std::to_string(image->height()), c.shapes);
    }
}

// Worlds and images are two tests: the image rows run under ASan's slow unwinder in the sanitizer
// build (SLOW_UNWIND in tests/hostile/CMakeLists.txt), which would make the world rows' many
// allocations (and their `bumpview check` processes, which inherit it) several times slower.
TEST_F(Hostile, EveryWorldCaseInTheTableHasItsExpectedOutcome) {
    const std::vector<Case> cases = readCases();
    ASSERT_GE(cases.size(), 30u);
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name + " (" + c.input + ")");
        if (c.kind == "world")
            expectWorld(c, materialize(c), temp_);
        else if (c.kind == "prefixes")
            expectPrefixes(c, materialize(c), temp_);
        else if (c.kind != "image")
            ADD_FAILURE() << "unknown kind '" << c.kind << "'";
    }
}

TEST_F(Hostile, EveryImageCaseInTheTableHasItsExpectedOutcome) {
    std::size_t images = 0;
    for (const Case& c : readCases()) {
        if (c.kind != "image") continue;
        SCOPED_TRACE(c.name + " (" + c.input + ")");
        expectImage(c, materialize(c));
        ++images;
    }
    EXPECT_GE(images, 10u);
}

// Every data file is used by some row, so none is dead weight.
TEST_F(Hostile, EveryDataFileIsInTheTable) {
    const std::vector<Case> cases = readCases();
    for (const auto& entry : std::filesystem::directory_iterator{kHere / "data"}) {
        const std::string name = entry.path().filename().string();
        bool used = false;
        for (const Case& c : cases) used = used || c.input == name || c.input.ends_with("/" + name);
        // box.wrl is only reached through network_url.wrl's url list.
        EXPECT_TRUE(used || name == "box.wrl") << name << " is not used by cases.tsv";
    }
}

}  // namespace
}  // namespace bumpview
