#pragma once
// The units of the command-line reports (SI inside, these at the edge only): a value in SI
// divided by the constant is in the report's unit (kDegPerRad multiplies).

#include <numbers>

namespace titan::client {

inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;
inline constexpr double kNmi = 1852.0;              //!< [m] nautical mile
inline constexpr double kLb = 0.45359237;           //!< [kg] pound (mass)
inline constexpr double kPsf = 47.880258980335843;  //!< [Pa] pound-force per square foot

}  // namespace titan::client
