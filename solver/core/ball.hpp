#pragma once
// The volume of a ball, the one formula behind phi, DP counts and shell densities.
#include <numbers>

namespace cytosol {

constexpr double ball_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

}  // namespace cytosol
