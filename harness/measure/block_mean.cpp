#include "harness/measure/block_mean.hpp"

#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace cytosol::harness {

std::pair<double, double> block_mean(const std::vector<double>& x, int blocks) {
  if (blocks < 2 || x.size() < static_cast<std::size_t>(blocks)) {
    std::ostringstream m;
    m << "block_mean: " << x.size() << " samples do not fill " << blocks
      << " blocks (need at least one sample per block and two blocks)";
    throw std::invalid_argument(m.str());
  }
  const std::size_t per = x.size() / blocks;
  std::vector<double> means;
  for (int b = 0; b < blocks; ++b) {
    double s = 0;
    for (std::size_t i = b * per; i < (b + 1) * per; ++i) s += x[i];
    means.push_back(s / per);
  }
  double m = 0, v = 0;
  for (double b : means) m += b;
  m /= blocks;
  for (double b : means) v += (b - m) * (b - m);
  return {m, std::sqrt(v / (blocks - 1) / blocks)};
}

std::pair<double, double> half_means(const std::vector<double>& x) {
  if (x.size() < 2) throw std::invalid_argument("half_means: fewer than 2 samples");
  const auto half = x.begin() + static_cast<std::ptrdiff_t>(x.size() / 2);
  return {std::accumulate(x.begin(), half, 0.0) / double(half - x.begin()),
          std::accumulate(half, x.end(), 0.0) / double(x.end() - half)};
}

}  // namespace cytosol::harness
