#pragma once
// `freetrim estimate CASE`: the modified-Newtonian Cm(alpha) of the case's body about its centre
// of gravity at its Mach number (meshgen/newtonian.hpp), its stable trim angle and the slope
// dCm/dalpha there, in well under a second: printed, and returned as JSON. The trim mode and
// the critical damping of a free run (meshgen::damping_from_rule) start from the same figures.
#include <nlohmann/json.hpp>

#include "io/case_file.hpp"

namespace ft::app {

nlohmann::ordered_json run_estimate(const io::Case& c);

}  // namespace ft::app
