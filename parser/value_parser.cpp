#include "parser/value_parser.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <type_traits>

#include "core/assert.h"
#include "core/huge_pages.h"
#include "core/parallel.h"
#include "parser/decimal.h"

namespace bumpview::parser {

using nodes::FieldType;
using nodes::FieldValue;

namespace {

std::string quoted(const char* begin, const char* end) { return "'" + std::string{begin, end} + "'"; }

bool startsIdentifier(char c) {
    return !Lexer::isDelimiter(c) && !(c >= '0' && c <= '9') && c != '+' && c != '-' && c != '.';
}

// Each reader below parses one SF element; readMulti() collects them.
template <class T>
constexpr int kComponents = 0;
template <> constexpr int kComponents<glm::vec2> = 2;
template <> constexpr int kComponents<glm::vec3> = 3;
template <> constexpr int kComponents<glm::vec4> = 4;
template <> constexpr int kComponents<glm::dvec2> = 2;
template <> constexpr int kComponents<glm::dvec3> = 3;
template <> constexpr int kComponents<glm::dvec4> = 4;

// What the general number readers make of the text, before anything is reported.
enum class Conversion : std::uint8_t { Ok, NotANumber, OutOfRange, NonFinite };
struct Converted {
    Conversion status = Conversion::NotANumber;
    const char* end = nullptr;  ///< Where the number ends (for Ok, OutOfRange and NonFinite).
};

bool hasNegativeExponent(const char* p, const char* end) {
    const auto n = static_cast<std::size_t>(end - p);
    return std::memchr(p, '-', n) != nullptr && (std::memchr(p, 'e', n) != nullptr || std::memchr(p, 'E', n) != nullptr);
}

Converted finish(const char* ptr, const char* end, std::errc ec, bool finite) {
    if (ec == std::errc::invalid_argument || (ptr < end && !Lexer::isDelimiter(*ptr))) return {};
    if (ec != std::errc{}) return {Conversion::OutOfRange, ptr};
    return {finite ? Conversion::Ok : Conversion::NonFinite, ptr};
}

// std::from_chars with the rules of spec/limits.md (Numbers): an optional '+', and tiny values
// kept (as 0 or a denormal) where from_chars reports underflow; only overflow is out of range.
Converted convertReal(const char* p, const char* end, float& out) {
    if (p < end && *p == '+') ++p;
    auto [ptr, ec] = std::from_chars(p, end, out);
    if (ec == std::errc::result_out_of_range) {
        double wide = 0.0;
        const auto [widePtr, wideEc] = std::from_chars(p, end, wide);
        if (wideEc == std::errc{} && std::isfinite(wide) && std::fabs(wide) <= std::numeric_limits<float>::max()) {
            out = static_cast<float>(wide);
            ec = std::errc{};
        } else if (wideEc == std::errc::result_out_of_range && hasNegativeExponent(p, widePtr)) {
            out = 0.0f;  // an exponent below the double range, e.g. 1e-400
            ec = std::errc{};
        }
        ptr = widePtr;
    }
    return finish(ptr, end, ec, std::isfinite(out));
}

Converted convertReal(const char* p, const char* end, double& out) {
    if (p < end && *p == '+') ++p;
    auto [ptr, ec] = std::from_chars(p, end, out);
    if (ec == std::errc::result_out_of_range && hasNegativeExponent(p, ptr)) {
        long double wide = 0.0L;
        std::from_chars(p, end, wide);
        if (std::fabs(wide) < 1.0L) {  // underflow, not overflow
            out = static_cast<double>(wide);
            ec = std::errc{};
        }
    }
    return finish(ptr, end, ec, std::isfinite(out));
}

// Reads [+-]digits or [+-]0xHEX into a 64-bit value; `hex` tells which form it was.
struct IntegerToken {
    std::int64_t value = 0;
    const char* end = nullptr;
    bool ok = false;
    bool overflow = false;
    bool hex = false;
};
IntegerToken readInteger(const char* p, const char* end) {
    IntegerToken t;
    bool negative = false;
    if (p < end && (*p == '+' || *p == '-')) {
        negative = *p == '-';
        ++p;
    }
    int base = 10;
    if (end - p > 2 && p[0] == '0' && (p[1] == 'x' || p[1] == 'X')) {
        base = 16;
        p += 2;
        t.hex = true;
    }
    std::uint64_t magnitude = 0;
    const auto [ptr, ec] = std::from_chars(p, end, magnitude, base);
    t.end = ptr;
    if (ec == std::errc::invalid_argument || (ptr < end && !Lexer::isDelimiter(*ptr))) return t;
    t.ok = true;
    if (ec == std::errc::result_out_of_range || magnitude > (std::uint64_t{1} << 62)) {
        t.overflow = true;
        return t;
    }
    t.value = negative ? -static_cast<std::int64_t>(magnitude) : static_cast<std::int64_t>(magnitude);
    return t;
}

bool int32FromToken(const IntegerToken& t, std::int32_t& out) {
    // Hexadecimal values may use all 32 bits (0xFFFFFFFF is -1), as colours packed into SFInt32 do.
    const std::int64_t low = std::numeric_limits<std::int32_t>::min();
    const std::int64_t high = t.hex ? std::int64_t{0xFFFFFFFF} : std::numeric_limits<std::int32_t>::max();
    if (t.overflow || t.value < low || t.value > high) return false;
    out = static_cast<std::int32_t>(static_cast<std::uint32_t>(t.value));
    return true;
}

// The fast paths of the element readers, straight on the text: each returns the end of what it
// read, or nullptr when the general reader must decide (it then also reports any error).
template <class T>
    requires std::is_floating_point_v<T>
const char* fastNumber(const char* p, const char* end, T& out) {
    if (p < end && *p == '+') ++p;
    return parseShortDecimal(p, end, out);
}
// Plain decimal digits without a leading zero, in range.
const char* fastNumber(const char* p, const char* end, std::int32_t& out) {
    const bool negative = p < end && *p == '-';
    if (negative) ++p;
    const char* digits = p;
    std::uint64_t v = 0;
    p = detail::readDigits(p, end, v);
    if (p == digits || p - digits > 10 || (p < end && !Lexer::isDelimiter(*p)) || (digits[0] == '0' && p - digits > 1))
        return nullptr;
    const std::int64_t s = negative ? -static_cast<std::int64_t>(v) : static_cast<std::int64_t>(v);
    if (s < std::numeric_limits<std::int32_t>::min() || s > std::numeric_limits<std::int32_t>::max()) return nullptr;
    out = static_cast<std::int32_t>(s);
    return p;
}

// Element types whose every component has a fast path.
template <class T>
constexpr bool kHasFastPath = std::is_same_v<T, std::int32_t> || std::is_same_v<T, float> ||
                              std::is_same_v<T, double> || kComponents<T> > 0 || std::is_same_v<T, nodes::SFColor> ||
                              std::is_same_v<T, nodes::SFColorRGBA> || std::is_same_v<T, nodes::Rotation> ||
                              std::is_same_v<T, nodes::SFTime>;

// The numbers an element of a fast-path type is made of, in storage order: the element is
// exactly kCount numbers of type Number (checked below), so pieces of numbers fill it by memcpy.
template <class T>
struct Numbers {
    using Number = T;
    static constexpr std::size_t kCount = 1;
};
template <glm::length_t L, class S>
struct Numbers<glm::vec<L, S>> {
    using Number = S;
    static constexpr std::size_t kCount = L;
};
template <>
struct Numbers<nodes::SFTime> : Numbers<double> {};
template <>
struct Numbers<nodes::SFColor> : Numbers<glm::vec3> {};
template <>
struct Numbers<nodes::SFColorRGBA> : Numbers<glm::vec4> {};
template <>
struct Numbers<nodes::Rotation> : Numbers<glm::vec4> {};

// One whole element, with the separators before each component (comments are left to the
// lexer: '#' fails the number).
template <class T>
const char* fastElement(const char* p, const char* end, T& out) {
    if constexpr (kComponents<T> > 0) {
        for (int i = 0; i < kComponents<T> && p != nullptr; ++i) p = fastElement(p, end, out[i]);
        return p;
    } else if constexpr (std::is_same_v<T, nodes::SFColor>) {
        return fastElement(p, end, out.rgb);
    } else if constexpr (std::is_same_v<T, nodes::SFColorRGBA>) {
        return fastElement(p, end, out.rgba);
    } else if constexpr (std::is_same_v<T, nodes::Rotation>) {
        p = fastElement(p, end, out.axis);
        return p != nullptr ? fastElement(p, end, out.angle) : nullptr;
    } else if constexpr (std::is_same_v<T, nodes::SFTime>) {
        return fastElement(p, end, out.seconds);
    } else {
        while (p < end && character::is(*p, character::kSpace)) ++p;
        return fastNumber(p, end, out);
    }
}

// The chunks of a big value (ValueParser::readRestInParallel) hold nothing but valid numbers
// and separators (no comment, no bracket); these read them as the element readers do, and
// report nothing: anything else makes them give up (the serial readers then report it).

// The number at `p` (not a separator); its end, or nullptr.
template <class N>
const char* readNumber(const char* p, const char* end, N& out) {
    if (const char* next = fastNumber(p, end, out); next != nullptr) return next;
    if constexpr (std::is_same_v<N, std::int32_t>) {
        const IntegerToken t = readInteger(p, end);
        return t.ok && int32FromToken(t, out) ? t.end : nullptr;
    } else {
        const Converted converted = convertReal(p, end, out);
        return converted.status == Conversion::Ok ? converted.end : nullptr;
    }
}

// Exactly `count` numbers in [p, end), stored one after the other from `out` on.
template <class N>
bool readNumbersInto(const char* p, const char* end, std::size_t count, unsigned char* out) {
    for (std::size_t i = 0;; ++i) {
        while (p < end && character::is(*p, character::kSpace)) ++p;
        if (p == end) return i == count;
        N value{};
        if (i == count || (p = readNumber(p, end, value)) == nullptr) return false;
        std::memcpy(out + i * sizeof(N), &value, sizeof(N));
    }
}

// The separators of character::kSpace.
bool isSeparatorByte(unsigned char c) { return c <= ' ' || c == ','; }

// How many runs of anything but separators start in [p, p + n); one that starts at p counts
// only when p[-1] is a separator (chunks of a big value start at a separator, or right after
// a number: a run there is no number, and the parse that checks the count gives up). Expects:
// p[-1] is readable. 16 bytes at a time in GCC/Clang vectors (12 GB/s here, against 0.6 GB/s
// for the byte loop, which GCC 12 vectorizes badly), the tail byte by byte.

std::size_t countTokens(const char* p, std::size_t n) {
    using Bytes = unsigned char __attribute__((vector_size(16)));
    std::size_t count = 0;
    std::size_t i = 0;
    while (i + 16 <= n) {
        Bytes starts{};  // per lane, at most 255 blocks, so no lane wraps
        for (int block = 0; block < 255 && i + 16 <= n; ++block, i += 16) {
            Bytes here;
            Bytes before;
            std::memcpy(&here, p + i, 16);
            std::memcpy(&before, p + i - 1, 16);
            const auto separator = reinterpret_cast<Bytes>((here <= ' ') | (here == ','));
            const auto separatorBefore = reinterpret_cast<Bytes>((before <= ' ') | (before == ','));
            starts -= separatorBefore & ~separator;  // lanes are 0 or 0xFF: subtracting counts them
        }
        for (int lane = 0; lane < 16; ++lane) count += starts[lane];
    }
    for (; i < n; ++i)
        count += isSeparatorByte(static_cast<unsigned char>((p + i)[-1])) && !isSeparatorByte(static_cast<unsigned char>(p[i]));
    return count;
}

// Reserves `out` once for the values in [here, last) at the density of the first 64, which took
// [first, here): big arrays then grow without copies.
template <class T>
void reserveAtDensity(std::vector<T>& out, const char* first, const char* here, const char* last) {
    const auto perValue = static_cast<double>(here - first) / 64.0;
    const auto estimate = static_cast<std::size_t>(static_cast<double>(last - here) / perValue);
    out.reserve(64 + estimate + estimate / 32 + 16);
    if constexpr (!std::is_same_v<T, bool>) core::adviseHugePages(out.data(), out.capacity() * sizeof(T));
}

}  // namespace

void ValueParser::setParallel(std::size_t minPieceBytes, std::size_t threads) {
    BUMPVIEW_ASSERT(minPieceBytes > 0, "parser::ValueParser::setParallel(): pieces need at least one byte");
    minPieceBytes_ = minPieceBytes;
    threads_ = std::max<std::size_t>(threads, 1);
}

void ValueParser::expected(std::string_view what) {
    sink_.error(lexer_.loc(), "expected " + std::string{what} + " for field '" + std::string{fieldName_} + "' (" +
                                  std::string{nodes::fieldTypeName(fieldType_)} + "), found " +
                                  lexer_.describeToken());
}

template <class T>
bool ValueParser::readReal(T& out) {
    lexer_.skipSpace();
    const char* start = lexer_.position();
    if (const char* next = fastNumber(start, lexer_.end(), out); next != nullptr) {
        lexer_.setPosition(next);
        return true;
    }
    const Converted converted = convertReal(start, lexer_.end(), out);
    switch (converted.status) {
        case Conversion::Ok:
            lexer_.setPosition(converted.end);
            return true;
        case Conversion::NotANumber:
            expected("a number");
            return false;
        case Conversion::OutOfRange:
            sink_.error(lexer_.locAt(start), "number " + quoted(start, converted.end) + " is out of range for field '" +
                                                 std::string{fieldName_} + "' (" +
                                                 std::string{nodes::fieldTypeName(fieldType_)} + ")");
            break;
        case Conversion::NonFinite:
            sink_.error(lexer_.locAt(start), "non-finite number " + quoted(start, converted.end) + " in field '" +
                                                 std::string{fieldName_} + "' (" +
                                                 std::string{nodes::fieldTypeName(fieldType_)} + ")");
            break;
    }
    lexer_.setPosition(converted.end);
    return false;
}

bool ValueParser::readFloat(float& out) { return readReal(out); }

bool ValueParser::readDouble(double& out) { return readReal(out); }

bool ValueParser::readInt32(std::int32_t& out) {
    lexer_.skipSpace();
    const char* start = lexer_.position();
    const char* end = lexer_.end();
    if (const char* next = fastNumber(start, end, out); next != nullptr) {
        lexer_.setPosition(next);
        return true;
    }
    const IntegerToken t = readInteger(start, end);
    if (!t.ok) {
        expected("an integer");
        return false;
    }
    lexer_.setPosition(t.end);
    if (!int32FromToken(t, out)) {
        sink_.error(lexer_.locAt(start), "integer " + quoted(start, t.end) + " is out of range for field '" +
                                             std::string{fieldName_} + "' (" +
                                             std::string{nodes::fieldTypeName(fieldType_)} + ")");
        return false;
    }
    return true;
}

bool ValueParser::readPixel(std::uint32_t& out) {
    lexer_.skipSpace();
    const char* start = lexer_.position();
    const IntegerToken t = readInteger(start, lexer_.end());
    if (!t.ok) {
        expected("a pixel value");
        return false;
    }
    lexer_.setPosition(t.end);
    if (t.overflow || t.value < std::numeric_limits<std::int32_t>::min() || t.value > std::int64_t{0xFFFFFFFF}) {
        sink_.error(lexer_.locAt(start), "pixel value " + quoted(start, t.end) + " is out of range for field '" +
                                             std::string{fieldName_} + "' (" +
                                             std::string{nodes::fieldTypeName(fieldType_)} + ")");
        return false;
    }
    out = static_cast<std::uint32_t>(t.value);
    return true;
}

bool ValueParser::readBool(bool& out) {
    const char* saved = lexer_.position();
    const std::string_view word = lexer_.identifier();
    const bool xml = syntax_ == ValueSyntax::Xml;
    if (word == "TRUE" || (xml && word == "true")) {
        out = true;
        return true;
    }
    if (word == "FALSE" || (xml && word == "false")) {
        out = false;
        return true;
    }
    lexer_.setPosition(saved);
    expected(xml ? "'true' or 'false'" : "TRUE or FALSE");
    return false;
}

bool ValueParser::readString(std::string& out) {
    if (lexer_.peek() != '"') {
        expected("a string");
        return false;
    }
    return lexer_.quotedString(out, sink_);
}

bool ValueParser::readImage(nodes::Image& out) {
    lexer_.skipSpace();
    const core::SourceLoc headerLoc = lexer_.loc();
    if (!readInt32(out.width) || !readInt32(out.height) || !readInt32(out.components)) return false;
    if (out.width < 0 || out.height < 0 || out.components < 0 || out.components > 4) {
        sink_.error(headerLoc, "invalid SFImage header " + std::to_string(out.width) + " " +
                                   std::to_string(out.height) + " " + std::to_string(out.components) +
                                   " for field '" + std::string{fieldName_} +
                                   "': expected width >= 0, height >= 0 and 0..4 components");
        return false;
    }
    const std::uint64_t count = std::uint64_t(out.width) * std::uint64_t(out.height);
    if (count > kMaxImagePixels) {
        sink_.error(headerLoc, "SFImage of " + std::to_string(out.width) + "x" + std::to_string(out.height) +
                                   " pixels in field '" + std::string{fieldName_} + "' exceeds the limit of " +
                                   std::to_string(kMaxImagePixels) + " pixels");
        return false;
    }
    // Each pixel needs at least two characters, so the text bounds what is worth reserving.
    const auto available = static_cast<std::uint64_t>(lexer_.end() - lexer_.position()) / 2;
    out.pixels.clear();
    out.pixels.reserve(static_cast<std::size_t>(std::min(count, available)));
    for (std::uint64_t i = 0; i < count; ++i) {
        std::uint32_t pixel = 0;
        if (!readPixel(pixel)) return false;
        out.pixels.push_back(pixel);
    }
    return true;
}

// One SF element of each storage type.
template <class T>
bool ValueParser::readValue(T& out) {
    if constexpr (std::is_same_v<T, bool>) {
        return readBool(out);
    } else if constexpr (std::is_same_v<T, std::int32_t>) {
        return readInt32(out);
    } else if constexpr (std::is_same_v<T, float>) {
        return readFloat(out);
    } else if constexpr (std::is_same_v<T, double>) {
        return readDouble(out);
    } else if constexpr (std::is_same_v<T, nodes::SFTime>) {
        return readDouble(out.seconds);
    } else if constexpr (std::is_same_v<T, std::string>) {
        return readString(out);
    } else if constexpr (kComponents<T> > 0) {
        for (int i = 0; i < kComponents<T>; ++i)
            if (!readValue(out[i])) return false;
        return true;
    } else if constexpr (std::is_same_v<T, nodes::Rotation>) {
        return readFloat(out.axis.x) && readFloat(out.axis.y) && readFloat(out.axis.z) && readFloat(out.angle);
    } else if constexpr (std::is_same_v<T, nodes::SFColor>) {
        return readValue(out.rgb);
    } else if constexpr (std::is_same_v<T, nodes::SFColorRGBA>) {
        return readValue(out.rgba);
    } else if constexpr (std::is_same_v<T, nodes::Image>) {
        return readImage(out);
    } else {
        // Matrices: the encodings list them row by row (ISO/IEC 19775-1 §5.3.10); glm stores columns.
        constexpr int n = T::length();
        for (int row = 0; row < n; ++row)
            for (int column = 0; column < n; ++column)
                if (!readValue(out[column][row])) return false;
        return true;
    }
}

void ValueParser::skipRestOfMulti() {
    for (;;) {
        const char c = lexer_.peek();
        if (c == '\0' || c == '}') return;
        if (c == ']') {
            lexer_.consume(']');
            return;
        }
        lexer_.skipToken();
    }
}

template <class T>
bool ValueParser::readMulti(std::vector<T>& out) {
    out.clear();
    if (syntax_ == ValueSyntax::Xml) {
        if constexpr (std::is_same_v<T, std::string>) {
            // X3D XML allows a single MFString element without quotes: url="a.png".
            if (!lexer_.atEnd() && lexer_.peek() != '"') {
                const char* p = lexer_.position();
                out.emplace_back(p, lexer_.end());
                while (!out.back().empty() && static_cast<unsigned char>(out.back().back()) <= ' ') out.back().pop_back();
                lexer_.setPosition(lexer_.end());
                return true;
            }
        }
        const char* first = lexer_.position();
        while (!lexer_.atEnd()) {
            T value{};
            const char* next = nullptr;
            if constexpr (kHasFastPath<T>) next = fastElement(lexer_.position(), lexer_.end(), value);
            if (next != nullptr) {
                lexer_.setPosition(next);
            } else if (!readValue(value)) {
                return false;
            }
            out.push_back(std::move(value));
            if constexpr (kHasFastPath<T>) {
                // As in the classic loop below: the rest on several threads, else one reservation.
                if (out.size() == 64) {
                    const char* here = lexer_.position();
                    if (const char* end = readRestInParallel(here, out); end != nullptr) {
                        lexer_.setPosition(end);
                        return true;
                    }
                    reserveAtDensity(out, first, here, lexer_.end());
                }
            }
        }
        return true;
    }
    if (!lexer_.consume('[')) {
        T value{};
        if (!readValue(value)) return false;
        out.push_back(std::move(value));
        return true;
    }
    const char* first = lexer_.position();
    for (;;) {
        T value{};
        const char* next = nullptr;
        if constexpr (kHasFastPath<T>) next = fastElement(lexer_.position(), lexer_.end(), value);
        if (next != nullptr) {
            lexer_.setPosition(next);
        } else {
            const char c = lexer_.peek();
            if (c == ']') {
                lexer_.consume(']');
                return true;
            }
            if (c == '\0' || c == '}' || c == '[' || c == '{') {
                expected("']'");
                if (c == '[' || c == '{') skipRestOfMulti();
                return false;
            }
            if (!readValue(value)) {
                skipRestOfMulti();
                return false;
            }
        }
        out.push_back(std::move(value));
        lexer_.releaseConsumed();
        if constexpr (std::is_same_v<T, bool> || kHasFastPath<T>) {
            // Reserve once from the density of the first values, so big arrays grow without copies.
            if (out.size() == 64) {
                const char* here = lexer_.position();
                if constexpr (!std::is_same_v<T, bool>) {
                    // The rest up to the ']' on several threads; when that fails the loop goes on from here.
                    if (const char* close = readRestInParallel(here, out); close != nullptr) {
                        lexer_.setPosition(close);
                        lexer_.releaseConsumed();
                        continue;
                    }
                }
                const void* close = std::memchr(here, ']', static_cast<std::size_t>(lexer_.end() - here));
                reserveAtDensity(out, first, here, close != nullptr ? static_cast<const char*>(close) : lexer_.end());
            }
        }
    }
}

// How far past a chunk's nominal start its first separator may lie.
constexpr std::size_t kBoundarySearchBytes = 4096;
// How much of a mapped text the check for a small value reads in place.
constexpr std::size_t kInPlaceSearchBytes = std::size_t{64} << 10;

// Two passes over the rest of a big value, both on every thread. The first takes chunks of the
// text in turn, each starting at a separator, and counts the numbers in each up to the first
// ']'. With the counts known, the field gets its final size at once and the second pass takes
// the chunks in turn again and parses each straight into its place. Chunks only read what the
// serial reader reads, with the same functions (readNumber), and must hold exactly the counted
// numbers, so the result is the serial one bit for bit. Anything else (a comment, a word, a number the
// serial reader rejects, no ']') leaves `out` as it was and returns nullptr: the serial loop
// goes on and reports exactly what it always did. Returns the ']' otherwise. In the XML syntax
// the value ends with the text (an attribute) instead of at a ']', and that end is returned.
// The text of a mapped file is copied chunk by chunk into a buffer per thread (each pass copies
// it once), so these passes never touch the mapping.

template <class T>
const char* ValueParser::readRestInParallel(const char* here, std::vector<T>& out) {
    using Number = typename Numbers<T>::Number;
    constexpr std::size_t kCount = Numbers<T>::kCount;
    static_assert(sizeof(T) == kCount * sizeof(Number) && std::is_trivially_copyable_v<T>);
    const auto left = static_cast<std::size_t>(lexer_.end() - here);
    const bool xml = syntax_ == ValueSyntax::Xml;
    if (threads_ < 2 || (xml && left < 2 * minPieceBytes_)) return nullptr;
    const std::size_t chunks = (left + minPieceBytes_ - 1) / minPieceBytes_;
    const std::size_t search = std::min(minPieceBytes_, kBoundarySearchBytes);
    const char* const textEnd = lexer_.end();
    // A mapped file's text is copied with pread into a window per thread rather than read
    // through the mapping (MappedFile::copy): the text of [from, to), in place or copied; nullptr
    // when the copy fails. A window holds at most minPieceBytes_ + search + 1 bytes.
    const bool copies = lexer_.textIsMapped();
    const std::size_t windowBytes = minPieceBytes_ + search + 1;
    const std::size_t threads = std::min(threads_, chunks);
    if (windowBytes_ != windowBytes) windows_.clear();
    windowBytes_ = windowBytes;
    windows_.resize(std::max(windows_.size(), threads));
    const auto window = [&](std::size_t thread, const char* from, const char* to) -> const char* {
        if (!copies) return from;
        if (windows_[thread] == nullptr) windows_[thread].reset(new char[windowBytes]);
        return lexer_.copyText(from, static_cast<std::size_t>(to - from), windows_[thread].get()) ? windows_[thread].get()
                                                                                                 : nullptr;
    };
    // Small values (most of them) end within two pieces: one memchr (classic; for a mapped
    // text, in place over the pages the serial reader then reads, and beyond them through a
    // window) or the attribute's length (XML, where the value ends with the text), no thread.
    if (!xml) {
        const std::size_t near = std::min(left, 2 * minPieceBytes_);
        const std::size_t inPlace = copies ? std::min(near, kInPlaceSearchBytes) : near;
        if (std::memchr(here, ']', inPlace) != nullptr) return nullptr;
        for (std::size_t done = inPlace; done < near; done += windowBytes) {
            const std::size_t n = std::min(windowBytes, near - done);
            const char* view = window(0, here + done, here + done + n);
            if (view == nullptr || std::memchr(view, ']', n) != nullptr) return nullptr;
        }
    }

    // Pass 1. Chunk c starts at the first separator in the `search` bytes from
    // here + c * minPieceBytes_, or at the end of the text (a longer run without one is no list
    // of numbers).
    const auto nominal = [&](std::size_t chunk) {
        return chunk >= chunks ? textEnd : here + chunk * minPieceBytes_;
    };
    const auto ahead = [&](const char* p, std::size_t n) { return p + std::min(n, static_cast<std::size_t>(textEnd - p)); };
    // The first separator at or after `p` within `search` bytes, found in `view`, which holds the
    // text from `from` on; the text's end when `p` is; else nullptr.
    const auto boundary = [&](const char* p, const char* view, const char* from) -> const char* {
        if (p == textEnd) return p;
        const char* limit = ahead(p, search);
        const char* q = view + (p - from);
        const char* viewLimit = view + (limit - from);
        while (q < viewLimit && !character::is(*q, character::kSpace)) ++q;
        return q < viewLimit || limit == textEnd ? from + (q - view) : nullptr;
    };
    constexpr std::size_t kNone = static_cast<std::size_t>(-1);
    std::atomic<std::size_t> nextChunk{0};
    std::atomic<std::size_t> lastChunk{kNone};  // the first chunk holding a ']' or a run without separators
    std::vector<std::size_t> counts(chunks, 0);
    std::vector<const char*> begins(chunks + 1, nullptr);
    std::vector<const char*> brackets(chunks, nullptr);
    core::parallelRanges(threads, threads, [&](std::size_t thread, std::size_t, std::size_t) {
        // Chunks are handed out in order and a thread stops only at chunks after a known last
        // one, so every chunk before the last is counted by the time the threads are joined.
        for (std::size_t chunk = nextChunk++; chunk < chunks && chunk < lastChunk.load(); chunk = nextChunk++) {
            // From one byte before the chunk (countTokens reads it) to the next one's boundary search.
            const char* from = nominal(chunk) - 1;
            const char* to = ahead(nominal(chunk + 1), search);
            const char* view = window(thread, from, to);
            const char* begin = view == nullptr ? nullptr : chunk == 0 ? here : boundary(nominal(chunk), view, from);
            const char* end = view == nullptr ? nullptr : boundary(nominal(chunk + 1), view, from);
            if (begin != nullptr && end != nullptr) {
                const char* viewBegin = view + (begin - from);
                const auto viewBytes = static_cast<std::size_t>(end - begin);
                // XML: the text's end closes the value (a ']' in it is a token the readers refuse).
                const auto* bracket =
                    xml ? (chunk + 1 == chunks ? viewBegin + viewBytes : nullptr)
                        : static_cast<const char*>(std::memchr(viewBegin, ']', viewBytes));
                brackets[chunk] = bracket != nullptr ? from + (bracket - view) : nullptr;
                begins[chunk] = begin;
                counts[chunk] = countTokens(viewBegin, bracket != nullptr ? static_cast<std::size_t>(bracket - viewBegin)
                                                                          : viewBytes);
                if (bracket == nullptr) continue;
            }
            std::size_t known = lastChunk.load();
            while (chunk < known && !lastChunk.compare_exchange_weak(known, chunk)) {
            }
        }
    });
    const std::size_t last = lastChunk.load();
    if (last == kNone || brackets[last] == nullptr) return nullptr;
    const char* close = brackets[last];
    begins[last + 1] = close;
    std::vector<std::size_t> firstIndex(last + 2, 0);  // of each chunk's first number
    for (std::size_t chunk = 0; chunk <= last; ++chunk) firstIndex[chunk + 1] = firstIndex[chunk] + counts[chunk];
    const std::size_t numbers = firstIndex[last + 1];
    if (numbers % kCount != 0) return nullptr;

    // Pass 2: the threads take the chunks in turn again (a thread that the machine's load holds
    // back delays the value by one chunk, not by a fixed share) and write each from its first
    // number's place on.
    const std::size_t readers = std::min(threads, last + 1);
    const std::size_t kept = out.size();
    out.reserve(kept + numbers / kCount);
    core::adviseHugePages(out.data(), out.capacity() * sizeof(T));
    core::populateForWriting(out.data() + kept, numbers / kCount * sizeof(T), readers);
    out.resize(kept + numbers / kCount);
    auto* bytes = reinterpret_cast<unsigned char*>(out.data() + kept);
    std::atomic<std::size_t> nextToRead{0};
    std::atomic<bool> failed{false};
    // Mapped text read in place is given back, up to the first chunk not yet read, in steps of
    // kReleaseStep, as the serial cursor does (one madvise per chunk cost a tenth of the load).
    std::vector<char> read(last + 1, 0);
    std::size_t unread = 0;
    const char* released = here;
    std::mutex releasing;
    core::parallelRanges(readers, readers, [&](std::size_t thread, std::size_t, std::size_t) {
        for (std::size_t chunk = nextToRead++; chunk <= last && !failed.load(); chunk = nextToRead++) {
            const char* view = window(thread, begins[chunk], begins[chunk + 1]);
            if (view == nullptr || !readNumbersInto<Number>(view, view + (begins[chunk + 1] - begins[chunk]), counts[chunk],
                                                            bytes + firstIndex[chunk] * sizeof(Number)))
                failed = true;
            if (copies) continue;
            const std::lock_guard lock{releasing};
            read[chunk] = 1;
            while (unread <= last && read[unread] != 0) ++unread;
            if (begins[unread] - released >= Lexer::kReleaseStep) {
                lexer_.releaseBetween(released, begins[unread]);
                released = begins[unread];
            }
        }
    });
    if (failed) {
        out.resize(kept);
        return nullptr;
    }
    ++parallelValues_;
    return close;
}

template <std::size_t I>
bool ValueParser::parseAlternative(FieldValue& out) {
    auto& stored = out.emplace<I>();
    auto& value = [&]() -> auto& {  // the value itself, inside its box for the boxed alternatives
        if constexpr (requires { stored.get(); }) return stored.get();
        else return stored;
    }();
    if constexpr (I % 2 == 1) return readMulti(value);
    else return readValue(value);
}

bool ValueParser::parse(FieldType type, std::string_view fieldName, FieldValue& out) {
    BUMPVIEW_ASSERT(type != FieldType::SFNode && type != FieldType::MFNode,
                    "parser::ValueParser::parse(): node fields are parsed by the front ends");
    fieldName_ = fieldName;
    fieldType_ = type;
    if (type == FieldType::SFString && syntax_ == ValueSyntax::Xml) {
        // An XML SFString attribute is the string itself, without quotes.
        lexer_.skipSpace();
        out.emplace<static_cast<std::size_t>(FieldType::SFString)>(lexer_.position(), lexer_.end());
        lexer_.setPosition(lexer_.end());
        return true;
    }
    bool ok = false;
    switch (type) {
#define BUMPVIEW_CASE(name)                                                   \
    case FieldType::name:                                                     \
        ok = parseAlternative<static_cast<std::size_t>(FieldType::name)>(out); \
        break;
        BUMPVIEW_CASE(SFBool) BUMPVIEW_CASE(MFBool) BUMPVIEW_CASE(SFInt32) BUMPVIEW_CASE(MFInt32)
        BUMPVIEW_CASE(SFFloat) BUMPVIEW_CASE(MFFloat) BUMPVIEW_CASE(SFDouble) BUMPVIEW_CASE(MFDouble)
        BUMPVIEW_CASE(SFTime) BUMPVIEW_CASE(MFTime) BUMPVIEW_CASE(SFString) BUMPVIEW_CASE(MFString)
        BUMPVIEW_CASE(SFVec2f) BUMPVIEW_CASE(MFVec2f) BUMPVIEW_CASE(SFVec3f) BUMPVIEW_CASE(MFVec3f)
        BUMPVIEW_CASE(SFVec4f) BUMPVIEW_CASE(MFVec4f) BUMPVIEW_CASE(SFVec2d) BUMPVIEW_CASE(MFVec2d)
        BUMPVIEW_CASE(SFVec3d) BUMPVIEW_CASE(MFVec3d) BUMPVIEW_CASE(SFVec4d) BUMPVIEW_CASE(MFVec4d)
        BUMPVIEW_CASE(SFRotation) BUMPVIEW_CASE(MFRotation) BUMPVIEW_CASE(SFColor) BUMPVIEW_CASE(MFColor)
        BUMPVIEW_CASE(SFColorRGBA) BUMPVIEW_CASE(MFColorRGBA) BUMPVIEW_CASE(SFImage) BUMPVIEW_CASE(MFImage)
        BUMPVIEW_CASE(SFMatrix3f) BUMPVIEW_CASE(MFMatrix3f) BUMPVIEW_CASE(SFMatrix4f) BUMPVIEW_CASE(MFMatrix4f)
        BUMPVIEW_CASE(SFMatrix3d) BUMPVIEW_CASE(MFMatrix3d) BUMPVIEW_CASE(SFMatrix4d) BUMPVIEW_CASE(MFMatrix4d)
#undef BUMPVIEW_CASE
        case FieldType::SFNode:
        case FieldType::MFNode:
            break;
    }
    if (syntax_ == ValueSyntax::Xml) {
        if (ok && !lexer_.atEnd()) {
            sink_.error(lexer_.loc(), "unexpected " + lexer_.describeToken() + " after the value of field '" +
                                          std::string{fieldName} + "' (" +
                                          std::string{nodes::fieldTypeName(type)} + ")");
            ok = false;
        }
        return ok;
    }
    if (!ok && !nodes::isMultiField(type)) {
        // Skip the rest of a broken SF value, but leave names and brackets to the node parser.
        for (char c = lexer_.peek(); c != '\0' && c != '{' && c != '}' && c != '[' && c != ']' && !startsIdentifier(c);
             c = lexer_.peek())
            lexer_.skipToken();
    }
    return ok;
}

}  // namespace bumpview::parser
