// Frame invariance of the discrete scheme: the same steady flow computed in two frames,
//   (a) the stream turned by alpha on the unturned capsule mesh (how a sweep computes it), and
//   (b) the stream at 0 deg on the mesh turned rigidly by alpha about the centre of gravity (how a
//       free run sees the same angle: motion/rigid_motion.hpp),
// must be one flow: Cm (the same in both frames) and every cell's density, pressure and velocity
// (b's turned back into a's frame; the cells keep their numbers under the turn) agree to round-off.
// Euler's equations commute with a rotation; a scheme commutes with it only if every choice it
// makes (reconstruction, limiter, fades, fallbacks, boundary fluxes) uses lengths, projections on
// face normals and scalars, never Cartesian components. The velocity limited component by
// component (the note's eqs. 10-12 applied to u, v, w) does not: limiting u and w separately clips
// a different increment in each frame. Limited in the body's axes (flow.velocity_limiting
// "body_axes", the default), which turn with the body, or as one vector ("vector"), it does. The
// check runs the note case 3's flow keys with the default, which must agree within the
// tolerances, with "vector" (reported beside it), and with the mesh's Cartesian components
// ("components") as the negative control, which must not: a check that cannot tell them apart
// proves nothing.
// Both frames run the same iterations (the case's steady solver and keys, the limiter live, from
// the free stream), so their states are compared after the same history whether or not the
// residual has reached machine level; the residual drop of each run is reported beside them.
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "case_geometry.hpp"
#include "io/case_file.hpp"
#include "motion/rigid_motion.hpp"
#include "run/steady.hpp"
#include "verification.hpp"

namespace ft::verify {

namespace {
constexpr double kDeg = M_PI / 180.0;
constexpr long kIterations = 3000;  // the steady iterations of each frame (--steps)

struct FrameDifference {
  double cm_a = 0, cm_b = 0;
  double orders_a = 0, orders_b = 0;
  long iterations_a = 0, iterations_b = 0;
  double field = 0;              // the largest of the three relative differences below
  double rho = 0, p = 0, u = 0;  // max over cells |b - a| / max over cells |a|
  long worst_cell = 0;
  double seconds = 0;
};

// The two frames' steady solutions for one case, and how far apart they are.
FrameDifference compare_frames(const io::Case& c, const mesh::TetMesh& m0) {
  const double alpha = c.flow.alpha_deg, theta = alpha * kDeg;
  FrameDifference d;
  // (a) the stream turned.
  flow::Residual residual_a(m0, run::flow_config_from_case(c));
  std::vector<flow::State> qa(size_t(m0.n_cells()), residual_a.config().free_stream.state());
  const run::SteadyResult ra = run::solve_steady(residual_a, qa, c);
  // (b) the mesh turned, the stream at 0 deg.
  io::Case cb = c;
  cb.flow.alpha_deg = 0.0;
  mesh::TetMesh mb = m0;
  motion::pitch_all(m0.x, c.geometry.center_of_gravity, theta, mb.x);
  mb.update_geometry();
  flow::Residual residual_b(mb, run::flow_config_from_case(cb));
  residual_b.set_body_rotation(motion::pitch_rotation(theta));  // the body turned, as in a free run
  std::vector<flow::State> qb(size_t(mb.n_cells()), residual_b.config().free_stream.state());
  const run::SteadyResult rb = run::solve_steady(residual_b, qb, cb);
  d.cm_a = ra.loads.cm, d.cm_b = rb.loads.cm;
  d.orders_a = ra.residual_drop_orders, d.orders_b = rb.residual_drop_orders;
  d.iterations_a = ra.iterations, d.iterations_b = rb.iterations;
  d.seconds = ra.seconds + rb.seconds;
  // b's states in a's frame: b's mesh is a's turned by R, so u_a = R^T u_b.
  motion::turn_momentum(qb, motion::pitch_rotation(theta).transpose());
  const flow::Gas& gas = residual_a.config().gas;
  double max_rho = 0, max_p = 0, max_u = 0, d_rho = 0, d_p = 0, d_u = 0, worst = -1;
  for (mesh::Index k = 0; k < m0.n_cells(); ++k) {
    const flow::Primitive a = gas.primitive(qa[k]), b = gas.primitive(qb[k]);
    max_rho = std::max(max_rho, std::abs(a.rho)), max_p = std::max(max_p, std::abs(a.p)),
    max_u = std::max(max_u, a.u.norm());
    d_rho = std::max(d_rho, std::abs(b.rho - a.rho)), d_p = std::max(d_p, std::abs(b.p - a.p)),
    d_u = std::max(d_u, (b.u - a.u).norm());
    const double here = std::max({std::abs(b.rho - a.rho), std::abs(b.p - a.p), (b.u - a.u).norm()});
    if (here > worst) worst = here, d.worst_cell = k;
  }
  d.rho = d_rho / max_rho, d.p = d_p / max_p, d.u = d_u / max_u;
  d.field = std::max({d.rho, d.p, d.u});
  return d;
}
}  // namespace

nlohmann::ordered_json frame_invariance(const Options& opt) {
  const std::string level = opt.level.empty() ? "coarse" : opt.level;
  const double alpha = 24.0, tol_cm = 1e-9, tol_field = 1e-8;
  const std::string case_path = validation_case("note_case3.json");
  const nlohmann::json note_case3 = validation_case_json("note_case3.json");
  auto make_case = [&](const std::string& velocity_limiting) {
    nlohmann::json j = note_case3;
    // Converged: 12 orders, or Cm within a tenth of the tolerance over steady.cm_window iterations.
    // The limiter live (a frozen one is part of the history of the iterations, not of the scheme).
    nlohmann::json steady = {{"residual_orders", 12}, {"cm_tolerance", 0.1 * tol_cm}, {"freeze_limiter_after", 0}};
    steady["max_iterations"] = opt.steps > 0 ? opt.steps : kIterations;
    j.merge_patch({{"name", "frame_invariance_" + velocity_limiting},
                   {"mesh", {{"level", level}}},
                   {"flow", {{"alpha_deg", alpha}, {"velocity_limiting", velocity_limiting}}},
                   {"dynamics", {{"mode", "fixed"}}},
                   {"steady", steady}});
    return io::parse_case(j.dump(), case_path + " (frame invariance, " + level + " capsule, velocity limited as " +
                                        velocity_limiting + ")");
  };
  const io::Case c0 = make_case("body_axes");
  const mesh::TetMesh m0 = mesh::TetMesh::build(meshgen::generate_mesh(c0), "capsule " + level);
  std::cout << "frame invariance: " << level << " capsule mesh (" << m0.n_cells() << " cells), note case 3's flow at "
            << alpha << " deg: (a) the stream turned, (b) the mesh turned rigidly about the centre of gravity; "
            << word(c0.steady.solver) << ", at most " << c0.steady.max_iterations
            << " iterations from the free stream\n";
  nlohmann::ordered_json out{{"name", "frame-invariance"}, {"level", level},         {"cells", m0.n_cells()},
                             {"alpha_deg", alpha},         {"tolerance_cm", tol_cm}, {"tolerance_field", tol_field}};
  bool invariant[3] = {false, false, false};
  int k = 0;
  for (const std::string limiting : {"body_axes", "vector", "components"}) {
    const FrameDifference d = compare_frames(make_case(limiting), m0);
    const double d_cm = std::abs(d.cm_b - d.cm_a);
    invariant[k++] = d_cm <= tol_cm && d.field <= tol_field;
    const auto& x = m0.cell_centroid[d.worst_cell];
    std::cout << std::setprecision(12) << "  velocity limited as " << limiting << ": Cm (a) " << d.cm_a << ", (b) "
              << d.cm_b << std::setprecision(3) << ", |difference| " << d_cm << " (<= " << tol_cm << ")\n"
              << "    fields, relative: density " << d.rho << ", pressure " << d.p << ", velocity " << d.u
              << " (<= " << tol_field << "); largest in cell " << d.worst_cell << " at (" << x.x() << ", " << x.y()
              << ", " << x.z() << ")\n    residual down " << std::setprecision(4) << d.orders_a << " / " << d.orders_b
              << " orders in " << d.iterations_a << " / " << d.iterations_b << " iterations, " << d.seconds << " s\n"
              << std::flush;
    out[limiting] = {{"cm_stream_turned", d.cm_a},
                     {"cm_mesh_turned", d.cm_b},
                     {"cm_difference", d_cm},
                     {"field_difference", d.field},
                     {"density_difference", d.rho},
                     {"pressure_difference", d.p},
                     {"velocity_difference", d.u},
                     {"worst_cell", d.worst_cell},
                     {"residual_drop_orders", {d.orders_a, d.orders_b}},
                     {"iterations", {d.iterations_a, d.iterations_b}},
                     {"invariant", invariant[k - 1]},
                     {"seconds", d.seconds}};
  }
  // Passed: the default is invariant and the negative control is caught ("vector" is reported).
  const bool passed = invariant[0] && !invariant[2];
  out["criterion"] = "the velocity limited in the body's axes: |dCm| <= " + criterion_number(tol_cm) +
                     " and fields within " + criterion_number(tol_field) +
                     " between the turned stream and the turned mesh; the mesh's components (negative control) "
                     "outside (measured: dCm and field difference, body axes then components)";
  out["measured"] = {out["body_axes"]["cm_difference"], out["body_axes"]["field_difference"],
                     out["components"]["cm_difference"], out["components"]["field_difference"]};
  out["passed"] = passed;
  std::cout << "  " << (passed ? "PASSED" : "FAILED")
            << (invariant[0] ? "" : ": the velocity limited in the body's axes differs between the frames")
            << (invariant[2] ? ": the negative control (components) agrees between the frames, so the check cannot tell"
                             : "")
            << "\n";
  return out;
}

}  // namespace ft::verify
