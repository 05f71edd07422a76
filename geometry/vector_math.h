#pragma once

// Small numeric helpers shared by the geometry sources (not part of the public API).

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/finite.h"

namespace bumpview::geometry::detail {

using core::isFinite;

/// v / |v|, or `fallback` when v is zero or not finite. Scales first, so huge
/// vectors whose squared length would overflow still normalize.
template <class Vec>
Vec normalizeOr(Vec v, Vec fallback) {
    using T = typename Vec::value_type;
    T largest = std::abs(v.x) > std::abs(v.y) ? std::abs(v.x) : std::abs(v.y);
    if (std::abs(v.z) > largest) largest = std::abs(v.z);
    if (!(largest > T(0)) || !std::isfinite(largest)) return fallback;
    v /= largest;
    return v / std::sqrt(glm::dot(v, v));
}

/// atan(r) for r in [0, 1], float or double. Range reduction atan(r) = π/4 + atan((r − 1)/(r + 1))
/// keeps the argument below tan(π/8), where the Taylor series to x¹⁵ is off by less than
/// 0.4143¹⁷/17 < 2e-8. Branch-free (selects only), so loops over lanes of triangles vectorize.
/// Several times cheaper than std::atan2 and exact enough for angle weights.
template <class T>
inline T atanUnit(T r) {
    const bool reduce = r > T(0.41421356237309503);  // tan(π/8)
    const T reduced = (r - T(1)) / (r + T(1));  // computed either way: a select, not a branch
    const T x = reduce ? reduced : r;
    const T base = reduce ? T(0.78539816339744831) : T(0);
    // x·(1 − x²/3 + x⁴/5 − … − x¹⁴/15) in Estrin's form: pairs of terms, then powers x⁴ and
    // x⁸, so the chain of dependent operations is 4 long instead of Horner's 8.
    const T x2 = x * x, x4 = x2 * x2, x8 = x4 * x4;
    const T q0 = T(1) - x2 * T(1.0 / 3), q1 = T(1.0 / 5) - x2 * T(1.0 / 7), q2 = T(1.0 / 9) - x2 * T(1.0 / 11),
            q3 = T(1.0 / 13) - x2 * T(1.0 / 15);
    return base + x * ((q0 + q1 * x4) + (q2 + q3 * x4) * x8);
}

/// The angle (radians, [0, π]) whose sine is proportional to `sine` >= 0 and cosine to
/// `cosine`, i.e. atan2(sine, cosine); 0 when both are 0 or either is not finite. Error
/// (tests/geometry/tangents_test.cpp AngleWeights): < 3e-8 rad in double, < 1e-6 rad in float.
/// Branch-free, like atanUnit.
template <class T>
inline T angleFromSineCosine(T sine, T cosine) {
    constexpr T kPi = T(3.14159265358979324);
    constexpr T kLargest = std::numeric_limits<T>::max();
    const T x = std::abs(cosine);
    const T low = sine < x ? sine : x, high = sine < x ? x : sine;
    const bool valid = (high > T(0)) & (high <= kLargest) & (sine <= kLargest) & (x <= kLargest);  // `&`: no branches
    const T a = atanUnit(low / (valid ? high : T(1)));  // garbage when not valid, then dropped
    const T first = sine <= x ? a : kPi / T(2) - a;
    const T angle = cosine < T(0) ? kPi - first : first;
    return valid ? angle : T(0);
}

/// The angles (radians) at corners 0, 1, 2 of the triangle with edges e1 = p1 − p0 and
/// e2 = p2 − p0, given its sine term |e1 × e2|: two by angleFromSineCosine and, when the
/// triangle has an area, the third as π minus them (they add up to π).
inline void triangleAnglesInto(glm::dvec3 e1, glm::dvec3 e2, double sine, double angles[3]) {
    constexpr double kPi = 3.14159265358979324;
    const glm::dvec3 e3 = e2 - e1;  // corner 1 to corner 2
    angles[0] = angleFromSineCosine(sine, glm::dot(e1, e2));
    angles[1] = angleFromSineCosine(sine, -glm::dot(e1, e3));
    angles[2] = sine > 0.0 ? std::max(kPi - angles[0] - angles[1], 0.0) : angleFromSineCosine(sine, glm::dot(e2, e3));
}

/// v / |v|, or zero when v is zero or not finite. Only for vectors built from float
/// inputs by at most products of two differences (edge cross products, triangle
/// tangents): their squared length can neither overflow nor underflow in double, so
/// no scaling is needed (one square root and one division instead of normalizeOr's
/// six divisions).
inline glm::dvec3 unitOrZero(glm::dvec3 v) {
    const double length2 = glm::dot(v, v);
    if (!(length2 > 0.0) || !std::isfinite(length2)) return glm::dvec3{0.0};
    return v * (1.0 / std::sqrt(length2));
}

/// The angle between a and b (radians, [0, π]); 0 when either is zero.
inline double angleBetween(glm::dvec3 a, glm::dvec3 b) {
    if (a == glm::dvec3{0.0} || b == glm::dvec3{0.0}) return 0.0;
    return angleFromSineCosine(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

}  // namespace bumpview::geometry::detail
