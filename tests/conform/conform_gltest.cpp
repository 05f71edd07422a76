#include <filesystem>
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

Expectations checkedInExpectations() {
    core::SourceManager sources;
    core::DiagnosticList diagnostics;
    Expectations expectations =
        Expectations::load(kSource / "tests/conform/expected_differences.tsv", sources, diagnostics);
    EXPECT_FALSE(diagnostics.hasErrors());
    return expectations;
}

std::string describe(const WorldResult& r) {
    std::string text = r.world.relativePath + " (" + std::string(renderer::bumpMethodName(r.method)) +
                       "): " + std::string(statusName(r.status)) + ", " + r.why;
    if (r.metrics)
        text += ", ssim " + std::to_string(r.metrics->ssim) + ", share " + std::to_string(r.metrics->shareAboveDeltaE);
    for (const std::string& d : r.diagnostics) text += "\n  " + d;
    return text;
}

// The small worlds of tests/data/conform at the tests' size: the good world matches its golden, and
// each deliberately broken variant (wrong texture, missing light, flipped normal map) fails against it.
TEST(Conformance, GoodWorldPassesAndEveryBrokenVariantFails) {
    const Expectations expectations = checkedInExpectations();
    RunOptions options;
    options.referenceDir = kSource / "tests/conform";
    options.width = 400;
    options.height = 225;
    options.methods = {renderer::BumpMethod::Normal};
    options.expectations = &expectations;
    core::DiagnosticList diagnostics;
    const RunSummary summary =
        runConformance(findWorlds({kSource / "tests/data/conform"}, diagnostics), options, diagnostics);
    EXPECT_FALSE(diagnostics.hasErrors());
    ASSERT_EQ(summary.results.size(), 4u);
    for (const WorldResult& r : summary.results) {
        SCOPED_TRACE(describe(r));
        ASSERT_TRUE(r.metrics);
        if (r.world.relativePath == "stones.x3dv") {
            EXPECT_EQ(r.status, Status::Pass);
            EXPECT_EQ(r.referenceKind, "golden");
            EXPECT_FALSE(r.expectation);
        } else {
            EXPECT_EQ(r.status, Status::Fail);
            EXPECT_EQ(r.referenceKind, "twin's golden");
            EXPECT_TRUE(r.expectedDifference());
        }
    }
    EXPECT_EQ(summary.passed, 1u);
    EXPECT_EQ(summary.failed, 3u);
    EXPECT_FALSE(summary.allPassed());
}

// The corpus, small (it runs in CI) with the default method: every world passes, or has no
// reference, or is listed in tests/conform/expected_differences.tsv with its reason, and no listed
// world passes. The 34 MANIFEST worlds and the 13 files they inline or take PROTOs from.
TEST(Conformance, CorpusWorldsPassUnlessListedAsDiffering) {
    const Expectations expectations = checkedInExpectations();
    RunOptions options;
    options.referenceDir = kSource / "tests/conform";
    // 16:9 like the corpus screenshots, so no crop changes the framing.
    options.width = 320;
    options.height = 180;
    options.frames = 1;
    options.expectations = &expectations;
    core::DiagnosticList diagnostics;
    const RunSummary summary = runConformance(findWorlds({kCorpus}, diagnostics), options, diagnostics);
    EXPECT_FALSE(diagnostics.hasErrors());
    EXPECT_EQ(summary.results.size(), 47u);
    for (const WorldResult& r : summary.results) {
        SCOPED_TRACE(describe(r));
        switch (r.status) {
            case Status::Pass: EXPECT_FALSE(r.unexpectedPass()); break;
            case Status::NoReference: EXPECT_FALSE(r.expectation && r.expectation->outcome == Expectation::Outcome::Differs); break;
            case Status::Fail:
            case Status::Error: EXPECT_TRUE(r.expectedDifference()) << "not listed in expected_differences.tsv"; break;
        }
    }
    EXPECT_GT(summary.passed, 0u);
}

}  // namespace
}  // namespace bumpview::conform
