#pragma once
// `mpirun -np N freetrim verify distributed`: the distributed solver on N ranks against the same
// solver in one process (rank 0 alone, the others waiting), in one run on a capsule mesh (coarse
// unless --level) with note case 3's keys:
//  1. the residual of a realistic state (the bow shock forming) on the ranks' pieces equals the
//     whole mesh's to 1e-13 relative in the 2-norm; the negative control, pieces without the ghosts that share
//     only a node, must miss it;
//  2. the steady Cm at 24 deg converged to machine level agrees to 1e-10;
//  3. the free oscillation's trim (the settling band's mean) agrees within 0.005 deg;
// with the wall times of both and the speed-up. In one process it fails and says how to run it.
#include <nlohmann/json.hpp>

#include "verification.hpp"

namespace ft::app {
nlohmann::ordered_json verify_distributed(const verify::Options& opt);
}  // namespace ft::app
