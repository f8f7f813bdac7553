#pragma once
// `freetrim sweep`: the note's force-measuring method. Steady Cm at a list of angles (each
// started from the previous angle's converged solution), then the trim angle where Cm crosses
// zero from positive to negative (a stable trim), by linear interpolation between the two
// bracketing angles. With `impulsive`, every angle starts from the free stream instead (the
// robustness check: an impulsive start at each angle); an angle whose solution fails is recorded
// as failed and the sweep goes on.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/case_file.hpp"
#include "mesh/tet_mesh.hpp"

namespace ft::app {

std::vector<double> parse_alpha_range(const std::string& spec);  // "A0:dA:A1"
nlohmann::ordered_json run_sweep(const io::Case& c, const mesh::TetMesh& m,
                                 const std::vector<double>& alphas, const std::string& dir,
                                 bool impulsive = false);

}  // namespace ft::app
