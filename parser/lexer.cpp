#include "parser/lexer.h"

namespace bumpview::parser {

std::string_view Lexer::identifier() {
    skipSpace();
    if (pos_ >= end_ || !character::is(*pos_, character::kIdFirst)) return {};
    const char* start = pos_++;
    while (pos_ < end_ && character::is(*pos_, character::kIdRest)) ++pos_;
    return {start, static_cast<std::size_t>(pos_ - start)};
}

bool Lexer::quotedString(std::string& out, core::DiagnosticSink& sink) {
    skipSpace();
    const char* start = pos_;
    ++pos_;  // the opening quote
    out.clear();
    const char* run = pos_;
    while (pos_ < end_) {
        const char c = *pos_;
        if (c == '"') {
            out.append(run, pos_);
            ++pos_;
            return true;
        }
        if (c == '\\' && pos_ + 1 < end_) {
            // §5.15 SFString: \" is a quote and \\ a backslash; other escapes keep the character.
            out.append(run, pos_);
            out.push_back(pos_[1]);
            pos_ += 2;
            run = pos_;
            continue;
        }
        ++pos_;
    }
    sink.error(locAt(start), "unterminated string literal");
    return false;
}

std::string Lexer::describeToken() {
    skipSpace();
    if (pos_ >= end_) return endDescription_;
    const char* p = pos_;
    if (*p == '"') {
        ++p;
        while (p < end_ && *p != '"' && p - pos_ < 40) p += (*p == '\\' && p + 1 < end_) ? 2 : 1;
        if (p < end_ && *p == '"') ++p;
    } else if (isDelimiter(*p)) {
        ++p;
    } else {
        while (p < end_ && !isDelimiter(*p) && p - pos_ < 40) ++p;
    }
    return "'" + std::string{pos_, static_cast<std::size_t>(p - pos_)} + "'";
}

void Lexer::skipToken() {
    skipSpace();
    if (pos_ >= end_) return;
    if (*pos_ == '"') {
        ++pos_;
        while (pos_ < end_ && *pos_ != '"') pos_ += (*pos_ == '\\' && pos_ + 1 < end_) ? 2 : 1;
        if (pos_ < end_) ++pos_;
    } else if (isDelimiter(*pos_)) {
        ++pos_;
    } else {
        while (pos_ < end_ && !isDelimiter(*pos_)) ++pos_;
    }
}

}  // namespace bumpview::parser
