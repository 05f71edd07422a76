#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "parser/lexer.h"

namespace bumpview::parser {

namespace detail {

// A decimal number as significand * 10^exponent, with at most 19 significant digits.
struct Decimal {
    std::uint64_t significand = 0;
    int exponent = 0;
    bool negative = false;
    const char* end = nullptr;
};

inline bool isDigit(char c) { return static_cast<unsigned>(c - '0') < 10u; }

// Eight bytes at `p` as one word, the first byte lowest (the SWAR helpers below count from it).
inline std::uint64_t loadWord(const char* p) {
    std::uint64_t word = 0;
    std::memcpy(&word, p, sizeof word);
    if constexpr (std::endian::native == std::endian::big) word = __builtin_bswap64(word);
    return word;
}

inline constexpr std::uint64_t kEveryByte = 0x0101010101010101ull;
inline constexpr std::uint64_t kHighBits = 0x8080808080808080ull;

// How many of the word's bytes, from the first, pass; `failing` has the high bit of every byte
// that does not. Bytes after the first failing one may be wrong (borrows and carries run towards
// them), and are never counted.
inline int leadingPassing(std::uint64_t failing) {
    return failing == 0 ? 8 : std::countr_zero(failing) / 8;
}

// The number of ASCII digits the word starts with. With v = byte - '0', a byte is a digit when
// v < 10, i.e. when neither v nor v + 0x76 has its high bit set.
inline int leadingDigits(std::uint64_t word) {
    const std::uint64_t v = word - '0' * kEveryByte;
    return leadingPassing((v | (v + 0x76 * kEveryByte)) & kHighBits);
}

// The value of the first `count` (1..8) digits of the word: the digits move to the top bytes,
// so that leading zero bytes fill the rest, and are then combined pairwise, 2 -> 4 -> 8 digits.
inline std::uint64_t digitsValue(std::uint64_t word, int count) {
    std::uint64_t x = (word - '0' * kEveryByte) << (8 * (8 - count));
    x = (x * 10 + (x >> 8)) & 0x00FF00FF00FF00FFull;
    x = (x * 100 + (x >> 16)) & 0x0000FFFF0000FFFFull;
    return (x * 10000 + (x >> 32)) & 0xFFFFFFFFull;
}

inline constexpr std::uint64_t kPowersOfTen[9] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};

// Appends the digits at `p` to `significand` (wrapping is harmless: more than 19 digits are refused).
// Eight bytes at a time while eight remain, so a run of digits costs no branch per digit.
inline const char* readDigits(const char* p, const char* end, std::uint64_t& significand) {
    std::uint64_t value = significand;
    while (end - p >= 8) {
        const std::uint64_t word = loadWord(p);
        const int count = leadingDigits(word);
        if (count == 0) break;
        value = value * kPowersOfTen[count] + digitsValue(word, count);
        p += count;
        if (count < 8) {
            significand = value;
            return p;
        }
    }
    for (; p < end; ++p) {
        const auto digit = static_cast<unsigned>(*p - '0');
        if (digit >= 10u) break;
        value = value * 10 + digit;
    }
    significand = value;
    return p;
}

inline const char* skipZeros(const char* p, const char* end) {
    while (p < end && *p == '0') ++p;
    return p;
}

// The significand of "digits[.digits]" at `p` into d (significand, exponent); the end of it, or
// nullptr when there is no digit or more than 19 significant ones.
inline const char* scanSignificand(const char* p, const char* end, Decimal& d) {
    const char* integerStart = p;
    // Leading zeros are not significant, so they do not count towards the 19 digits.
    const char* significantStart = skipZeros(p, end);
    p = readDigits(significantStart, end, d.significand);
    std::ptrdiff_t significantDigits = p - significantStart;
    bool anyDigit = p > integerStart;
    if (p < end && *p == '.') {
        const char* fractionStart = ++p;
        if (d.significand == 0) p = skipZeros(p, end);
        const char* fractionDigits = p;
        p = readDigits(p, end, d.significand);
        significantDigits += p - fractionDigits;
        if (p - fractionStart > 1000) return nullptr;
        d.exponent = -static_cast<int>(p - fractionStart);
        anyDigit = anyDigit || p > fractionStart;
    }
    if (!anyDigit || significantDigits > 19) return nullptr;
    return p;
}

// The same for the common short form, at most 7 digits before and 7 after the point, with a
// word load for each run instead of a loop per digit (at most 14 digits: the 19-digit limit holds).
// Returns nullptr, leaving d alone, for anything else. Expects: 17 bytes readable at `p`.
inline const char* scanShortSignificand(const char* p, Decimal& d) {
    const std::uint64_t integer = loadWord(p);
    const int integerDigits = leadingDigits(integer);
    if (integerDigits == 8) return nullptr;
    std::uint64_t significand = integerDigits > 0 ? digitsValue(integer, integerDigits) : 0;
    p += integerDigits;
    int fractionDigits = 0;
    if (*p == '.') {
        const std::uint64_t fraction = loadWord(p + 1);
        fractionDigits = leadingDigits(fraction);
        if (fractionDigits == 8) return nullptr;
        if (fractionDigits > 0)
            significand = significand * kPowersOfTen[fractionDigits] + digitsValue(fraction, fractionDigits);
        p += 1 + fractionDigits;
    }
    if (integerDigits + fractionDigits == 0) return nullptr;
    d.significand = significand;
    d.exponent = -fractionDigits;
    return p;
}

inline bool scan(const char* p, const char* end, Decimal& d) {
    if (p < end && *p == '-') {
        d.negative = true;
        ++p;
    }
    const char* next = end - p >= 17 ? scanShortSignificand(p, d) : nullptr;
    p = next != nullptr ? next : scanSignificand(p, end, d);
    if (p == nullptr) return false;
    if (p < end && (*p == 'e' || *p == 'E')) {
        ++p;
        bool negativeExponent = false;
        if (p < end && (*p == '+' || *p == '-')) {
            negativeExponent = *p == '-';
            ++p;
        }
        if (p == end || !isDigit(*p)) return false;  // "1e" and "1e+" are left to from_chars
        int exponent = 0;
        for (; p < end && isDigit(*p); ++p) {
            if (exponent > 10000) return false;
            exponent = exponent * 10 + (*p - '0');
        }
        d.exponent += negativeExponent ? -exponent : exponent;
    }
    if (p < end && !Lexer::isDelimiter(*p)) return false;
    d.end = p;
    return true;
}

// Clinger's fast path (W. D. Clinger, "How to Read Floating Point Numbers Accurately",
// PLDI 1990): when the significand and 10^|exponent| are both exact in the target type, one
// IEEE multiplication or division rounds the exact product or quotient once, correctly.
// float: 2^24 and 10^10 (5^10 < 2^24); double: 2^53 and 10^22 (5^22 < 2^53).
template <class T, std::uint64_t kMaxSignificand, int kMaxExponent>
const char* convert(const char* begin, const char* end, T& out) {
    static constexpr auto kPowers = [] {
        std::array<T, kMaxExponent + 1> powers{};
        T power = 1;
        for (T& p : powers) {
            p = power;
            power *= 10;
        }
        return powers;
    }();
    Decimal d;
    if (!scan(begin, end, d)) return nullptr;
    if (d.significand == 0) {
        out = d.negative ? -T{0} : T{0};
        return d.end;
    }
    if (d.significand > kMaxSignificand || d.exponent < -kMaxExponent || d.exponent > kMaxExponent) return nullptr;
    T value = static_cast<T>(d.significand);
    value = d.exponent < 0 ? value / kPowers[-d.exponent] : value * kPowers[d.exponent];
    out = d.negative ? -value : value;
    return d.end;
}

}  // namespace detail

/// Exact fast paths for the short decimal numbers that make up nearly all of a big world
/// ("0.00094", "-12.5", "3e-4"). Each reads "[-]digits[.digits][(e|E)[+-]digits]" that
/// ends at `end` or at a delimiter, and returns the correctly rounded value, the same
/// bits std::from_chars gives. Returns nullptr when the text is anything else (more
/// significant digits than the fast path handles, a large exponent, hex, inf/nan, a
/// malformed number): the caller then uses std::from_chars. Otherwise returns the end of
/// the number. Internal to the parser module; the rule is in spec/limits.md (Numbers).
inline const char* parseShortDecimal(const char* begin, const char* end, float& out) {
    return detail::convert<float, std::uint64_t{1} << 24, 10>(begin, end, out);
}

inline const char* parseShortDecimal(const char* begin, const char* end, double& out) {
    return detail::convert<double, std::uint64_t{1} << 53, 22>(begin, end, out);
}

}  // namespace bumpview::parser
