#pragma once
// `freetrim study STUDY.json`: a set of runs (free oscillations, or steady runs of a static mesh
// study) and the table that compares them.
//   kind "cases":         the listed case files as they are (the note's five damping/inertia
//                         cases: repeatability, their trim angles' spread);
//   kind "initial_angle": the base case released from each of initial_angles_deg;
//   kind "mesh":          the base case on each of `levels` (names or mesh keys), the trim of each
//                         from a free run or from steady Cm at static_angles_deg, with Richardson
//                         extrapolation, its observed order and the grid-convergence index
//                         (mesh_study.hpp, grid_convergence.hpp).
// The study file's keys and what each kind must show to pass: docs/studies.md.
// Each run is a `freetrim run` child process (its own folder, log and checkpoints), `parallel`
// of them at once with the machine's cores shared out as OpenMP threads. Run again, a study
// keeps the runs that finished and resumes the ones that were stopped (SIGINT/SIGTERM reach the
// runs, which checkpoint and stop; the study then reports what it has and exits with 4). A run
// whose folder holds the outputs of another case (the study or a case file changed since) is
// refused (FolderError naming the runs and the keys), or with `force` run again from the start.
#include <nlohmann/json.hpp>
#include <string>

namespace ft::app {

// Throws io::CaseError naming the study file and the key for bad input. Returns the study table.
nlohmann::ordered_json run_study(const std::string& study_path, int parallel_override, const std::string& out_override,
                                 bool force);

}  // namespace ft::app
