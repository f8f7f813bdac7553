#pragma once
// The trim against every discretisation choice a verification folder measured, in one table:
// each mesh study's levels (static or free-oscillation trims) and its Richardson extrapolation
// with its band (or why it has none), each variants study's choices with their difference from
// the first, and the free-oscillation trims of the checks (free_trims).
#include <string>
#include <utility>
#include <vector>

#include "common.hpp"

namespace ft::app::report {

// Columns: study, choice, cells, static trim, free-oscillation trim, difference from the study's
// reference (its first variant, or its extrapolated value) [deg].
std::vector<std::string> uncertainty_columns();
std::vector<std::vector<std::string>> uncertainty_rows(const fs::path& dir,
                                                       const std::vector<std::pair<std::string, double>>& free_trims);

}  // namespace ft::app::report
