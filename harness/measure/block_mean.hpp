#pragma once
// The mean of a correlated time series and its standard error from the means of equal
// blocks, so that correlated samples do not understate the error.
#include <utility>
#include <vector>

namespace cytosol::harness {

// {mean, standard error} over `blocks` blocks of x.size() / blocks samples (the remainder
// left out). Throws std::invalid_argument for fewer than 2 blocks or samples than blocks.
std::pair<double, double> block_mean(const std::vector<double>& x, int blocks);

// {mean of the first half, mean of the second half} of x (the middle sample, if any, in the
// second): whether a window still drifts. Throws std::invalid_argument for fewer than 2 samples.
std::pair<double, double> half_means(const std::vector<double>& x);

}  // namespace cytosol::harness
