#pragma once
// The mean of a correlated time series and its standard error from the means of equal
// blocks, so that correlated samples do not understate the error.
#include <utility>
#include <vector>

namespace cytosol::harness {

// {mean, standard error} over `blocks` blocks of x.size() / blocks samples (the remainder
// left out). Throws std::invalid_argument for fewer than 2 blocks or samples than blocks.
std::pair<double, double> block_mean(const std::vector<double>& x, int blocks);

}  // namespace cytosol::harness
