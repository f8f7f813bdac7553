#include "adapt.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>

#include "base/seconds_since.hpp"
#include "adaptation.hpp"
#include "case_geometry.hpp"
#include "flow/gas.hpp"
#include "io/checkpoint.hpp"
#include "io/json_input.hpp"
#include "io/native_mesh.hpp"
#include "io/output_file.hpp"
#include "mesh_step.hpp"
#include "output_folder.hpp"
#include "size_field.hpp"

namespace ft::app {

namespace {
namespace fs = std::filesystem;

struct SteadyRun {
  std::string dir;
  io::Case c;
  mesh::RawMesh raw;
  std::vector<flow::State> q;
  nlohmann::ordered_json steady;  // summary.json's "steady"
};

SteadyRun read_run(const std::string& dir) {
  SteadyRun r;
  r.dir = dir;
  for (const char* f : {"case.json", "mesh.ftm", "steady_start.bin", "summary.json"})
    if (!fs::is_regular_file(dir + "/" + f))
      throw io::CaseError(dir + ": no " + f +
                          " (adapt takes the folders of finished steady runs, "
                          "dynamics.mode \"fixed\")");
  r.c = io::load_case(dir + "/case.json");
  if (!r.c.mesh.file.empty())
    throw io::CaseError(dir + ": its mesh is the file " + r.c.mesh.file +
                        "; adapt takes runs on a generated mesh "
                        "(the size bound it was made with calibrates the cell count and caps the sizes)");
  r.raw = io::read_native_mesh(dir + "/mesh.ftm");
  const nlohmann::ordered_json s = io::read_json_input(dir + "/summary.json", "run summary");
  if (!s.contains("steady") || !s["steady"].is_object())
    throw io::CaseError(dir + "/summary.json: no \"steady\" section (not a steady run)");
  r.steady = s["steady"];
  io::CheckpointReader in(dir + "/steady_start.bin");
  std::string fingerprint;
  in.get("start.fingerprint", fingerprint);
  in.get("start.q", r.q, long(r.raw.tets.size()));
  return r;
}

double scalar(const std::string& variable, const flow::Gas& gas, const flow::State& q) {
  const flow::Primitive w = gas.primitive(q);
  if (variable == "density") return w.rho;
  if (variable == "pressure") return w.p;
  return w.u.norm() / gas.sound_speed(w.rho, w.p);
}
}  // namespace

nlohmann::ordered_json run_adapt(const AdaptArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  if (a.runs.empty()) throw io::CaseError("adapt: no run folder given");
  std::vector<SteadyRun> runs;
  for (const std::string& d : a.runs) runs.push_back(read_run(d));
  const SteadyRun& first = runs.front();
  for (const SteadyRun& r : runs)
    if (r.raw.nodes != first.raw.nodes || r.raw.tets != first.raw.tets)
      throw io::CaseError(r.dir + ": its mesh is not " + first.dir + "'s (the flows of one adaptation share a mesh)");
  const mesh::TetMesh m = mesh::TetMesh::build(first.raw, first.dir + "/mesh.ftm", /*renumber=*/false);
  const flow::Gas gas{first.c.flow.gamma};
  auto per_cell = [&](const std::string& variable) {  // per run, per cell
    std::vector<std::vector<double>> out(runs.size(), std::vector<double>(size_t(m.n_cells())));
    for (size_t k = 0; k < runs.size(); ++k)
      for (size_t i = 0; i < out[k].size(); ++i) out[k][i] = scalar(variable, gas, runs[k].q[i]);
    return out;
  };
  const std::vector<std::vector<double>> scalars = per_cell(a.variable);
  std::cout << "adapting " << m.n_cells() << " cells of " << first.dir << " to the " << a.variable << " of";
  for (const SteadyRun& r : runs) {
    const double orders = r.steady.value("residual_drop_orders", std::numeric_limits<double>::quiet_NaN());
    std::cout << " " << r.steady.value("alpha_deg", 0.0) << " deg (" << orders << " orders)";
  }
  std::cout << "\n";
  for (const SteadyRun& r : runs)  // a Hessian of an unconverged flow is allowed, but said
    if (r.steady.value("stopped_by", "") == "max_iterations")
      std::cout << "warning: " << r.dir << " stopped at its iteration limit, not by its criterion: its flow is "
                << "not converged\n";

  // The bound the background was meshed with, at each centroid: the generator's cells per bound
  // volume calibrate the expected count.
  const meshgen::MesherOptions bg = meshgen::mesher_options_from_case(first.c);
  const geom::AxisymmetricBody body = meshgen::body_from_case(first.c);
  std::vector<double> made_with(size_t(m.n_cells()));
  double smallest = std::numeric_limits<double>::infinity(), largest = 0;
  for (size_t c = 0; c < made_with.size(); ++c) {
    const mesh::Vec3& x = m.cell_centroid[c];
    made_with[c] = bg.sizing.at(x, body.signed_distance(x));
    smallest = std::min(smallest, made_with[c]), largest = std::max(largest, made_with[c]);
  }
  meshgen::AdaptationOptions opt;
  opt.error_norm = a.error_norm > 0 ? a.error_norm : std::numeric_limits<double>::infinity();
  opt.min_size = a.min_size > 0 ? a.min_size : 0.25 * smallest;
  opt.max_size = a.max_size > 0 ? a.max_size : largest;
  // The background's own grading away from the wall: its sizes grow by scale * growth per unit
  // length (meshgen/sizing.hpp), not by growth alone.
  opt.gradation = a.gradation > 0 ? a.gradation : bg.sizing.scale * bg.sizing.growth;
  opt.coarsen = a.coarsen;

  nlohmann::ordered_json out;
  out["runs"] = nlohmann::ordered_json::array();
  for (const SteadyRun& r : runs)
    out["runs"].push_back({{"dir", fs::absolute(r.dir).lexically_normal().string()},
                           {"alpha_deg", r.steady.value("alpha_deg", 0.0)},
                           {"residual_drop_orders", r.steady.value("residual_drop_orders", 0.0)}});
  out["variable"] = a.variable;
  out["error_norm"] =
      std::isinf(opt.error_norm) ? nlohmann::ordered_json("infinity") : nlohmann::ordered_json(opt.error_norm);
  out["target_cells"] = a.cells;
  out["min_size"] = opt.min_size;
  out["max_size"] = opt.max_size;
  out["gradation"] = opt.gradation;
  out["coarsen"] = opt.coarsen;
  out["background_cells"] = m.n_cells();
  out["attempts"] = nlohmann::ordered_json::array();

  fs::path out_path = fs::absolute(a.out).lexically_normal();
  if (out_path.filename().empty()) out_path = out_path.parent_path();  // "dir/"
  const std::string dir = out_path.string();
  fs::create_directories(dir);
  const std::string field_path = dir + "/size_field.bin", case_path = dir + "/case.json", mesh_dir = dir + "/mesh";
  // The adapted case: the first run's, sized by the field, named after the output folder.
  nlohmann::ordered_json cj = first.c.resolved;
  cj["name"] = out_path.filename().string();
  cj["mesh"]["level"] = "custom";
  cj["mesh"]["size_field"] = field_path;
  cj["output"]["dir"] = dir + "/run";
  cj["steady"].erase("start_from");

  // The expected count is the generator's cells per bound volume on the background; a generator
  // meshes another field a little more or less densely (Gmsh's curvature sizing near the body),
  // so the target is corrected by the count obtained, up to three meshings.
  const std::vector<double> lambda = meshgen::node_hessian(m, scalars);
  if (a.body_faces > 0) {
    // The body's own sizes, from the wall pressure of every flow (meshgen::body_sizes).
    const meshgen::BodySizes wall =
        meshgen::body_sizes(m, meshgen::node_hessian(m, per_cell("pressure")), made_with, a.body_faces, opt.min_size);
    double wall_min = std::numeric_limits<double>::infinity();
    for (double h : wall.node_size) wall_min = std::min(wall_min, h);
    std::cout << "body: " << std::lround(wall.expected_faces) << " faces expected (asked " << std::lround(a.body_faces)
              << ", the background has " << wall.background_faces << "), " << wall.nodes_refined
              << " of its nodes below the background's bound, the smallest size " << wall_min << " D\n";
    out["body_faces"] = a.body_faces;
    out["body"] = {{"variable", "pressure"},
                   {"expected_faces", wall.expected_faces},
                   {"background_faces", wall.background_faces},
                   {"calibration", wall.calibration},
                   {"nodes_refined", wall.nodes_refined},
                   {"size_min", wall_min}};
    opt.node_bound = wall.node_size;
  }
  double goal = a.cells;
  for (int attempt = 1;; ++attempt) {
    opt.target_cells = goal;
    const meshgen::AdaptedSizes sizes = meshgen::hessian_sizes(m, lambda, made_with, opt);
    double body_min = std::numeric_limits<double>::infinity(), body_max = 0;
    for (size_t f = size_t(m.n_interior_faces); f < size_t(m.n_faces()); ++f)
      if (m.boundary_tag[f - size_t(m.n_interior_faces)] == mesh::kBody)
        for (mesh::Index n : m.face_nodes[f])
          body_min = std::min(body_min, sizes.node_size[size_t(n)]),
          body_max = std::max(body_max, sizes.node_size[size_t(n)]);
    nlohmann::ordered_json made{{"goal_cells", goal},
                                {"expected_cells", sizes.expected_cells},
                                {"calibration", sizes.calibration},
                                {"nodes_at_min_size", sizes.nodes_at_min},
                                {"nodes_at_cap", sizes.nodes_at_max},
                                {"nodes_graded", sizes.nodes_graded},
                                {"body_size_min", body_min},
                                {"body_size_max", body_max}};
    nlohmann::ordered_json provenance = out;
    provenance.erase("attempts");
    provenance["field"] = made;
    meshgen::SizeField(m.to_raw(), sizes.node_size, !opt.coarsen, provenance.dump(), field_path).write(field_path);
    io::write_file_atomic(case_path, cj.dump(2) + "\n");
    const io::Case adapted = io::load_case(case_path);
    std::cout << "size field " << attempt << ": expected " << std::lround(sizes.expected_cells) << " cells (goal "
              << std::lround(goal) << "), sizes " << opt.min_size << " .. " << opt.max_size << " D (on the body "
              << body_min << " .. " << body_max << "), " << sizes.nodes_at_min << " nodes at the smallest, "
              << sizes.nodes_at_max << " at the cap, " << sizes.nodes_graded << " graded\n";
    const MeshStep step =
        run_mesh_step(adapted, mesh_dir, true, [&] { prepare_output_folder(mesh_dir, adapted.resolved, false); });
    const double cells = step.summary["cells"].get<double>();
    made["cells"] = cells;
    made["min_dihedral_deg"] = step.summary["min_dihedral_deg"];
    out["attempts"].push_back(made);
    // The cap (the background's bound unless --coarsen) and the body's sizes graded into the
    // volume set a floor on the count that no scale of the volume's indicator lowers: the field
    // is at its coarsest when it expects more than the goal, and meshing again gives the same
    // mesh unless the corrected goal lies above that floor.
    const bool at_floor = sizes.expected_cells > 1.05 * goal && goal * a.cells / cells <= sizes.expected_cells;
    if (at_floor)
      std::cout << "warning: the field at its coarsest gives " << std::lround(cells) << " cells, "
                << (cells <= a.cells   ? "and a finer one is not expected to come closer"
                    : a.body_faces > 0 ? "more than asked (the body's sizes; fewer --body-faces give fewer)"
                    : !opt.coarsen     ? "more than asked (the background's bound; --coarsen lets the field coarsen)"
                                       : "more than asked")
                << "\n";
    if (std::abs(cells / a.cells - 1) <= 0.05 || attempt == 3 || at_floor) {
      out["size_field"] = field_path;
      out["case"] = case_path;
      out["mesh"] = step.summary;
      out["cells"] = std::lround(cells);
      break;
    }
    goal *= a.cells / cells;
  }
  // The static trim on the adapted mesh at the runs' angles: a one-variant study.
  std::vector<double> angles;
  for (const SteadyRun& r : runs) angles.push_back(r.steady.value("alpha_deg", 0.0));
  std::sort(angles.begin(), angles.end());
  const nlohmann::ordered_json study{{"name", cj["name"]},
                                     {"kind", "variants"},
                                     {"base_case", case_path},
                                     {"static_angles_deg", angles},
                                     {"variants", {{{"name", "static"}}}},
                                     {"parallel", 2}};
  io::write_file_atomic(dir + "/study.json", study.dump(2) + "\n");
  out["study"] = dir + "/study.json";
  out["seconds"] = base::seconds_since(t0);
  io::write_file_atomic(dir + "/adapt.json", out.dump(2) + "\n");
  std::cout << "adapted mesh: " << out["cells"] << " cells (target " << std::lround(a.cells) << "), worst dihedral "
            << out["mesh"]["min_dihedral_deg"] << " deg; case " << case_path << "; its static trim: freetrim study "
            << dir << "/study.json\n";
  return out;
}

}  // namespace ft::app
