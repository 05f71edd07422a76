#pragma once

#include <span>
#include <string>

namespace bumpview::core {

/// The shortest decimal text that reads back as `value` (std::to_chars): "0.5", "-1e-07",
/// "inf", "nan" (every NaN). Used wherever a number is written or quoted in a message.
std::string shortestDecimal(float value);
std::string shortestDecimal(double value);
/// The values' shortest decimals separated by spaces ("1.2 0.5"), as messages quote a vector.
std::string shortestDecimals(std::span<const float> values);

}  // namespace bumpview::core
