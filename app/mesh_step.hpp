#pragma once
// The mesh step of every command that needs a mesh: generate it from the case's geometry (CGAL)
// or import the case's mesh file, build the solver's mesh, measure its quality and fit, and then
// (nothing is written before) write mesh.ftm, mesh.vtu, case.json (the echo) and
// mesh_summary.json into the output folder.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "io/case_file.hpp"
#include "mesh/tet_mesh.hpp"

namespace ft::app {

struct MeshStep {
  mesh::TetMesh mesh;
  nlohmann::ordered_json summary;
};

// before_writing: called once the mesh is read (or made) and checked, before the first file is
// written (the output folder's policy, output_folder.hpp).
MeshStep run_mesh_step(const io::Case& c, const std::string& out_dir, bool verbose,
                       const std::function<void()>& before_writing = {});
// Peak resident memory of this process so far, in MiB (since reset_peak_rss where Linux allows).
double peak_rss_mib();
// Starts the peak afresh from the memory resident now, so that a run's peak is its solver's and not
// the mesher's before it (no effect where /proc/self/clear_refs is missing).
void reset_peak_rss();

}  // namespace ft::app
