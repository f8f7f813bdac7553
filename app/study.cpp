#include "study.hpp"

#include <omp.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <cstring>
#include <algorithm>

#include "mesh_study.hpp"
#include "variant_study.hpp"
#include "output_folder.hpp"
#include "resume_check.hpp"
#include "study_verdict.hpp"
#include "io/case_file.hpp"
#include "io/input_file.hpp"
#include "io/json_input.hpp"
#include "io/output_file.hpp"

namespace ft::app {

namespace {
namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

volatile std::sig_atomic_t g_study_stop = 0;
extern "C" void study_stop(int) { g_study_stop = 1; }

struct Member {
  std::string name, case_path, dir;
  double alpha0 = NAN;        // kind "initial_angle": the release angle
  std::string level;          // kind "mesh": the level's name; kind "variants": the variant's
  double alpha_static = NAN;  // kind "mesh" from static trims: the steady run's angle
};

[[noreturn]] void bad(const std::string& file, const std::string& key, const std::string& what) {
  throw io::CaseError(file + ": key \"" + key + "\": " + what);
}

json read_json(const std::string& path, const std::string& what) {
  return io::read_json_input(path, what);  // a regular file, bounded in size and depth
}

// Members a study may have: each is a run of minutes to hours.
constexpr size_t kMaxMembers = 1000;

std::string number_name(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The members of the study, their case files written into the study folder.
std::vector<Member> members_of(const std::string& path, const json& st, const std::string& dir) {
  const std::string kind = st["kind"];
  std::vector<Member> out;
  auto derived = [&](const std::string& name, const json& base, const fs::path& source_dir) {
    // The member's folder and case file are named after it: a name, never a path out of the study.
    if (const std::string why = io::not_a_plain_name(name); !why.empty())
      bad(path, "name", "a run's name must be a plain file name; \"" + io::cut(name) + "\" " + why);
    Member m;
    m.name = name;
    m.dir = dir + "/" + name;
    m.case_path = dir + "/" + name + ".json";
    json j = base;
    j["name"] = name;
    j["output"]["dir"] = m.dir;
    // A relative mesh file is relative to the case file it came from, which now lies elsewhere.
    if (j.contains("mesh") && j["mesh"].contains("file") && j["mesh"]["file"].is_string() &&
        fs::path(j["mesh"]["file"].get<std::string>()).is_relative())
      j["mesh"]["file"] = (fs::absolute(source_dir) / j["mesh"]["file"].get<std::string>()).lexically_normal().string();
    io::write_file_atomic(m.case_path, j.dump(2) + "\n");
    return m;
  };
  // "overrides" is merged into every case before the study varies it (RFC 7386 merge patch): the
  // same cases on another mesh, or with shorter runs, without copies of the case files.
  auto patched = [&](json j) {
    if (st.contains("overrides")) j.merge_patch(st["overrides"]);
    return j;
  };
  if (kind == "cases") {
    if (!st.contains("cases") || !st["cases"].is_array() || st["cases"].empty())
      bad(path, "cases", "a non-empty list of case files is required for kind \"cases\"");
    if (st["cases"].size() > kMaxMembers) bad(path, "cases", "at most " + std::to_string(kMaxMembers) + " runs");
    for (const auto& c : st["cases"]) {
      if (!c.is_string()) bad(path, "cases", "each entry must be a case file's path");
      const std::string file = c;
      const json j = patched(read_json(file, "case file"));
      if (!j.is_object()) bad(file, "", "a case file must hold a JSON object");
      if (j.contains("name") && !j["name"].is_string()) bad(file, "name", "must be a string");
      const std::string name = j.contains("name") ? j["name"].get<std::string>() : fs::path(file).stem().string();
      out.push_back(derived(name, j, fs::path(file).parent_path()));
    }
    return out;
  }
  if (!st.contains("base_case") || !st["base_case"].is_string())
    bad(path, "base_case", "the base case file is required for kind \"" + kind + "\"");
  const std::string base_file = st["base_case"];
  const json base = patched(read_json(base_file, "base case file"));
  if (!base.is_object()) bad(base_file, "", "a case file must hold a JSON object");
  if (base.contains("name") && !base["name"].is_string()) bad(base_file, "name", "must be a string");
  const std::string base_name =
      base.contains("name") ? base["name"].get<std::string>() : fs::path(base_file).stem().string();
  if (kind == "initial_angle") {
    if (!st.contains("initial_angles_deg") || !st["initial_angles_deg"].is_array() || st["initial_angles_deg"].empty())
      bad(path, "initial_angles_deg", "a non-empty list of angles is required for kind \"initial_angle\"");
    if (st["initial_angles_deg"].size() > kMaxMembers)
      bad(path, "initial_angles_deg", "at most " + std::to_string(kMaxMembers) + " runs");
    for (const auto& a : st["initial_angles_deg"]) {
      if (!a.is_number()) bad(path, "initial_angles_deg", "each entry must be a number (degrees)");
      json j = base;
      j["flow"]["alpha_deg"] = a;
      Member m = derived(base_name + "_alpha" + number_name(a.get<double>()), j, fs::path(base_file).parent_path());
      m.alpha0 = a.get<double>();
      out.push_back(m);
    }
    return out;
  }
  // One steady run (dynamics.mode "fixed") of case j at each angle, for a mesh level or a variant.
  auto add_static_runs = [&](const json& j, const std::string& group, const std::vector<double>& angles) {
    for (double a : angles) {
      json ja = j;
      ja["dynamics"] = {{"mode", "fixed"}};
      ja["flow"]["alpha_deg"] = a;
      Member m = derived(base_name + "_" + group + "_alpha" + number_name(a), ja, fs::path(base_file).parent_path());
      m.level = group;
      m.alpha_static = a;
      out.push_back(m);
    }
  };
  if (kind == "variants") {  // each variant's overrides merged into the base case
    const bool free = variant_study_trim_from(path, st) == "free";
    const std::vector<double> angles = free ? std::vector<double>{} : mesh_study_static_angles(path, st);
    for (const StudyVariant& v : study_variants(path, st)) {
      json j = base;
      j.merge_patch(v.overrides);
      if (!free) {
        add_static_runs(j, v.name, angles);
        continue;
      }
      Member m = derived(base_name + "_" + v.name, j, fs::path(base_file).parent_path());  // its own free run
      m.level = v.name;
      out.push_back(m);
    }
    return out;
  }
  // kind "mesh": each level's mesh keys merged into the base case's; from static trims, one steady
  // run per level and angle, else one free run per level.
  const std::string trim_from = mesh_study_trim_from(path, st);
  const std::vector<double> angles = trim_from == "static" ? mesh_study_static_angles(path, st) : std::vector<double>{};
  for (const MeshStudyLevel& level : mesh_study_levels(path, st)) {
    json j = base;
    if (j["mesh"].contains("file")) j["mesh"].erase("file");
    j["mesh"].merge_patch(level.mesh);
    if (angles.empty()) {
      Member m = derived(base_name + "_" + level.name, j, fs::path(base_file).parent_path());
      m.level = level.name;
      out.push_back(m);
      continue;
    }
    add_static_runs(j, level.name, angles);
  }
  return out;
}

// Runs whose geometry, mesh, flow and steady keys are the same (the five note cases: only the
// dynamics differ) share one steady start: each later one takes the first one's
// steady_start.bin (steady.start_from), the same bits as solving it again.
void share_steady_starts(const std::vector<Member>& members) {
  std::map<std::string, std::string> first;  // the sections' text -> the first run's start file
  for (const auto& m : members) {
    json j = read_json(m.case_path, "run's case file");
    if (j.contains("steady") && j["steady"].contains("start_from")) continue;  // the case's own
    json key;
    for (const char* k : {"geometry", "mesh", "flow", "steady"}) key[k] = j.contains(k) ? j[k] : json::object();
    const auto [it, inserted] = first.emplace(key.dump(), fs::absolute(m.dir + "/steady_start.bin").string());
    if (inserted) continue;
    j["steady"]["start_from"] = it->second;
    io::write_file_atomic(m.case_path, j.dump(2) + "\n");
  }
}

json read_summary(const Member& m) {
  std::ifstream in(m.dir + "/summary.json");
  if (!in) return nullptr;
  try {
    return json::parse(in);
  } catch (const json::parse_error&) {
    return nullptr;
  }
}

bool finished(const json& s) {
  return s.is_object() && s.contains("status") &&
         (s["status"] == "complete" || s["status"] == "incomplete" || s["status"] == "failed");
}

// The members whose folders hold the outputs of another case (the study, its base case or a
// member's case file changed since they ran), each with the keys that differ: their results
// describe another case and must not enter the table.
std::map<size_t, std::string> members_with_other_outputs(const std::vector<Member>& members) {
  std::map<size_t, std::string> out;
  for (size_t i = 0; i < members.size(); ++i) {
    const Member& m = members[i];
    if (earlier_outputs(m.dir).empty()) continue;
    std::ifstream in(m.dir + "/case.json");
    const auto before = json::parse(in, nullptr, false);
    const json now = io::load_case(m.case_path).resolved;
    if (!before.is_object()) {
      out[i] = "outputs without a readable case.json";
    } else if (const auto diff = case_differences(before, now); !diff.empty()) {
      out[i] = list_of(diff, 3);
    }
  }
  return out;
}

pid_t launch(const std::string& exe, const Member& m, bool resume, bool force, long max_steps, int threads,
             const std::string& mesh_cache) {
  fs::create_directories(m.dir);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("study: fork failed: ") + std::strerror(errno));
  if (pid > 0) return pid;
  // The child: its log, its share of the cores, then `freetrim run`.
  const std::string log = m.dir + "/run.log";
  FILE* f = std::freopen(log.c_str(), resume ? "a" : "w", stdout);
  if (f) dup2(fileno(stdout), fileno(stderr));
  setenv("OMP_NUM_THREADS", std::to_string(threads).c_str(), 1);
  if (!mesh_cache.empty()) setenv("FREETRIM_MESH_CACHE", mesh_cache.c_str(), 1);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  std::vector<std::string> args{exe, "run", m.case_path};
  if (resume) args.push_back("--resume");
  if (force) args.push_back("--force");
  if (max_steps > 0) args.insert(args.end(), {"--max-steps", std::to_string(max_steps)});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // The study's own binary through /proc/self/exe (the fork's is the parent's), not the file at
  // its path: a rebuild during a long study must not give its later members another program.
  execv("/proc/self/exe", argv.data());
  std::perror("study: exec freetrim");
  _exit(127);
}
}  // namespace

json run_study(const std::string& path, int parallel_override, const std::string& out_override, bool force) {
  const json st = read_json(path, "study file");
  if (!st.is_object()) throw io::CaseError(path + ": a study file is one JSON object");
  const std::vector<std::string> keys{"name",
                                      "kind",
                                      "cases",
                                      "base_case",
                                      "initial_angles_deg",
                                      "levels",
                                      "trim_from",
                                      "static_angles_deg",
                                      "variants",
                                      "parallel",
                                      "max_steps",
                                      "overrides",
                                      "output"};
  for (const auto& [k, v] : st.items())
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) {
      const std::string near = io::closest_name(k, keys);
      bad(path, k, "unknown key" + (near.empty() ? "" : " (did you mean \"" + near + "\"?)"));
    }
  if (!st.contains("kind") || !st["kind"].is_string() ||
      (st["kind"] != "cases" && st["kind"] != "initial_angle" && st["kind"] != "mesh" && st["kind"] != "variants"))
    bad(path, "kind", "required, one of \"cases\", \"initial_angle\", \"mesh\", \"variants\"");
  const std::string kind = st["kind"];
  if (kind != "mesh" && st.contains("levels")) bad(path, "levels", "only for kind \"mesh\"");
  if (kind != "mesh" && kind != "variants" && st.contains("trim_from"))
    bad(path, "trim_from", "only for kinds \"mesh\" and \"variants\"");
  if (kind != "mesh" && kind != "variants" && st.contains("static_angles_deg"))
    bad(path, "static_angles_deg", "only for kinds \"mesh\" and \"variants\"");
  if (kind != "variants" && st.contains("variants")) bad(path, "variants", "only for kind \"variants\"");
  if (st.contains("overrides") && !st["overrides"].is_object())
    bad(path, "overrides", "must be an object of case keys, merged into every run's case");
  // Each key's type checked here, so that no raw JSON type error reaches the user.
  if (st.contains("name") && (!st["name"].is_string() || !io::not_a_plain_name(st["name"].get<std::string>()).empty()))
    bad(path, "name", "must be a plain file name (the default folder's last part)");
  const std::string name = st.contains("name") ? st["name"].get<std::string>() : fs::path(path).stem().string();
  if (st.contains("parallel") &&
      (!st["parallel"].is_number_integer() || st["parallel"].get<long>() < 1 || st["parallel"].get<long>() > 256))
    bad(path, "parallel", "must be an integer from 1 to 256");
  int parallel = st.contains("parallel") ? st["parallel"].get<int>() : 1;
  if (parallel_override > 0) parallel = parallel_override;
  if (st.contains("max_steps") && (!st["max_steps"].is_number_integer() || st["max_steps"].get<long>() < 0 ||
                                   st["max_steps"].get<long>() > 100000000))
    bad(path, "max_steps", "must be an integer from 0 to 100000000");
  const long max_steps = st.contains("max_steps") ? st["max_steps"].get<long>() : 0;
  if (st.contains("output") &&
      (!st["output"].is_object() || (st["output"].contains("dir") && !st["output"]["dir"].is_string())))
    bad(path, "output", "must be an object { \"dir\": \"folder\" }");
  std::string dir = "reports/studies/" + name;
  if (st.contains("output") && st["output"].contains("dir")) dir = st["output"]["dir"];
  if (!out_override.empty()) dir = out_override;
  fs::create_directories(dir);

  const std::vector<Member> members = members_of(path, st, dir);
  share_steady_starts(members);
  for (const auto& m : members) io::load_case(m.case_path);  // every member valid before any runs
  const std::map<size_t, std::string> stale = members_with_other_outputs(members);
  if (!stale.empty() && !force) {
    std::vector<std::string> which;
    for (const auto& [i, why] : stale) which.push_back(members[i].name + " (" + why + ")");
    throw FolderError("study folder " + dir + ": the runs " + list_of(which, 4) +
                      " were made with another case; choose another --out, or add --force to run them again");
  }
  // The cores shared out, but never more threads than the caller allows (OMP_NUM_THREADS: make
  // verify's quick profile runs a study beside another step, one thread each).
  const int threads = std::max(1, std::min(omp_get_max_threads(), omp_get_num_procs() / parallel));
  // The runs of one mesh level (a static mesh study's angles) read one mesh: the caller's cache
  // (FREETRIM_MESH_CACHE, as make verify sets it) or the study folder's own.
  const char* cache_env = std::getenv("FREETRIM_MESH_CACHE");
  const std::string mesh_cache =
      cache_env != nullptr && *cache_env != '\0' ? "" : fs::absolute(dir + "/mesh_cache").string();
  const std::string exe = fs::read_symlink("/proc/self/exe").string();
  std::cout << "study " << name << " (" << kind << "): " << members.size() << " runs, " << parallel
            << " at a time with " << threads << " threads each; folder " << dir << "\n";

  struct sigaction sa {};
  sa.sa_handler = study_stop;  // no SA_RESTART: waitpid returns on a signal
  sigemptyset(&sa.sa_mask);
  struct sigaction old_int {
  }, old_term{};
  g_study_stop = 0;
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);

  std::map<pid_t, size_t> running;
  std::set<size_t> interrupted;
  // The order the runs start in: as listed, but a static mesh study's by angle first, so that
  // the runs beside each other are of different levels and each level is meshed once (the
  // first run of a level meshes it into the cache; the level's later runs read it).
  std::vector<size_t> order(members.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return !std::isnan(members[a].alpha_static) && members[a].alpha_static < members[b].alpha_static;
  });
  size_t next = 0;  // (in order)
  auto start_next = [&]() {
    while (next < members.size() && !g_study_stop) {
      const size_t i = order[next];
      const Member& m = members[i];
      const bool rerun = stale.count(i) > 0;  // (--force) outputs of another case: run afresh
      const json s = rerun ? json(nullptr) : read_summary(m);
      if (finished(s)) {
        std::cout << "  " << m.name << ": done before (" << s["status"].get<std::string>() << ")\n";
        ++next;
        continue;
      }
      const bool resume = fs::exists(m.dir + "/checkpoint.bin") && s.is_object();
      std::cout << "  " << m.name << ": "
                << (resume  ? "resuming"
                    : rerun ? "running again (--force)"
                            : "starting")
                << " (log " << m.dir << "/run.log)\n"
                << std::flush;
      running[launch(exe, m, resume, rerun, max_steps, threads, mesh_cache)] = i;
      ++next;
      return;
    }
  };
  while (running.size() < size_t(parallel) && next < members.size() && !g_study_stop) start_next();
  bool forwarded = false;
  while (!running.empty()) {
    if (g_study_stop && !forwarded) {                       // (also when the signal came outside waitpid)
      for (const auto& [p, i] : running) kill(p, SIGTERM);  // they checkpoint and stop
      forwarded = true;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) continue;  // EINTR: a signal; the loop forwards it
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const size_t i = it->second;
    running.erase(it);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::cout << "  " << members[i].name << ": exit " << code << "\n" << std::flush;
    if (code == 4) interrupted.insert(i);
    if (!g_study_stop)
      while (running.size() < size_t(parallel) && next < members.size()) {
        const size_t before = next;
        start_next();
        if (next == before) break;
      }
  }
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);

  // The table.
  json rows = json::array();
  std::vector<double> trims;
  bool all_met = true;
  for (const auto& m : members) {
    const json s = read_summary(m);
    json row{{"run", m.name}};
    if (!std::isnan(m.alpha0)) row["initial_alpha_deg"] = m.alpha0;
    if (!m.level.empty()) row["level"] = m.level;
    if (s.is_object()) {
      for (const char* k : {"status", "reason", "alpha_trim_deg", "criterion_met", "steps", "physical_time",
                            "wall_seconds", "solve_seconds", "peak_memory_mib", "cells"})
        if (s.contains(k)) row[k] = s[k];
      if (s.contains("motion") && s["motion"].contains("final_alpha_deg"))
        row["final_alpha_deg"] = s["motion"]["final_alpha_deg"];
      if (s.contains("motion") && s["motion"].contains("stopped_by")) row["stopped_by"] = s["motion"]["stopped_by"];
      if (row.value("stopped_by", "") == "limit_cycle")
        row["limit_cycle_amplitude_deg"] = s["motion"]["limit_cycle"]["amplitude_deg"];
      if (s.contains("mesh"))
        for (const char* k : {"min_dihedral_deg", "shoulder_edges_along"})
          if (s["mesh"].contains(k)) row[k] = s["mesh"][k];
      if (!std::isnan(m.alpha_static) && s.contains("steady")) {  // a steady run of a static mesh study
        row["alpha_deg"] = m.alpha_static;
        for (const char* k : {"cm", "iterations", "residual_drop_orders", "seconds"})
          if (s["steady"].contains(k)) row[k] = s["steady"][k];
        if (s["steady"].contains("stopped_by")) row["stopped_by"] = s["steady"]["stopped_by"];
      }
    } else {
      row["status"] = "not run";
    }
    // A run at a stationary limit cycle has not settled: its cycle's mean (alpha_trim_deg in its
    // row) is no trim, and the study does not count it (study_verdict.hpp).
    // A steady run has met its criterion when it converged (status "complete": not stopped by
    // steady.max_iterations); its Cm enters its level's static trim.
    const bool steady_run = !std::isnan(m.alpha_static);
    const bool met = steady_run ? row["status"] == "complete"
                                : row.contains("alpha_trim_deg") && row["alpha_trim_deg"].is_number() &&
                                      row.contains("criterion_met") && row["criterion_met"] == true;
    all_met = all_met && met;
    if (met && !steady_run) trims.push_back(row["alpha_trim_deg"]);
    rows.push_back(row);
  }
  json out{{"study", name}, {"kind", kind}, {"file", path}, {"runs", rows}};
  if (max_steps > 0) out["max_steps"] = max_steps;
  // Failed: every run that did not end as a run ends (criterion met, or its step limit): "failed",
  // and "running" or "not run" left by a crash or a kill.
  out["runs_failed"] = std::count_if(
      rows.begin(), rows.end(), [](const json& r) { return r["status"] != "complete" && r["status"] != "incomplete"; });
  if (!trims.empty()) {
    const auto [lo, hi] = std::minmax_element(trims.begin(), trims.end());
    double mean = 0;
    for (double v : trims) mean += v / double(trims.size());
    out["trim_mean_deg"] = mean;
    out["trim_spread_deg"] = *hi - *lo;
  }
  if (kind == "mesh") {
    const std::string trim_from = mesh_study_trim_from(path, st);
    out["trim_from"] = trim_from;
    if (trim_from == "static") out["static_angles_deg"] = mesh_study_static_angles(path, st);
    out["levels"] = mesh_study_level_rows(mesh_study_levels(path, st), rows, trim_from);
    if (const json r = mesh_study_richardson(out["levels"]); !r.is_null()) out["richardson"] = r;
  }
  if (kind == "variants") {
    const std::string trim_from = variant_study_trim_from(path, st);
    out["trim_from"] = trim_from;
    if (trim_from == "static") out["static_angles_deg"] = mesh_study_static_angles(path, st);
    out["variants"] = variant_study_rows(study_variants(path, st), rows, trim_from);
  }
  const bool stopped = g_study_stop || !interrupted.empty();
  out["status"] = stopped ? "interrupted" : all_met ? "complete" : "incomplete";
  const StudyVerdict verdict = study_verdict(out);
  out["criterion"] = verdict.threshold;
  out["measured"] = verdict.measured;
  out["passed"] = verdict.passed;
  io::write_file_atomic(dir + "/study.json", out.dump(2) + "\n");
  std::ofstream csv(dir + "/study.csv");
  csv << "run,initial_alpha_deg,level,cells,status,criterion_met,stopped_by,alpha_trim_deg,limit_cycle_amplitude_deg,"
         "steps,"
         "physical_time,wall_seconds,alpha_deg,cm\n";
  auto field = [](const json& r, const char* k) {
    return r.contains(k) ? (r[k].is_string() ? r[k].get<std::string>() : r[k].dump()) : std::string();
  };
  for (const auto& r : rows)
    csv << field(r, "run") << "," << field(r, "initial_alpha_deg") << "," << field(r, "level") << ","
        << field(r, "cells") << "," << field(r, "status") << "," << field(r, "criterion_met") << ","
        << field(r, "stopped_by") << "," << field(r, "alpha_trim_deg") << "," << field(r, "limit_cycle_amplitude_deg")
        << "," << field(r, "steps") << "," << field(r, "physical_time") << "," << field(r, "wall_seconds") << ","
        << field(r, "alpha_deg") << "," << field(r, "cm") << "\n";
  io::close_checked(csv, dir + "/study.csv");
  auto shown = [&](const json& r, const char* k, int digits) {  // the console table's numbers, rounded
    if (!r.contains(k) || !r[k].is_number_float()) return field(r, k);
    std::ostringstream v;
    v << std::setprecision(digits) << r[k].get<double>();
    return v.str();
  };
  auto whole = [&](const json& r, const char* k) {  // a number of MiB or seconds, without decimals
    if (!r.contains(k) || !r[k].is_number()) return field(r, k);
    std::ostringstream v;
    v << std::fixed << std::setprecision(0) << r[k].get<double>();
    return v.str();
  };
  const bool steady_runs = out.value("trim_from", "") == "static";  // (a static mesh study: steady runs)
  int name_width = 28;                                              // the longest run's name and two spaces
  for (const auto& r : rows) name_width = std::max(name_width, int(field(r, "run").size()) + 2);
  std::cout << "\n" << std::left << std::setw(name_width) << "run" << std::setw(14) << "status";
  if (steady_runs)
    std::cout << std::setw(10) << "alpha_deg" << std::setw(16) << "Cm" << std::setw(12) << "iterations"
              << "s\n";
  else
    std::cout << std::setw(16) << "alpha_trim_deg" << std::setw(8) << "steps" << std::setw(10) << "time"
              << "wall s\n";
  for (const auto& r : rows) {
    std::cout << std::setw(name_width) << field(r, "run") << std::setw(14)
              << (field(r, "stopped_by") == "limit_cycle" ? "limit cycle" : field(r, "status"));
    if (steady_runs)
      std::cout << std::setw(10) << field(r, "alpha_deg") << std::setw(16) << shown(r, "cm", 6) << std::setw(12)
                << field(r, "iterations") << shown(r, "seconds", 5) << "\n";
    else
      std::cout << std::setw(16) << shown(r, "alpha_trim_deg", 8) << std::setw(8) << field(r, "steps") << std::setw(10)
                << shown(r, "physical_time", 5) << shown(r, "wall_seconds", 5) << "\n";
  }
  std::cout << std::right;
  if (out.contains("trim_spread_deg"))
    std::cout << "trim angle: mean " << out["trim_mean_deg"].get<double>() << " deg, spread "
              << out["trim_spread_deg"].get<double>() << " deg over " << trims.size() << " runs\n";
  if (out.contains("levels")) {
    std::cout << "\n"
              << std::left << std::setw(16) << "level" << std::setw(10) << "cells" << std::setw(10) << "min dih"
              << std::setw(10) << "shoulder" << std::setw(10) << "MiB" << std::setw(10) << "s/run"
              << "alpha_trim_deg\n";
    for (const auto& l : out["levels"])
      std::cout << std::setw(16) << field(l, "level") << std::setw(10) << field(l, "cells") << std::setw(10)
                << shown(l, "min_dihedral_deg", 4) << std::setw(10) << shown(l, "shoulder_edges_along", 3)
                << std::setw(10) << whole(l, "peak_memory_mib") << std::setw(10) << whole(l, "solve_seconds_per_run")
                << (l.contains("alpha_trim_deg") ? shown(l, "alpha_trim_deg", 8)
                                                 : "- (" + field(l, "why_no_trim") + ")")
                << "\n";
    std::cout << std::right;
  }
  if (out.contains("variants")) {
    std::cout << "\n"
              << std::left << std::setw(28) << "variant" << std::setw(16) << "alpha_trim_deg"
              << "minus the first\n";
    for (const auto& v : out["variants"])
      std::cout << std::setw(28) << field(v, "variant") << std::setw(16)
                << (v.contains("alpha_trim_deg") ? shown(v, "alpha_trim_deg", 8) : "-")
                << (v.contains("trim_minus_first_deg") ? shown(v, "trim_minus_first_deg", 4)
                    : v.contains("why_no_trim")        ? field(v, "why_no_trim")
                                                       : "-")
                << "\n";
    std::cout << std::right;
  }
  if (out.contains("richardson") && out["richardson"]["observed_order"].is_number())
    std::cout << "Richardson: observed order " << out["richardson"]["observed_order"].get<double>() << ", extrapolated "
              << out["richardson"]["alpha_trim_extrapolated_deg"].get<double>() << " deg, GCI(fine) "
              << 100 * out["richardson"]["gci_fine"].get<double>() << " % ("
              << out["richardson"]["gci_fine_deg"].get<double>() << " deg)\n";
  std::cout << "wrote " << dir << "/study.json, " << dir << "/study.csv\n";
  return out;
}

}  // namespace ft::app
