#pragma once
// Mesh deformation by the note's improved spring analogy (eqs. 1-2): every edge of the mesh is a
// spring of stiffness
//   K_ij = (phi / beta) l_ij^psi,
// beta the smallest internal angle (radians) facing the edge among the triangles of the cells
// that contain it (torsional effect: a vertex closing on an edge stiffens it), phi = 5 and
// psi = -2 on the edges of the element layer that touches the moving body, phi = 1, psi = -2
// elsewhere. The node forces are held at the values that keep the initial mesh in equilibrium,
// so in displacements d = x - x0 the system is sum_j K_ij (d_j - d_i) = 0 at the free nodes,
// with Dirichlet data on the body (its rigid motion) and on the far field (fixed). It is solved
// by Jacobi iterations warm-started from the previous displacement; the stiffness is recomputed
// from the current mesh every `stiffness_interval` solves (the note warns against too often).
//
// A rigid core (RigidCore, radius > 0): the free nodes within `radius` of `centre` move with the
// body too (Dirichlet data like the body's), so the cells round the body, the shock layer of a
// capsule among them, turn without changing shape and the springs take up the motion outside.
// A body at rest then sees the same cells near it as a mesh turned whole; with the body's nodes
// alone moving, the shear of the cells near a capsule turned by 9 deg moved its steady Cm by
// -9e-4 on the coarse mesh (README, "Flow runs").
//
// Two reference models for the deformation-limit study: plain linear springs (K = 1 / l, the
// classic Batina model) and torsional springs without the near-body stiffening (phi = 1).
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "base/archive.hpp"
#include "mesh/tet_mesh.hpp"
#include "parallel/distribution.hpp"

namespace ft::motion {

// Eq. 1's parameters: phi on the element layer touching the moving body and elsewhere, psi.
inline constexpr double kNearBodyPhi = 5.0, kPhi = 1.0, kPsi = -2.0;
// Eq. 1: the stiffness (phi / beta) l^psi of an edge of length l whose smallest facing angle is beta.
inline double spring_stiffness(double phi, double beta, double l) { return phi * std::pow(l, kPsi) / beta; }

enum class SpringModel { Linear, Torsional, Note };
struct RigidCore {
  mesh::Vec3 centre{0, 0, 0};
  double radius = 0;  // 0: none
};

class SpringAnalogy {
 public:
  // moving_tag: boundary tag whose nodes get the prescribed displacement; every other boundary
  // node is fixed.
  SpringAnalogy(const mesh::TetMesh& m, SpringModel model, int32_t moving_tag, int jacobi_iterations,
                int stiffness_interval, RigidCore core = {});

  // New node positions x (size n_nodes) for the body displacement d_body(x0) of each moving node
  // (the body's and the rigid core's):
  // moving nodes are set exactly, fixed boundary nodes stay at x0, free nodes follow by Jacobi.
  // d_body must return a mesh::Vec3, not an Eigen expression (a lambda `return a(p) - p;` returns
  // one that refers to a dead temporary: write `-> mesh::Vec3`); deform rejects expressions.
  template <class BodyDisplacement>
  void deform(const BodyDisplacement& d_body, std::vector<mesh::Vec3>& x);

  const std::vector<double>& stiffness() const { return k_; }  // per edge
  // A distributed run's piece: the nodes other ranks own take their displacements from them
  // before the sweeps and after each one (parallel/distribution.hpp). Null: one process.
  void set_distribution(parallel::Distribution* d);
  int jacobi_iterations() const { return iterations_; }
  // Recompute the stiffness from positions x (the solves do so every stiffness_interval).
  void update_stiffness(const std::vector<mesh::Vec3>& x);
  // Checkpoint: the warm start (displacements), the stiffness and the solve count.
  void save(base::ArchiveWriter& w) const;
  void load(base::ArchiveReader& r);

 private:
  void jacobi();
  void mark_near_body_edges();  // near_body_edge_ from kind_

  const mesh::TetMesh& mesh_;
  SpringModel model_;
  int iterations_, interval_, solves_ = 0;
  std::vector<mesh::Vec3> x0_, d_, d_next_, x_now_;
  std::vector<char> kind_;                                              // 0 free, 1 moving, 2 fixed
  std::vector<char> near_body_edge_;                                    // edge of a cell touching the moving boundary
  std::vector<mesh::Index> node_edge_offset_, node_edge_, node_other_;  // CSR node -> (edge, other node)
  std::vector<double> k_;
  parallel::Distribution* distribution_ = nullptr;
};

template <class BodyDisplacement>
void SpringAnalogy::deform(const BodyDisplacement& d_body, std::vector<mesh::Vec3>& x) {
  const mesh::Index n = mesh_.n_nodes();
  static_assert(std::is_same_v<std::decay_t<decltype(d_body(x0_[0]))>, mesh::Vec3>,
                "d_body must return mesh::Vec3 (see above)");
  if (interval_ > 0 && solves_ > 0 && solves_ % interval_ == 0) {  // at the last solve's positions
    x_now_.resize(size_t(n));
    for (mesh::Index i = 0; i < n; ++i) x_now_[i] = x0_[i] + d_[i];
    update_stiffness(x_now_);
  }
  for (mesh::Index i = 0; i < n; ++i)
    if (kind_[i] == 1) d_[i] = d_body(x0_[i]);
  ++solves_;
  jacobi();
  x.resize(size_t(n));
  for (mesh::Index i = 0; i < n; ++i) x[i] = x0_[i] + d_[i];
}

}  // namespace ft::motion
