#pragma once
// A run's options, typed: what the case file says, turned once at the edge (io/case_file.hpp,
// from the key table of io/case_schema.cpp) into numbers, flags and enums. The solver and the
// mesher take these and never read a case file or compare a word; every key's meaning, default
// and range is in that table, beside the member it fills.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

namespace ft {

// The words a case file spells an option's values with, in the order of its enumerators: the
// schema's choices come from here (OptionWords<E>::words), so an enumerator and its word are
// declared side by side.
template <class E>
struct OptionWords;

enum class Body { Capsule, Sphere, Cone };
template <>
struct OptionWords<Body> {
  static constexpr std::array<std::string_view, 3> words{"capsule", "sphere", "cone"};
};
enum class AftClosure { Sphere, Flat };
template <>
struct OptionWords<AftClosure> {
  static constexpr std::array<std::string_view, 2> words{"sphere", "flat"};
};
enum class MeshLevel { Coarse, Medium, Fine, Custom };
template <>
struct OptionWords<MeshLevel> {
  static constexpr std::array<std::string_view, 4> words{"coarse", "medium", "fine", "custom"};
};
enum class MeshGenerator { Cgal, Gmsh };
template <>
struct OptionWords<MeshGenerator> {
  static constexpr std::array<std::string_view, 2> words{"cgal", "gmsh"};
};
// The velocity that makes time nondimensional: the free stream's speed or its speed of sound.
enum class ReferenceVelocity { FreeStream, Sound };
template <>
struct OptionWords<ReferenceVelocity> {
  static constexpr std::array<std::string_view, 2> words{"freestream", "sound"};
};
enum class Flux { VanLeer, VanLeerHaenel, StegerWarming };
template <>
struct OptionWords<Flux> {
  static constexpr std::array<std::string_view, 3> words{"van_leer", "van_leer_haenel", "steger_warming"};
};
enum class LimiterKind { Minmod, Venkatakrishnan, None };
template <>
struct OptionWords<LimiterKind> {
  static constexpr std::array<std::string_view, 3> words{"minmod", "venkatakrishnan", "none"};
};
enum class LimiterEpsilon { FreeStream, Local };
template <>
struct OptionWords<LimiterEpsilon> {
  static constexpr std::array<std::string_view, 2> words{"freestream", "local"};
};
enum class LimiterSwitches { Sharp, Smooth };
template <>
struct OptionWords<LimiterSwitches> {
  static constexpr std::array<std::string_view, 2> words{"sharp", "smooth"};
};
enum class LimiterScope { Face, Cell };
template <>
struct OptionWords<LimiterScope> {
  static constexpr std::array<std::string_view, 2> words{"face", "cell"};
};
enum class VelocityLimiting { BodyAxes, Components, Vector };
template <>
struct OptionWords<VelocityLimiting> {
  static constexpr std::array<std::string_view, 3> words{"body_axes", "components", "vector"};
};
enum class ReconstructedVariables { Primitive, Conserved };
template <>
struct OptionWords<ReconstructedVariables> {
  static constexpr std::array<std::string_view, 2> words{"primitive", "conserved"};
};
enum class NodalWeights { PseudoLaplacian, InverseDistance };
template <>
struct OptionWords<NodalWeights> {
  static constexpr std::array<std::string_view, 2> words{"pseudo_laplacian", "inverse_distance"};
};
enum class SteadySolver { Rk4, LuSgs, Newton };
template <>
struct OptionWords<SteadySolver> {
  static constexpr std::array<std::string_view, 3> words{"rk4", "lu_sgs", "newton"};
};
enum class BodyMotion { Fixed, Free, Prescribed, Trim };
template <>
struct OptionWords<BodyMotion> {
  static constexpr std::array<std::string_view, 4> words{"fixed", "free", "prescribed", "trim"};
};
// dynamics.damping: a number (Value), or a rule that sets it from the modified-Newtonian estimate.
enum class DampingRule { Value, Critical, Optimal };
template <>
struct OptionWords<DampingRule> {
  static constexpr std::array<std::string_view, 3> words{"value", "critical", "optimal"};
};
enum class TimeIntegration { DualTime, Explicit };
template <>
struct OptionWords<TimeIntegration> {
  static constexpr std::array<std::string_view, 2> words{"dual_time", "explicit"};
};
enum class InnerSolverKind { LuSgs, Rk4 };
template <>
struct OptionWords<InnerSolverKind> {
  static constexpr std::array<std::string_view, 2> words{"lu_sgs", "rk4"};
};
enum class InnerLimiter { Frozen, Live, Steady };
template <>
struct OptionWords<InnerLimiter> {
  static constexpr std::array<std::string_view, 3> words{"frozen", "live", "steady"};
};
enum class TrimCriterionKind { Eq13, Band, Fit };
template <>
struct OptionWords<TrimCriterionKind> {
  static constexpr std::array<std::string_view, 3> words{"eq13", "band", "fit"};
};
enum class MeshMotion { Springs, Rigid };
template <>
struct OptionWords<MeshMotion> {
  static constexpr std::array<std::string_view, 2> words{"springs", "rigid"};
};
enum class SpringModelKind { Note, Torsional, Linear };
template <>
struct OptionWords<SpringModelKind> {
  static constexpr std::array<std::string_view, 3> words{"note", "torsional", "linear"};
};
enum class PrescribedShape { Sine, SmoothStart };
template <>
struct OptionWords<PrescribedShape> {
  static constexpr std::array<std::string_view, 2> words{"sine", "smooth_start"};
};
enum class TrimStart { Estimate, Case };
template <>
struct OptionWords<TrimStart> {
  static constexpr std::array<std::string_view, 2> words{"estimate", "case"};
};

// The case file's word for an option's value (messages, output names, the echoed case).
template <class E>
std::string word(E value) {
  return std::string(OptionWords<E>::words[std::size_t(value)]);
}
// The value a word names, or nothing.
template <class E>
std::optional<E> from_word(std::string_view w) {
  const auto& words = OptionWords<E>::words;
  for (std::size_t i = 0; i < words.size(); ++i)
    if (words[i] == w) return E(i);
  return std::nullopt;
}

// Printed as their word (a JSON value takes word() explicitly: nlohmann would write the number).
template <class E, class = decltype(OptionWords<E>::words)>
std::ostream& operator<<(std::ostream& os, E value) {
  return os << OptionWords<E>::words[std::size_t(value)];
}

// The options of one run. Members in the units of the case file (lengths in D, angles in degrees
// where the name says _deg); what each means is its key's text in io/case_schema.cpp.
struct CaseOptions {
  std::string name;
  std::string source;  // the file the case came from ("<string>" when parsed from text): messages name it
  struct Geometry {
    Body body;
    double nose_radius, max_radius, shoulder_radius, cone_half_angle_deg, cone_length;
    AftClosure aft;
    double sphere_radius;
    double sharp_cone_half_angle_deg, sharp_cone_length;
    Eigen::Vector3d center_of_gravity;
  } geometry;
  struct Mesh {
    MeshLevel level;
    double size_scale;       // from the level, or the case's value for level Custom
    std::string file;        // empty: generate
    std::string size_field;  // empty: the size keys (meshgen/size_field.hpp)
    MeshGenerator generator;
    double farfield_radius, wall_size, growth, max_size, farfield_facet_size, surface_tolerance;
    double sliver_bound_deg;
    int odt_iterations;                     // 0: no ODT smoothing
    std::optional<double> outflow_plane_x;  // domain cut at x = this (outflow), if set
    Eigen::Vector3d refine_centre;
    double refine_radius, refine_size;
    double shoulder_edges, shoulder_growth;  // shoulder_edges 0: no shoulder zone
    double shock_band_size, shock_band_growth, shock_nose_radius, shock_band_radius;  // size 0: no band
    double shock_alpha_min_deg, shock_alpha_max_deg;
  } mesh;
  struct Flow {
    double mach, gamma, alpha_deg;
    ReferenceVelocity reference_velocity;
    Flux flux;
    LimiterKind limiter;
    LimiterScope limiter_scope;
    VelocityLimiting velocity_limiting;
    double limiter_k;
    LimiterEpsilon limiter_epsilon;
    LimiterSwitches limiter_switches;
    double density_fade;
    // The additions to the note's scheme, each with its off value (the note's).
    bool energy_fade, face_fallback, positivity_fallback, hold_first_order, vacuum_fix;
    bool wall_velocity_projection, nodal_weight_clipping;
    NodalWeights nodal_weights;
    ReconstructedVariables reconstructed_variables;
    int order;
    double cfl;
  } flow;
  struct Steady {
    long max_iterations;
    double residual_orders;
    long cm_window;
    double cm_tolerance;
    long history_every;
    long first_order_iterations;
    long freeze_limiter_after;
    long release_held_after;
    SteadySolver solver;
    double cfl;                                    // 0: flow.cfl for rk4, 10 for lu_sgs
    int lu_sgs_blocks;                             // blocks of cells that sweep on their own (time/lu_sgs.hpp)
    std::string start_from;                        // empty: solve the steady start
    double newton_after_orders, linear_tolerance;  // SteadySolver::Newton: run/newton_krylov.hpp
    int linear_iterations;
  } steady;
  struct Dynamics {
    BodyMotion mode;
    double inertia, damping;  // damping: the value, or 0 until its rule sets it
    DampingRule damping_rule;
    TimeIntegration time_integration;
    double time_step;
    int inner_iterations;
    double inner_cfl;  // CFL number of the pseudo-time iterations (0: the solver's default)
    double inner_orders;
    InnerLimiter inner_limiter;
    InnerSolverKind inner_solver;
    int lu_sgs_blocks;  // as steady.lu_sgs_blocks, for the pseudo-time iterations
    int trim_window;
    double trim_rate_tol, trim_cm_tol;
    TrimCriterionKind trim_criterion;
    double trim_band_time, trim_band_deg;
    double trim_fit_time, trim_fit_deg;
    int limit_cycle_periods;  // 0: no limit-cycle stop
    double limit_cycle_amplitude_tol, limit_cycle_mean_tol_deg;
    MeshMotion mesh_motion;
    SpringModelKind spring_model;
    int spring_iterations, stiffness_interval;
    double rigid_core_radius;  // springs: nodes this near the centre of gravity turn with the body
    long max_steps, history_every, fields_every, checkpoint_every;
    double prescribed_amplitude_deg, prescribed_omega;
    PrescribedShape prescribed_shape;
  } dynamics;
  struct Trim {  // dynamics.mode trim (run/trim_driver.hpp)
    TrimStart start;
    std::optional<double> slope_per_rad;
    double orders_per_update, relaxation, alpha_tol_deg, secant_min_deg;
  } trim;
  struct Output {
    std::string dir;
  } output;
};

}  // namespace ft
