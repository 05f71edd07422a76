#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "core/diagnostics.h"
#include "core/source_file.h"
#include "parser/mapped_file.h"

namespace bumpview::parser {

/// Character classes of the classic encoding, one table lookup per byte.
namespace character {
inline constexpr std::uint8_t kSpace = 1;      ///< Control characters, space and ',' (ISO/IEC 19776-2 §5.2).
inline constexpr std::uint8_t kDelimiter = 2;  ///< Ends a number or identifier token.
inline constexpr std::uint8_t kIdFirst = 4;    ///< May start an identifier (§5.3 IdFirstChar).
inline constexpr std::uint8_t kIdRest = 8;     ///< May continue one (§5.3 IdRestChars).

constexpr std::uint8_t classify(unsigned char c) {
    std::uint8_t bits = 0;
    if (c <= ' ' || c == ',') bits |= kSpace;
    if (c <= ' ' || c == ',' || c == '[' || c == ']' || c == '{' || c == '}' || c == '"' || c == '#' || c == '\'' ||
        c == '\\')
        bits |= kDelimiter;
    // IdFirstChar excludes control characters, space, the characters " # ' + , - . [ \ ] { } and
    // digits; IdRestChars also allows digits, + and -.
    const bool excluded = c <= 0x20 || c == 0x7f || c == '"' || c == '#' || c == '\'' || c == ',' || c == '.' ||
                          c == '[' || c == '\\' || c == ']' || c == '{' || c == '}';
    const bool digit = c >= '0' && c <= '9';
    if (!excluded && !digit && c != '+' && c != '-') bits |= kIdFirst;
    if (!excluded) bits |= kIdRest;
    return bits;
}

struct Table {
    std::uint8_t bits[256];
    constexpr Table() : bits{} {
        for (int c = 0; c < 256; ++c) bits[c] = classify(static_cast<unsigned char>(c));
    }
};
inline constexpr Table kTable{};

inline bool is(char c, std::uint8_t bits) { return (kTable.bits[static_cast<unsigned char>(c)] & bits) != 0; }
}  // namespace character

/// Character-level scanner over (part of) a source file's text, shared by the
/// classic parser and by XML attribute values. Offsets are reported relative to
/// the file: `baseOffset` is the file offset of text[0].
/// Internal to the parser module (tests use it directly).
class Lexer {
public:
    Lexer(std::string_view text, std::uint32_t file, std::uint32_t baseOffset = 0)
        : begin_{text.data()}, pos_{text.data()}, end_{text.data() + text.size()}, file_{file}, base_{baseOffset} {}

    /// Skips whitespace, commas and `#` comments (ISO/IEC 19776-2 §5.2).
    void skipSpace() {
        while (pos_ < end_) {
            const char c = *pos_;
            if (character::is(c, character::kSpace)) {
                ++pos_;
            } else if (c == '#' && commentsAllowed_) {
                while (pos_ < end_ && *pos_ != '\n' && *pos_ != '\r') ++pos_;
            } else {
                return;
            }
        }
    }
    /// The next character after skipSpace(), or '\0' at the end.
    char peek() {
        skipSpace();
        return pos_ < end_ ? *pos_ : '\0';
    }
    bool atEnd() {
        skipSpace();
        return pos_ >= end_;
    }
    /// Consumes `c` if it is the next character (after skipSpace()).
    bool consume(char c) {
        if (peek() != c) return false;
        ++pos_;
        return true;
    }
    /// Reads an identifier (ISO/IEC 19776-2 §5.3 Id); empty when the next token is not one.
    std::string_view identifier();
    /// True when the next token is exactly the keyword (consumes it then). Compared in place at
    /// the literal's length: the word must match and the identifier must end right after it.
    template <std::size_t N>
    bool keyword(const char (&word)[N]) {
        static_assert(N > 1, "parser::Lexer::keyword(): an empty keyword");
        constexpr std::size_t kSize = N - 1;
        skipSpace();
        const auto left = static_cast<std::size_t>(end_ - pos_);
        if (left < kSize || !character::is(*pos_, character::kIdFirst) || std::memcmp(pos_, word, kSize) != 0 ||
            (left > kSize && character::is(pos_[kSize], character::kIdRest)))
            return false;
        pos_ += kSize;
        return true;
    }
    /// Reads a quoted string with `\"` and `\\` escapes into `out`. Expects: peek() == '"'.
    /// Returns false after reporting an unterminated string (the lexer is then at the end).
    bool quotedString(std::string& out, core::DiagnosticSink& sink);
    /// The raw token at the current position, for messages ("end of file" at the end).
    std::string describeToken();
    /// Skips one token (a string, a bracket or a run of other characters).
    void skipToken();

    core::SourceLoc loc() const { return {file_, base_ + static_cast<std::uint32_t>(pos_ - begin_)}; }
    core::SourceLoc locAt(const char* p) const { return {file_, base_ + static_cast<std::uint32_t>(p - begin_)}; }
    const char* position() const { return pos_; }
    void setPosition(const char* p) { pos_ = p; }
    const char* end() const { return end_; }
    std::uint32_t file() const { return file_; }
    /// XML attribute values have no comments: '#' is an ordinary character there.
    void setCommentsAllowed(bool allowed) { commentsAllowed_ = allowed; }
    /// Lets releaseConsumed() drop the pages of `mapping` behind the cursor. Expects: the
    /// lexer's text starts at the mapping's first byte.
    void setMapping(const MappedFile* mapping) {
        mapping_ = mapping;
        released_ = begin_;
    }
    /// Called during long values: gives back the mapped text already read, in steps of
    /// kReleaseStep bytes, so a big file is never resident in whole.
    void releaseConsumed() {
        if (mapping_ != nullptr && pos_ - released_ >= kReleaseStep) {
            released_ = pos_;
            mapping_->releaseBefore(static_cast<std::size_t>(pos_ - begin_));
        }
    }
    static constexpr std::ptrdiff_t kReleaseStep = 4 << 20;
    /// Gives back the mapped pages wholly inside [from, to), for text read outside the cursor
    /// (big values parsed on several threads; safe to call from each).
    void releaseBetween(const char* from, const char* to) const {
        if (mapping_ != nullptr)
            mapping_->releaseBetween(static_cast<std::size_t>(from - begin_), static_cast<std::size_t>(to - begin_));
    }
    /// Whether the text is a mapped file's (whose bytes copyText() reads without the mapping).
    bool textIsMapped() const { return mapping_ != nullptr && mapping_->mapped(); }
    /// Copies [from, from + size) of a mapped text into `out` (MappedFile::copy); false when it
    /// cannot (see there) or the text is not mapped.
    bool copyText(const char* from, std::size_t size, char* out) const {
        return textIsMapped() && mapping_->copy(static_cast<std::size_t>(from - begin_), size, out);
    }
    /// How describeToken() names the end of the text ("end of file" by default).
    void setEndDescription(const char* description) { endDescription_ = description; }

    /// True for the characters that end a number or identifier token.
    static bool isDelimiter(char c) { return character::is(c, character::kDelimiter); }

private:
    const char* begin_;
    const char* pos_;
    const char* end_;
    std::uint32_t file_;
    std::uint32_t base_;
    const MappedFile* mapping_ = nullptr;
    const char* released_ = nullptr;
    bool commentsAllowed_ = true;
    const char* endDescription_ = "end of file";
};

}  // namespace bumpview::parser
