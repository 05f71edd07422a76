#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/diagnostics.h"
#include "core/source_file.h"
#include "geometry/mesh_cache.h"
#include "geometry_test_util.h"
#include "parser/load.h"
#include "tests/corpus_manifest.h"

namespace bumpview::geometry {
namespace {

/// Every geometry node reachable from the roots: through SFNode/MFNode fields
/// and PROTO/Inline expansions, each node once.
void collectGeometry(const nodes::Node* node, std::set<const nodes::Node*>& seen, std::vector<const nodes::Node*>& out) {
    if (node == nullptr || !seen.insert(node).second) return;
    if (node->type().isA("X3DGeometryNode")) out.push_back(node);
    for (std::size_t i = 0; i < node->type().fields().size(); ++i) {
        const nodes::FieldValue& value = node->value(i);
        if (const nodes::SFNode* child = std::get_if<nodes::SFNode>(&value)) collectGeometry(*child, seen, out);
        if (const nodes::MFNode* children = std::get_if<nodes::MFNode>(&value))
            for (const nodes::Node* child : *children) collectGeometry(child, seen, out);
    }
    for (const nodes::Node* child : node->expansion()) collectGeometry(child, seen, out);
}

TEST(Corpus, EveryWorldBuildsFiniteMeshes) {
    const std::vector<std::string> worlds = bumpview::testing::corpusManifestPaths();
    ASSERT_FALSE(worlds.empty());
    std::size_t totalMeshes = 0;
    for (const std::string& path : worlds) {
        SCOPED_TRACE(path);
        core::SourceManager sources;
        core::DiagnosticList loadDiagnostics;
        const std::unique_ptr<nodes::Scene> scene =
            parser::loadFile(std::string{BUMPVIEW_CORPUS_DIR} + "/" + path, sources, loadDiagnostics);
        std::set<const nodes::Node*> seen;
        std::vector<const nodes::Node*> geometry;
        for (const nodes::Node* root : scene->roots()) collectGeometry(root, seen, geometry);
        MeshCache cache;
        core::DiagnosticList diagnostics;
        Requirements everything = testing::allOf(true);
        everything.texCoordSets = 2;
        for (const nodes::Node* g : geometry) {
            const nodes::Node* effective = g->effective();
            if (effective == nullptr || !isSupportedGeometry(effective->type().name())) continue;
            const MeshData& m = cache.get(*g, everything, diagnostics);
            EXPECT_TRUE(testing::allFinite(m)) << effective->type().name();
            if (m.primitive == Primitive::Triangles) {
                EXPECT_EQ(m.tangents.size(), m.vertexCount());
                EXPECT_EQ(m.normals.size(), m.vertexCount());
            }
            for (std::uint32_t index : m.indices) ASSERT_LT(index, m.vertexCount());
        }
        // The corpus is valid input. The one expected warning: the QuadSets of the
        // triangle_quad_sets worlds carry 2 extra points on purpose (MANIFEST p06).
        for (const core::Diagnostic& d : diagnostics.all()) {
            if (d.message == "'QuadSet': 2 trailing vertices do not make a whole quad; ignored") continue;
            ADD_FAILURE() << formatDiagnostic(d, sources);
        }
        totalMeshes += cache.statistics().meshesBuilt;
    }
    EXPECT_GT(totalMeshes, 50u);
}

}  // namespace
}  // namespace bumpview::geometry
