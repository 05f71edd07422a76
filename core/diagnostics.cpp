#include "core/diagnostics.h"

#include <algorithm>
#include <cctype>

namespace bumpview::core {

void DiagnosticList::report(Diagnostic diagnostic) {
    if (shouldStop()) return;
    if (diagnostic.severity == Severity::Error) {
        ++errorCount_;
        if (errorCount_ == maxErrors_) {
            stop();
            diagnostics_.push_back(std::move(diagnostic));
            diagnostics_.push_back({Severity::Error, diagnostics_.back().loc,
                                    "too many errors (" + std::to_string(maxErrors_) + "), stopping"});
            return;
        }
    } else if (diagnostic.severity == Severity::Warning) {
        ++warningCount_;
    }
    diagnostics_.push_back(std::move(diagnostic));
}

void DiagnosticList::clear() {
    diagnostics_.clear();
    errorCount_ = 0;
    warningCount_ = 0;
    if (maxErrors_ != 0) resume();
}

const char* severityName(Severity severity) {
    static constexpr const char* kNames[] = {"note", "warning", "error"};
    return kNames[static_cast<int>(severity)];
}

std::string formatDiagnostic(const Diagnostic& diagnostic, const SourceManager& sources) {
    return sources.describe(diagnostic.loc) + ": " + severityName(diagnostic.severity) + ": " + diagnostic.message;
}

std::size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                              std::tolower(static_cast<unsigned char>(b[j - 1]));
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

std::string closestMatch(std::string_view name, const std::vector<std::string_view>& candidates) {
    std::string_view best;
    std::size_t bestDistance = std::max<std::size_t>(2, name.size() / 3) + 1;
    for (std::string_view candidate : candidates) {
        const std::size_t d = editDistance(name, candidate);
        if (d < bestDistance) {
            bestDistance = d;
            best = candidate;
        }
    }
    return std::string{best};
}

}  // namespace bumpview::core
