#pragma once
// The pitch derivatives of a motion run (dynamics/pitch_derivatives.hpp) from its
// history_motion.csv.
#include <nlohmann/json.hpp>
#include <string>

#include "dynamics/pitch_derivatives.hpp"
#include "io/case_file.hpp"

namespace ft::app {

// Null where the history cannot give them (too short, not oscillating), with the reason.
nlohmann::ordered_json pitch_derivatives(const std::string& history_csv, const io::Case& c);

}  // namespace ft::app
