// Geometry-stage speed: triangulation + normals + tangents (buildMesh) on the
// parser benchmark's grid world and on an irregular mesh, each next to the time
// the same world takes to parse (the target is geometry < parse / 4), and tangent
// generation alone at three sizes to show linear scaling. Not part of ctest;
// numbers and the command are in bench/RESULTS.md.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>

#include "core/diagnostics.h"
#include "geometry/build_mesh.h"
#include "geometry/tangents.h"
#include "nodes/node.h"
#include "nodes/node_type.h"
#include "nodes/scene.h"
#include "parser/load.h"
#include "parser/writer.h"

namespace bumpview::geometry {
namespace {

nodes::Node& make(nodes::Scene& scene, const char* type) {
    return scene.createNode(*nodes::NodeRegistry::standard().find(type), core::SourceLoc{});
}

double heightAt(double u, double v) { return 0.05 * std::sin(6.0 * M_PI * u) * std::cos(6.0 * M_PI * v); }

/// The grid of bench/world_generator.cpp: side × side vertices, quads, with an
/// explicit Normal and TextureCoordinate when `explicitAttributes`.
nodes::Node& gridIfs(nodes::Scene& scene, int side, bool explicitAttributes) {
    nodes::MFVec3f points, normals;
    nodes::MFVec2f texCoords;
    const double step = 1.0 / (side - 1);
    for (int j = 0; j < side; ++j) {
        for (int i = 0; i < side; ++i) {
            const double u = i * step, v = j * step;
            points.emplace_back(u, heightAt(u, v), v);
            const double du = 0.05 * 6.0 * M_PI * std::cos(6.0 * M_PI * u) * std::cos(6.0 * M_PI * v);
            const double dv = -0.05 * 6.0 * M_PI * std::sin(6.0 * M_PI * u) * std::sin(6.0 * M_PI * v);
            normals.push_back(glm::normalize(glm::vec3(-du, 1.0, -dv)));
            texCoords.emplace_back(u, v);
        }
    }
    nodes::MFInt32 index;
    index.reserve(std::size_t(side - 1) * (side - 1) * 5);
    for (int j = 0; j + 1 < side; ++j)
        for (int i = 0; i + 1 < side; ++i)
            index.insert(index.end(), {j * side + i, (j + 1) * side + i, (j + 1) * side + i + 1, j * side + i + 1, -1});
    nodes::Node& ifs = make(scene, "IndexedFaceSet");
    nodes::Node& coord = make(scene, "Coordinate");
    coord.set("point", std::move(points));
    ifs.set("coord", &coord);
    ifs.set("coordIndex", std::move(index));
    ifs.set("solid", false);
    if (explicitAttributes) {
        nodes::Node& normal = make(scene, "Normal");
        normal.set("vector", std::move(normals));
        ifs.set("normal", &normal);
        nodes::Node& texCoord = make(scene, "TextureCoordinate");
        texCoord.set("point", std::move(texCoords));
        ifs.set("texCoord", &texCoord);
    } else {
        ifs.set("creaseAngle", 0.5f);
    }
    return ifs;
}

/// About `triangles` triangles over a jittered grid with pseudo-random diagonals
/// (so valences vary), as an IndexedTriangleSet with smooth default normals.
nodes::Node& irregularMesh(nodes::Scene& scene, std::size_t triangles) {
    const int side = int(std::sqrt(double(triangles) / 2.0)) + 1;
    std::uint32_t state = 12345;
    auto next = [&state] {
        state = state * 1664525u + 1013904223u;
        return double(state >> 8) / double(1u << 24);
    };
    nodes::MFVec3f points;
    for (int j = 0; j < side; ++j)
        for (int i = 0; i < side; ++i)
            // Five decimals, as bench/world_generator.cpp writes its worlds, so the parse comparison is fair.
            points.emplace_back(std::round(1e5 * (i + 0.4 * (next() - 0.5))) * 1e-5, std::round(3e4 * next()) * 1e-5,
                                std::round(1e5 * (j + 0.4 * (next() - 0.5))) * 1e-5);
    nodes::MFInt32 index;
    for (int j = 0; j + 1 < side; ++j) {
        for (int i = 0; i + 1 < side; ++i) {
            const int a = j * side + i, b = a + 1, c = a + side, d = c + 1;
            if (next() < 0.5) index.insert(index.end(), {a, c, d, a, d, b});
            else index.insert(index.end(), {a, c, b, b, c, d});
        }
    }
    nodes::Node& set = make(scene, "IndexedTriangleSet");
    nodes::Node& coord = make(scene, "Coordinate");
    coord.set("point", std::move(points));
    set.set("coord", &coord);
    set.set("index", std::move(index));
    return set;
}

Requirements bumpMapped() {
    Requirements r;
    r.normals = true;
    r.tangents = true;
    r.texCoordSets = 1;
    return r;
}

void report(benchmark::State& state, std::size_t triangles) {
    state.counters["Mtriangles/s"] =
        benchmark::Counter(double(triangles) * double(state.iterations()) / 1e6, benchmark::Counter::kIsRate);
    state.counters["triangles"] = double(triangles);
}

void GridIfs(benchmark::State& state) {
    nodes::Scene scene;
    const nodes::Node& ifs = gridIfs(scene, 1001, state.range(0) != 0);
    std::size_t triangles = 0;
    for (auto _ : state) {
        core::DiagnosticList diagnostics;
        const MeshData mesh = buildMesh(ifs, bumpMapped(), diagnostics);
        triangles = mesh.triangleCount();
        benchmark::DoNotOptimize(mesh.tangents.data());
    }
    report(state, triangles);
}
BENCHMARK(GridIfs)->ArgName("explicitNormalsAndTexCoords")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

void IrregularMesh(benchmark::State& state) {
    nodes::Scene scene;
    const nodes::Node& set = irregularMesh(scene, 1000000);
    std::size_t triangles = 0;
    for (auto _ : state) {
        core::DiagnosticList diagnostics;
        const MeshData mesh = buildMesh(set, bumpMapped(), diagnostics);
        triangles = mesh.triangleCount();
        benchmark::DoNotOptimize(mesh.tangents.data());
    }
    report(state, triangles);
}
BENCHMARK(IrregularMesh)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

void TangentsOnly(benchmark::State& state) {
    nodes::Scene scene;
    Requirements r;
    r.texCoordSets = 1;
    core::DiagnosticList diagnostics;
    const MeshData base = buildMesh(irregularMesh(scene, std::size_t(state.range(0))), r, diagnostics);
    for (auto _ : state) {
        state.PauseTiming();
        MeshData mesh = base;
        state.ResumeTiming();
        generateTangentsInto(mesh, 0);
        benchmark::DoNotOptimize(mesh.tangents.data());
    }
    report(state, base.triangleCount());
}
BENCHMARK(TangentsOnly)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

/// A parsed world and its first Shape's geometry.
struct ParsedWorld {
    core::SourceManager sources;
    core::DiagnosticList diagnostics;
    std::unique_ptr<nodes::Scene> scene;
    const nodes::Node* geometry = nullptr;
};

/// `text` parsed (or, when empty, the file at `path`).
std::unique_ptr<ParsedWorld> parseWorld(const std::string& path, const std::string& text) {
    auto world = std::make_unique<ParsedWorld>();
    world->scene = text.empty() ? parser::loadFile(path, world->sources, world->diagnostics)
                                : parser::loadString(text, path, world->sources, world->diagnostics);
    for (const nodes::Node* root : world->scene->roots()) {
        const nodes::SFNode* geometry = root != nullptr ? root->find<nodes::SFNode>("geometry") : nullptr;
        if (geometry != nullptr && *geometry != nullptr) {
            world->geometry = *geometry;
            break;
        }
    }
    return world;
}

/// Parse and geometry of one world, measured in the same process: Parse/<name> reads it,
/// Geometry/<name> builds its mesh with normals, tangents and one UV set.
void registerWorld(const std::string& name, const std::string& path, const std::string& text) {
    benchmark::RegisterBenchmark(("Parse/" + name).c_str(), [path, text](benchmark::State& state) {
        const std::size_t bytes = text.empty() ? std::size_t(std::filesystem::file_size(path)) : text.size();
        for (auto _ : state) {
            const auto world = parseWorld(path, text);
            if (world->geometry == nullptr) state.SkipWithError("no Shape with geometry");
        }
        state.counters["MB/s"] = benchmark::Counter(double(bytes) * double(state.iterations()) / 1e6,
                                                    benchmark::Counter::kIsRate);
    })->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
    benchmark::RegisterBenchmark(("Geometry/" + name).c_str(), [path, text](benchmark::State& state) {
        const auto world = parseWorld(path, text);
        if (world->geometry == nullptr) {
            state.SkipWithError("no Shape with geometry");
            return;
        }
        std::size_t triangles = 0;
        for (auto _ : state) {
            core::DiagnosticList diagnostics;
            const MeshData mesh = buildMesh(*world->geometry, bumpMapped(), diagnostics);
            triangles = mesh.triangleCount();
            benchmark::DoNotOptimize(mesh.tangents.data());
        }
        report(state, triangles);
    })->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
}

/// The irregular mesh as a VRML 2.0 world, written by the classic writer.
std::string irregularWorld(std::size_t triangles) {
    nodes::Scene scene;
    nodes::Node& shape = make(scene, "Shape");
    shape.set("geometry", &irregularMesh(scene, triangles));
    scene.roots().push_back(&shape);
    scene.header().encoding = nodes::Encoding::X3dClassic;
    scene.header().version = "3.3";
    return parser::writeClassic(scene, nodes::Encoding::X3dClassic);
}

}  // namespace
}  // namespace bumpview::geometry

// BUMPVIEW_BENCH_GRID_WORLD: the parser bench's grid world (bench/run_parse.sh writes
// bench-worlds/mesh_1001.wrl); without it only the irregular mesh is compared with its parse.
int main(int argc, char** argv) {
    using namespace bumpview::geometry;
    if (const char* grid = std::getenv("BUMPVIEW_BENCH_GRID_WORLD")) registerWorld("grid1001", grid, "");
    registerWorld("irregular1M", "irregular.x3dv", irregularWorld(1000000));
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
