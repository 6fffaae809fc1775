#include "harness/plan/rates.hpp"

#include <fstream>

#include "harness/schema.hpp"

namespace cytosol::harness {
namespace {

double positive(const json& doc, const std::string& key, const std::string& path) {
  const json* v = doc.contains(key) ? &doc[key] : nullptr;
  if (v && v->is_object() && v->contains("value")) v = &(*v)["value"];
  if (!v || !v->is_number() || !(v->get<double>() > 0))
    throw CaseError(path + ": " + key +
                    ": expected a number > 0 (or {\"value\": number > 0, \"source\": ...})");
  return v->get<double>();
}

}  // namespace

Rates load_rates(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CaseError(path + ": cannot open (the plan's measured rates)");
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::exception& e) {
    throw CaseError(path + ": not valid JSON: " + e.what());
  }
  if (!doc.is_object()) throw CaseError(path + ": expected an object of rates");
  Rates r;
  r.fluid_mlups = positive(doc, "fluid_mlups", path);
  r.membrane_node_steps_s = positive(doc, "membrane_node_steps_per_s", path);
  r.particle_steps_s = positive(doc, "particle_steps_per_s", path);
  r.relaxed_particle_seedings_s = positive(doc, "relaxed_particle_seedings_per_s", path);
  r.confined_particle_seedings_s = positive(doc, "confined_particle_seedings_per_s", path);
  r.fluid_bytes_per_node_f64 = positive(doc, "fluid_bytes_per_node_f64", path);
  r.fluid_bytes_per_node_f32 = positive(doc, "fluid_bytes_per_node_f32", path);
  r.membrane_bytes_per_node = positive(doc, "membrane_bytes_per_node", path);
  r.particle_bytes = positive(doc, "particle_bytes", path);
  r.process_bytes = positive(doc, "process_bytes", path);
  return r;
}

}  // namespace cytosol::harness
