#pragma once
// Shared by the fuzz targets: the readers take file names, so each input is written to a
// file first (in /dev/shm when there is one: a memory file system keeps the rate up), and
// an exception that is not the reader's own clear error is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace cytosol::fuzz {

inline std::filesystem::path scratch_dir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path base = std::filesystem::is_directory("/dev/shm")
                                           ? "/dev/shm"
                                           : std::filesystem::temp_directory_path();
    auto d = base / ("cytosol-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::string write_input(const std::string& name, std::string_view bytes) {
  const std::string path = (scratch_dir() / name).string();
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

// A crash libFuzzer reports with the input: what escaped, and from which reader.
[[noreturn]] inline void finding(const char* reader, const std::exception& e) {
  std::fprintf(stderr, "fuzz finding: %s threw an unexpected %s: %s\n", reader, typeid(e).name(),
               e.what());
  std::abort();
}

}  // namespace cytosol::fuzz
