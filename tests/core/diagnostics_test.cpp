#include "core/diagnostics.h"

#include <thread>

#include <gtest/gtest.h>

namespace bumpview::core {
namespace {

TEST(Diagnostics, FormatsFileLineColumn) {
    SourceManager sources;
    const std::uint32_t id = sources.add("scene.wrl", "#VRML V2.0 utf8\nSphere { raduis 1 }\n");
    const Diagnostic d{Severity::Error, {id, 25}, "field 'raduis' does not exist in node 'Sphere'"};
    EXPECT_EQ(formatDiagnostic(d, sources), "scene.wrl:2:10: error: field 'raduis' does not exist in node 'Sphere'");
}

TEST(Diagnostics, StopsAfterMaxErrors) {
    DiagnosticList list{3};
    for (int i = 0; i < 10; ++i) list.error({}, "bad");
    EXPECT_TRUE(list.shouldStop());
    EXPECT_EQ(list.errorCount(), 3u);
    ASSERT_EQ(list.all().size(), 4u);
    EXPECT_EQ(list.all().back().message, "too many errors (3), stopping");
}

TEST(Diagnostics, StopFromAnotherThreadIsSeenAndClearTakesItBack) {
    DiagnosticList list;
    EXPECT_FALSE(list.shouldStop());
    std::thread{[&list] { list.stop(); }}.join();
    EXPECT_TRUE(list.shouldStop());
    EXPECT_TRUE(list.all().empty());
    list.clear();
    EXPECT_FALSE(list.shouldStop());
    for (int i = 0; i < 3; ++i) list.error({}, "bad");
    EXPECT_FALSE(list.shouldStop());
}

TEST(Diagnostics, NoErrorsAllowedStopsFromTheStart) {
    DiagnosticList list{0};
    EXPECT_TRUE(list.shouldStop());
    list.clear();
    EXPECT_TRUE(list.shouldStop());
}

TEST(Diagnostics, CountsWarningsSeparately) {
    DiagnosticList list;
    list.warning({}, "w");
    list.note({}, "n");
    EXPECT_FALSE(list.hasErrors());
    EXPECT_EQ(list.warningCount(), 1u);
}

TEST(Diagnostics, SuggestsCloseNames) {
    EXPECT_EQ(closestMatch("raduis", {"radius", "solid"}), "radius");
    EXPECT_EQ(closestMatch("Trasform", {"Transform", "Group"}), "Transform");
    EXPECT_EQ(closestMatch("zzzzzz", {"radius", "solid"}), "");
}

}  // namespace
}  // namespace bumpview::core
