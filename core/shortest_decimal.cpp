#include "core/shortest_decimal.h"

#include <array>
#include <charconv>
#include <cmath>

namespace bumpview::core {
namespace {

template <class T>
std::string shortest(T value) {
    if (std::isnan(value)) return "nan";
    std::array<char, 64> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), result.ptr);
}

}  // namespace

std::string shortestDecimal(float value) { return shortest(value); }
std::string shortestDecimal(double value) { return shortest(value); }

std::string shortestDecimals(std::span<const float> values) {
    std::string out;
    for (const float value : values) {
        if (!out.empty()) out += ' ';
        out += shortest(value);
    }
    return out;
}

}  // namespace bumpview::core
