#include "mesh_step.hpp"

#include <malloc.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>

#include "base/seconds_since.hpp"
#include "case_geometry.hpp"
#include "io/mesh_files.hpp"
#include "io/native_mesh.hpp"
#include "io/output_file.hpp"
#include "io/temporary_file.hpp"
#include "mesh/quality.hpp"

namespace ft::app {

// Linux's VmHWM (/proc/self/status), which reset_peak_rss can lower; elsewhere getrusage's
// maximum, which nothing resets.
double peak_rss_mib() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // "VmHWM:  123456 kB"
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

void reset_peak_rss() {
  malloc_trim(0);  // the mesher's freed heap back to the system first, or it stays resident
  std::ofstream("/proc/self/clear_refs") << "5";  // 5: reset the peak to the current resident size
}

namespace {
using base::seconds_since;
void write_json(const std::string& path, const nlohmann::ordered_json& j) {
  io::write_file_atomic(path, j.dump(2) + "\n");
}
}  // namespace

MeshStep run_mesh_step(const io::Case& c, const std::string& out_dir, bool verbose,
                       const std::function<void()>& before_writing) {
  namespace fs = std::filesystem;
  const auto t0 = std::chrono::steady_clock::now();

  const geom::AxisymmetricBody body = meshgen::body_from_case(c);
  const meshgen::MesherOptions opt = meshgen::mesher_options_from_case(c);
  meshgen::MesherTimings timings;
  // Gmsh's own .msh file goes to the output folder too, once the folder may be touched.
  const bool gmsh = c.mesh.file.empty() && c.mesh.generator == MeshGenerator::Gmsh;
  const auto gmsh_tmp = gmsh ? std::make_unique<io::TemporaryFile>("freetrim_gmsh", ".msh") : nullptr;
  const std::string gmsh_file = gmsh ? gmsh_tmp->path() : "";
  mesh::RawMesh raw;
  std::string source;
  if (!c.mesh.file.empty()) {
    source = c.mesh.file;
    if (verbose) std::cout << "reading mesh " << source << "\n" << std::flush;
    raw = io::read_mesh_file(source);
  } else {
    source = c.source + " (" + word(c.mesh.level) + " mesh)";
    if (verbose)
      std::cout << "meshing " << body.name() << " (" << (gmsh ? "Gmsh" : "CGAL") << "), level " << c.mesh.level
                << " (size scale " << c.mesh.size_scale << "), far field radius " << opt.farfield_radius << " D ...\n"
                << std::flush;
    raw = meshgen::generate_mesh(c, opt, &timings, gmsh_file);
  }
  const double mesh_seconds = seconds_since(t0);  // meshing, or reading the file
  MeshStep step{mesh::TetMesh::build(std::move(raw), source), {}};
  const mesh::TetMesh& m = step.mesh;
  const double build_seconds = seconds_since(t0) - mesh_seconds;

  const mesh::QualitySummary q = mesh::mesh_quality(m);
  const meshgen::BodyFit fit = meshgen::body_fit(m, body, opt);
  const meshgen::ExactDomain exact = meshgen::exact_domain(body, opt);
  double fluid_volume = 0;
  for (double v : m.volume) fluid_volume += v;
  const double exact_fluid_volume = exact.fluid_volume;

  // The inputs are read and checked: only now is the output folder touched.
  if (before_writing) before_writing();
  fs::create_directories(out_dir);
  write_json(out_dir + "/case.json", c.resolved);
  const std::string ftm = out_dir + "/mesh.ftm", vtu = out_dir + "/mesh.vtu";
  const mesh::RawMesh written = m.to_raw();
  io::write_native_mesh(ftm, written);
  io::write_vtu_mesh(vtu, written);
  if (gmsh) fs::copy_file(gmsh_file, out_dir + "/mesh.msh", fs::copy_options::overwrite_existing);

  auto& s = step.summary;
  s["case"] = c.source;
  s["body"] = body.name();
  s["mesh_source"] = c.mesh.file.empty() ? "generated" : c.mesh.file;
  s["level"] = c.mesh.file.empty() ? word(c.mesh.level) : "file";
  if (c.mesh.file.empty()) s["generator"] = word(c.mesh.generator);
  s["size_scale"] = c.mesh.size_scale;
  s["nodes"] = m.n_nodes();
  s["cells"] = m.n_cells();
  s["faces"] = m.n_faces();
  s["boundary_faces"] = m.n_boundary_faces();
  s["body_faces"] = m.count_boundary_faces(mesh::kBody);
  s["farfield_faces"] = m.count_boundary_faces(mesh::kFarField);
  s["edges"] = m.edges.size();
  s["min_dihedral_deg"] = q.min_dihedral_deg;
  s["max_dihedral_deg"] = q.max_dihedral_deg;
  {  // where the worst cell is, and how far from the body: what a refinement zone may have done
    const Eigen::Vector3d& x = m.cell_centroid[q.worst_dihedral_cell];
    s["worst_dihedral_cell"] = {{"cell", q.worst_dihedral_cell},
                                {"centroid", {x.x(), x.y(), x.z()}},
                                {"distance_from_body", body.signed_distance(x)}};
  }
  s["min_radius_ratio"] = q.min_radius_ratio;
  s["mean_radius_ratio"] = q.mean_radius_ratio;
  s["min_dihedral_histogram"] = {{"0-5", q.dihedral_histogram[0]},   {"5-10", q.dihedral_histogram[1]},
                                 {"10-15", q.dihedral_histogram[2]}, {"15-20", q.dihedral_histogram[3]},
                                 {"20-30", q.dihedral_histogram[4]}, {"30-90", q.dihedral_histogram[5]}};
  s["min_cell_volume"] = q.min_volume;
  s["max_body_vertex_error"] = fit.max_vertex_error;
  s["body_vertices"] = fit.body_vertices;
  s["body_area_mesh"] = fit.surface_area;
  s["body_area_exact"] = exact.body_area;
  s["body_volume_mesh"] = fit.enclosed_volume;
  s["body_volume_exact"] = exact.body_volume;
  s["fluid_volume_mesh"] = fluid_volume;
  s["fluid_volume_exact"] = exact_fluid_volume;
  if (const auto along = meshgen::shoulder_edges_along(m, c)) s["shoulder_edges_along"] = *along;
  s["reoriented_cells"] = m.reoriented_cells;
  s["mesh_memory_bytes"] = m.memory_bytes();
  s["boundary_faces_off_mesher_surface"] = timings.boundary_faces_off_surface;
  s["mesher_refine_seconds"] = timings.refine_seconds;
  s["mesher_optimise_seconds"] = timings.optimise_seconds;
  if (!timings.cache_file.empty()) s["mesh_cache_file"] = timings.cache_file;
  s[c.mesh.file.empty() ? "mesher_seconds" : "read_seconds"] = mesh_seconds;
  s["build_seconds"] = build_seconds;
  s["seconds"] = seconds_since(t0);
  s["peak_rss_mib"] = peak_rss_mib();
  s["files"] = {ftm, vtu, out_dir + "/case.json", out_dir + "/mesh_summary.json"};
  if (gmsh) s["files"].push_back(out_dir + "/mesh.msh");
  write_json(out_dir + "/mesh_summary.json", s);

  if (verbose) {
    std::cout << std::setprecision(4) << "  " << m.n_nodes() << " nodes, " << m.n_cells() << " tetrahedra, "
              << m.count_boundary_faces(mesh::kBody) << " body and " << m.count_boundary_faces(mesh::kFarField)
              << " far-field faces\n"
              << "  dihedral angles " << q.min_dihedral_deg << " .. " << q.max_dihedral_deg << " deg, radius ratio min "
              << q.min_radius_ratio << " mean " << q.mean_radius_ratio << "\n"
              << "  body vertices within " << fit.max_vertex_error << " D of the surface; body area "
              << fit.surface_area << " (exact " << exact.body_area << "), fluid volume " << fluid_volume << " (exact "
              << exact_fluid_volume << ")\n";
    if (s.contains("shoulder_edges_along"))
      std::cout << "  edges along the shoulder arc: " << s["shoulder_edges_along"].get<double>() << "\n";
    std::cout << "  " << s["seconds"].get<double>() << " s (";
    if (timings.cache_file.empty())
      std::cout << "mesher " << timings.refine_seconds << " + " << timings.optimise_seconds << " s optimisation";
    else
      std::cout << "read from the mesh cache " << timings.cache_file;
    std::cout << "), peak memory " << peak_rss_mib() << " MiB\n  wrote " << ftm << ", " << vtu
              << (gmsh ? ", " + out_dir + "/mesh.msh" : "") << "\n";
  }
  return step;
}

}  // namespace ft::app
