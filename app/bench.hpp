#pragma once
#include <nlohmann/json.hpp>
#include <string>

namespace ft::app {
// `freetrim bench`: residual evaluation and one RK stage on a capsule mesh, in nanoseconds per
// cell, on 1 and `max_threads` OpenMP threads, and bytes of memory per cell.
nlohmann::ordered_json run_bench(const std::string& level, int max_threads, int repeats);
}  // namespace ft::app
