#pragma once
// Where a computed flow's bow shock lies: along a line against the stream, the farthest cell
// (within a tube about the line) whose pressure has risen half way to the normal shock's,
// p > p_inf (1 + (p2/p1 - 1) / 2), p2/p1 = 1 + 2 gamma (M^2 - 1) / (gamma + 1) (Anderson,
// Modern Compressible Flow, eq. 3.57). Measures the stand-off distance ahead of the body and
// the shock's shape beside it: what the mesher's shock band (meshgen/bow_shock.hpp) is placed
// by, checked against the flow it is meant for.
#include <vector>

#include "flow/gas.hpp"
#include "mesh/tet_mesh.hpp"

namespace ft::flow {

// Distance from `from` against the stream direction (upstream, along -V) to the shock on the
// line through `from`; NaN if no cell in the tube is past the threshold.
double shock_distance_upstream(const mesh::TetMesh& m, const std::vector<State>& q, const FreeStream& fs,
                               const Vec3& from, double tube_radius);

// The body's front point seen from the stream: the body vertex farthest upstream.
Vec3 front_point(const mesh::TetMesh& m, const FreeStream& fs);

}  // namespace ft::flow
