#include "output_folder.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "resume_check.hpp"

namespace ft::app {

namespace fs = std::filesystem;

namespace {
bool starts_ends(const std::string& s, const std::string& head, const std::string& tail) {
  return s.size() >= head.size() + tail.size() && s.compare(0, head.size(), head) == 0 &&
         s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

bool is_output_name(const std::string& f) {
  static const std::vector<std::string> names{"case.json",
                                              "mesh.ftm",
                                              "mesh.vtu",
                                              "mesh_summary.json",
                                              "summary.json",
                                              "history.csv",
                                              "history_motion.csv",
                                              "checkpoint.bin",
                                              "steady_start.bin",
                                              "fields.vtu",
                                              "surface.vtu",
                                              "fields.pvd",
                                              "last_good_fields.vtu",
                                              "fields.pvtu",
                                              "surface.pvtu",
                                              "last_good_fields.pvtu",
                                              "sweep.csv",
                                              "sweep_summary.json",
                                              "index.html"};
  if (std::find(names.begin(), names.end(), f) != names.end()) return true;
  // The series and the sweep's angles, the report's pictures, temporaries of atomic writes.
  return starts_ends(f, "fields_", ".vtu") || starts_ends(f, "surface_", ".vtu") ||
         starts_ends(f, "fields_", ".pvtu") || starts_ends(f, "surface_", ".pvtu") || starts_ends(f, "", ".png") ||
         starts_ends(f, "", ".tmp");
}
}  // namespace

std::vector<std::string> earlier_outputs(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code e;
  if (!fs::is_directory(dir, e)) return out;
  for (const auto& entry : fs::directory_iterator(dir, e)) {
    const std::string name = entry.path().filename().string();
    // pieces/: a distributed run's per-rank files (app/placement.hpp), all its own.
    if (entry.is_directory(e) ? name == "pieces" : is_output_name(name)) out.push_back(name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

void prepare_output_folder(const std::string& dir, const nlohmann::ordered_json& resolved, bool force) {
  std::error_code e;
  if (fs::exists(dir, e) && !fs::is_directory(dir, e))
    throw FolderError("output folder " + dir + " is a file, not a folder");
  const std::vector<std::string> files = earlier_outputs(dir);
  if (files.empty()) return;
  std::string why;
  {
    std::ifstream in(dir + "/case.json");
    const auto before = nlohmann::ordered_json::parse(in, nullptr, false);
    if (!before.is_object()) {
      why = "outputs without a readable case.json";
    } else if (const auto diff = case_differences(before, resolved); !diff.empty()) {
      why = "the outputs of another case (" + list_of(diff, 4) + ")";
    }
  }
  if (!why.empty() && !force)
    throw FolderError("output folder " + dir + " holds " + why + ": " + list_of(files, 8) +
                      "; choose another --out, or add --force to replace them");
  std::cout << "replacing the outputs of an earlier " << (why.empty() ? "run of this case" : "run (--force)") << " in "
            << dir << " (" << files.size() << " files)\n";
  for (const auto& f : files) {
    fs::remove_all(fs::path(dir) / f, e);
    if (e) throw FolderError("output folder " + dir + ": cannot remove " + f + ": " + e.message());
  }
}

}  // namespace ft::app
