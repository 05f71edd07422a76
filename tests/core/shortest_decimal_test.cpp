#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "core/shortest_decimal.h"

namespace bumpview::core {
namespace {

TEST(ShortestDecimal, WritesTheShortestTextThatReadsBack) {
    EXPECT_EQ(shortestDecimal(0.1f), "0.1");
    EXPECT_EQ(shortestDecimal(1.0f), "1");
    EXPECT_EQ(shortestDecimal(-1.0f), "-1");
    EXPECT_EQ(shortestDecimal(-0.0f), "-0");
    EXPECT_EQ(shortestDecimal(3.4028235e38f), "3.4028235e+38");
    EXPECT_EQ(shortestDecimal(1.17549435e-38f), "1.1754944e-38");
    EXPECT_EQ(shortestDecimal(0.1), "0.1");
    EXPECT_EQ(shortestDecimal(1e100), "1e+100");
    for (float v : {0.785398f, 1.570796f, 0.01f, 123456.79f, 1e-7f}) EXPECT_EQ(std::stof(shortestDecimal(v)), v);
}

TEST(ShortestDecimal, NamesInfinitiesAndEveryNaN) {
    EXPECT_EQ(shortestDecimal(std::numeric_limits<float>::infinity()), "inf");
    EXPECT_EQ(shortestDecimal(-std::numeric_limits<double>::infinity()), "-inf");
    EXPECT_EQ(shortestDecimal(std::numeric_limits<float>::quiet_NaN()), "nan");
    EXPECT_EQ(shortestDecimal(-std::numeric_limits<double>::quiet_NaN()), "nan");
}

}  // namespace
}  // namespace bumpview::core
