// Each addition to the note's scheme has an off value (flow::FlowConfig; case keys flow.energy_fade,
// flow.face_fallback, flow.positivity_fallback, flow.hold_first_order, flow.vacuum_fix,
// flow.wall_velocity_projection, flow.nodal_weight_clipping): off, the operator is the note's where
// the addition would act, and on, it acts there (the negative control of each test).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <random>

#include "flow/residual.hpp"
#include "io/case_file.hpp"
#include "io/case_schema.hpp"
#include "mesh/box_mesh.hpp"
#include "residual_fixtures.hpp"
#include "time/runge_kutta.hpp"

using namespace ft;

namespace {

flow::FlowConfig second_order_far_field() {
  flow::FlowConfig c;
  c.free_stream = {4.0, 0.0, ReferenceVelocity::FreeStream, c.gas};
  c.boundary = {flow::BoundaryKind::FarField, flow::BoundaryKind::FarField, flow::BoundaryKind::FarField};
  c.order = 2;
  return c;
}

// A gas at rest whose density and pressure vary over four decades below the free stream's, cell
// to cell: with the free stream's epsilon Venkatakrishnan's limiter lets faces reconstruct a
// negative density or pressure (tests/test_residual.cpp, Limiter.LocalEpsilon...).
std::vector<flow::State> near_vacuum_noise(const mesh::TetMesh& m, const flow::FlowConfig& c) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> decades(-4.0, 0.0);
  std::vector<flow::State> q(size_t(m.n_cells()));
  for (auto& s : q) {
    flow::Primitive w = c.free_stream.primitive();
    w.u = mesh::Vec3::Zero();
    w.rho *= std::pow(10.0, decades(rng));
    w.p *= std::pow(10.0, decades(rng));
    s = c.gas.conserved(w);
  }
  return q;
}
}  // namespace

TEST(NoteSwitches, EnergyFadeOffKeepsSecondOrderInAFastColdStream) {
  // A linear density field ten times faster than the free stream: its internal-energy fraction is
  // below the fade's lower bound everywhere, so the fade gives the first-order residual; off, the
  // residual is second order.
  const mesh::TetMesh m = perturbed_box();
  flow::FlowConfig first = second_order_far_field(), faded = first, note = first;
  first.order = 1;
  note.energy_fade = false;
  std::vector<flow::State> q(size_t(m.n_cells()));
  for (mesh::Index c = 0; c < m.n_cells(); ++c) {
    flow::Primitive w = first.free_stream.primitive();
    w.rho = 1.0 + 0.3 * m.cell_centroid[c].x();
    w.u *= 10.0;
    q[c] = first.gas.conserved(w);
  }
  flow::Residual r1(m, first), rf(m, faded), rn(m, note);
  std::vector<flow::State> a(q.size()), b(q.size()), n(q.size());
  r1.evaluate(q, {}, a);
  rf.evaluate(q, {}, b);
  rn.evaluate(q, {}, n);
  EXPECT_LT(largest_difference(a, b), 1e-12);
  EXPECT_GT(largest_difference(a, n), 1e-3);
}

TEST(NoteSwitches, FaceFallbackOffHandsTheNonPhysicalFaceStatesToTheFlux) {
  const mesh::TetMesh m = perturbed_box();
  flow::FlowConfig on = second_order_far_field();
  on.limiter = flow::Limiter::Venkatakrishnan;
  flow::FlowConfig off = on;
  off.face_fallback = false;
  const auto q = near_vacuum_noise(m, on);
  flow::Residual r_on(m, on), r_off(m, off);
  std::vector<flow::State> a(q.size()), b(q.size());
  r_on.evaluate(q, {}, a);
  r_off.evaluate(q, {}, b);
  long not_finite_on = 0, not_finite_off = 0;
  for (size_t c = 0; c < q.size(); ++c)
    for (int k = 0; k < 5; ++k) not_finite_on += !std::isfinite(a[c][k]), not_finite_off += !std::isfinite(b[c][k]);
  std::cout << "faces at first order: " << r_on.fallback_faces() << " (fallback on), " << r_off.fallback_faces()
            << " (off); residual components not finite: " << not_finite_on << ", " << not_finite_off << "\n";
  EXPECT_GT(r_on.fallback_faces(), 0);
  EXPECT_EQ(not_finite_on, 0);
  EXPECT_EQ(r_off.fallback_faces(), 0);
  EXPECT_GT(not_finite_off, 0);  // the sound speed of a negative pressure
}

TEST(NoteSwitches, WithoutFallbackAndVacuumFixANonPhysicalStageStopsTheStep) {
  // Local steps five times the stable ones on the near-vacuum noise at first order: some cells'
  // updates leave the admissible set. With the fallback (and its halving of the local steps) and
  // the vacuum fix the step ends admissible; with neither it throws, naming a cell, and leaves q
  // at the step's start.
  const mesh::TetMesh m = perturbed_box();
  flow::FlowConfig on = second_order_far_field();
  on.order = 1;
  flow::FlowConfig off = on;
  off.positivity_fallback = false;
  off.vacuum_fix = false;
  const auto q0 = near_vacuum_noise(m, on);
  for (bool note : {false, true}) {
    flow::Residual r(m, note ? off : on);
    timestep::RungeKutta4 rk(r);
    std::vector<double> lambda(q0.size()), dt(q0.size());
    timestep::time_steps(r, q0, 5.0, true, lambda, dt);
    std::vector<flow::State> q = q0;
    if (!note) {
      EXPECT_NO_THROW(rk.step(q, dt, 0, true));
      for (const auto& s : q) EXPECT_TRUE(on.gas.admissible(s));
      continue;
    }
    try {
      rk.step(q, dt, 0, true);
      ADD_FAILURE() << "a non-physical update passed without the fallback";
    } catch (const timestep::NonPhysicalState& e) {
      std::cout << e.what() << "\n";
      EXPECT_GE(e.cell, 0);
      EXPECT_LT(e.cell, m.n_cells());
      EXPECT_EQ(largest_difference(q, q0), 0.0);
    }
  }
}

TEST(NoteSwitches, CellsThatFellBackReturnToSecondOrderWithoutHolding) {
  const mesh::TetMesh m = perturbed_box();
  flow::FlowConfig hold = second_order_far_field();
  hold.limiter = flow::Limiter::Minmod;
  flow::FlowConfig note = hold;
  note.hold_first_order = false;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> noise(-0.1, 0.1);
  std::vector<flow::State> q(size_t(m.n_cells()));
  for (auto& s : q) {
    flow::Primitive w = hold.free_stream.primitive();
    w.rho *= 1.0 + noise(rng);
    s = hold.gas.conserved(w);
  }
  flow::Residual fresh(m, note), held(m, hold), released(m, note);
  std::vector<flow::State> r_fresh(q.size()), r_held(q.size()), r_released(q.size());
  fresh.evaluate(q, {}, r_fresh);
  for (flow::Residual* r : {&held, &released}) {
    r->set_fallback_cells({0, 5, 17}, q);
    r->end_fallback_step();
  }
  EXPECT_EQ(held.first_order_cells(), 3);
  EXPECT_EQ(released.first_order_cells(), 0);
  held.evaluate(q, {}, r_held);
  released.evaluate(q, {}, r_released);
  EXPECT_GT(largest_difference(r_fresh, r_held), 1e-6);
  EXPECT_EQ(largest_difference(r_fresh, r_released), 0.0);
}

TEST(NoteSwitches, UnclippedPseudoLaplacianWeightsAreExactForLinearFieldsAtEveryInteriorNode) {
  const mesh::TetMesh m = perturbed_box();
  flow::NodalAverage clipped(m, -1), unclipped(m, -1, flow::NodalAverage::Weights::PseudoLaplacian, false);
  const mesh::Vec3 a(0.7, -1.3, 2.1);
  std::vector<flow::PrimitiveArray> cell(size_t(m.n_cells())), node_clipped(m.x.size()), node_unclipped(m.x.size());
  for (mesh::Index c = 0; c < m.n_cells(); ++c) cell[c] = {1.0 + a.dot(m.cell_centroid[c]), 0, 0, 0, 1};
  clipped.evaluate(cell, node_clipped);
  unclipped.evaluate(cell, node_unclipped);
  double err_clipped = 0, err_unclipped = 0;
  for (mesh::Index n = 0; n < m.n_nodes(); ++n) {
    if (m.node_cell_offset[n + 1] - m.node_cell_offset[n] < 4) continue;  // inverse distance there
    const mesh::Vec3& p = m.x[n];
    if (p.minCoeff() < 1e-9 || p.maxCoeff() > 1.0 - 1e-9) continue;  // boundary nodes: one-sided
    const double exact = 1.0 + a.dot(p);
    err_clipped = std::max(err_clipped, std::abs(node_clipped[n][0] - exact));
    err_unclipped = std::max(err_unclipped, std::abs(node_unclipped[n][0] - exact));
  }
  std::cout << "nodes with clipped weights: " << clipped.clipped_nodes() << "; interior error clipped " << err_clipped
            << ", unclipped " << err_unclipped << "\n";
  EXPECT_GT(clipped.clipped_nodes(), 0);
  EXPECT_GT(err_clipped, 1e-6);
  EXPECT_LT(err_unclipped, 1e-10);
}

TEST(NoteSwitches, WithoutTheWallProjectionAUniformStreamIntoAWallIsReconstructedUniform) {
  // A uniform stream through the slip wall at x = 0: projected, the wall nodes lose their normal
  // velocity and the second-order residual differs from the first-order one next to the wall;
  // without the projection the field's nodal values are uniform and the two residuals agree
  // (unlimited: a limiter would clip the increments of a uniform field's cells to nothing).
  const mesh::TetMesh m = perturbed_box();
  flow::FlowConfig first = second_order_far_field();
  first.boundary[mesh::kBody] = flow::BoundaryKind::SlipWall;
  first.limiter = flow::Limiter::None;
  first.order = 1;
  flow::FlowConfig projected = first, note = first;
  projected.order = note.order = 2;
  note.wall_velocity_projection = false;
  const std::vector<flow::State> q(size_t(m.n_cells()), first.free_stream.state());
  flow::Residual r1(m, first), rp(m, projected), rn(m, note);
  std::vector<flow::State> a(q.size()), b(q.size()), n(q.size());
  r1.evaluate(q, {}, a);
  rp.evaluate(q, {}, b);
  rn.evaluate(q, {}, n);
  EXPECT_GT(largest_difference(a, b), 1e-3);
  EXPECT_LT(largest_difference(a, n), 1e-12);
}

TEST(NoteSwitches, ConservedReconstructionIsAnotherSecondOrderScheme) {
  // The note's conserved variables reconstructed: a uniform stream gives the first-order residual
  // (every increment vanishes), and a varying field a finite residual other than the primitive
  // variables' (the negative control: the switch is live). Its rotation invariance is
  // Limiter.VelocityLimitingCommutesWithARotation's.
  const mesh::TetMesh m = perturbed_box();
  flow::FlowConfig first = second_order_far_field();
  first.boundary[mesh::kBody] = flow::BoundaryKind::SlipWall;
  first.order = 1;
  flow::FlowConfig primitive = first, conserved = first;
  primitive.order = conserved.order = 2;
  primitive.limiter = conserved.limiter = flow::Limiter::Minmod;
  conserved.conserved_reconstruction = true;
  flow::FlowConfig wall_free = conserved;
  wall_free.boundary[mesh::kBody] = flow::BoundaryKind::FarField;
  const std::vector<flow::State> uniform(size_t(m.n_cells()), first.free_stream.state());
  flow::FlowConfig first_far = first;
  first_far.boundary[mesh::kBody] = flow::BoundaryKind::FarField;
  flow::Residual r1(m, first_far), rc(m, wall_free);
  std::vector<flow::State> a(uniform.size()), b(uniform.size()), c(uniform.size());
  r1.evaluate(uniform, {}, a);
  rc.evaluate(uniform, {}, b);
  EXPECT_LT(largest_difference(a, b), 1e-13);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> noise(-0.2, 0.2);
  std::vector<flow::State> q(uniform.size());
  for (auto& s : q) {
    flow::Primitive w = first.free_stream.primitive();
    w.rho *= 1.0 + noise(rng);
    w.u *= 1.0 + noise(rng);
    w.p *= 1.0 + noise(rng);
    s = first.gas.conserved(w);
  }
  flow::Residual rp(m, primitive), rq(m, conserved);
  rp.evaluate(q, {}, b);
  rq.evaluate(q, {}, c);
  EXPECT_GT(largest_difference(b, c), 1e-4);
  for (const auto& s : c)
    for (double v : s) EXPECT_TRUE(std::isfinite(v));
}

TEST(NoteSwitches, NoteMethodCasesHoldEveryValueTheNoteFixes) {
  // cases/note_method_case*.json against the schema's note values (freetrim schema --note), and
  // their damping and inertia against the note's five cases.
  const nlohmann::ordered_json note = io::note_settings();
  ASSERT_TRUE(note.contains("flow"));
  const double damping[5] = {0.01, 0.02, 0.03, 0.05, 0.03}, inertia[5] = {0.1, 0.1, 0.1, 0.1, 0.05};
  for (int i = 0; i < 5; ++i) {
    const std::string file = FREETRIM_SOURCE_DIR "/cases/note_method_case" + std::to_string(i + 1) + ".json";
    const io::Case c = io::load_case(file);
    for (const auto& [section, keys] : note.items())
      for (const auto& [key, value] : keys.items())
        EXPECT_EQ(c.resolved[section][key], value) << file << ": " << section << "." << key;
    EXPECT_EQ(c.resolved["dynamics"]["damping"], damping[i]) << file;
    EXPECT_EQ(c.resolved["dynamics"]["inertia"], inertia[i]) << file;
  }
}
