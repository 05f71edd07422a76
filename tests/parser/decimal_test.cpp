// The short-decimal fast path must give exactly what std::from_chars gives, or step aside.
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <type_traits>

#include "parser/decimal.h"

namespace bumpview::parser::test {
namespace {

// Checks one text; returns true when the fast path took it.
template <class T>
bool matchesFromChars(const std::string& text) {
    T fast = 0;
    const char* end = text.data() + text.size();
    const char* next = parseShortDecimal(text.data(), end, fast);
    if (next == nullptr) return false;
    T exact = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), end, exact);
    EXPECT_EQ(ec, std::errc{}) << text;
    EXPECT_EQ(next, ptr) << text;
    using Bits = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
    EXPECT_EQ(std::bit_cast<Bits>(fast), std::bit_cast<Bits>(exact)) << text << ": fast " << fast << ", from_chars " << exact;
    return true;
}

// A random decimal: up to `maxDigits` digits with the point anywhere (or nowhere), an
// optional sign and an optional exponent in [-exponentRange, exponentRange].
std::string randomDecimal(std::mt19937_64& random, int maxDigits, int exponentRange) {
    std::uniform_int_distribution<int> digitCount{1, maxDigits}, digit{0, 9}, coin{0, 3};
    const int digits = digitCount(random);
    std::string text;
    if (coin(random) == 0) text += '-';
    const int point = std::uniform_int_distribution<int>{-1, digits}(random);
    for (int i = 0; i < digits; ++i) {
        if (i == point) text += '.';
        text += static_cast<char>('0' + digit(random));
    }
    if (point == digits) text += '.';
    if (coin(random) == 0) {
        text += coin(random) < 2 ? 'e' : 'E';
        const int exponent = std::uniform_int_distribution<int>{-exponentRange, exponentRange}(random);
        if (exponent >= 0 && coin(random) == 0) text += '+';
        text += std::to_string(exponent);
    }
    return text;
}

// Most random texts are short enough for the fast path; the rest must go to from_chars.
template <class T>
void expectRandomDecimalsMatch(std::uint64_t seed, int maxDigits, int exponentRange) {
    std::mt19937_64 random{seed};
    int taken = 0;
    constexpr int kCount = 400000;
    for (int i = 0; i < kCount; ++i) taken += matchesFromChars<T>(randomDecimal(random, maxDigits, exponentRange));
    EXPECT_GT(taken, kCount / 4);
    EXPECT_LT(taken, kCount);
}

TEST(ShortDecimal, RandomFloatsMatchFromChars) { expectRandomDecimalsMatch<float>(1, 12, 14); }

TEST(ShortDecimal, RandomDoublesMatchFromChars) { expectRandomDecimalsMatch<double>(2, 22, 30); }

// The texts above end with the number; in a file more text follows it, and the fast path must
// stop where from_chars stops, with the same value.
TEST(ShortDecimal, NumbersFollowedByMoreTextMatchFromChars) {
    const std::string after[] = {" ", ",", "]", " 0.5 1 2,", "\n-12.25e3,\n", "        x", "\t\t\t\t\t\t\t\t\t"};
    std::mt19937_64 random{3};
    int taken = 0;
    for (int i = 0; i < 200000; ++i) {
        const std::string text = randomDecimal(random, 24, 14) + after[static_cast<std::size_t>(i) % std::size(after)];
        taken += matchesFromChars<float>(text);
        taken += matchesFromChars<double>(text);
    }
    EXPECT_GT(taken, 100000);
    // Runs of digits and zeros of every length from 1 to 24, on both sides of the point.
    for (int length = 1; length <= 24; ++length) {
        const std::string digits(static_cast<std::size_t>(length), '7');
        const std::string zeros(static_cast<std::size_t>(length), '0');
        for (const std::string& number : {digits, zeros + "5", "0." + zeros + "31", digits + "." + digits, "-" + zeros + digits})
            for (const char* next : {" ", ", 1 2 3 4 5 6 7 8"}) {
                SCOPED_TRACE(number + next);
                matchesFromChars<float>(number + next);
                matchesFromChars<double>(number + next);
            }
    }
}

TEST(ShortDecimal, EverySignificandNearTheFloatLimitMatches) {
    // Around 2^24, where the float fast path ends, with every exponent it accepts and more.
    int taken = 0;
    for (std::uint64_t m = (1u << 24) - 2000; m <= (1u << 24) + 2000; ++m)
        for (int e = -12; e <= 12; ++e) taken += matchesFromChars<float>(std::to_string(m) + "e" + std::to_string(e));
    EXPECT_GT(taken, 0);
}

TEST(ShortDecimal, EverySignificandNearTheDoubleLimitMatches) {
    int taken = 0;
    for (std::uint64_t m = (std::uint64_t{1} << 53) - 2000; m <= (std::uint64_t{1} << 53) + 2000; ++m)
        for (int e = -24; e <= 24; e += 3) taken += matchesFromChars<double>(std::to_string(m) + "e" + std::to_string(e));
    EXPECT_GT(taken, 0);
}

TEST(ShortDecimal, DenormalsAndExtremesMatchOrFallBack) {
    const char* texts[] = {"1e-45", "1.4e-45", "1e-38", "1.17549435e-38", "3.4028235e38", "3.5e38", "1e-320",
                           "4.9e-324", "2.2250738585072014e-308", "1.7976931348623157e308", "1e309", "1e-400",
                           "0.000000000000000000000000000000000000000000001", "123456789012345678901234567890"};
    for (const char* text : texts) {
        matchesFromChars<float>(text);
        matchesFromChars<double>(text);
    }
}

TEST(ShortDecimal, TakesTheNumbersOfTypicalWorlds) {
    // The generated bench worlds and most real files look like these; each must be taken.
    const char* texts[] = {"0", "-0", "0.00094", "1", "-1", "12.5", "0.50", "1e3", "-2.5E-3", ".5", "5.", "1.e2",
                           "3.14159", "0.0000001", "9999999", "1e10", "1e-10"};
    for (const char* text : texts) {
        SCOPED_TRACE(text);
        EXPECT_TRUE(matchesFromChars<float>(text));
        EXPECT_TRUE(matchesFromChars<double>(text));
    }
}

TEST(ShortDecimal, StopsAtDelimitersAndRefusesOtherText) {
    float value = 0;
    const std::string delimited = "1.5]";
    EXPECT_EQ(parseShortDecimal(delimited.data(), delimited.data() + delimited.size(), value), delimited.data() + 3);
    EXPECT_EQ(value, 1.5f);
    const char* refused[] = {"", "-", ".", "1e", "1e+", "12abc", "1.5.5", "+1", "inf", "nan", "0x10", "--1", "1e99999"};
    for (const char* text : refused) {
        SCOPED_TRACE(text);
        const std::string s = text;
        EXPECT_EQ(parseShortDecimal(s.data(), s.data() + s.size(), value), nullptr);
    }
}

TEST(ShortDecimal, SignedZeroKeepsItsSign) {
    double value = 1;
    const std::string text = "-0.000e5";
    ASSERT_NE(parseShortDecimal(text.data(), text.data() + text.size(), value), nullptr);
    EXPECT_TRUE(std::signbit(value));
}

}  // namespace
}  // namespace bumpview::parser::test
