#include "conform/expectations.h"

#include <charconv>
#include <fstream>
#include <sstream>

#include "core/diagnostics.h"
#include "renderer/shader_key.h"

namespace bumpview::conform {

namespace {

constexpr int kColumnCount = 7;
constexpr const char* kColumns = "world, method, expect, reference_world, ssim_min, share_max, reason";

struct Cell {
    std::string_view text;
    std::uint32_t offset = 0;
};

std::optional<double> parseNumber(std::string_view text) {
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc{} || end != text.data() + text.size()) return std::nullopt;
    return value;
}

std::vector<std::string> components(const std::filesystem::path& path) {
    std::vector<std::string> parts;
    for (const std::filesystem::path& part : path.lexically_normal())
        if (!part.empty() && part != "/") parts.push_back(part.string());
    return parts;
}

}  // namespace

bool pathHasSuffix(const std::filesystem::path& path, const std::string& suffix) {
    const std::vector<std::string> whole = components(path);
    const std::vector<std::string> tail = components(std::filesystem::path(suffix));
    if (tail.empty() || tail.size() > whole.size()) return false;
    return std::equal(tail.rbegin(), tail.rend(), whole.rbegin());
}

Thresholds thresholdsFor(const Thresholds& base, const Expectation* expectation) {
    Thresholds thresholds = base;
    if (expectation && expectation->minSsim) thresholds.minSsim = *expectation->minSsim;
    if (expectation && expectation->maxShare) thresholds.maxShare = *expectation->maxShare;
    return thresholds;
}

Expectations Expectations::load(const std::filesystem::path& path, core::SourceManager& sources,
                                core::DiagnosticSink& sink) {
    Expectations result;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        sink.error({}, "cannot read expectations file '" + path.string() + "'");
        return result;
    }
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::uint32_t fileId = sources.add(path.string(), buffer.str());
    const std::string_view text = sources.file(fileId).text();

    bool headerSeen = false;
    std::size_t lineStart = 0;
    while (lineStart < text.size()) {
        std::size_t lineEnd = text.find('\n', lineStart);
        if (lineEnd == std::string_view::npos) lineEnd = text.size();
        std::string_view line = text.substr(lineStart, lineEnd - lineStart);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        // The row's own start: lineStart moves on to the next row below, before any cell is checked.
        const std::size_t rowStart = lineStart;
        const auto at = [fileId, rowStart](std::size_t offsetInLine) {
            return core::SourceLoc{fileId, static_cast<std::uint32_t>(rowStart + offsetInLine)};
        };
        lineStart = lineEnd + 1;
        if (line.empty() || line.front() == '#') continue;

        std::vector<Cell> cells;
        std::size_t cellStart = 0;
        while (true) {
            const std::size_t tab = line.find('\t', cellStart);
            const std::size_t end = tab == std::string_view::npos ? line.size() : tab;
            cells.push_back({line.substr(cellStart, end - cellStart), static_cast<std::uint32_t>(cellStart)});
            if (tab == std::string_view::npos) break;
            cellStart = tab + 1;
        }
        if (!headerSeen) {
            headerSeen = true;
            if (cells.front().text == "world") {
                if (cells.size() != kColumnCount)
                    sink.error(at(0), std::string("expected the header columns ") + kColumns + ", found " +
                                          std::to_string(cells.size()) + " columns");
                continue;
            }
        }
        if (cells.size() != kColumnCount) {
            sink.error(at(0), "expected " + std::to_string(kColumnCount) + " tab-separated columns (" + kColumns +
                                  "), found " + std::to_string(cells.size()));
            continue;
        }
        Expectation entry;
        entry.loc = at(0);
        bool ok = true;
        const auto bad = [&](const Cell& cell, std::string message) {
            sink.error(at(cell.offset), std::move(message));
            ok = false;
        };
        entry.world = std::string(cells[0].text);
        if (entry.world.empty() || entry.world == "-") bad(cells[0], "expected a world path suffix, found nothing");

        entry.method = std::string(cells[1].text);
        if (entry.method != "*" && !renderer::bumpMethodFromName(entry.method))
            bad(cells[1], "unknown method '" + entry.method + "'; expected a --method name or '*'");

        if (cells[2].text == "pass")
            entry.outcome = Expectation::Outcome::Pass;
        else if (cells[2].text == "differs")
            entry.outcome = Expectation::Outcome::Differs;
        else
            bad(cells[2], "expected 'pass' or 'differs', found '" + std::string(cells[2].text) + "'");

        if (cells[3].text != "-") entry.referenceWorld = std::string(cells[3].text);

        const auto number = [&](const Cell& cell, std::optional<double>& out, double low, const char* range) {
            if (cell.text == "-") return;
            out = parseNumber(cell.text);
            if (!out || *out < low || *out > 1.0)
                bad(cell, std::string("expected '-' or a number in ") + range + ", found '" + std::string(cell.text) + "'");
        };
        number(cells[4], entry.minSsim, -1.0, "[-1, 1]");
        number(cells[5], entry.maxShare, 0.0, "[0, 1]");

        entry.reason = std::string(cells[6].text);
        const bool needsReason =
            entry.outcome == Expectation::Outcome::Differs || entry.minSsim || entry.maxShare || !entry.referenceWorld.empty();
        if (needsReason && (entry.reason.empty() || entry.reason == "-"))
            bad(cells[6], "expected a reason for this entry, found none");
        for (const Expectation& earlier : result.entries_)
            if (ok && earlier.world == entry.world && earlier.method == entry.method) {
                bad(cells[0], "a second row for '" + entry.world + "' and method '" + entry.method + "'");
                sink.note(earlier.loc, "the first row is here");
            }
        if (ok) result.entries_.push_back(std::move(entry));
    }
    return result;
}

const Expectation* Expectations::find(const std::filesystem::path& worldPath, const std::string& method) const {
    const Expectation* best = nullptr;
    std::size_t bestLength = 0;
    bool bestExact = false;
    for (const Expectation& entry : entries_) {
        if (entry.method != "*" && entry.method != method) continue;
        if (!pathHasSuffix(worldPath, entry.world)) continue;
        const std::size_t length = entry.world.size();
        const bool exact = entry.method != "*";
        if (!best || length > bestLength || (length == bestLength && exact && !bestExact)) {
            best = &entry;
            bestLength = length;
            bestExact = exact;
        }
    }
    return best;
}

}  // namespace bumpview::conform
