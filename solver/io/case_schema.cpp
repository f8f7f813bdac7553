#include "case_schema.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace ft::io {

namespace {
using J = nlohmann::ordered_json;
using C = CaseOptions;

// The member a key fills: a section's member (at(&C::flow, &C::Flow::mach)) or a top-level one.
template <class Section, class T>
struct SectionMember {
  Section C::*section;
  T Section::*member;
  T& operator()(C& c) const { return (c.*section).*member; }
  const T& operator()(const C& c) const { return (c.*section).*member; }
};
template <class T>
struct TopMember {
  T C::*member;
  T& operator()(C& c) const { return c.*member; }
  const T& operator()(const C& c) const { return c.*member; }
};
template <class Section, class T>
SectionMember<Section, T> at(Section C::*section, T Section::*member) {
  return {section, member};
}
template <class T>
TopMember<T> at(T C::*member) {
  return {member};
}

// The value of a checked key (case_file.cpp's check_value) into its member, and back. An
// optional string's null is the empty string.
template <class T>
void from_value(const J& v, T& x) {
  if constexpr (std::is_enum_v<T>)
    x = *from_word<T>(v.get<std::string>());
  else if constexpr (std::is_same_v<T, Eigen::Vector3d>)
    x = {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
  else if constexpr (std::is_same_v<T, std::optional<double>>)
    x = v.is_null() ? std::nullopt : std::optional<double>(v.get<double>());
  else if constexpr (std::is_same_v<T, std::string>)
    x = v.is_null() ? std::string() : v.get<std::string>();
  else
    x = v.get<T>();
}
template <class T>
J to_value(const T& x, KeyType type) {
  if constexpr (std::is_enum_v<T>)
    return word(x);
  else if constexpr (std::is_same_v<T, Eigen::Vector3d>)
    return J::array({x.x(), x.y(), x.z()});
  else if constexpr (std::is_same_v<T, std::optional<double>>)
    return x ? J(*x) : J();
  else if constexpr (std::is_same_v<T, std::string>)
    return x.empty() && type == KeyType::OptionalString ? J() : J(x);
  else
    return x;
}

template <class Member>
SchemaKey bound(std::string path, KeyType type, Member m, std::string doc) {
  SchemaKey k;
  k.path = std::move(path);
  k.type = type;
  k.doc = std::move(doc);
  k.read = [m](const J& v, C& c) { from_value(v, m(c)); };
  k.write = [m, type](const C& c) { return to_value(m(c), type); };
  return k;
}

template <class Member>
SchemaKey num(std::string path, Member m, double def, double lo, double hi, std::string doc,
              bool lo_exclusive = false) {
  SchemaKey k = bound(std::move(path), KeyType::Number, m, std::move(doc));
  k.default_value = def;
  k.min = lo;
  k.max = hi;
  k.min_exclusive = lo_exclusive;
  return k;
}
template <class Member>
SchemaKey integer(std::string path, Member m, long def, long lo, long hi, std::string doc) {
  SchemaKey k = bound(std::move(path), KeyType::Integer, m, std::move(doc));
  k.default_value = def;
  k.min = double(lo);
  k.max = double(hi);
  return k;
}
// A choice among the words of the member's enum (OptionWords); def "": the key must be given.
template <class Member>
SchemaKey choice(std::string path, Member m, std::string def, std::string doc) {
  using E = std::decay_t<decltype(m(std::declval<C&>()))>;
  SchemaKey k = bound(std::move(path), KeyType::Choice, m, std::move(doc));
  for (std::string_view w : OptionWords<E>::words) k.choices.emplace_back(w);
  if (!def.empty() && !from_word<E>(def)) throw std::logic_error(k.path + ": default '" + def + "' is not a choice");
  k.default_value = def.empty() ? J() : J(def);
  k.required = def.empty();
  return k;
}
template <class Member>
SchemaKey text(std::string path, Member m, std::string def, std::string doc) {
  SchemaKey k = bound(std::move(path), KeyType::String, m, std::move(doc));
  k.default_value = def;
  return k;
}
template <class Member>
SchemaKey optional_num(std::string path, Member m, double lo, double hi, std::string doc) {
  SchemaKey k = num(std::move(path), m, 0.0, lo, hi, std::move(doc));
  k.type = KeyType::OptionalNumber;
  k.default_value = nullptr;
  return k;
}
template <class Member>
SchemaKey optional_text(std::string path, Member m, std::string doc) {
  SchemaKey k = bound(std::move(path), KeyType::OptionalString, m, std::move(doc));
  k.default_value = nullptr;
  return k;
}
template <class Member>
SchemaKey boolean(std::string path, Member m, bool def, std::string doc) {
  SchemaKey k = bound(std::move(path), KeyType::Bool, m, std::move(doc));
  k.default_value = def;
  return k;
}
template <class Member>
SchemaKey vec3(std::string path, Member m, J def, std::string doc) {
  SchemaKey k = bound(std::move(path), KeyType::Vec3, m, std::move(doc));
  k.default_value = std::move(def);
  return k;
}
// dynamics.damping: a number, or the word of a rule (DampingRule other than Value) that sets the
// number later (meshgen/newtonian.hpp).
SchemaKey damping(std::string path, double def, double lo, double hi, std::string doc) {
  SchemaKey k;
  k.path = std::move(path);
  k.type = KeyType::NumberOrChoice;
  k.default_value = def;
  k.min = lo;
  k.max = hi;
  for (std::string_view w : OptionWords<DampingRule>::words)
    if (w != word(DampingRule::Value)) k.choices.emplace_back(w);
  k.doc = std::move(doc);
  k.read = [](const J& v, C& c) {
    c.dynamics.damping_rule = v.is_string() ? *from_word<DampingRule>(v.get<std::string>()) : DampingRule::Value;
    c.dynamics.damping = v.is_number() ? v.get<double>() : 0.0;
  };
  k.write = [](const C& c) {
    return c.dynamics.damping_rule == DampingRule::Value ? J(c.dynamics.damping) : J(word(c.dynamics.damping_rule));
  };
  return k;
}
// The key's value in the note's method (SchemaKey::note_value).
SchemaKey note(SchemaKey k, J value) {
  k.note_value = std::move(value);
  return k;
}

constexpr bool kExclusive = true;

std::vector<SchemaKey> build() {
  // Lengths in reference lengths D (maximum diameter), angles in degrees; capsule values
  // from docs/reference/capsule.md (Hirschel & Weiland 2009).
  return {
      text("name", at(&C::name), "", "Case name; default: the case file's name without extension"),
      choice("geometry.body", at(&C::geometry, &C::Geometry::body), "capsule", "Body to mesh"),
      num("geometry.capsule.nose_radius", at(&C::geometry, &C::Geometry::nose_radius), 1.20002, 0, 100,
          "Heat-shield sphere radius Rn [D]", kExclusive),
      num("geometry.capsule.max_radius", at(&C::geometry, &C::Geometry::max_radius), 0.50005, 0, 100,
          "Maximum radius Rmax [D]", kExclusive),
      num("geometry.capsule.shoulder_radius", at(&C::geometry, &C::Geometry::shoulder_radius), 0.05011, 0, 100,
          "Shoulder torus radius rs [D]", kExclusive),
      num("geometry.capsule.cone_half_angle_deg", at(&C::geometry, &C::Geometry::cone_half_angle_deg), 33.0, 0, 90,
          "Afterbody cone half-angle [deg]", kExclusive),
      num("geometry.capsule.cone_length", at(&C::geometry, &C::Geometry::cone_length), 0.68055, 0, 100,
          "Afterbody cone axial length [D]", kExclusive),
      choice("geometry.capsule.aft", at(&C::geometry, &C::Geometry::aft), "sphere",
             "Aft closure: sphere tangent to the cone, or a flat disc"),
      num("geometry.sphere.radius", at(&C::geometry, &C::Geometry::sphere_radius), 0.5, 0, 100, "Sphere radius [D]",
          kExclusive),
      num("geometry.cone.half_angle_deg", at(&C::geometry, &C::Geometry::sharp_cone_half_angle_deg), 15.0, 0, 90,
          "Sharp cone half-angle [deg]", kExclusive),
      num("geometry.cone.length", at(&C::geometry, &C::Geometry::sharp_cone_length), 1.0, 0, 100,
          "Sharp cone axial length [D]", kExclusive),
      vec3("geometry.center_of_gravity", at(&C::geometry, &C::Geometry::center_of_gravity),
           J::array({0.26502, 0.0, -0.03500}),
           "Centre of gravity in body axes (x aft from the apex, z in the pitch plane) [D]"),

      choice("mesh.level", at(&C::mesh, &C::Mesh::level), "medium",
             "Mesh level; each level about doubles the cell count of the one before"),
      num("mesh.size_scale", at(&C::mesh, &C::Mesh::size_scale), 1.0, 0.05, 20,
          "Size factor for level 'custom' (named levels set it)"),
      optional_text("mesh.file", at(&C::mesh, &C::Mesh::file),
                    "Use this mesh (.ftm, .vtu or Gmsh .msh) instead of meshing"),
      optional_text("mesh.size_field", at(&C::mesh, &C::Mesh::size_field),
                    "A size field written by `freetrim adapt` (size_field.bin): the cell sizes come from it "
                    "instead of the size keys (the surface tolerance and far-field facet size still apply); "
                    "relative to the case file's folder"),
      choice("mesh.generator", at(&C::mesh, &C::Mesh::generator), "cgal",
             "Mesh generator: CGAL Mesh_3, or the Gmsh library (OpenCASCADE geometry, Delaunay "
             "tetrahedra, read back through its .msh file) with the same size keys as edge lengths"),
      num("mesh.farfield_radius", at(&C::mesh, &C::Mesh::farfield_radius), 5.0, 1.5, 100,
          "Far-field sphere radius, centred at the centre of gravity [D]"),
      // Sizes are CGAL Mesh_3 bounds (facet surface-ball and cell circumradius); edges come out
      // about 1.5 times longer. All scale with mesh.size_scale.
      num("mesh.wall_size", at(&C::mesh, &C::Mesh::wall_size), 0.028, 1e-4, 10, "Mesh size at the body at scale 1 [D]",
          kExclusive),
      num("mesh.growth", at(&C::mesh, &C::Mesh::growth), 0.17, 0, 5,
          "Growth of the mesh size per unit distance from the body"),
      num("mesh.max_size", at(&C::mesh, &C::Mesh::max_size), 0.5, 1e-3, 50, "Largest mesh size at scale 1 [D]",
          kExclusive),
      num("mesh.farfield_facet_size", at(&C::mesh, &C::Mesh::farfield_facet_size), 0.3, 1e-3, 50,
          "Facet size on the far-field sphere at scale 1 (bounds the volume the flat facets cut "
          "off the sphere) [D]",
          kExclusive),
      num("mesh.surface_tolerance", at(&C::mesh, &C::Mesh::surface_tolerance), 0.0015, 1e-6, 1,
          "Largest facet-to-surface distance on the body at scale 1 [D]", kExclusive),
      vec3("mesh.refine_centre", at(&C::mesh, &C::Mesh::refine_centre), J::array({0.0, 0.0, 0.0}),
           "Centre of a ball of local refinement [D]"),
      num("mesh.refine_radius", at(&C::mesh, &C::Mesh::refine_radius), 0.0, 0, 100,
          "Radius of the refinement ball (0: none) [D]"),
      num("mesh.refine_size", at(&C::mesh, &C::Mesh::refine_size), 0.01, 1e-4, 10,
          "Mesh size inside the refinement ball at scale 1 [D]", kExclusive),
      // Refinement that follows the flow of a capsule near trim (meshgen/sizing.hpp): the shoulder,
      // where the windward sonic line sits, and a band on the bow shock.
      num("mesh.shoulder_edges", at(&C::mesh, &C::Mesh::shoulder_edges), 0.0, 0, 1000,
          "Capsule: edges along the shoulder arc's meridian at scale 1, more on finer levels "
          "(the count divides by mesh.size_scale); 0: the wall size alone"),
      num("mesh.shoulder_growth", at(&C::mesh, &C::Mesh::shoulder_growth), 0.25, 0.05, 5,
          "Growth of the mesh size per unit distance from the shoulder"),
      num("mesh.shock_band_size", at(&C::mesh, &C::Mesh::shock_band_size), 0.0, 0, 10,
          "Mesh size on the bow shock at scale 1 (Billig's correlation, meshgen/bow_shock.hpp); 0: no band [D]"),
      num("mesh.shock_band_growth", at(&C::mesh, &C::Mesh::shock_band_growth), 0.25, 0.05, 5,
          "Growth of the mesh size per unit distance from the shock"),
      num("mesh.shock_nose_radius", at(&C::mesh, &C::Mesh::shock_nose_radius), 0.6, 0, 100,
          "Radius of the sphere whose Billig shock stands in for the body's, touching the body's "
          "front point [D]",
          kExclusive),
      num("mesh.shock_band_radius", at(&C::mesh, &C::Mesh::shock_band_radius), 1.0, 0, 100,
          "The band ends this far from the stream axis through the sphere's centre [D]", kExclusive),
      num("mesh.shock_alpha_min_deg", at(&C::mesh, &C::Mesh::shock_alpha_min_deg), 15.0, -90, 90,
          "The band covers the shock for stream angles from this ..."),
      num("mesh.shock_alpha_max_deg", at(&C::mesh, &C::Mesh::shock_alpha_max_deg), 30.0, -90, 90,
          "... to this, in steps of at most 2.5 deg [deg]"),
      optional_num("mesh.outflow_plane_x", at(&C::mesh, &C::Mesh::outflow_plane_x), -1e3, 1e3,
                   "Cut the domain at the plane x = this (body axes, [D]): a supersonic outflow "
                   "boundary through the body, e.g. for a cone without its base and wake; null: none"),
      num("mesh.sliver_bound_deg", at(&C::mesh, &C::Mesh::sliver_bound_deg), 15.0, 0, 30,
          "Perturbation and exudation aim for no dihedral angle below this [deg]"),
      integer("mesh.odt_iterations", at(&C::mesh, &C::Mesh::odt_iterations), 0, 0, 1000,
              "Sweeps of CGAL's optimal-Delaunay smoothing (odt_optimize_mesh_3) after refinement, "
              "before perturbation and exudation: it moves the vertices towards well-shaped cells "
              "where those two cannot reach (a sliver beside a curved wall); 0: none"),

      note(num("flow.mach", at(&C::flow, &C::Flow::mach), 4.0, 0, 30, "Free-stream Mach number", kExclusive), 4.0),
      num("flow.gamma", at(&C::flow, &C::Flow::gamma), 1.4, 1, 3, "Ratio of specific heats", kExclusive),
      note(num("flow.alpha_deg", at(&C::flow, &C::Flow::alpha_deg), 15.0, -180, 180, "(Initial) angle of attack [deg]"),
           15.0),
      choice("flow.reference_velocity", at(&C::flow, &C::Flow::reference_velocity), "",
             "Velocity that makes time nondimensional: free-stream speed or speed of sound "
             "(required: the note does not say which it used)"),
      note(choice("flow.flux", at(&C::flow, &C::Flow::flux), "van_leer", "Flux-vector splitting (note eq. 7)"),
           "van_leer"),
      note(integer("flow.order", at(&C::flow, &C::Flow::order), 2, 1, 2,
                   "Spatial order: 1 or 2 (reconstruction of eq. 8-9)"),
           2),
      note(choice("flow.limiter", at(&C::flow, &C::Flow::limiter), "minmod",
                  "Limiter: the note's minmod (eq. 10-12), or Venkatakrishnan's smooth one (a flow at a "
                  "fixed angle then settles; minmod's switching keeps it oscillating)"),
           "minmod"),
      num("flow.limiter_k", at(&C::flow, &C::Flow::limiter_k), 5.0, 0, 1e3,
          "Venkatakrishnan's K: differences below about (K h)^1.5 times the free-stream value are not limited"),
      choice("flow.limiter_epsilon", at(&C::flow, &C::Flow::limiter_epsilon), "freestream",
             "Venkatakrishnan's eps^2 = (K h)^3 s^2: s the free stream's density, speed and pressure, "
             "or for the density and pressure s_inf m / (s_inf + m), m the smallest value of the cell "
             "and its neighbours ('local': the limiter then keeps the reconstructed density and "
             "pressure positive near a vacuum, where the first-order fallback would switch)"),
      choice("flow.limiter_switches", at(&C::flow, &C::Flow::limiter_switches), "sharp",
             "The cell-scope Venkatakrishnan limiter's switches: 'sharp', the neighbours' largest and "
             "smallest values, the smallest of the faces' factors and the fades' linear ramps; "
             "'smooth', differentiable versions of each (the steady residual is then a smooth "
             "function of the state, and no switch holds a steady run short of machine level "
             "with the limiter live)"),
      note(choice("flow.limiter_scope", at(&C::flow, &C::Flow::limiter_scope), "face",
                  "Where the limiter bounds the increments: each face against its neighbour (the note's "
                  "eqs. 10-12), or one factor per cell, the smallest its faces need against all its "
                  "neighbours' range (Barth & Jespersen; Venkatakrishnan's original form)"),
           "face"),
      note(choice("flow.velocity_limiting", at(&C::flow, &C::Flow::velocity_limiting), "body_axes",
                  "How the limiter treats the velocity: each component in the body's axes, which turn "
                  "with the body (a free run, whose mesh turns, and a sweep, whose stream turns, then "
                  "solve the same problem; with the body as meshed, the note's eqs. 10-12 bit for bit), "
                  "each Cartesian component of the mesh's fixed axes (the note's literal form), or as "
                  "one vector with one factor from its increment's length (independent of any axes)"),
           "components"),
      note(num("flow.density_fade", at(&C::flow, &C::Flow::density_fade), 0.0, 0, 1,
               "Reconstruction faded to first order where the density is below this fraction of the "
               "free stream's (full second order above 2.5 times it; 0: off): the near vacuum behind a "
               "capsule's shoulder"),
           0.0),
      note(choice("flow.reconstructed_variables", at(&C::flow, &C::Flow::reconstructed_variables), "primitive",
                  "The variables eqs. 8-9 reconstruct on the faces: primitive (rho, u, v, w, p), whose "
                  "limited face density and pressure stay within their cells' under minmod, or the "
                  "conserved Q of the note's eq. 8 (a face's pressure, from its energy and momentum, "
                  "then has no such bound)"),
           "conserved"),
      note(boolean("flow.energy_fade", at(&C::flow, &C::Flow::energy_fade), true,
                   "Reconstruction faded to first order where the internal energy is a vanishing part of "
                   "the total (below half the free stream's fraction; none below a fifth): the strong "
                   "expansions round a capsule's shoulder, where second-order updates drive the pressure "
                   "negative"),
           false),
      note(boolean("flow.face_fallback", at(&C::flow, &C::Flow::face_fallback), true,
                   "A face whose reconstructed density or pressure is not positive is computed at first "
                   "order (false: the flux takes the face states as they are, and a non-physical state "
                   "stops the run)"),
           false),
      note(boolean("flow.positivity_fallback", at(&C::flow, &C::Flow::positivity_fallback), true,
                   "A four-stage update that leaves a cell with no positive density or pressure is redone "
                   "with the cell's faces at first order from the step's start (and, with local steps, "
                   "the cell's step halved); false: such a cell stops the run, named with its position "
                   "and the step"),
           false),
      note(boolean("flow.hold_first_order", at(&C::flow, &C::Flow::hold_first_order), true,
                   "Cells the positivity fallback caught (or whose LU-SGS update was refused) stay at first "
                   "order from then on; false: back to second order at the next step"),
           false),
      note(boolean("flow.vacuum_fix", at(&C::flow, &C::Flow::vacuum_fix), true,
                   "A cell still non-physical after the fallbacks whose density or pressure was below 1e-4 "
                   "of the free stream's gets a floor of 1e-8 of them and its speed capped at sqrt(2 H_inf) "
                   "(the vacuum behind a shoulder); false: it stops the run"),
           false),
      note(boolean("flow.wall_velocity_projection", at(&C::flow, &C::Flow::wall_velocity_projection), true,
                   "The nodal velocity of slip-wall nodes made tangent to the wall (relative to the wall "
                   "when it moves), consistently with the wall condition; false: the plain average"),
           false),
      choice("flow.nodal_weights", at(&C::flow, &C::Flow::nodal_weights), "pseudo_laplacian",
             "Weights of the cell-to-node average of eq. 9 (the note: a weighted average): Holmes & "
             "Connell's pseudo-Laplacian, exact for linear fields, or inverse distance (positive, not "
             "exact: about first order on irregular tetrahedra)"),
      note(boolean("flow.nodal_weight_clipping", at(&C::flow, &C::Flow::nodal_weight_clipping), true,
                   "Pseudo-Laplacian weights clipped to [0, 2] (Frink 1994), so that a nodal value stays "
                   "within its cells' range; false: unclipped (exact for linear fields everywhere)"),
           false),
      num("flow.cfl", at(&C::flow, &C::Flow::cfl), 0.8, 0, 10, "CFL number", kExclusive),

      integer("steady.max_iterations", at(&C::steady, &C::Steady::max_iterations), 20000, 1, 100000000,
              "Most iterations of a steady run"),
      num("steady.residual_orders", at(&C::steady, &C::Steady::residual_orders), 5.0, 0, 16,
          "A steady run stops when the density residual has fallen this many orders"),
      integer("steady.cm_window", at(&C::steady, &C::Steady::cm_window), 500, 1, 1000000,
              "... or when Cm has stayed within steady.cm_tolerance over this many iterations"),
      num("steady.cm_tolerance", at(&C::steady, &C::Steady::cm_tolerance), 1e-5, 0, 1,
          "Band of Cm over steady.cm_window", kExclusive),
      integer("steady.first_order_iterations", at(&C::steady, &C::Steady::first_order_iterations), 300, 0, 100000000,
              "A second-order steady run starts with this many first-order iterations"),
      integer("steady.lu_sgs_blocks", at(&C::steady, &C::Steady::lu_sgs_blocks), 1, 1, 4096,
              "lu_sgs (and newton): contiguous blocks of cells whose Gauss-Seidel sweeps leave out the "
              "couplings to the other blocks and run on all threads at once; 1: one sweep over all "
              "cells, serial (the same bits on any number of threads either way; more blocks, a few "
              "more iterations)"),
      note(integer("steady.freeze_limiter_after", at(&C::steady, &C::Steady::freeze_limiter_after), 1500, 0, 100000000,
                   "Iterations after which a second-order steady run freezes its limiter (0: never)"),
           0),
      integer("steady.release_held_after", at(&C::steady, &C::Steady::release_held_after), 0, 0, 100000000,
              "Iterations without a new cell held at first order after which a steady run lets its "
              "held cells back to second order, so that the answer does not depend on the path "
              "(at most three times; 0: held for good)"),
      note(choice("steady.solver", at(&C::steady, &C::Steady::solver), "rk4",
                  "Steady iterations: the four-stage scheme with local steps (the note's), matrix-free "
                  "LU-SGS with larger local steps (the same converged state; the motion's start in fewer "
                  "iterations), or LU-SGS then Jacobian-free Newton-Krylov steps (GMRES preconditioned by "
                  "LU-SGS, the CFL number growing as the residual falls: converges to machine level where "
                  "the residual is differentiable)"),
           "rk4"),
      num("steady.newton_after_orders", at(&C::steady, &C::Steady::newton_after_orders), 2.0, 0, 16,
          "steady.solver newton: LU-SGS iterations until the density residual has fallen this many "
          "orders (at second order, the limiter not being frozen in that iteration, and, where "
          "steady.freeze_limiter_after is set, not before the limiter is frozen), Newton steps after"),
      integer("steady.linear_iterations", at(&C::steady, &C::Steady::linear_iterations), 60, 1, 100000,
              "steady.solver newton: most GMRES iterations of a Newton step"),
      num("steady.linear_tolerance", at(&C::steady, &C::Steady::linear_tolerance), 0.01, 0, 1,
          "steady.solver newton: a Newton step's GMRES stops when its (preconditioned) residual has "
          "fallen by this factor",
          kExclusive),
      num("steady.cfl", at(&C::steady, &C::Steady::cfl), 0.0, 0, 1e6,
          "CFL number of the steady iterations (0: flow.cfl for rk4, 10 for lu_sgs)"),
      integer("steady.history_every", at(&C::steady, &C::Steady::history_every), 10, 1, 1000000,
              "Iterations between history rows"),
      optional_text("steady.start_from", at(&C::steady, &C::Steady::start_from),
                    "The steady_start.bin of an earlier run with the same geometry, mesh, flow and steady "
                    "keys: its steady solution is taken instead of solving again (the same bits; a study "
                    "of cases that share their start sets it); a missing file: solved here"),

      note(choice("dynamics.mode", at(&C::dynamics, &C::Dynamics::mode), "fixed",
                  "Body motion: fixed, free pitch oscillation, or prescribed pitching; trim: a steady solution "
                  "whose free-stream angle is driven to Cm = 0 as it converges (keys trim.*)"),
           "free"),
      num("dynamics.inertia", at(&C::dynamics, &C::Dynamics::inertia), 0.1, 0, 1e6, "Pitch inertia I_z [rho D^5]",
          kExclusive),
      damping("dynamics.damping", 0.03, 0, 1e6,
              "Artificial damping c, T_z = -c omega [rho U_ref D^4]; critical: c = 2 sqrt(I_z k), k = -q S D "
              "dCm/dalpha from the modified-Newtonian estimate (freetrim estimate); optimal: the damping ratio "
              "whose first overshoot just reaches the trim criterion's band (dynamics.trim_fit_deg, or half "
              "dynamics.trim_band_deg) from the release's distance to the estimated trim: the quickest settling"),
      note(choice("dynamics.time_integration", at(&C::dynamics, &C::Dynamics::time_integration), "dual_time",
                  "Time-accurate scheme: BDF2 with pseudo-time iterations (large steps), or the note's "
                  "explicit four-stage Runge-Kutta with a global CFL step"),
           "explicit"),
      num("dynamics.time_step", at(&C::dynamics, &C::Dynamics::time_step), 0.05, 0, 1e3,
          "dual_time: physical time step [D / U_ref]", kExclusive),
      integer("dynamics.inner_iterations", at(&C::dynamics, &C::Dynamics::inner_iterations), 40, 1, 100000,
              "dual_time: pseudo-time iterations per step at most"),
      choice("dynamics.inner_solver", at(&C::dynamics, &C::Dynamics::inner_solver), "rk4",
             "dual_time: pseudo-time iterations by matrix-free LU-SGS (implicit, large pseudo-time steps) "
             "or by the four-stage scheme with local steps"),
      integer("dynamics.lu_sgs_blocks", at(&C::dynamics, &C::Dynamics::lu_sgs_blocks), 1, 1, 4096,
              "dual_time with lu_sgs: the blocks of steady.lu_sgs_blocks for the pseudo-time iterations"),
      num("dynamics.inner_cfl", at(&C::dynamics, &C::Dynamics::inner_cfl), 0.0, 0, 1e6,
          "dual_time: CFL number of the pseudo-time iterations (local steps; 0: flow.cfl for rk4, "
          "10 for lu_sgs)"),
      num("dynamics.inner_orders", at(&C::dynamics, &C::Dynamics::inner_orders), 2.0, 0, 16,
          "dual_time: a step's iterations stop when the unsteady residual has fallen this many orders"),
      choice("dynamics.inner_limiter", at(&C::dynamics, &C::Dynamics::inner_limiter), "frozen",
             "dual_time: the limiter in a step's iterations, frozen at the step's first residual, "
             "recomputed at each (its switching stalls the iterations), or kept as the steady start "
             "froze it for the whole motion (a diagnostic: the limiter then does not follow the shocks)"),
      note(integer("dynamics.trim_window", at(&C::dynamics, &C::Dynamics::trim_window), 500, 1, 1000000,
                   "Steps n of the trim criterion (eq. 13)"),
           500),
      note(num("dynamics.trim_rate_tol", at(&C::dynamics, &C::Dynamics::trim_rate_tol), 0.01, 0, 1,
               "Bound on |dCm/dt| over the window (eq. 13)", kExclusive),
           0.01),
      note(num("dynamics.trim_cm_tol", at(&C::dynamics, &C::Dynamics::trim_cm_tol), 1e-4, 0, 1,
               "Bound on |Cm| (eq. 13)", kExclusive),
           1e-4),
      note(choice("dynamics.trim_criterion", at(&C::dynamics, &C::Dynamics::trim_criterion), "eq13",
                  "When a free run has trimmed: the note's eq. 13, or the settling band (alpha within "
                  "dynamics.trim_band_deg over the last dynamics.trim_band_time; the trim angle is then "
                  "alpha's time mean over that window; eq. 13 can hold mid-swing), or the fitted "
                  "oscillator (dynamics/oscillator_fit.hpp: Cm = Cm_0 + Cm_alpha alpha + Cm_omega omega over "
                  "the last dynamics.trim_fit_time; its trim angle once the swing it predicts from the "
                  "current angle and rate is within dynamics.trim_fit_deg and the fit's trim has held to "
                  "half that over half the window)"),
           "eq13"),
      num("dynamics.trim_fit_time", at(&C::dynamics, &C::Dynamics::trim_fit_time), 5.0, 0, 1e6,
          "Fitted oscillator: the window of the fit [D / U_ref]", kExclusive),
      num("dynamics.trim_fit_deg", at(&C::dynamics, &C::Dynamics::trim_fit_deg), 0.01, 0, 90,
          "Fitted oscillator: largest predicted remaining swing about the fitted trim [deg]", kExclusive),
      num("dynamics.trim_band_time", at(&C::dynamics, &C::Dynamics::trim_band_time), 10.0, 0, 1e6,
          "Settling band: the window, at least one pitch period [D / U_ref]", kExclusive),
      num("dynamics.trim_band_deg", at(&C::dynamics, &C::Dynamics::trim_band_deg), 0.2, 0, 90,
          "Settling band: largest max - min of alpha in the window [deg]", kExclusive),
      note(integer("dynamics.limit_cycle_periods", at(&C::dynamics, &C::Dynamics::limit_cycle_periods), 4, 0, 1000,
                   "A free run also stops at a stationary limit cycle (dynamics/limit_cycle.hpp): this many "
                   "full periods of alpha with half swings and period means as steady as the two keys below; "
                   "alpha_trim_deg is then the cycle's time mean (0: never)"),
           0),
      num("dynamics.limit_cycle_amplitude_tol", at(&C::dynamics, &C::Dynamics::limit_cycle_amplitude_tol), 0.1, 0, 1,
          "Limit cycle: largest spread of the half swings, relative to their mean", kExclusive),
      num("dynamics.limit_cycle_mean_tol_deg", at(&C::dynamics, &C::Dynamics::limit_cycle_mean_tol_deg), 0.02, 0, 90,
          "Limit cycle: largest spread of the means of alpha over each period [deg]", kExclusive),
      note(choice("dynamics.mesh_motion", at(&C::dynamics, &C::Dynamics::mesh_motion), "springs",
                  "Mesh motion: the body turns and the interior follows by springs, or the whole mesh turns"),
           "springs"),
      note(choice("dynamics.spring_model", at(&C::dynamics, &C::Dynamics::spring_model), "note",
                  "Spring stiffness: the note's eq. 1 model, torsional without near-body stiffening, or 1/l"),
           "note"),
      note(integer("dynamics.spring_iterations", at(&C::dynamics, &C::Dynamics::spring_iterations), 4, 1, 10000,
                   "Jacobi iterations per mesh update (the note: 3-4)"),
           4),
      note(num("dynamics.rigid_core_radius", at(&C::dynamics, &C::Dynamics::rigid_core_radius), 0.0, 0, 1e3,
               "Springs: nodes within this distance of the centre of gravity [D] turn rigidly with the "
               "body, the springs deform the mesh outside it (0: only the body's nodes, the note's)"),
           0.0),
      integer("dynamics.stiffness_interval", at(&C::dynamics, &C::Dynamics::stiffness_interval), 20, 0, 1000000,
              "Mesh updates between stiffness updates (0: never; the note warns against too often)"),
      integer("dynamics.max_steps", at(&C::dynamics, &C::Dynamics::max_steps), 200000, 1, 100000000,
              "Time steps at most"),
      integer("dynamics.checkpoint_every", at(&C::dynamics, &C::Dynamics::checkpoint_every), 50, 0, 100000000,
              "Steps between checkpoints of a motion run (checkpoint.bin; also at the end and on "
              "SIGINT/SIGTERM; `freetrim run --resume` continues from it; 0: only then)"),
      integer("dynamics.history_every", at(&C::dynamics, &C::Dynamics::history_every), 1, 1, 1000000,
              "Steps between history rows"),
      integer("dynamics.fields_every", at(&C::dynamics, &C::Dynamics::fields_every), 2000, 0, 100000000,
              "Steps between volume fields of the motion (fields_<step>.vtu and fields.pvd; 0: none)"),
      num("dynamics.prescribed_amplitude_deg", at(&C::dynamics, &C::Dynamics::prescribed_amplitude_deg), 5.0, 0, 90,
          "Prescribed pitching: amplitude [deg]"),
      choice("dynamics.prescribed_shape", at(&C::dynamics, &C::Dynamics::prescribed_shape), "sine",
             "Prescribed pitching: theta = A sin(omega t), or A (1 - cos(omega t))^2 / 4, whose "
             "rate and acceleration start at zero (a start from rest without an impulse)"),
      num("dynamics.prescribed_omega", at(&C::dynamics, &C::Dynamics::prescribed_omega), 1.0, 0, 1e3,
          "Prescribed pitching: angular frequency [U_ref / D]", kExclusive),

      choice("trim.start", at(&C::trim, &C::Trim::start), "estimate",
             "dynamics.mode trim: the first angle, the modified-Newtonian trim (freetrim estimate) or "
             "flow.alpha_deg"),
      optional_num("trim.slope_per_rad", at(&C::trim, &C::Trim::slope_per_rad), -1e3, -1e-9,
                   "dynamics.mode trim: dCm/dalpha [1/rad] of the first angle updates (< 0; null: the "
                   "modified-Newtonian estimate's); later ones take the secant of the last two"),
      num("trim.orders_per_update", at(&C::trim, &C::Trim::orders_per_update), 2.0, 0, 16,
          "dynamics.mode trim: the density residual falls this many orders after an angle update "
          "(the flow's answer) before the next",
          kExclusive),
      num("trim.relaxation", at(&C::trim, &C::Trim::relaxation), 1.0, 0, 2,
          "dynamics.mode trim: factor of the Newton step on the angle", kExclusive),
      num("trim.alpha_tol_deg", at(&C::trim, &C::Trim::alpha_tol_deg), 1e-4, 0, 10,
          "dynamics.mode trim: the angle's search has converged when an update would move it by no more "
          "than this [deg]; the run then converges the flow to steady.residual_orders",
          kExclusive),
      num("trim.secant_min_deg", at(&C::trim, &C::Trim::secant_min_deg), 0.1, 0, 90,
          "dynamics.mode trim: the secant slope is taken from two updates at least this far apart [deg]"),

      optional_text("output.dir", at(&C::output, &C::Output::dir), "Output folder; default reports/runs/<name>"),
  };
}
}  // namespace

const std::vector<SchemaKey>& case_schema() {
  static const std::vector<SchemaKey> schema = build();
  return schema;
}

J& place_key(J& root, const std::string& dotted_path) {
  J* node = &root;
  std::istringstream parts(dotted_path);
  for (std::string part; std::getline(parts, part, '.');) node = &(*node)[part];
  return *node;
}

J note_settings() {
  J out = J::object();
  for (const auto& k : case_schema())
    if (!k.note_value.is_null()) place_key(out, k.path) = k.note_value;
  return out;
}

J case_json(const CaseOptions& c) {
  J out = J::object();
  for (const auto& k : case_schema()) place_key(out, k.path) = k.write(c);
  return out;
}

const SchemaKey* find_schema_key(const std::string& path) {
  for (const auto& k : case_schema())
    if (k.path == path) return &k;
  return nullptr;
}

std::string describe_type(const SchemaKey& k) {
  std::ostringstream s;
  auto range = [&] {
    if (k.min > -1e299) s << (k.min_exclusive ? " > " : " >= ") << k.min;
    if (k.max < 1e299) s << (k.min > -1e299 ? " and <= " : " <= ") << k.max;
  };
  switch (k.type) {
    case KeyType::Number:
      s << "number";
      range();
      break;
    case KeyType::Integer:
      s << "integer";
      range();
      break;
    case KeyType::String:
      s << "string";
      break;
    case KeyType::OptionalString:
      s << "string or null";
      break;
    case KeyType::OptionalNumber:
      s << "number or null";
      range();
      break;
    case KeyType::Bool:
      s << "true or false";
      break;
    case KeyType::Vec3:
      s << "array of 3 numbers";
      break;
    case KeyType::NumberOrChoice:
      s << "number";
      range();
      s << " or one of {";
      for (size_t i = 0; i < k.choices.size(); ++i) s << (i ? ", " : "") << '"' << k.choices[i] << '"';
      s << "}";
      break;
    case KeyType::Choice: {
      s << "one of {";
      for (size_t i = 0; i < k.choices.size(); ++i) s << (i ? ", " : "") << '"' << k.choices[i] << '"';
      s << "}";
      break;
    }
  }
  return s.str();
}

}  // namespace ft::io

namespace ft::io {
double mesh_level_scale(MeshLevel level) {
  const double r = std::cbrt(2.0);
  switch (level) {
    case MeshLevel::Coarse:
      return r;
    case MeshLevel::Medium:
      return 1.0;
    case MeshLevel::Fine:
      return 1.0 / r;
    case MeshLevel::Custom:
      break;
  }
  throw std::invalid_argument("mesh level 'custom' has no scale of its own (mesh.size_scale gives it)");
}
}  // namespace ft::io
