#pragma once
// The mesh step of every command that needs a mesh: generate it from the case's geometry (CGAL)
// or import the case's mesh file, build the solver's mesh, measure its quality and fit, and
// write mesh.ftm, mesh.vtu, case.json (the echo) and mesh_summary.json into the output folder.
#include <nlohmann/json.hpp>
#include <string>

#include "io/case_file.hpp"
#include "mesh/tet_mesh.hpp"

namespace ft::app {

struct MeshStep {
  mesh::TetMesh mesh;
  nlohmann::ordered_json summary;
};

MeshStep run_mesh_step(const io::Case& c, const std::string& out_dir, bool verbose);
// Peak resident memory of this process so far, in MiB.
double peak_rss_mib();

}  // namespace ft::app
