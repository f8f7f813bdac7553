#pragma once
// `freetrim run` after the mesh step: the steady solution at the case's angle (the whole job for
// dynamics.mode "fixed", the start of a free or prescribed motion), its history and summary.
#include <nlohmann/json.hpp>
#include <string>

#include "io/case_file.hpp"
#include "mesh/tet_mesh.hpp"

namespace ft::app {

// Writes history.csv and summary.json into dir; returns the summary (status "complete",
// "incomplete" or "failed" with a reason, or "interrupted" by SIGINT/SIGTERM after a
// checkpoint). resume: continue the motion run whose checkpoint.bin and summary.json are in
// dir (the steady start is not repeated).
nlohmann::ordered_json run_case(const io::Case& c, const mesh::TetMesh& m, const std::string& dir,
                                const nlohmann::ordered_json& mesh_summary, bool resume = false);

}  // namespace ft::app
