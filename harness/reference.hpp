#pragma once
// The paper's numbers (reference/*.json), each entry with its table, row, column.
#include <string>

#include "harness/schema.hpp"

namespace cytosol::harness {

class References {
 public:
  // Loads every .json under `dir` and its folders (reference/paper.json,
  // reference/espresso/*.json); entry names must be unique.
  explicit References(const std::string& dir);
  bool has(const std::string& name) const { return entries_.contains(name); }
  const json& at(const std::string& name) const { return entries_.at(name); }

 private:
  json entries_ = json::object();
};

}  // namespace cytosol::harness
