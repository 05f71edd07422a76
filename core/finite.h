#pragma once

// Whether every component of a glm vector or matrix is finite: the one test the stages use to
// catch infinities and NaNs (from bad input or overflow) before they spread.

#include <cmath>

#include <glm/mat2x2.hpp>
#include <glm/vec4.hpp>

namespace bumpview::core {

template <glm::length_t L, class T, glm::qualifier Q>
bool isFinite(const glm::vec<L, T, Q>& v) {
    for (glm::length_t i = 0; i < L; ++i)
        if (!std::isfinite(v[i])) return false;
    return true;
}

template <glm::length_t C, glm::length_t R, class T, glm::qualifier Q>
bool isFinite(const glm::mat<C, R, T, Q>& m) {
    for (glm::length_t c = 0; c < C; ++c)
        if (!isFinite(m[c])) return false;
    return true;
}

}  // namespace bumpview::core
