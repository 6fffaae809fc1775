#include "solver/confinement/inside_mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "solver/confinement/bins.hpp"
#include "solver/particles/parallel.hpp"

namespace cytosol::confinement {
namespace {

double cross2(const Vec3& a, const Vec3& b) { return a.x() * b.y() - a.y() * b.x(); }

// The signed crossing of the ray from the origin along +z with triangle (a, b, c), given
// relative to the ray's start; nullopt when the ray comes within eps of an edge or meets the
// triangle within eps of the start (degenerate for parity).
std::optional<int> crossing(const Vec3& a, const Vec3& b, const Vec3& c, double eps) {
  // Twice the signed areas of (p, b, c), (p, c, a), (p, a, b): the barycentric weights of a, b, c.
  const std::array<double, 3> e{cross2(b, c), cross2(c, a), cross2(a, b)};
  const std::array<double, 3> len{std::hypot(c.x() - b.x(), c.y() - b.y()),
                                  std::hypot(a.x() - c.x(), a.y() - c.y()),
                                  std::hypot(b.x() - a.x(), b.y() - a.y())};
  const double twice_area = e[0] + e[1] + e[2];  // > 0: the triangle faces up
  const int s = twice_area >= 0.0 ? 1 : -1;
  double d_min = std::numeric_limits<double>::infinity();  // distance inside the edges
  for (int k = 0; k < 3; ++k) d_min = std::min(d_min, s * e[k] / std::max(len[k], 1e-300));
  if (d_min < -eps) return 0;
  if (d_min <= eps) return std::nullopt;
  const double z = (e[0] * a.z() + e[1] * b.z() + e[2] * c.z()) / twice_area;
  if (std::abs(z) <= eps) return std::nullopt;
  return z > 0.0 ? s : 0;
}

}  // namespace

double winding_number(const Vec3& p, std::span<const Vec3> nodes,
                      std::span<const Triangle> triangles) {
  double sum = 0.0;
  for (const Triangle& t : triangles) {
    const Vec3 a = nodes[t[0]] - p, b = nodes[t[1]] - p, c = nodes[t[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    sum += 2.0 * std::atan2(a.dot(b.cross(c)), den);
  }
  return sum / (4.0 * std::numbers::pi);
}

InsideTest::InsideTest(std::span<const Vec3> nodes, std::span<const Triangle> triangles)
    : nodes_(nodes), triangles_(triangles) {
  box_ = nonempty_node_box(nodes);
  eps_um_ = 1e-9 * std::max(box_.diagonal().norm(), 1e-300);
  // About two triangles' worth of bins: a column meets some 20 triangles of a smooth cell.
  const Vec3 size = box_.sizes();
  const double area = std::max(size.x(), eps_um_) * std::max(size.y(), eps_um_);
  const double bin = std::sqrt(2.0 * area / std::max<double>(1.0, triangles.size()));
  inv_bin_ = 1.0 / bin;
  nx_ = std::max(1, static_cast<int>(std::ceil(size.x() * inv_bin_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(size.y() * inv_bin_)));

  // The bins each triangle's xy box (widened by eps) overlaps; two passes: count, fill.
  const auto bins_of = [&](const Triangle& t, auto&& f) {
    Eigen::AlignedBox3d tb;
    for (int v : t) tb.extend(nodes[v]);
    const int x0 = bin_index(tb.min().x() - eps_um_, box_.min().x(), inv_bin_, nx_);
    const int x1 = bin_index(tb.max().x() + eps_um_, box_.min().x(), inv_bin_, nx_);
    const int y0 = bin_index(tb.min().y() - eps_um_, box_.min().y(), inv_bin_, ny_);
    const int y1 = bin_index(tb.max().y() + eps_um_, box_.min().y(), inv_bin_, ny_);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) f(static_cast<std::size_t>(y) * nx_ + x);
  };
  start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  for (const Triangle& t : triangles) bins_of(t, [&](std::size_t b) { ++start_[b + 1]; });
  for (std::size_t b = 1; b < start_.size(); ++b) start_[b] += start_[b - 1];
  triangle_.resize(start_.back());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::uint32_t i = 0; i < triangles.size(); ++i)
    bins_of(triangles[i], [&](std::size_t b) { triangle_[fill[b]++] = i; });
}

bool InsideTest::inside(const Vec3& p) const {
  const Eigen::AlignedBox3d reach(box_.min().array() - eps_um_, box_.max().array() + eps_um_);
  if (!reach.contains(p)) return false;  // also NaN
  const std::size_t b =
      static_cast<std::size_t>(bin_index(p.y(), box_.min().y(), inv_bin_, ny_)) * nx_ +
      bin_index(p.x(), box_.min().x(), inv_bin_, nx_);
  int winding = 0;
  for (std::uint32_t s = start_[b]; s < start_[b + 1]; ++s) {
    const Triangle& t = triangles_[triangle_[s]];
    const auto w = crossing(nodes_[t[0]] - p, nodes_[t[1]] - p, nodes_[t[2]] - p, eps_um_);
    if (!w) return winding_number(p, nodes_, triangles_) > 0.5;
    winding += *w;
  }
  return winding > 0;
}

std::size_t count_outside(std::span<const Vec3> nodes, std::span<const Triangle> triangles,
                          std::span<const Vec3> points) {
  const InsideTest test(nodes, triangles);
  const auto n = static_cast<std::ptrdiff_t>(points.size());
  std::size_t outside = 0;
#pragma omp parallel for schedule(static) reduction(+ : outside) if (n >= particles::kParallelFrom)
  for (std::ptrdiff_t i = 0; i < n; ++i) outside += test.inside(points[i]) ? 0 : 1;
  return outside;
}

}  // namespace cytosol::confinement
