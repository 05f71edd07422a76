#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/fwd.h"
#include "core/source_file.h"

namespace bumpview::conform {

/// When a render matches its reference (spec/conformance.md, "Pass criteria").
struct Thresholds {
    /// Lowest mean SSIM of luma accepted (1 = identical).
    double minSsim = 0.80;
    /// Highest share of pixels, in [0, 1], whose CIE76 colour difference exceeds deltaE.
    double maxShare = 0.10;
    /// Delta E*ab above which a pixel counts as differing for maxShare.
    double deltaE = 10.0;
    /// Position deviation, in pixels, forgiven when counting the pixels above deltaE (imaging::CompareOptions).
    int positionTolerance = 1;
};

/// What the expectations file says about one world (and method).
struct Expectation {
    enum class Outcome { Pass, Differs };
    std::string world;   ///< Path suffix, '/'-separated, matched against whole trailing components.
    std::string method;  ///< A --method spelling, or "*" for every method.
    Outcome outcome = Outcome::Pass;
    /// Another world, relative to this world's directory, whose reference is used instead ("" = none).
    std::string referenceWorld;
    std::optional<double> minSsim;
    std::optional<double> maxShare;
    std::string reason;
    core::SourceLoc loc;  ///< The row in the expectations file.
};

/// The expectations file (spec/conformance.md, "The expectations file"): per-world known
/// differences, reference overrides and thresholds.
class Expectations {
public:
    /// Parses a tab-separated expectations file. Bad rows are reported with their location and skipped.
    /// A file that cannot be read is one error.
    static Expectations load(const std::filesystem::path& path, core::SourceManager& sources,
                             core::DiagnosticSink& sink);

    /// The entry for `worldPath` and `method`: the longest matching world suffix wins, and for equal
    /// suffixes an exact method beats "*". nullptr when none matches.
    const Expectation* find(const std::filesystem::path& worldPath, const std::string& method) const;

    const std::vector<Expectation>& entries() const { return entries_; }

private:
    std::vector<Expectation> entries_;
};

/// `base` with the entry's threshold overrides applied (nullptr: `base` itself).
Thresholds thresholdsFor(const Thresholds& base, const Expectation* expectation);

/// True when the '/'-separated `suffix` equals the last components of `path`.
bool pathHasSuffix(const std::filesystem::path& path, const std::string& suffix);

}  // namespace bumpview::conform
