#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/source_file.h"

namespace bumpview::core {

enum class Severity { Note, Warning, Error };

/// One message about the input. Messages start in lowercase, have no trailing
/// period and quote names with '...'.
struct Diagnostic {
    Severity severity = Severity::Error;
    SourceLoc loc;
    std::string message;
};

/// Where libraries send diagnostics. Libraries never print.
class DiagnosticSink {
public:
    virtual ~DiagnosticSink() = default;
    virtual void report(Diagnostic diagnostic) = 0;
    /// True once the sink wants no more work (for example after maxErrors errors).
    virtual bool shouldStop() const { return false; }

    void error(SourceLoc loc, std::string message) { report({Severity::Error, loc, std::move(message)}); }
    void warning(SourceLoc loc, std::string message) { report({Severity::Warning, loc, std::move(message)}); }
    void note(SourceLoc loc, std::string message) { report({Severity::Note, loc, std::move(message)}); }
};

/// Collects diagnostics in order. After maxErrors errors it records one final
/// "too many errors" error and asks producers to stop.
class DiagnosticList final : public DiagnosticSink {
public:
    static constexpr std::size_t kDefaultMaxErrors = 100;
    explicit DiagnosticList(std::size_t maxErrors = kDefaultMaxErrors) : maxErrors_{maxErrors} {}

    void report(Diagnostic diagnostic) override;
    bool shouldStop() const override { return errorCount_ >= maxErrors_; }

    const std::vector<Diagnostic>& all() const { return diagnostics_; }
    std::size_t errorCount() const { return errorCount_; }
    std::size_t warningCount() const { return warningCount_; }
    bool hasErrors() const { return errorCount_ > 0; }
    void clear();

private:
    std::vector<Diagnostic> diagnostics_;
    std::size_t maxErrors_;
    std::size_t errorCount_ = 0;
    std::size_t warningCount_ = 0;
};

/// "note", "warning" or "error".
const char* severityName(Severity severity);

/// "file:line:column: error|warning|note: message".
std::string formatDiagnostic(const Diagnostic& diagnostic, const SourceManager& sources);

/// Levenshtein distance, for "did you mean" suggestions.
std::size_t editDistance(std::string_view a, std::string_view b);

/// The candidate closest to name, if it is close enough to be a likely typo; else "".
std::string closestMatch(std::string_view name, const std::vector<std::string_view>& candidates);

}  // namespace bumpview::core
