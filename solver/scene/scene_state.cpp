// The scene's checkpoint: a text line per part naming it (so a mismatch says what differs),
// then raw doubles in native byte order, so a resumed run continues bit for bit.
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "solver/scene/scene.hpp"

namespace cytosol {
namespace {

constexpr const char* kMagic = "cytosol-scene v1";

std::string set_line(const PointSet& s) {
  std::ostringstream h;
  h.precision(17);
  h << "set " << s.name << ' ' << s.size() << ' ' << s.mass_pg;
  return h.str();
}

void expect_line(std::istream& in, const std::string& expected, const char* what) {
  std::string line;
  std::getline(in, line);
  if (!in || line != expected)
    throw std::runtime_error(std::string("scene checkpoint: ") + what + " '" + line.substr(0, 80) +
                             "' does not match this scene's '" + expected + "'");
}

template <class T>
void write_raw(std::ostream& out, const std::vector<T>& v) {
  out.write(reinterpret_cast<const char*>(v.data()),
            static_cast<std::streamsize>(sizeof(T) * v.size()));
}
template <class T>
void read_raw(std::istream& in, std::vector<T>& v) {
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(sizeof(T) * v.size()));
}

}  // namespace

void Scene::save_state(std::ostream& out) const {
  out << kMagic << ' ' << world.points.size() << ' ' << effects_.size() << '\n';
  out.write(reinterpret_cast<const char*>(&world.step), sizeof world.step);
  out.write(reinterpret_cast<const char*>(&world.dt_us), sizeof world.dt_us);
  out << '\n';
  for (const auto& s : world.points) {
    out << set_line(s) << '\n';
    write_raw(out, s.x), write_raw(out, s.v), write_raw(out, s.f);
    out << '\n';
  }
  for (const auto& e : effects_) {
    out << "effect " << e->name() << '\n';
    e->save_state(out);
    out << '\n';
  }
  if (!out) throw std::runtime_error("scene checkpoint: writing failed");
}

void Scene::load_state(std::istream& in) {
  std::ostringstream head;
  head << kMagic << ' ' << world.points.size() << ' ' << effects_.size();
  expect_line(in, head.str(), "header (format, point sets, effects)");
  double dt_us = 0;
  in.read(reinterpret_cast<char*>(&world.step), sizeof world.step);
  in.read(reinterpret_cast<char*>(&dt_us), sizeof dt_us);
  in.ignore(1);
  if (!in) throw std::runtime_error("scene checkpoint: truncated in the header");
  if (dt_us != world.dt_us) {
    std::ostringstream m;
    m << "scene checkpoint: written with dt_us = " << dt_us << ", this scene has " << world.dt_us;
    throw std::runtime_error(m.str());
  }
  for (auto& s : world.points) {
    expect_line(in, set_line(s), "point set");
    read_raw(in, s.x), read_raw(in, s.v), read_raw(in, s.f);
    in.ignore(1);
    if (!in) throw std::runtime_error("scene checkpoint: truncated in point set " + s.name);
  }
  for (auto& e : effects_) {
    expect_line(in, "effect " + std::string(e->name()), "effect");
    e->load_state(in);
    in.ignore(1);
    if (!in)
      throw std::runtime_error("scene checkpoint: truncated in effect " + std::string(e->name()));
  }
}

}  // namespace cytosol
