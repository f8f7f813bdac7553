#pragma once
// A size field from a flow: isotropic Hessian-based adaptation (the interpolation error of a
// scalar, after Alauzet & Loseille's continuous mesh, J. Comput. Phys. 229, 2010, restricted to
// isotropic sizes).
//
// On the background mesh, the scalar f (e.g. the Mach number, one value per cell) is recovered at
// the nodes (volume-weighted averages of the cells around them), differentiated linearly in each
// tetrahedron, averaged to the nodes again and differentiated once more: a Hessian H per cell,
// whose largest eigenvalue in magnitude, lambda, is averaged to the nodes. The linear
// interpolation error on a cell of size h is about lambda h^2; minimising its L^p norm over the
// domain for a given number of cells (complexity N ~ integral of h^-3) gives the density
//   h^-3 ~ lambda^(3p / (2p + 3))       (p -> infinity: the error equidistributed, h ~ lambda^-1/2)
// scaled so that the mesh is expected to have the target cell count, clipped to
// [min_size, max_size], and graded so that the size grows by at most `gradation` per unit length
// along every edge (h_j <= h_i + gradation |x_j - x_i|), as the geometric sizing's growth does.
//
// Unless coarsening is allowed, no size exceeds the bound the background was meshed with (the
// flow refines a mesh whose geometric sizing, e.g. of the shoulder, stays).
//
// The expected count: cells ~ calibration * integral of h^-3, with calibration the background's
// own cells over the integral of the size bound it was meshed with (made_with): the generator's
// cells per bound volume, so that the count comes out right for CGAL's and Gmsh's meshes alike.
#include <string>
#include <vector>

#include "mesh/tet_mesh.hpp"

namespace ft::meshgen {

struct AdaptationOptions {
  double target_cells = 0;
  double error_norm = 2;  // p of the L^p norm; infinity: L^infinity
  double min_size = 0, max_size = 0;
  double gradation = 0.2;
  bool coarsen = false;  // false: h <= the background's bound (made_with) at every node
  // Per node, a further bound applied before the grading (empty: none), e.g. body_sizes' on the
  // body: the grading carries it into the volume, and the cell count includes what it adds.
  std::vector<double> node_bound;
};

// Sizes on the body's surface from the interpolation error of a wall scalar (the pressure: what
// the force and the moment integrate). The volume's indicator cannot place them: a captured
// shock's Hessian grows as 1/h^2 and takes any cell budget, while the trim follows the shoulder's
// resolution (docs/findings/2026-12-25-adaptation-leaves-the-shoulder.md). Equidistributed on the
// body's nodes (L^infinity): h = c lambda^(-1/2), lambda the scalar's Hessian magnitude there,
// clipped to [min_size, the background's bound], with c such that the body is expected to have
// target_faces triangles: faces ~ calibration * integral over the body of h^-2, calibrated on the
// background's own body faces against its bound.
struct BodySizes {
  std::vector<double> node_size;  // per node; infinite off the body
  double expected_faces = 0, calibration = 0;
  long background_faces = 0, nodes_refined = 0;  // body nodes below the background's bound
};
BodySizes body_sizes(const mesh::TetMesh& m, const std::vector<double>& lambda, const std::vector<double>& made_with,
                     double target_faces, double min_size);

struct AdaptedSizes {
  std::vector<double> node_size;
  double expected_cells = 0;
  double calibration = 0;  // cells per integral of h^-3 of the background
  long nodes_at_min = 0, nodes_at_max = 0, nodes_graded = 0;
};

// lambda per node (the largest |eigenvalue| of the recovered Hessian) for the scalars fs (one
// vector per flow, one value per cell, all on m): the largest of the flows' at each node, so that
// one mesh serves every flow (the angles of a static trim).
std::vector<double> node_hessian(const mesh::TetMesh& m, const std::vector<std::vector<double>>& fs);
// The sizes for those lambda and the options' target count. made_with: per cell, the size bound
// the background was meshed with at its centroid.
AdaptedSizes hessian_sizes(const mesh::TetMesh& m, const std::vector<double>& lambda,
                           const std::vector<double>& made_with, const AdaptationOptions& opt);

// Volume-weighted averages of cell values at the nodes.
std::vector<double> cell_to_node_average(const mesh::TetMesh& m, const std::vector<double>& cell);

}  // namespace ft::meshgen
