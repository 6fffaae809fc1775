#include "solver/particles/neighbour_list.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace cytosol::particles {
namespace {

// Chunks of about 4096 slots, at most 64: enough for load balance on many threads while the
// per-chunk force buffers stay near N in total. Depends on N only (reproducible bits).
std::size_t chunk_count(std::size_t n) { return std::clamp<std::size_t>(n / 4096, 1, 64); }

bool same_domain(const Domain& a, const Domain& b) {
  return a.length_um == b.length_um && a.periodic == b.periodic;
}

}  // namespace

MinImage::MinImage(const Domain& d) {
  for (int k = 0; k < 3; ++k) {
    length_[k] = d.periodic[k] ? d.length_um[k] : 0.0;
    inv_length_[k] = d.periodic[k] ? 1.0 / d.length_um[k] : 0.0;
  }
}

void CellGrid::build(const Domain& domain, double min_cell_um, std::span<const Vec3> x) {
  if (!(min_cell_um > 0.0)) throw std::invalid_argument("CellGrid: min_cell_um must be > 0");
  if (x.size() >= std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("CellGrid: too many points for 32-bit slots");
  const double max_cells = 2.0 * static_cast<double>(x.size()) + 27.0;
  const double cell_um = std::max(min_cell_um, std::cbrt(domain.volume_um3() / max_cells));
  periodic_ = domain.periodic;
  Vec3 cells_per_um;
  for (int k = 0; k < 3; ++k) {
    n_[k] = static_cast<int>(std::max(1.0, std::floor(domain.length_um[k] / cell_um)));
    cells_per_um[k] = n_[k] / domain.length_um[k];
  }
  const std::size_t n_cells = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];

  std::vector<std::uint32_t> cell_of(x.size());
  const auto n = static_cast<std::ptrdiff_t>(x.size());
#pragma omp parallel for schedule(static) if (n >= kParallelFrom)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const Vec3 xf = domain.fold(x[i]);
    std::size_t c = 0;
    for (int k = 2; k >= 0; --k) {
      double t = std::floor(xf[k] * cells_per_um[k]);
      if (!(t >= 0.0)) t = 0.0;  // also NaN
      t = std::min(t, n_[k] - 1.0);
      c = c * n_[k] + static_cast<std::size_t>(t);
    }
    cell_of[i] = static_cast<std::uint32_t>(c);
  }
  // Counting sort, stable in the point index.
  cell_start_.assign(n_cells + 1, 0);
  for (std::uint32_t c : cell_of) ++cell_start_[c + 1];
  for (std::size_t c = 0; c < n_cells; ++c) cell_start_[c + 1] += cell_start_[c];
  order_.resize(x.size());
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::uint32_t i = 0; i < x.size(); ++i) order_[fill[cell_of[i]]++] = i;
}

int CellGrid::adjacent(std::size_t cell, std::array<std::size_t, 27>& out) const {
  std::array<std::array<int, 3>, 3> values{};
  std::array<int, 3> count{};
  std::array<int, 3> at{static_cast<int>(cell % n_[0]), static_cast<int>(cell / n_[0] % n_[1]),
                        static_cast<int>(cell / n_[0] / n_[1])};
  for (int k = 0; k < 3; ++k) {
    const int n = n_[k];
    if (periodic_[k]) {
      // A periodic axis of one or two cells has fewer than three distinct neighbours.
      for (int o = (n >= 3 ? -1 : 0); o <= (n >= 2 ? 1 : 0); ++o)
        values[k][count[k]++] = (at[k] + o + n) % n;
    } else {
      for (int o = -1; o <= 1; ++o)
        if (at[k] + o >= 0 && at[k] + o < n) values[k][count[k]++] = at[k] + o;
    }
  }
  int m = 0;
  for (int a = 0; a < count[2]; ++a)
    for (int b = 0; b < count[1]; ++b)
      for (int c = 0; c < count[0]; ++c)
        out[m++] =
            (static_cast<std::size_t>(values[2][a]) * n_[1] + values[1][b]) * n_[0] + values[0][c];
  return m;
}

NeighbourList::NeighbourList(double cutoff_um, double skin_um)
    : cutoff_um_(cutoff_um), skin_um_(skin_um) {
  if (!(cutoff_um > 0.0)) throw std::invalid_argument("NeighbourList: cutoff_um must be > 0");
  if (!(skin_um >= 0.0)) throw std::invalid_argument("NeighbourList: skin_um must be >= 0");
}

bool NeighbourList::update(const Domain& domain, std::span<const Vec3> x) {
  if (builds_ == 0 || x.size() != x_slot_.size() || !same_domain(domain, domain_)) {
    rebuild(domain, x);
    return true;
  }
  const auto ord = order();
  const auto n = static_cast<std::ptrdiff_t>(x.size());
  double moved2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : moved2) if (n >= kParallelFrom)
  for (std::ptrdiff_t s = 0; s < n; ++s) {
    x_slot_[s] = x[ord[s]];
    moved2 = std::max(moved2, (x_slot_[s] - x_built_[s]).squaredNorm());
  }
  // NaN never compares greater: a non-finite point keeps the old list (forces go non-finite
  // and the watchdog reports it).
  if (4.0 * moved2 > skin_um_ * skin_um_) {
    rebuild(domain, x);
    return true;
  }
  return false;
}

void NeighbourList::rebuild(const Domain& domain, std::span<const Vec3> x) {
  domain_ = domain;
  grid_.build(domain, radius_um(), x);
  const auto ord = order();
  x_slot_.resize(x.size());
  slot_of_.resize(x.size());
  for (std::uint32_t s = 0; s < x.size(); ++s) {
    x_slot_[s] = x[ord[s]];
    slot_of_[ord[s]] = s;
  }
  x_built_ = x_slot_;

  // Chunk boundaries on cell boundaries, near equal slot counts.
  const std::size_t n_chunks = chunk_count(x.size());
  std::vector<std::size_t> first_cell(n_chunks + 1, grid_.cells());
  first_cell[0] = 0;
  std::size_t cell = 0;
  for (std::size_t t = 1; t < n_chunks; ++t) {
    const std::size_t target = x.size() * t / n_chunks;
    while (cell < grid_.cells() && grid_.begin(cell) < target) ++cell;
    first_cell[t] = cell;
  }
  chunks_.resize(n_chunks);
  const MinImage image(domain);
  const auto nc = static_cast<std::ptrdiff_t>(n_chunks);
#pragma omp parallel for schedule(dynamic, 1) if (nc > 1)
  for (std::ptrdiff_t t = 0; t < nc; ++t) {
    Chunk& c = chunks_[t];
    c.first = grid_.begin(first_cell[t]);
    c.last = grid_.begin(first_cell[t + 1]);
    build_chunk(c, first_cell[t], first_cell[t + 1], image);
  }
  ++builds_;
}

void NeighbourList::build_chunk(Chunk& c, std::size_t cell0, std::size_t cell1,
                                const MinImage& image) const {
  const double r2 = radius_um() * radius_um();
  c.start.assign(c.last - c.first + 1, 0);
  c.partner.clear();
  c.partner.reserve(8 * static_cast<std::size_t>(c.last - c.first));
  std::array<std::size_t, 27> adj{};
  std::array<std::pair<std::uint32_t, std::uint32_t>, 27> ranges{};
  for (std::size_t cell = cell0; cell < cell1; ++cell) {
    // Half stencil: the cell itself (j > i) and the adjacent cells after it in slot order,
    // merged into runs of consecutive cells (contiguous slots): about 5 instead of 14.
    const int m = grid_.adjacent(cell, adj);
    std::sort(adj.begin(), adj.begin() + m);
    int n_ranges = 0;
    for (int a = 0; a < m; ++a) {
      if (adj[a] < cell) continue;
      if (n_ranges > 0 && adj[a] == adj[a - 1] + 1)
        ranges[n_ranges - 1].second = grid_.end(adj[a]);
      else
        ranges[n_ranges++] = {grid_.begin(adj[a]), grid_.end(adj[a])};
    }
    for (std::uint32_t i = grid_.begin(cell); i < grid_.end(cell); ++i) {
      const Vec3& xi = x_slot_[i];
      ranges[0].first = i + 1;  // the first run starts at the cell itself
      for (int a = 0; a < n_ranges; ++a)
        for (std::uint32_t j = ranges[a].first; j < ranges[a].second; ++j)
          if (image(xi, x_slot_[j]).squaredNorm() < r2) c.partner.push_back(j);
      c.start[i - c.first + 1] = c.partner.size();
    }
  }
  // Signed offsets from `first`, those past half the slots taken as behind it.
  const auto n = static_cast<std::int64_t>(x_slot_.size());
  std::int64_t lo = 0, hi = static_cast<std::int64_t>(c.last - c.first) - 1;
  for (std::uint32_t j : c.partner) {
    std::int64_t off = static_cast<std::int64_t>(j) - c.first;
    if (off > n / 2) off -= n;
    lo = std::min(lo, off);
    hi = std::max(hi, off);
  }
  c.window_begin = static_cast<std::uint32_t>((c.first + lo + n) % std::max<std::int64_t>(n, 1));
  c.window_size = static_cast<std::uint32_t>(std::clamp<std::int64_t>(hi - lo + 1, 0, n));
}

std::size_t NeighbourList::candidate_pairs() const {
  std::size_t n = 0;
  for (const Chunk& c : chunks_) n += c.partner.size();
  return n;
}

}  // namespace cytosol::particles
