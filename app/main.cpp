// freetrim: the command-line program. One subcommand per job; each has --help.
#include <CLI/CLI.hpp>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "build_info.hpp"
#include "case_geometry.hpp"
#include "io/case_file.hpp"
#include "io/case_schema.hpp"
#include "io/checkpoint.hpp"
#include "io/input_file.hpp"
#include "mesh/raw_mesh.hpp"
#include "adapt.hpp"
#include "estimate.hpp"
#include "bench.hpp"
#include "bench_distributed.hpp"
#include "partition.hpp"
#include "mesh_step.hpp"
#include "output_folder.hpp"
#include "placement.hpp"
#include "ranks.hpp"
#include "resume_check.hpp"
#include "run/unsteady.hpp"
#include "run_case.hpp"
#include "report.hpp"
#include "study.hpp"
#include "sweep.hpp"
#include "verification.hpp"
#include "verify_distributed.hpp"

namespace {

struct CaseArgs {
  std::string case_path, level, out;
  long max_steps = 0;       // run only: overrides dynamics.max_steps (0: the case's)
  long max_iterations = 0;  // run only: overrides steady.max_iterations (0: the case's)
  bool resume = false;      // run only: continue from the output folder's checkpoint
  bool force = false;       // replace the outputs of another case's run in the output folder
  bool json = false;
};

void add_case_args(CLI::App* cmd, CaseArgs& a) {
  cmd->add_option("case", a.case_path, "Case file (JSON), e.g. cases/note_case3.json")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--level", a.level, "Mesh level, overriding the case file's")
      ->check(CLI::IsMember({"coarse", "medium", "fine"}));
  cmd->add_option("--out", a.out, "Output folder (default: the case's output.dir)");
  cmd->add_flag("--json", a.json, "End stdout with one line of JSON: the summary");
  cmd->add_flag("--force", a.force,
                "Replace the outputs of another case's run in the output folder (those of an earlier run "
                "of the same case are always replaced)");
}

ft::io::Case load(const CaseArgs& a) {
  ft::io::Case c = ft::io::load_case(a.case_path);
  if (!a.level.empty()) ft::io::override_mesh_level(c, a.level);
  if (a.max_steps > 0) {
    c.dynamics.max_steps = a.max_steps;
    c.resolved["dynamics"]["max_steps"] = a.max_steps;
  }
  if (a.max_iterations > 0) {
    c.steady.max_iterations = a.max_iterations;
    c.resolved["steady"]["max_iterations"] = a.max_iterations;
  }
  return c;
}

std::string out_dir(const CaseArgs& a, const ft::io::Case& c) { return a.out.empty() ? c.output.dir : a.out; }

// Before the first write into a new run's folder: the earlier run's outputs go (output_folder.hpp).
std::function<void()> prepare_folder(const CaseArgs& a, const ft::io::Case& c) {
  return [&a, &c] { ft::app::prepare_output_folder(out_dir(a, c), c.resolved, a.force); };
}

// The mesh step on rank 0 (the one that writes the mesh files), its mesh and summary sent to the
// other ranks of a distributed run.
ft::app::MeshStep mesh_step_on_rank0(const std::function<ft::app::MeshStep()>& step) {
  ft::app::MeshStep s;
  if (ft::app::ranks().root()) s = step();
  ft::app::broadcast_mesh(s.mesh, s.summary);
  return s;
}

int cmd_mesh(const CaseArgs& a) {
  const ft::io::Case c = load(a);
  const auto step = ft::app::run_mesh_step(c, out_dir(a, c), true, prepare_folder(a, c));
  if (a.json) std::cout << step.summary.dump() << "\n";
  return 0;
}

int cmd_run(const CaseArgs& a) {
  const ft::io::Case c = load(a);
  std::cout << "case " << c.source << ": " << c.geometry.body << " at Mach " << c.flow.mach << ", alpha "
            << c.flow.alpha_deg << " deg, " << c.flow.flux << " order " << c.flow.order << ", dynamics "
            << c.dynamics.mode << "; time made nondimensional with the "
            << (c.flow.reference_velocity == ft::ReferenceVelocity::Sound ? "free-stream speed of sound"
                                                                          : "free-stream speed")
            << "\n";
  const std::string dir = out_dir(a, c);
  // (distributed: this rank's piece; a run is resumed on as many ranks as it ran on)
  const std::string checkpoint = ft::app::piece_path(dir + "/checkpoint.bin");
  if (a.resume && !std::filesystem::exists(checkpoint)) {
    std::cerr << "error: --resume: no " << checkpoint << " (nothing to resume"
              << (ft::app::ranks().distributed() || std::filesystem::exists(dir + "/pieces")
                      ? "; a run is resumed on the number of ranks it ran on"
                      : "")
              << ")\n";
    return 2;
  }
  if (a.resume && a.force) {
    std::cerr << "error: --resume and --force exclude each other (--force starts the run again)\n";
    return 2;
  }
  if (a.resume) {
    // The case the checkpoint was made with, recorded in it (case.json in the folder can be
    // edited): a key that changes the flow, mesh or motion must be the same.
    const nlohmann::ordered_json before = ft::run::checkpoint_case(checkpoint);
    if (const auto diff = ft::app::case_differences(before, c.resolved); !diff.empty()) {
      std::cerr << "error: --resume: " << c.source << " differs from the case of " << checkpoint << " in "
                << diff.size() << (diff.size() == 1 ? " key that changes" : " keys that change")
                << " the computed flow, mesh or motion: " << ft::app::list_of(diff)
                << "; only the stopping keys (trim criterion, max_steps, limit cycle) and the output "
                   "cadence may change; run without --resume to start again\n";
      return 2;
    }
    // A run at trim stays as it is (stepping on would run past the trim it found), unless the
    // case now asks for another criterion: then the motion goes on, bit for bit as if the run
    // had had that criterion from the start (the criterion does not act on the motion).
    std::ifstream in(dir + "/summary.json");
    const auto s = nlohmann::json::parse(in, nullptr, false);
    if (s.is_object() && s.value("criterion_met", false)) {
      // Going on is the same motion only for the same window with tolerances as strict or
      // stricter (a looser one would have stopped earlier; another window holds other samples).
      const auto& d = c.resolved["dynamics"];
      const bool known = before.contains("dynamics") && before["dynamics"].is_object();
      const auto old_d = known ? before["dynamics"] : nlohmann::ordered_json::object();
      // The old run's keys; one echoed before a key existed gets the key's default.
      auto was = [&](const char* k) -> nlohmann::ordered_json {
        return old_d.contains(k) ? old_d[k] : ft::io::find_schema_key(std::string("dynamics.") + k)->default_value;
      };
      bool stricter = known && was("trim_window") == d["trim_window"] && was("trim_criterion") == d["trim_criterion"] &&
                      was("trim_band_time") == d["trim_band_time"];
      bool strictly = false;  // the tolerances of the criterion that decides: eq. 13's two, or the band's
      const std::vector<const char*> tolerances = d["trim_criterion"] == "band"
                                                      ? std::vector<const char*>{"trim_band_deg"}
                                                      : std::vector<const char*>{"trim_rate_tol", "trim_cm_tol"};
      for (const char* k : tolerances) {
        const auto old_k = was(k);
        if (!old_k.is_number()) {
          stricter = false;
          break;
        }
        stricter = stricter && d[k].get<double>() <= old_k.get<double>();
        strictly = strictly || d[k].get<double>() < old_k.get<double>();
      }
      stricter = stricter && strictly;
      if (!stricter) {
        std::cerr << "error: --resume: the run in " << dir << " met the trim criterion after " << s.value("steps", 0L)
                  << " steps; nothing to resume (only a stricter "
                  << "trim_rate_tol or trim_cm_tol, or trim_band_deg, with the same criterion and windows goes on)\n";
        return 2;
      }
      std::cout << "the run met its trim criterion after " << s.value("steps", 0L)
                << " steps; going on to this case's stricter one\n";
    }
  }
  ft::io::Case mesh_case = c;
  if (a.resume) mesh_case.mesh.file = dir + "/mesh.ftm";  // the very mesh of the checkpoint
  // A new run replaces an earlier one's outputs once its inputs are read; a resume keeps them.
  const ft::app::MeshStep step = mesh_step_on_rank0([&] {
    return a.resume ? ft::app::run_mesh_step(mesh_case, dir, true)
                    : ft::app::run_mesh_step(mesh_case, dir, true, prepare_folder(a, c));
  });
  const nlohmann::ordered_json summary = ft::app::run_case(c, step.mesh, dir, step.summary, a.resume);
  if (a.json) std::cout << summary.dump() << "\n";
  // incomplete runs say why in summary.json
  return summary["status"] == "failed" ? 3 : summary["status"] == "interrupted" ? 4 : 0;
}

int cmd_verify(const std::string& name, const ft::verify::Options& opt, bool json) {
  // The distributed engine's check needs the ranks (app/ranks.hpp); the others run in one process.
  const nlohmann::ordered_json result =
      name == "distributed" ? ft::app::verify_distributed(opt) : ft::verify::run(name, opt);
  if (json) std::cout << result.dump() << "\n";
  return result["passed"].get<bool>() ? 0 : 1;
}

int cmd_schema(bool json, bool note) {
  if (note) {  // the note's method as case keys, to start a case file from
    std::cout << ft::io::note_settings().dump(2) << "\n";
    return 0;
  }
  const auto& schema = ft::io::case_schema();
  if (json) {
    nlohmann::ordered_json j = nlohmann::ordered_json::array();
    for (const auto& k : schema)
      j.push_back({{"key", k.path},
                   {"type", ft::io::describe_type(k)},
                   {"default", k.default_value},
                   {"required", k.required},
                   {"note", k.note_value},
                   {"doc", k.doc}});
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  for (const auto& k : schema) {
    std::cout << std::left << std::setw(36) << k.path << " " << ft::io::describe_type(k) << "\n"
              << std::setw(37) << "" << k.doc << "\n"
              << std::setw(37) << "" << (k.required ? "required" : "default " + k.default_value.dump());
    if (!k.note_value.is_null()) std::cout << "; the note's method: " << k.note_value.dump();
    std::cout << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // Under mpirun: MPI, this process's rank, and stdout from rank 0 only (ranks.hpp).
  ft::app::RankScope ranks_scope(&argc, &argv);
  std::cout.setf(std::ios::unitbuf);  // progress lines appear as they are written, also in logs
  // The mesh cache: a folder where each mesh is made once (make verify sets one for each call).
  if (const char* cache = std::getenv("FREETRIM_MESH_CACHE"); cache != nullptr) ft::meshgen::set_mesh_cache(cache);
  CLI::App app{
      "freetrim: trim angle of attack of a reentry capsule by free oscillation "
      "(ALE Euler on deforming tetrahedral meshes)"};
  app.require_subcommand(1);
  // --version: what the binary was built from (fixed at build time, cmake/build_info.cmake).
  {
    const int dirty = ft::build_info::dirty();
    app.set_version_flag("--version", std::string("freetrim ") + ft::build_info::version() + "\ncommit " +
                                          ft::build_info::commit() +
                                          (dirty == 1   ? " (with local changes)"
                                           : dirty == 0 ? ""
                                                        : " (local changes unknown)") +
                                          "\nbuild type " + ft::build_info::build_type());
  }

  CaseArgs mesh_args, run_args;
  auto* mesh = app.add_subcommand("mesh",
                                  "Mesh a case's fluid domain (or import its mesh file) "
                                  "and write the mesh and its quality summary");
  add_case_args(mesh, mesh_args);
  auto* run = app.add_subcommand("run",
                                 "Run a case: mesh, then solve (a steady solution at a fixed "
                                 "angle, or a free or prescribed pitching run after a steady start)");
  add_case_args(run, run_args);
  run->add_option("--max-steps", run_args.max_steps, "Time steps at most, overriding dynamics.max_steps")
      ->check(CLI::PositiveNumber);
  run->add_option("--max-iterations", run_args.max_iterations,
                  "Steady iterations at most, overriding steady.max_iterations")
      ->check(CLI::PositiveNumber);
  run->add_flag("--resume", run_args.resume,
                "Continue the motion run from the output folder's checkpoint.bin (after a stop, a "
                "signal or a kill), bit for bit as if it had not stopped");
  bool schema_json = false;
  auto* schema = app.add_subcommand("schema", "List every case-file key with its type and default");
  schema->add_flag("--json", schema_json, "As JSON");
  bool schema_note = false;
  schema->add_flag("--note", schema_note,
                   "Print the note's method as case keys (every key whose value the note fixes), as JSON");

  std::string verify_name;
  ft::verify::Options verify_opt;
  bool verify_json = false;
  auto* verify = app.add_subcommand("verify", "Run one verification and print its comparison");
  std::vector<std::string> verify_names = ft::verify::names();
  verify_names.push_back("distributed");  // (under mpirun: the ranks against one process)
  verify->add_option("name", verify_name, "Verification")->required()->check(CLI::IsMember(verify_names));
  verify->add_option("--level", verify_opt.level, "Mesh level (default: the one the threshold refers to)")
      ->check(CLI::IsMember({"coarse", "medium", "fine"}));
  verify->add_option("--steps", verify_opt.steps, "Time steps or iterations (default: the verification's)");
  verify->add_option("--studies", verify_opt.studies,
                     "mesh-families: the mesh-study folders to compare (two or more); adaptation: the uniform mesh "
                     "study's and the adapted mesh's");
  verify->add_option("--out", verify_opt.out_dir,
                     "uniqueness: folder for each start's body surface and the two most different flows (.vtu)");
  verify
      ->add_option("--order", verify_opt.order,
                   "uniqueness: the order of the solves from the four starts (1: first order from the same "
                   "second-order flows, the control that one flow is found where there is one)")
      ->check(CLI::IsMember({1, 2}));
  verify->add_option("--flux", verify_opt.flux, "consistency, uniqueness: this flux in place of note case 3's")
      ->check(CLI::IsMember(ft::io::find_schema_key("flow.flux")->choices));
  verify->add_flag("--json", verify_json, "End stdout with one line of JSON: the result");

  std::string study_path, study_out;
  int study_parallel = 0;
  auto* study = app.add_subcommand("study",
                                   "Run a study (the five note cases, initial angles, or three meshes with "
                                   "Richardson extrapolation) as parallel, resumable runs");
  study->add_option("study", study_path, "Study file (JSON), e.g. cases/study_five_cases.json")
      ->required()
      ->check(CLI::ExistingFile);
  study->add_option("--parallel", study_parallel, "Runs at once (overrides the study's \"parallel\")")
      ->check(CLI::PositiveNumber);
  study->add_option("--out", study_out, "Study folder (default: the study's output.dir)");
  bool study_json = false, study_force = false;
  study->add_flag("--json", study_json, "End stdout with one line of JSON: the study table");
  study->add_flag("--force", study_force,
                  "Run again the runs whose folders hold the outputs of another case (the study changed)");

  std::string report_dir;
  auto* report = app.add_subcommand("report",
                                    "Write index.html with its pictures for a run, sweep, study or "
                                    "verification folder");
  report->add_option("dir", report_dir, "The folder, e.g. reports/runs/note_case3")
      ->required()
      ->check(CLI::ExistingDirectory);

  CaseArgs sweep_args;
  std::string sweep_alpha;
  auto* sweep = app.add_subcommand("sweep",
                                   "Force-measuring method: steady Cm over a range of angles, "
                                   "and the trim angle where Cm crosses zero");
  add_case_args(sweep, sweep_args);
  sweep->add_option("--alpha", sweep_alpha, "Angles A0:dA:A1 in degrees, up (0:5:40) or down (26:-0.5:23)")->required();
  bool sweep_impulsive = false;
  sweep->add_flag("--impulsive", sweep_impulsive,
                  "Start every angle from the free stream (default: from the previous angle's solution)");
  std::string sweep_turn = "stream";
  sweep
      ->add_option("--turn", sweep_turn,
                   "What turns: stream (the free stream, the note's method), springs (the body, the mesh "
                   "deformed by the case's spring model; the stream stays at alpha_0) or rigid (the whole mesh)")
      ->check(CLI::IsMember({"stream", "springs", "rigid"}));

  ft::app::AdaptArgs adapt_args;
  bool adapt_json = false;
  auto* adapt = app.add_subcommand("adapt",
                                   "Adapt a mesh to converged steady flows: a Hessian-based size field, "
                                   "the adapted case and its mesh");
  adapt->add_option("runs", adapt_args.runs, "Folders of steady runs on one mesh (e.g. the angles of a static trim)")
      ->required()
      ->check(CLI::ExistingDirectory);
  adapt->add_option("--cells", adapt_args.cells, "Cells the adapted mesh should have")
      ->required()
      ->check(CLI::PositiveNumber);
  adapt->add_option("--out", adapt_args.out, "Folder for size_field.bin, case.json, mesh/ and adapt.json")->required();
  adapt->add_option("--variable", adapt_args.variable, "The scalar whose interpolation error is equidistributed")
      ->check(CLI::IsMember({"mach", "density", "pressure"}))
      ->capture_default_str();
  adapt->add_option("--norm", adapt_args.error_norm, "p of the L^p norm of that error (0: L^infinity)")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  adapt
      ->add_option("--min-size", adapt_args.min_size,
                   "Smallest size bound [D] (default: a quarter of the mesh's smallest)")
      ->check(CLI::PositiveNumber);
  adapt->add_option("--max-size", adapt_args.max_size, "Largest size bound [D] (default: the mesh's largest)")
      ->check(CLI::PositiveNumber);
  adapt
      ->add_option("--gradation", adapt_args.gradation,
                   "Largest growth of the size per unit length along an edge (default: the runs' mesh's own, "
                   "mesh.growth times mesh.size_scale)")
      ->check(CLI::PositiveNumber);
  adapt
      ->add_option("--body-faces", adapt_args.body_faces,
                   "Triangles the body's surface should have, sized by the wall pressure's interpolation "
                   "error (default: the body as the volume's indicator leaves it)")
      ->check(CLI::PositiveNumber);
  adapt->add_flag("--coarsen", adapt_args.coarsen,
                  "Let the field coarsen the mesh where the flow is smooth (default: sizes at most the "
                  "background's, which the flow refines)");
  adapt->add_flag("--json", adapt_json, "End stdout with one line of JSON: the figures");

  std::string estimate_case;
  bool estimate_json = false;
  auto* estimate = app.add_subcommand("estimate",
                                      "Modified-Newtonian estimate of the case's trim angle and "
                                      "slope dCm/dalpha, in under a second");
  estimate->add_option("case", estimate_case, "Case file (JSON)")->required()->check(CLI::ExistingFile);
  estimate->add_flag("--json", estimate_json, "End stdout with one line of JSON: the figures and the Cm(alpha) scan");

  std::string bench_level = "medium";
  int bench_threads = 2, bench_repeats = 40;
  std::string bench_case = "cases/note_case3.json";
  bool bench_json = false;
  auto* bench = app.add_subcommand(
      "bench", "Measure the solver's speed against the memory bandwidth (ns per cell, dual-time step)");
  bench->add_option("--case", bench_case, "Case whose flow and dynamics keys are the production operator and step")
      ->check(CLI::ExistingFile);
  bench->add_option("--level", bench_level, "Capsule mesh level")->check(CLI::IsMember({"coarse", "medium", "fine"}));
  bench->add_option("--threads", bench_threads, "Measure on 1 .. N OpenMP threads")->check(CLI::Range(1, 64));
  bench
      ->add_option(
          "--repeats", bench_repeats,
          "Residual evaluations timed per operator and thread count (the operators in turn; the median is printed)")
      ->check(CLI::Range(1, 100000));
  long bench_iterations = 20;
  bench
      ->add_option("--iterations", bench_iterations,
                   "Under mpirun: steady LU-SGS iterations timed in one process and on the ranks")
      ->check(CLI::Range(1, 100000));
  bench->add_flag("--json", bench_json, "End stdout with one line of JSON: the figures");

  std::string partition_level = "fine", partition_markdown;
  std::vector<int> partition_parts{2, 8, 64, 512};
  std::string partition_case = "cases/note_case3.json";
  bool partition_json = false;
  auto* partition = app.add_subcommand(
      "partition",
      "Partition a capsule mesh with METIS: ghost cells, neighbours and a model of distributed efficiency");
  partition->add_option("--level", partition_level, "Capsule mesh level")
      ->check(CLI::IsMember({"coarse", "medium", "fine"}));
  partition->add_option("--parts", partition_parts, "Part counts (comma-separated)")
      ->delimiter(',')
      ->check(CLI::Range(1, 1 << 20));
  partition->add_option("--case", partition_case, "Case whose flow keys set the time per cell")
      ->check(CLI::ExistingFile);
  partition->add_option("--markdown", partition_markdown, "Write the statistics and the model to this file");
  partition->add_flag("--json", partition_json, "End stdout with one line of JSON: the figures");

  CLI11_PARSE(app, argc, argv);
  const ft::app::Ranks& ranks = ft::app::ranks();
  if (ranks.distributed() && !(*run || *sweep || *verify || *bench)) {
    if (ranks.root())
      std::cerr << "error: freetrim " << app.get_subcommands().front()->get_name() << " runs in one process; on "
                << ranks.ranks << " MPI ranks only run, sweep, verify and bench are distributed\n";
    return 2;
  }
  if (ranks.distributed() && *verify && verify_name != "distributed") {
    if (ranks.root())
      std::cerr << "error: freetrim verify " << verify_name << " runs in one process; on " << ranks.ranks
                << " MPI ranks only 'verify distributed' runs\n";
    return 2;
  }
  // An error on one rank of several stops every rank (another may wait for it in an exchange);
  // its line names the rank.
  const std::string where =
      ranks.distributed() ? "rank " + std::to_string(ranks.rank) + " of " + std::to_string(ranks.ranks) + ": " : "";
  try {
    if (*mesh) return cmd_mesh(mesh_args);
    if (*run) return cmd_run(run_args);
    if (*schema) return cmd_schema(schema_json, schema_note);
    if (*verify) return cmd_verify(verify_name, verify_opt, verify_json);
    if (*sweep) {
      const std::vector<double> alphas = ft::app::parse_alpha_range(sweep_alpha);
      const ft::io::Case c = load(sweep_args);
      const std::string dir = out_dir(sweep_args, c);
      const ft::app::MeshStep step =
          mesh_step_on_rank0([&] { return ft::app::run_mesh_step(c, dir, true, prepare_folder(sweep_args, c)); });
      const auto result = ft::app::run_sweep(c, step.mesh, alphas, dir, sweep_impulsive, sweep_turn);
      if (sweep_args.json) std::cout << result.dump() << "\n";
      return 0;
    }
    if (*report) {
      ft::app::write_report(report_dir);
      return 0;
    }
    if (*study) {
      const auto result = ft::app::run_study(study_path, study_parallel, study_out, study_force);
      if (study_json) std::cout << result.dump() << "\n";
      // 0: every run met the criterion, or (a study of short runs, "max_steps") none failed
      const bool short_runs_ok = result.contains("max_steps") && result["runs_failed"] == 0;
      return result["status"] == "interrupted" ? 4 : result["status"] == "complete" || short_runs_ok ? 0 : 1;
    }
    if (*adapt) {
      const auto result = ft::app::run_adapt(adapt_args);
      if (adapt_json) std::cout << result.dump() << "\n";
      return 0;
    }
    if (*estimate) {
      const auto result = ft::app::run_estimate(ft::io::load_case(estimate_case));
      if (estimate_json) std::cout << result.dump() << "\n";
      return 0;
    }
    if (*partition) {
      const auto result = ft::app::run_partition(partition_level, partition_parts, partition_case, partition_markdown);
      if (partition_json) std::cout << result.dump() << "\n";
      return 0;
    }
    if (*bench && ranks.distributed()) {
      const auto result = ft::app::run_bench_distributed(bench_level, bench_repeats, bench_iterations, bench_case);
      if (bench_json) std::cout << result.dump() << "\n";
      // The ranks' residual must be the whole mesh's to rounding (rank 0 decides; the exit code
      // is the job's).
      if (ranks.root() && result.value("residual_matches", false) != true) {
        std::cerr << "error: bench: the ranks' residual differs from the whole mesh's by more than 1e-13 (relative, "
                     "2-norm)\n";
        return ranks_scope.failed(1);
      }
      return 0;
    }
    if (*bench) {
      const auto result = ft::app::run_bench(bench_level, bench_threads, bench_repeats, bench_case);
      if (bench_json) std::cout << result.dump() << "\n";
      // The residuals must be the same bits on any number of threads (a race or an unordered sum
      // breaks it): the one thing a benchmark can fail on.
      if (result.value("identical_across_threads", false) != true) {
        std::cerr << "error: bench: the residuals differ across thread counts\n";
        return 1;
      }
      return 0;
    }
  } catch (const ft::io::CaseError& e) {
    std::cerr << where + "error: " + e.what() + "\n";
    return ranks_scope.failed(2);
  } catch (const ft::mesh::MeshError& e) {
    std::cerr << where + "error: " + e.what() + "\n";
    return ranks_scope.failed(2);
  } catch (const ft::io::CheckpointError& e) {  // read before anything is written: a bad input
    std::cerr << where + "error: " + e.what() + "\n";
    return ranks_scope.failed(2);
  } catch (const ft::app::FolderError& e) {
    std::cerr << where + "error: " + e.what() + "\n";
    return ranks_scope.failed(2);
  } catch (const std::bad_alloc&) {
    std::cerr << where + "error: out of memory (an input asks for more than this machine has)\n";
    return ranks_scope.failed(1);
  } catch (const nlohmann::json::exception& e) {
    // Inputs are checked where they are read (naming the file and the key); this is a bug's net.
    std::cerr << where + "error: unexpected JSON value: " + ft::io::cut(e.what(), 200) + "\n";
    return ranks_scope.failed(1);
  } catch (const std::exception& e) {
    std::cerr << where + "error: " + ft::io::cut(e.what(), 2000) + "\n";
    return ranks_scope.failed(1);
  }
  return 0;
}
