#pragma once
#include <nlohmann/json.hpp>
#include <string>

namespace ft::app {
// `freetrim bench`: on a capsule mesh, the memory bandwidth (STREAM triad) and an arithmetic
// peak, the residual operators (the note's and those of the production case's flow keys) in
// nanoseconds per cell on 1 .. `max_threads` OpenMP threads against their bandwidth bound, with
// their flops per cell, one four-stage stage, the LU-SGS solve and a dual-time step of the
// production case.
nlohmann::ordered_json run_bench(const std::string& level, int max_threads, int repeats, const std::string& case_path);
}  // namespace ft::app
