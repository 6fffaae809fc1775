#include "harness/reference.hpp"

#include <filesystem>
#include <fstream>

namespace cytosol::harness {

References::References(const std::string& dir) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw CaseError(dir + ": reference directory not found");
  for (const auto& file : fs::recursive_directory_iterator(dir)) {
    if (file.path().extension() != ".json") continue;
    std::ifstream in(file.path());
    json doc;
    try {
      doc = json::parse(in);
    } catch (const json::exception& e) {
      throw CaseError(file.path().string() + ": not valid JSON: " + e.what());
    }
    if (!doc.contains("entries") || !doc["entries"].is_object())
      throw CaseError(file.path().string() + ": entries: expected an object of named values");
    for (const auto& [name, entry] : doc["entries"].items()) {
      if (entries_.contains(name))
        throw CaseError(file.path().string() + ": entries." + name + ": defined twice");
      if (!entry.contains("value") && !entry.contains("bounds"))
        throw CaseError(file.path().string() + ": entries." + name + ": expected value or bounds");
      entries_[name] = entry;
    }
  }
}

}  // namespace cytosol::harness
