#pragma once
// Physical constants used throughout. The paper quotes g = 9.81 m s^-2
// (Results, walking limit), so that value is used everywhere for consistency
// with its numbers.

namespace quadwalk {

inline constexpr double g_mps2 = 9.81;
inline constexpr double pi = 3.14159265358979323846;

}  // namespace quadwalk
