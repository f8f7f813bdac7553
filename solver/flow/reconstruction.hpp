#pragma once
// Second-order reconstruction of the note's eqs. (8)-(12), after Frink (AIAA J. 30(1), 1992).
//
// Nodal values: the primitive variables (rho, u, v, w, p) at each node are a weighted average of
// the cells around it, with one of
//   pseudo-Laplacian (Holmes & Connell, AIAA 89-1932): w_c = 1 + lambda . (x_c - x_n), lambda
//     from sum_c w_c (x_c - x_n) = 0 (a 3x3 solve per node), so that a linear field is averaged
//     exactly (needed for second-order accuracy on irregular tets); clipped to [0, 2] as Frink
//     (AIAA 94-0061) does, so that the average stays within the cells' range;
//   inverse distance: w_c = 1 / |x_c - x_n|: positive, but not exact for linear fields (the
//     scheme then loses accuracy on irregular meshes: the MMS order drops to ~1.4).
// The weights are normalised. On slip-wall nodes the velocity is made tangent to the wall (its
// normal part removed), consistently with the wall condition.
//
// Face values (eq. 9): for cell i and its face k with nodes p1, p2, p3 (opposite node p4),
//   Delta = ((W_p1 + W_p2 + W_p3) / 3 - W_p4) / 4,
// which is grad W . (x_face - x_cell) for W linear in the tet. The limiter (eqs. 10-12) is
//   W_L = W_i + Psi(Delta, W_j - W_i),  Psi(x, y) = (sign x + sign y) / 2 min(|x|, |y|)  (minmod),
// W_j the neighbour across the face (at boundary faces: the mean of the face's nodal values).
// Or the smooth limiter of Venkatakrishnan (AIAA 93-0880, 1993; J. Comput. Phys. 118, 120-130,
// 1995) in the same face-based form: Delta_- = Delta, Delta_+ = W_j - W_i where it has the sign
// of Delta and 0 otherwise (the neighbour is the face's bound, as max/min of the neighbours is
// in the original), and
//   W_L = W_i + phi Delta,  phi = (D+^2 + 2 D+ D- + eps^2) / (D+^2 + 2 D-^2 + D+ D- + eps^2),
//   eps^2 = (K h)^3 s^2 with h^3 the cell's volume and s the variable's free-stream scale
// (rho_inf, |u_inf| for the velocity components, p_inf; FlowConfig::local_limiter_epsilon scales
// the density's and pressure's down to the local values in a near vacuum). phi is a smooth function of the
// differences: 1 where D+ = 2 D- (a linear field on a regular mesh), 3/4 where D+ = D-, and
// towards 1 where the differences are small against eps (smooth extrema are not clipped). The
// minmod switch is not differentiable; its kinks make the steady iterations wander and the
// time-accurate flow at a fixed angle oscillate about its steady state (a limit cycle of
// about +-1e-4 in Cm on the coarse capsule), which no smooth limiter does.
// Both limiters bound each face by the neighbour across it (the note's form). FlowConfig::
// cell_limiter instead takes one factor per cell and variable, the smallest its four faces need
// against the range of all its neighbours (Barth & Jespersen, AIAA 89-0366): face-wise limiting
// lets a cell ahead of a shock expand (flow/residual.hpp).
// The note limits each primitive variable, the velocity's Cartesian components among them; the
// limited scheme then depends on the mesh's axes (a rotated problem switches the limiter
// elsewhere). FlowConfig::body_axes_limiter takes the components in the body's axes instead
// (Residual::set_body_rotation), which turn with the body and with any rigid turn of the whole
// problem. FlowConfig::vector_limiter limits the velocity as one vector, with one factor for
// its three components: at cell scope the length of its increment against the radius of the ball
// round u_i that holds the neighbours' velocities, max_j |u_j - u_i| (the vector form of Barth &
// Jespersen's bound); at face scope against the part of u_j - u_i along the increment. Lengths and
// projections do not change under a rotation, so neither does the scheme.
// Primitive variables are reconstructed, and a face whose reconstructed density or pressure is
// not positive falls back to first order (counted).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "gas.hpp"
#include "mesh/tet_mesh.hpp"

namespace ft::flow {

// Eq. (9) on the face of a tetrahedron opposite its node k: the face centroid less the cell
// centroid is ((x_1 + x_2 + x_3) / 3 - x_k) / 4 (x_1..x_3 the face's nodes), so the increment of
// the nodal values' linear interpolant is ((w_1 + w_2 + w_3) / 3 - w_k) / 4 = (mean - w_k) / 3,
// mean the four nodal values' mean (the interpolant at the cell centroid): one nodal value a
// face once the cell's mean is known.
inline PrimitiveArray face_increment(const PrimitiveArray& mean, const PrimitiveArray& node_k) {
  constexpr double kThird = 1.0 / 3.0;
  PrimitiveArray delta;
  for (int v = 0; v < 5; ++v) delta[v] = (mean[v] - node_k[v]) * kThird;
  return delta;
}
inline PrimitiveArray node_mean(const PrimitiveArray* const p[4]) {
  PrimitiveArray mean;
  for (int v = 0; v < 5; ++v) mean[v] = 0.25 * (((*p[0])[v] + (*p[1])[v]) + ((*p[2])[v] + (*p[3])[v]));
  return mean;
}

// Eqs. (10)-(12): (sign x + sign y) / 2 min(|x|, |y|).
inline double minmod(double x, double y) {
  return 0.5 * ((x > 0) - (x < 0) + (y > 0) - (y < 0)) * std::min(std::abs(x), std::abs(y));
}
// Limited increment of Venkatakrishnan's limiter (above): delta the unlimited increment, diff the
// difference to the neighbour, eps2 = (K h)^3 s^2.
// Its factor phi (delta != 0) as numerator and denominator (den > 0).
inline void venkatakrishnan_fraction(double delta, double diff, double eps2, double& num, double& den) {
  const double dp = diff * delta > 0.0 ? diff : 0.0, dm = delta;
  num = dp * dp + 2.0 * dp * dm + eps2;
  den = dp * dp + 2.0 * dm * dm + dp * dm + eps2;
}
inline double venkatakrishnan_factor(double delta, double diff, double eps2) {
  double num, den;
  venkatakrishnan_fraction(delta, diff, eps2, num, den);
  return num / den;
}
inline double venkatakrishnan(double delta, double diff, double eps2) {
  return delta == 0.0 ? 0.0 : venkatakrishnan_factor(delta, diff, eps2) * delta;
}

// Their floating-point operations, counted as flux.hpp's kernels are: minmod 2 abs, a min and
// 2 multiplications; venkatakrishnan the test diff delta > 0, 5 for the numerator, 7 for the
// denominator, the division and the product with delta.
inline constexpr int kMinmodFlops = 5, kVenkatakrishnanFlops = 15;

// The smallest of fractions num / den (den > 0, starting from 1), compared by cross-multiplication:
// one division at the end instead of one per fraction. A NaN fraction is never taken (as
// std::min(phi, NaN) keeps phi).
struct SmallestFraction {
  double num = 1.0, den = 1.0;
  void add(double n, double d) {  // (selects rather than branches: the outcome is unpredictable)
    const bool smaller = n * den < num * d;
    num = smaller ? n : num;
    den = smaller ? d : den;
  }
  double value() const { return num / den; }
};

// Differentiable stand-ins for the cell-scope limiter's switches (FlowConfig::smooth_limiter).
// The sharp limiter's minima and maxima switch from one neighbour or face to another as the state
// changes; each switch is a kink in the residual, and near a steady state the iterations then
// wander between the pieces instead of converging (a live limiter on a shoulder-resolved capsule
// holds LU-SGS far above machine level). With w > 0 these are smooth everywhere:
//   smooth_max(a, b) = (a + b + sqrt((a - b)^2 + w^2)) / 2, in [max(a, b), max(a, b) + w / 2],
//   smooth_min(a, b) = (a + b - sqrt((a - b)^2 + w^2)) / 2, in [min(a, b) - w / 2, min(a, b)]
// (a neighbours' range widened by at most w / 2 per neighbour, as Venkatakrishnan's eps already
// lets a face pass it).
inline double smooth_max(double a, double b, double w) { return 0.5 * (a + b + std::sqrt((a - b) * (a - b) + w * w)); }
inline double smooth_min(double a, double b, double w) { return 0.5 * (a + b - std::sqrt((a - b) * (a - b) + w * w)); }
// Venkatakrishnan's factor phi (above) for an increment delta bounded by up > 0 (delta > 0) or
// down > 0 (delta < 0), the neighbours' range above and below the cell's value, with no kink at
// delta = 0: as a function of |delta|, phi = 1 + B |delta| / (B^2 + eps^2) + ..., a cusp where the
// increment changes sign (and the bound with it). Here |delta| is sqrt(delta^2 + t^2) - t and the
// bound blends from down to up as delta passes through a band of width t = eps / 10, where phi
// is 1 to within a few t / B; outside it phi is Venkatakrishnan's.
inline double venkatakrishnan_factor_smooth(double delta, double up, double down, double eps2) {
  const double t2 = 0.01 * eps2, root = std::sqrt(delta * delta + t2);
  if (root == 0.0) return 1.0;
  const double d = root - std::sqrt(t2), w = 0.5 * (1.0 + delta / root), b = w * up + (1.0 - w) * down;
  return (b * b + 2.0 * b * d + eps2) / (b * b + 2.0 * d * d + b * d + eps2);
}
// The smallest of n values x_i >= 0, smoothly and relative to its size: the power mean
// (sum x_i^-p / n)^(-1/p), a smooth function of positive x_i that equals x where all x_i = x (a
// factor of 1 on every face stays 1), is 0 where any x_i is (a face that needs first order gets
// it, as with the sharp minimum), and lies in [min, n^(1/p) min]. An additive smoothing such as
// (a + b + w - sqrt((a - b)^2 + w^2)) / 2 instead leaves about w of the increment where a face
// needs none: a few cells beside the coarse capsule's shoulder then cycle, and the residual stops
// falling.
// p a power of 2 (the powers by squaring).
inline double smooth_min_nonnegative(const double* x, int n, int p) {
  double lo = x[0];
  for (int i = 1; i < n; ++i) lo = std::min(lo, x[i]);
  if (!(lo > 0.0)) return 0.0;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    double r = lo / x[i];  // (x_i / lo)^-p, in (0, 1]
    for (int k = p; k > 1; k >>= 1) r *= r;
    sum += r;
  }
  return lo * std::pow(sum / n, -1.0 / p);
}
// The power of smooth_min_nonnegative for the cell's factor, the smallest of its four faces':
// at most 4^(1/16) = 1.09 times the sharp minimum.
inline constexpr int kFaceFactorPower = 16;
// ... and for the local eps scale, which needs the size of the smallest value, not its exact
// value: within 5^(1/8) = 1.22 of it for a cell and its four neighbours.
inline constexpr int kLocalScalePower = 8;
// The ramp of a fade (flow/residual.hpp) through [0, 1]: smooth, t^2 (3 - 2 t), whose slope
// vanishes at both ends, or linear.
inline double fade_ramp(double t, bool smooth) {
  t = std::clamp(t, 0.0, 1.0);
  return smooth ? t * t * (3.0 - 2.0 * t) : t;
}

enum class Limiter { None, Minmod, Venkatakrishnan };

class NodalAverage {
 public:
  long wall_nodes() const { return long(wall_node_.size()); }  // nodes on the slip wall
  enum class Weights { PseudoLaplacian, InverseDistance };
  // wall_tag: boundary tag whose nodes get a tangent velocity (-1: none).
  // clip: pseudo-Laplacian weights clipped to [0, 2] (Frink 1994). conserved: the values averaged
  // are conserved variables (their momentum is made tangent at the wall), not primitive ones.
  NodalAverage(const mesh::TetMesh& m, int32_t wall_tag, Weights weights = Weights::PseudoLaplacian, bool clip = true,
               bool conserved = false);
  // Nodes whose pseudo-Laplacian weights had to be clipped (not exact for linear fields there).
  long clipped_nodes() const { return clipped_nodes_; }
  // Moving mesh: the weights and the wall normals from the mesh's current geometry, and the wall
  // nodes' velocities (the nodal velocity is then made tangent relative to the wall:
  // (u - x_t) . n = 0). Weights kept from the undeformed mesh would not average a linear field
  // exactly where the springs shear the cells (a rigid turn leaves them exact).
  void follow_mesh(const std::vector<Vec3>& node_velocity);
  // Nodal primitive values from the cells' ones.
  // nodes >= 0: only nodes [0, nodes) (a distributed run's piece numbers the ones it needs first).
  void evaluate(const std::vector<PrimitiveArray>& cell, std::vector<PrimitiveArray>& node,
                mesh::Index nodes = -1) const;

 private:
  const mesh::TetMesh& mesh_;
  std::vector<double> weight_;  // aligned with mesh.node_cells
  Weights weights_;
  bool clip_;
  bool conserved_;
  void compute_weights();
  void compute_wall_normals();
  std::vector<mesh::Index> wall_node_;
  std::vector<mesh::Index> wall_face_;   // boundary faces with the wall tag
  std::vector<mesh::Index> wall_index_;  // per node: its place in wall_node_, -1 if not on the wall
  std::vector<Vec3> wall_normal_;        // unit, per wall node
  std::vector<Vec3> wall_velocity_;      // per wall node (empty: fixed wall)
  long clipped_nodes_ = 0;
};

}  // namespace ft::flow
