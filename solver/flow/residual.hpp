#pragma once
// The finite-volume residual of the note's eq. (6): for every cell, the sum over its four faces
// of the split ALE flux (eq. 7) times the face area, R_i = sum_k F_k . S_k.
//
// The face loop writes one flux per face into an array; a second loop gathers each cell's four
// face fluxes (with the sign of the face's orientation). No two threads write the same place, and
// the sum per cell is always taken in the same order, so results do not depend on the thread
// count (bit for bit).
//
// Boundary faces (by tag):
//   slip wall   pressure only, in moving-wall form: F = p_w (0, n, a_t), p_w the cell's pressure;
//   far field   characteristic by the splitting itself: F+(Q_i) + F-(Q_inf);
//   exact       the same with a given exterior state (verification, Dirichlet data).
#include <functional>
#include <vector>

#include "base/archive.hpp"
#include "flux.hpp"
#include "gas.hpp"
#include "reconstruction.hpp"
#include "mesh/tet_mesh.hpp"
#include "parallel/distribution.hpp"

namespace ft::flow {

enum class BoundaryKind { SlipWall, FarField, Exact };

// Where the internal energy is a vanishing part of the total energy the reconstruction fades to
// first order. The indicator is the internal-energy fraction eps = rho e / rho E =
// 1 / (1 + (gamma - 1) rho |u|^2 / (2 p)) of a cell against the free stream's; a cell's
// increments (eq. 9) are scaled by 1 above kFadeFull eps_inf, 0 below kFadeZero eps_inf, linearly
// between. Such cells are the strong expansions round a capsule's shoulder (Mach 10-20 at Mach 4)
// and the near vacuum behind a base: there the pressure is a small difference of the conserved
// variables, and second-order updates drive it negative every few steps. The a-posteriori
// fallback alone (which holds such cells at first order once they fell back) then holds about
// 1,000 cells of the coarse capsule, and which ones depends on the path; with the fade, which is
// a continuous function of the state, tens. The limiter acts on the unfaded increment and the
// fade scales the result, so a frozen limiter (phi) stays valid as the fade changes. The
// threshold is relative to the free stream: at Mach 4 (eps_inf = 0.18) the fade starts at
// Mach 6.0 and is complete at Mach 9.7.
inline constexpr double kFadeFull = 0.5;
inline constexpr double kFadeZero = 0.2;
// A second indicator, the density against the free stream's (FlowConfig::density_fade), catches
// the other failure of the near vacuum: a cell of almost no mass beside denser ones reconstructs
// face densities many times its own, its outflow drains it at constant pressure, and its total
// enthalpy grows without bound (fine capsule at 22.6 deg: 681 cells above 4 H_inf, the largest
// 5e5 H_inf at density 2e-7, before the flow breaks down; in a steady inviscid flow H = H_inf).
inline constexpr double kDensityFadeSpan = 2.5;

struct FlowConfig {
  Gas gas;
  FluxScheme scheme = FluxScheme::VanLeer;
  FreeStream free_stream{4.0, 0.0, ReferenceVelocity::FreeStream, Gas{}};
  // Kind of each boundary tag (index = tag): body is a slip wall, far field is far field.
  std::array<BoundaryKind, 3> boundary{BoundaryKind::FarField, BoundaryKind::SlipWall, BoundaryKind::FarField};
  int order = 1;                      // 1: cell values on faces; 2: reconstruction of eqs. (8)-(9)
  Limiter limiter = Limiter::Minmod;  // eqs. (10)-(12), or Venkatakrishnan's (reconstruction.hpp)
  double limiter_k = 5.0;             // Venkatakrishnan's K: eps^2 = (K h)^3 s^2
  // Venkatakrishnan's scale s for the density and pressure: false, the free stream's s_inf;
  // true, s_inf m / (s_inf + m), m the smallest value of the cell and the neighbours it is bounded
  // by (about s_inf / 2 to s_inf where m >= s_inf, m where m << s_inf). eps lets a face value
  // pass the neighbours' bound by up to 0.35 eps (at a local minimum); with the free stream's
  // scale that is more than the whole pressure of a near-vacuum cell behind a capsule's shoulder,
  // whose faces then reconstruct a negative pressure and fall back to first order (face_states).
  // That switch, on and off from one iteration to the next, holds steady runs in a cycle
  // whether the limiter is live or frozen, under Newton as under LU-SGS; with the local scale no
  // face falls back (docs/findings/2026-12-21-positivity-fallback-cycles-steady-runs.md).
  bool local_limiter_epsilon = false;
  // The cell-scope Venkatakrishnan limiter with differentiable switches (reconstruction.hpp:
  // smooth_max and the rest): the neighbours' range from smooth maxima and minima of width eps
  // (the variable's own), each face's factor without the cusp where its increment changes sign
  // (venkatakrishnan_factor_smooth), the cell's factor a power mean of its faces' factors,
  // the velocity ball's radius a smooth maximum of smoothed lengths, the local eps scale from a
  // power mean, and the fades' ramps smooth and multiplied instead of the smaller taken. The residual
  // is then a smooth function of the state: no switch holds a steady iteration short of machine
  // level with the limiter live, though other causes still can
  // (docs/findings/2026-12-21-smooth-limiter-switches.md); false: the sharp switches.
  bool smooth_limiter = false;
  // The density fade (see kFadeFull): increments scaled by 0 below density_fade rho_inf, 1 above
  // kDensityFadeSpan times that, linearly between; 0 switches it off.
  double density_fade = 0.0;
  // Limiter scope: false, each face's increment against the neighbour across it (eqs. 10-12);
  // true, one factor per cell and variable, the smallest of its faces' with each face bounded by
  // the range of all the cell's neighbours (Barth & Jespersen, AIAA 89-0366; Venkatakrishnan's
  // original form). Face-wise limiting is not local-extremum diminishing: a cell ahead of a shock
  // (uniform upstream) keeps its full increment towards the shock while its upstream faces are
  // clipped to first order, so its outflow grows and it expands (capsule at Mach 4: hundreds of
  // cells ahead of the bow shock at Mach 6-15 and a fifth of the free stream's pressure). With
  // the cell's factor the upstream bound (no neighbour below it) stops both.
  bool cell_limiter = false;
  // The velocity limited as one vector (one factor for its three components, from its
  // increment's length), so that the scheme commutes with a rotation of the problem: limited
  // component by component in the mesh's axes, a free run (the mesh turns) and a sweep (the
  // stream turns) solve slightly different problems. false: component by component.
  bool vector_limiter = false;
  // Component by component in the body's axes (Residual::set_body_rotation), which turn with the
  // body: a free run and a sweep then limit the same components of the same flow, and a rigid
  // turn of the whole problem (mesh, body and stream) leaves the scheme as it was. With the body
  // unturned the body's axes are the mesh's, and the scheme is the note's bit for bit.
  bool body_axes_limiter = false;
  // The additions to the note's scheme that keep its states physical, each switchable (false: the
  // note's). energy_fade: the fade of kFadeFull. face_fallback: a face whose reconstructed density
  // or pressure is not positive at first order (face_states). positivity_fallback and vacuum_fix:
  // the time steppers' a-posteriori fallback and vacuum fix (time/runge_kutta.hpp; LU-SGS's
  // refused updates are its own). hold_first_order: cells that fell back held at first order for
  // good (end_fallback_step), or back to second order at the next step.
  bool energy_fade = true;
  bool face_fallback = true;
  bool positivity_fallback = true;
  bool hold_first_order = true;
  bool vacuum_fix = true;
  // The variables reconstructed (eqs. 8-9): the note's conserved Q, or the primitive (rho, u, v, w,
  // p). Primitive values keep a face's density and pressure within its cells' under minmod; a
  // conserved face state's pressure, a difference of its energy and momentum, has no such bound.
  // Either way the face states are primitive when the flux takes them.
  bool conserved_reconstruction = false;
  // The cell-to-node average (NodalAverage): its weights, their clipping to [0, 2], and the
  // slip-wall nodes' velocity made tangent to the wall.
  NodalAverage::Weights nodal_weights = NodalAverage::Weights::PseudoLaplacian;
  bool nodal_weight_clipping = true;
  bool wall_velocity_projection = true;
  // Exterior state for BoundaryKind::Exact, from the face centroid.
  std::function<State(const Vec3&)> exact;
  // Volume source (manufactured solutions): R_i -= S(x_i) V_i, S at the cell centroid
  // (midpoint rule, second order).
  std::function<State(const Vec3&)> source;
};

class Residual {
 public:
  Residual(const mesh::TetMesh& mesh, FlowConfig config);

  // r[i] = sum of F . S over cell i's faces. face_speed: a_t of each face (empty: fixed mesh).
  void evaluate(const std::vector<State>& q, const std::vector<double>& face_speed, std::vector<State>& r);
  // Sum over cell i's faces of (|Ubar| + c) |S|: the convective spectral radius, for the time
  // step dt_i = CFL V_i / lambda_i.
  void spectral_radius(const std::vector<State>& q, const std::vector<double>& face_speed,
                       std::vector<double>& lambda) const;

  // Pressure on each boundary face (index f - n_interior_faces), as the wall flux sees it.
  void boundary_pressure(const std::vector<State>& q, std::vector<double>& p);
  // Faces the last evaluate() computed at first order although the order is 2: a reconstructed
  // density or pressure that was not positive, or a cell held at first order.
  long fallback_faces() const { return fallbacks_; }
  // The a-posteriori fallback of the time stepper (cells whose update left the admissible set):
  // for the rest of the step their faces are evaluated at first order from the states in `base`
  // (the step's start level). Each such face flux is the same for both its cells (conservative),
  // and the cell's stage update becomes a first-order forward-Euler step from an admissible level,
  // which split fluxes keep positive under the CFL condition.
  void set_fallback_cells(const std::vector<mesh::Index>& cells, const std::vector<State>& base);
  // At the end of the step the fallback cells are held at first order (with the current states)
  // from then on: a cell let back to second order falls back again within a few steps, and one
  // flipping between the orders every step stalls a steady run (or, in the unsteady regions of
  // a capsule's lee side, feeds an instability).
  void end_fallback_step();
  // Cells held at first order (in a distributed run: owned by any rank).
  long first_order_cells() const;
  // Every held cell back to second order (a steady run, once its transient is over: the answer
  // should not depend on which cells the path troubled); returns how many.
  long release_held_cells();

  // Moving mesh: the reconstruction's nodal weights from the mesh's current geometry, and the
  // wall nodes' velocities for the slip wall.
  void set_wall_motion(const std::vector<Vec3>* node_velocity) {
    if (node_velocity) nodal_.follow_mesh(*node_velocity);
  }
  // The body turned by rotation r from the orientation it has in the mesh as built (the pitch:
  // motion/rigid_motion.hpp): FlowConfig::body_axes_limiter limits the velocity's components in
  // the axes r e_x, r e_y, r e_z. The identity (the default) for a body as meshed.
  void set_body_rotation(const Eigen::Matrix3d& r);
  // A distributed run (parallel/distribution.hpp): the mesh is this rank's piece. The time
  // steppers leave q with its ghosts' states taken from their owners after every update (before
  // each evaluation, the loads' among them), the norms and loads sum the owned cells over the
  // ranks, and end_fallback_step() takes the ghosts' holding from their owners. Null (the
  // default): one process.
  // Also restricts the computation to the piece's owned cells (set_computed_cells).
  void set_distribution(parallel::Distribution* d) {
    distribution_ = d;
    if (d)
      set_computed_cells(d->owned_cells(), d->computed_cells(), d->computed_nodes());
    else
      set_computed_cells(mesh_.n_cells(), mesh_.n_cells(), mesh_.n_nodes());
  }
  parallel::Distribution* distribution() const { return distribution_; }
  // A distributed run's piece (parallel/sub_mesh.hpp: owned cells first, then the face ghosts,
  // and their nodes first): evaluate() computes the residual of cells [0, owned) only (the rest
  // get zero), the nodal averages of nodes [0, nodes), the limiter of cells [0, computed), and
  // the fluxes of the owned cells' faces. The default is every cell and node.
  void set_computed_cells(mesh::Index owned, mesh::Index computed, mesh::Index nodes);
  mesh::Index owned_cells() const { return owned_cells_; }
  mesh::Index computed_cells() const { return computed_cells_; }
  // The faces evaluate() computes: interior faces [0, active_interior_faces()) (faces are sorted
  // by owner), and the boundary faces listed (all of them by default).
  mesh::Index active_interior_faces() const { return active_interior_faces_; }
  const std::vector<mesh::Index>& active_boundary_faces() const { return active_boundary_faces_; }
  // Switch the spatial order (a steady run starts at first order).
  void set_order(int order);
  // Limiter freezing for steady runs: the next evaluate() records, per face side and variable,
  // the limited increment as a fraction of the unlimited one (eq. 10: phi); later evaluations use
  // those phi instead of recomputing them, so the residual becomes differentiable and can keep
  // falling where the minmod switch would otherwise chatter (a stall at two to three orders).
  void freeze_limiter();
  bool limiter_frozen() const { return freeze_state_ == Freeze::Frozen; }
  bool limiter_recording() const { return freeze_state_ == Freeze::Recording; }
  // Back to the live limiter: a time-accurate run after a steady start (its shocks move).
  void unfreeze_limiter() { freeze_state_ = Freeze::Off; }

  // Checkpoint: the cells held at first order and the limiter's freezing (the rest is rebuilt
  // from the mesh and the state).
  void save(base::ArchiveWriter& w) const;
  void load(base::ArchiveReader& r);

  // The bytes one evaluate() on a fixed mesh moves at least at the current settings: every array
  // each of its passes streams, read once (and written once), the repeated reads of a gather
  // not counted. Over the machine's memory bandwidth: the time no implementation can beat.
  double streamed_bytes() const;
  // The floating-point operations of one evaluate() on a fixed mesh at state q, counted from the
  // code (the kernels' counts in flux.hpp and reconstruction.hpp, the loops' in residual.cpp),
  // with van Leer's branch taken on each face side at q; NaN where the smooth limiter's powers
  // or the face-scope vector limiter make them uncounted. Runs the reconstruction at q.
  struct OperationCount {
    double flops = NAN;
    long subsonic_sides = 0, supersonic_sides = 0, zero_sides = 0;  // van Leer's branches
  };
  OperationCount operation_count(const std::vector<State>& q);
  const FlowConfig& config() const { return config_; }
  const mesh::TetMesh& mesh() const { return mesh_; }
  // The free stream turned to another angle of attack (the trim solver's update): the far-field
  // state follows; nothing else depends on the stream's direction (the limiter's scales and the
  // vacuum bounds take its speed only).
  void set_free_stream_alpha(double alpha_deg) {
    config_.free_stream.alpha_deg = alpha_deg;
    w_inf_ = to_primitive(config_.gas, config_.free_stream.state());
  }

 private:
  State boundary_flux(mesh::Index f, const PrimitiveArray& wi, const Vec3& n, double a_t) const;
  // Order 2: the cells' and nodes' reconstructed values of q (primitive or conserved) and the fades.
  void prepare(const std::vector<State>& q);
  // How the face loop gets its face values: Generic tests every setting (first order, a frozen
  // or recording limiter, the face-scope vector limiter); the others are evaluate()'s loops for
  // one live setting each: the cell-scope limiter's stored values, or face scope component by
  // component with minmod or Venkatakrishnan's form. Every loop takes the held and fallback cells.
  enum class FaceMode { Generic, CellLimited, Minmod, Venkatakrishnan };
  // Reconstructed state of cell c on its local face k (in the reconstructed variables), limited against w_other.
  template <FaceMode kMode>
  PrimitiveArray face_value(mesh::Index c, int k, const PrimitiveArray& w_other, mesh::Index f, int side) const;
  PrimitiveArray face_value_any(mesh::Index c, int k, const PrimitiveArray& w_other, mesh::Index f, int side) const;
  static constexpr mesh::Index kPrefetchFaces = 16;  // how far ahead face_fluxes asks for the neighbour's values
  // The face loop: each face's flux F . S into face_flux_; returns the faces that fell back.
  template <FaceMode kMode>
  long face_fluxes(const std::vector<State>& q, const std::vector<double>& face_speed);
  PrimitiveArray boundary_neighbour(mesh::Index f) const;  // mean nodal value of face f
  PrimitiveArray neighbour_w(mesh::Index c, int k) const;  // across cell c's local face k
  // Per cell and local face: the neighbour's index, or -1 - f at a boundary face f.
  std::vector<std::array<mesh::Index, 4>> cell_neighbour_;
  std::vector<std::array<float, 4>> face_sign_;  // per cell and local face: +1 out of its owner, -1 into it
  // The owner-side (and neighbour-side) primitive face states, velocities in the mesh's axes;
  // false if reconstruction fell back.
  template <FaceMode kMode>
  bool face_states(mesh::Index f, const std::vector<State>& q, PrimitiveArray& wl, PrimitiveArray& wr) const;

  const mesh::TetMesh& mesh_;
  FlowConfig config_;
  GasConstants gas_constants_;
  PrimitiveArray w_inf_;                               // the free stream
  double eps_inf_;                                     // the free stream's internal-energy fraction
  double rho_inf_;                                     // the free stream's density
  std::vector<State> face_flux_;                       // F . S of each face, out of its owner
  std::vector<int8_t> owner_local_, neighbour_local_;  // local face index in owner / neighbour
  NodalAverage nodal_;
  // The reconstructed variables of the cells and nodes: primitive, or conserved with
  // FlowConfig::conserved_reconstruction (velocities or momenta in the limiter's axes).
  std::vector<PrimitiveArray> cell_w_, node_w_;
  // A face value of the reconstructed variables as the primitive state the flux takes.
  PrimitiveArray face_primitive(const PrimitiveArray& v) const {
    return config_.conserved_reconstruction ? to_primitive(config_.gas, v) : v;
  }
  Eigen::Matrix3d body_rotation_ = Eigen::Matrix3d::Identity();
  bool body_turned_ = false;  // body_axes_limiter and body_rotation_ is not the identity
  static void turn_velocity(const Eigen::Matrix3d& r, PrimitiveArray& w) {
    const Vec3 u = r * Vec3(w[1], w[2], w[3]);
    w[1] = u.x(), w[2] = u.y(), w[3] = u.z();
  }
  std::array<double, 5> eps_scale2_{};    // Venkatakrishnan: K^3 s_v^2 (times the volume: eps^2)
  std::array<double, 5> scale_{};         // the free stream's s_v (FlowConfig::local_limiter_epsilon)
  std::vector<double> fade_;              // per cell: the reconstruction's fade factor (see kFadeFull)
  std::vector<PrimitiveArray> cell_phi_;  // FlowConfig::cell_limiter: per cell, the limiter's factor (recording)
  // ... and the cells' limited, faded face values, per face side (2 f for the owner's, 2 f + 1
  // for the neighbour's), written by the cell loop that has the increments at hand: the face
  // loop reads them in its own order, one stream (stored per cell, the neighbour's value would
  // be a cache miss a face).
  std::vector<PrimitiveArray> side_w_;
  std::vector<std::array<mesh::Index, 4>> cell_side_;  // per cell and local face: its side's index in side_w_
  void store_cell_limited(mesh::Index c, const PrimitiveArray& phi, const std::array<PrimitiveArray, 4>& delta);
  // The unlimited increments of eq. (9) of cell c on its local face k, all five variables, from
  // the cell's node_mean_ and the node opposite the face.
  PrimitiveArray increments(mesh::Index c, int k) const;
  // Per cell: the mean of its four nodal values, written by prepare() where the face loop or
  // the smooth limiter reconstructs (face scope, a frozen or smooth limiter).
  std::vector<PrimitiveArray> node_mean_;
  // eqs. (10)-(12) (minmod) or Venkatakrishnan's form, for variable v of cell c.
  // local_min: the smallest value of variable v among the cell and the neighbours that bound
  // it (FlowConfig::local_limiter_epsilon; unused for the velocity).
  double limited_increment(double delta, double bound, int v, mesh::Index c, double local_min) const;
  // Venkatakrishnan's eps^2 for variable v of cell c (local_min: as in limited_increment).
  double epsilon2(int v, mesh::Index c, double local_min) const;
  static Vec3 velocity_difference(const PrimitiveArray& w, const PrimitiveArray& minus) {
    return {w[1] - minus[1], w[2] - minus[2], w[3] - minus[3]};
  }
  void limit_cells();  // cell_phi_ and side_w_ from cell_w_ and node_w_
  template <bool kVector, bool kVenkatakrishnan>
  void limit_cells_sharp();                        // limit_cells for one setting (no flag tested inside the loop)
  void limit_cells_smooth();                       // the same with FlowConfig::smooth_limiter's switches
  std::vector<mesh::Index> exact_nodes_;           // nodes on BoundaryKind::Exact faces
  std::vector<PrimitiveArray> exact_node_values_;  // the exterior state there
  enum : char { kSecondOrder = 0, kHeld = 1, kFallback = 2 };
  std::vector<char> first_order_cell_;                 // per cell: kSecondOrder, kHeld or kFallback
  std::vector<mesh::Index> fallback_now_;              // the kFallback cells
  const std::vector<State>* fallback_base_ = nullptr;  // their faces' states
  std::vector<State> source_volume_;                   // S(x_i) V_i, if a source is given
  long first_order_count_ = 0;
  long fallbacks_ = 0;
  parallel::Distribution* distribution_ = nullptr;
  mesh::Index owned_cells_ = 0, computed_cells_ = 0, computed_nodes_ = 0, active_interior_faces_ = 0;
  std::vector<mesh::Index> active_boundary_faces_;  // set_computed_cells (all by default)
  enum class Freeze { Off, Recording, Frozen } freeze_state_ = Freeze::Off;
  mutable std::vector<std::array<float, 5>> phi_;  // per face side (2 f + side)
};

}  // namespace ft::flow
