#pragma once
// Renumbering for locality: order points along a Morton (Z-order) space-filling curve.
#include <vector>

#include "raw_mesh.hpp"

namespace ft::mesh {

// Permutation p such that points[p[0]], points[p[1]], ... follow the Morton curve of the
// points' bounding box (21 bits per axis). Ties keep the input order, so it is deterministic.
std::vector<Index> morton_order(const std::vector<Vec3>& points);

}  // namespace ft::mesh
