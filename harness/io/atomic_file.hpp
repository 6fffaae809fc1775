#pragma once
// Files are written whole or not at all: into a temporary beside the target,
// flushed, then renamed over it (rename is atomic within a file system).
#include <functional>
#include <ostream>
#include <string>

namespace cytosol::harness {

// Calls write(stream) on a temporary file and renames it to `path`; on any
// failure the temporary is removed and std::runtime_error names the path.
void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace cytosol::harness
