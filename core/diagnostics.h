#pragma once

#include <atomic>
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
    /// True once the sink wants no more work: after stop() (DiagnosticList calls it after maxErrors
    /// errors). Producers poll it for every node and statement, so it is a flag, not a virtual call.
    bool shouldStop() const { return stopped_.load(std::memory_order_relaxed); }
    /// Asks the producers to stop at their next check (a load checks at every node, field and
    /// statement; its scene then holds what was read before). Safe to call from any thread, for
    /// example to cancel a load from a user interface.
    void stop() { stopped_.store(true, std::memory_order_relaxed); }

    void error(SourceLoc loc, std::string message) { report({Severity::Error, loc, std::move(message)}); }
    void warning(SourceLoc loc, std::string message) { report({Severity::Warning, loc, std::move(message)}); }
    void note(SourceLoc loc, std::string message) { report({Severity::Note, loc, std::move(message)}); }

protected:
    /// Takes back stop(), for a sink that starts over.
    void resume() { stopped_.store(false, std::memory_order_relaxed); }

private:
    std::atomic<bool> stopped_{false};
};

/// Collects diagnostics in order. After maxErrors errors it records one final
/// "too many errors" error and asks producers to stop.
class DiagnosticList final : public DiagnosticSink {
public:
    static constexpr std::size_t kDefaultMaxErrors = 100;
    explicit DiagnosticList(std::size_t maxErrors = kDefaultMaxErrors) : maxErrors_{maxErrors} {
        if (maxErrors_ == 0) stop();
    }

    void report(Diagnostic diagnostic) override;

    const std::vector<Diagnostic>& all() const { return diagnostics_; }
    std::size_t errorCount() const { return errorCount_; }
    std::size_t warningCount() const { return warningCount_; }
    bool hasErrors() const { return errorCount_ > 0; }
    /// Forgets every diagnostic and takes back a stop.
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
