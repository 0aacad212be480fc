#pragma once
// Physical constants used throughout. The paper quotes g = 9.81 m s^-2
// (Results, walking limit), so that value is used everywhere for consistency
// with its numbers.

#include <limits>

namespace quadwalk {

inline constexpr double g_mps2 = 9.81;
inline constexpr double pi = 3.14159265358979323846;
// A missing value (a gap, a quantity that could not be computed).
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace quadwalk
