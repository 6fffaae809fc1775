// Checkpoint: a one-line text header naming the lattice, then the raw arrays
// (native byte order) in node order, so a restart is bit-exact on the same machine.
// Beside the populations it keeps what the fields of the last step need: that
// step's force and body force, and whether a step has run since initialise().
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "solver/fluid/lb_fluid.hpp"

namespace cytosol {
namespace {

template <class T>
std::string header(const FluidParams& p, bool odd_next) {
  std::ostringstream h;
  h << "cytosol-fluid-d3q19 v3 " << p.n[0] << ' ' << p.n[1] << ' ' << p.n[2] << ' '
    << (sizeof(T) == sizeof(double) ? "f64" : "f32") << ' ' << (odd_next ? "odd" : "even");
  return h.str();
}

}  // namespace

template <class T>
void LbFluid<T>::save(std::ostream& out) const {
  out << header<T>(params_, odd_next_) << '\n';
  out.write(reinterpret_cast<const char*>(rates_.body), sizeof(rates_.body));
  out.write(reinterpret_cast<const char*>(last_body_), sizeof(last_body_));
  const char initial = fields_initial_ ? 1 : 0;
  out.write(&initial, 1);
  for (int q = 0; q < d3q19::Q; ++q)
    out.write(reinterpret_cast<const char*>(population(q)), sizeof(T) * box_.sites());
  for (int a = 0; a < 3; ++a)
    out.write(reinterpret_cast<const char*>(force(last_set(), a)), sizeof(T) * box_.nodes());
  if (!out) throw std::runtime_error("fluid: writing the checkpoint failed");
}

template <class T>
void LbFluid<T>::load(std::istream& in) {
  std::string line;
  std::getline(in, line);
  const bool odd = line == header<T>(params_, true);
  if (!odd && line != header<T>(params_, false))
    throw std::runtime_error("fluid: checkpoint header '" + line.substr(0, 80) +
                             "' does not match this lattice ('" + header<T>(params_, false) +
                             "' or odd)");
  in.read(reinterpret_cast<char*>(rates_.body), sizeof(rates_.body));
  in.read(reinterpret_cast<char*>(last_body_), sizeof(last_body_));
  char initial = 0;
  in.read(&initial, 1);
  for (int q = 0; q < d3q19::Q; ++q)
    in.read(reinterpret_cast<char*>(population(q)), sizeof(T) * box_.sites());
  // The saved force goes to the last step's set; the other set starts empty.
  for (int a = 0; a < 3; ++a)
    in.read(reinterpret_cast<char*>(force(last_set(), a)), sizeof(T) * box_.nodes());
  if (!in) throw std::runtime_error("fluid: the checkpoint is truncated");
  odd_next_ = odd;
  fields_initial_ = initial != 0;
  forget_streamed_field();
  for (int row = 0; row < box_.rows(); ++row) {
    clear_force(force_set_, row);
    row_forced_[last_set()][row] = 1;  // cleared by the next sweep, whatever it holds
  }
}

template void LbFluid<double>::save(std::ostream&) const;
template void LbFluid<float>::save(std::ostream&) const;
template void LbFluid<double>::load(std::istream&);
template void LbFluid<float>::load(std::istream&);

}  // namespace cytosol
