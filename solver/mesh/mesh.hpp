#pragma once
// A closed triangulated surface: node positions (um) and triangles of node
// indices (0-based), each counter-clockwise seen from outside (normals point out).
#include <array>
#include <vector>

#include "solver/core/vec.hpp"

namespace cytosol {

using Triangle = std::array<int, 3>;

struct Mesh {
  std::vector<Vec3> nodes;
  std::vector<Triangle> triangles;
};

}  // namespace cytosol
