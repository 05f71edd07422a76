#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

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

// Appends the digits at `p` to `significand` (wrapping is harmless: more than 19 digits are refused).
inline const char* readDigits(const char* p, const char* end, std::uint64_t& significand) {
    std::uint64_t value = significand;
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

inline bool scan(const char* p, const char* end, Decimal& d) {
    if (p < end && *p == '-') {
        d.negative = true;
        ++p;
    }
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
        if (p - fractionStart > 1000) return false;
        d.exponent = -static_cast<int>(p - fractionStart);
        anyDigit = anyDigit || p > fractionStart;
    }
    if (!anyDigit || significantDigits > 19) return false;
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
