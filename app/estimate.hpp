#pragma once
// `freetrim estimate CASE`: the modified-Newtonian Cm(alpha) of the case's body about its centre
// of gravity at its Mach number (meshgen/newtonian.hpp), its stable trim angle and the slope
// dCm/dalpha there, in well under a second: printed, and returned as JSON. The trim mode and
// the critical damping of a free run start from the same figures.
#include <nlohmann/json.hpp>

#include "io/case_file.hpp"

namespace ft::app {

nlohmann::ordered_json run_estimate(const io::Case& c);

// The case with dynamics.damping set from its rule ("critical" or "optimal"; a number stays as it
// is): the motion's damping 2 zeta sqrt(I_z k), k = -q S D dCm/dalpha, less the flow's own
// -q S D Cm_q (D / V) (both from the estimate at its trim; no less than 0); zeta = 1 (critical),
// or the damping ratio whose first overshoot exp(-pi zeta / sqrt(1 - zeta^2)) is the trim
// criterion's band over the release's distance from the estimated trim (optimal: the quickest
// settling of a second-order system into that band). What was chosen goes to `out`.
io::Case with_damping_rule(const io::Case& c, nlohmann::ordered_json& out);

}  // namespace ft::app
