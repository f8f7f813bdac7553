#pragma once
// The pitch derivatives of a motion run, from its history_motion.csv (dynamics/oscillator_fit.hpp):
// - a free run: the damped oscillator fitted to alpha over the last half of its time; its decay
//   rate and frequency give Cm_alpha = -I omega_n^2 / (q S D) and the pitch-damping sum
//   Cm_q + Cm_alphadot = (c - 2 sigma I) / (q S D) |V| / U_ref, at the reduced frequency
//   k = omega_d D / |V| (c the artificial damping: with c = 0 the sum is the flow's own);
// - a prescribed run: the moment regressed on the angle and the rate over its whole periods after
//   the first (in-phase and out-of-phase parts), at k = omega D / |V|.
// The body is dynamically stable in pitch where the sum is negative (the moment opposes the rate).
#include <nlohmann/json.hpp>
#include <string>

#include "io/case_file.hpp"

namespace ft::app {

// Null where the history cannot give them (too short, not oscillating), with the reason.
nlohmann::ordered_json pitch_derivatives(const std::string& history_csv, const io::Case& c);

}  // namespace ft::app
