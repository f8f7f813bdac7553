#pragma once
// `freetrim sweep`: the note's force-measuring method. Steady Cm at a list of angles (each
// started from the previous angle's converged solution), then the trim angle where Cm crosses
// zero from positive to negative (a stable trim), by linear interpolation between the two
// bracketing angles.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/case_file.hpp"
#include "mesh/tet_mesh.hpp"

namespace ft::app {

std::vector<double> parse_alpha_range(const std::string& spec);  // "A0:dA:A1"
nlohmann::ordered_json run_sweep(const io::Case& c, const mesh::TetMesh& m,
                                 const std::vector<double>& alphas, const std::string& dir);

}  // namespace ft::app
