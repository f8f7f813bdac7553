#pragma once
// Tetrahedral meshes of a box, for verification (manufactured solutions, free-stream tests)
// and unit tests: n_x * n_y * n_z cubes, each split into six tetrahedra along its main
// diagonal (Kuhn's subdivision, conforming across cubes), optionally with the interior nodes
// moved at random.
#include <functional>

#include "raw_mesh.hpp"

namespace ft::mesh {

struct BoxMeshSpec {
  Vec3 lo{0, 0, 0}, hi{1, 1, 1};
  int nx = 4, ny = 4, nz = 4;
  // Interior nodes move by up to this fraction of the spacing. Above 0.2 a node can pass through
  // a face of its cells (0.3 tangles most boxes of 10^3 cubes and more), and TetMesh::build refuses
  // the tangled mesh.
  double perturbation = 0.0;
  unsigned seed = 1;
  // Tag of a boundary face from its centroid; default: every face far field.
  std::function<int32_t(const Vec3&)> tag = [](const Vec3&) { return int32_t(kFarField); };
};

RawMesh box_mesh(const BoxMeshSpec& spec);

}  // namespace ft::mesh
