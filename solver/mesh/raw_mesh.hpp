#pragma once
// The interchange form of a tetrahedral mesh: what mesh generators and importers produce and
// what the native file stores. TetMesh::build turns it into the solver's data structures.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace ft::mesh {

using Vec3 = Eigen::Vector3d;
using Index = int32_t;

// Boundary patch tags. Boundary triangles carry one of these.
enum BoundaryTag : int32_t { kBody = 1, kFarField = 2 };
const char* boundary_tag_name(int32_t tag);  // "body", "farfield", or "unknown"

struct RawMesh {
  std::vector<Vec3> nodes;
  std::vector<std::array<Index, 4>> tets;
  std::vector<std::array<Index, 3>> boundary_faces;  // any orientation
  std::vector<int32_t> boundary_tags;                // one per boundary face
};

class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ft::mesh
