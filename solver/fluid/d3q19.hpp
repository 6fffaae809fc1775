#pragma once
// The D3Q19 velocity set in lattice units (cs^2 = 1/3). Ordering: the rest
// velocity, nine velocities with a positive leading component, then their
// negatives in the same order, so the opposite of q is q +- 9 and (q, q + 9)
// for q = 1..9 are the pairs the TRT collision splits into even and odd parts.
namespace cytosol::d3q19 {

inline constexpr int Q = 19;
inline constexpr int pairs = 9;
inline constexpr double cs2 = 1.0 / 3.0;

inline constexpr int c[Q][3] = {
    {0, 0, 0},                                                                  // rest
    {1, 0, 0},   {0, 1, 0},  {0, 0, 1},                                         // faces
    {1, 1, 0},   {1, -1, 0}, {1, 0, 1},   {1, 0, -1}, {0, 1, 1},   {0, 1, -1},  // edges
    {-1, 0, 0},  {0, -1, 0}, {0, 0, -1},                                        //
    {-1, -1, 0}, {-1, 1, 0}, {-1, 0, -1}, {-1, 0, 1}, {0, -1, -1}, {0, -1, 1}};

inline constexpr double w[Q] = {1.0 / 3,  1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 36,
                                1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36,
                                1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 36, 1.0 / 36,
                                1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36};

constexpr int opposite(int q) { return q == 0 ? 0 : (q <= pairs ? q + pairs : q - pairs); }

}  // namespace cytosol::d3q19
