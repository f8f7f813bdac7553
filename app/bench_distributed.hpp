#pragma once
// `mpirun -np N freetrim bench`: the distributed solver against the same solver in one process,
// measured in one run on a capsule mesh with the production case's flow keys:
//  - the residual on the ranks' pieces (each with its ghost exchange) against the whole mesh's:
//    equal to 1e-13 relative in the 2-norm (`residual_matches`, what the command fails on; the
//    largest component's difference is printed beside it);
//  - the seconds of one residual evaluation and of one second-order LU-SGS iteration of the
//    case's steady solve from the free stream, in one process on one thread and on as many
//    threads as the ranks have (rank 0, the other ranks waiting without spinning) and on the N
//    ranks, and the speed-ups;
//  - each rank's owned and ghost cells and its seconds in the exchanges.
#include <nlohmann/json.hpp>
#include <string>

namespace ft::app {
nlohmann::ordered_json run_bench_distributed(const std::string& level, int repeats, long iterations,
                                             const std::string& case_path);
}  // namespace ft::app
