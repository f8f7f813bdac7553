#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ft::app {
// `freetrim partition`: a capsule mesh partitioned by METIS into each of `parts` (the partition
// statistics of solver/parallel/partition_stats.hpp), this machine's time per cell of one steady
// LU-SGS iteration of `case_path`'s flow keys, and the model of a distributed iteration's
// efficiency on those partitions and, extrapolated, at 10^7 and 10^8 cells (docs/scaling.md,
// which `markdown` rewrites when given).
nlohmann::ordered_json run_partition(const std::string& level, const std::vector<int>& parts,
                                     const std::string& case_path, const std::string& markdown);
}  // namespace ft::app
