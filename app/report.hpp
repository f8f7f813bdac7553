#pragma once
// `freetrim report DIR`: a self-contained index.html with its PNGs for a run, sweep, study or
// verification folder (what DIR holds decides which): a summary table, the pictures
// (viz/), for verification folders a table of every check with its threshold, measured value and
// pass/fail (also written as summary.json), and provenance (commit, case-file hash, machine,
// date, wall times). A failed or unfinished run gets a report that says so.
#include <nlohmann/json.hpp>
#include <string>

namespace ft::app {

// Returns what was written (the index path, the pictures with their render times).
nlohmann::ordered_json write_report(const std::string& dir);

}  // namespace ft::app
