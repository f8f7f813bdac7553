#include "verification.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "io/case_file.hpp"

namespace ft::verify {

std::string criterion_number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

// The source tree's cases/ where it is there (a build), else the installed copy (cmake --install).
std::string validation_case(const std::string& name) {
  const std::string source = std::string(FREETRIM_SOURCE_DIR) + "/cases/" + name;
  const std::string installed = std::string(FREETRIM_DATA_DIR) + "/cases/" + name;
  return std::filesystem::exists(source) || !std::filesystem::exists(installed) ? source : installed;
}

nlohmann::json validation_case_json(const std::string& name) {
  const std::string path = validation_case(name);
  std::ifstream in(path);
  if (!in) throw io::CaseError(path + ": cannot read the case");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw io::CaseError(path + ": not JSON (" + e.what() + ")");
  }
}

nlohmann::json note_case3_json(const Options& opt) {
  nlohmann::json j = validation_case_json("note_case3.json");
  if (!opt.flux.empty()) j["flow"]["flux"] = opt.flux;
  return j;
}

PressureDifference largest_pressure_difference(const flow::Gas& gas, const std::vector<flow::State>& a,
                                               const std::vector<flow::State>& b) {
  double scale = 0, largest = 0;
  PressureDifference out;
  for (size_t k = 0; k < a.size(); ++k) {
    const double pa = gas.pressure(a[k]), pb = gas.pressure(b[k]);
    scale = std::max(scale, std::abs(pa));
    if (std::abs(pb - pa) > largest) largest = std::abs(pb - pa), out.cell = long(k);
  }
  out.relative = largest / scale;
  return out;
}

nlohmann::ordered_json read_study(const std::string& check, const std::string& folder, const std::string& kind) {
  const std::string path = (std::filesystem::path(folder) / "study.json").string();
  std::ifstream in(path);
  if (!in) throw std::runtime_error(check + ": no study at " + path + " (run `freetrim study` into " + folder + ")");
  nlohmann::ordered_json s = nlohmann::ordered_json::parse(in, nullptr, false);
  if (s.is_discarded() || !s.is_object()) throw std::runtime_error(check + ": " + path + " is not valid JSON");
  if (s.value("kind", "") != kind)
    throw std::runtime_error(check + ": " + path + " is not a study of kind \"" + kind + "\"");
  return s;
}

std::vector<std::string> names() {
  return {"mms",
          "cone15",
          "cone20",
          "sphere",
          "freestream-fixed",
          "freestream-moving",
          "gcl",
          "deformation-limit",
          "temporal-order",
          "consistency",
          "frame-invariance",
          "uniqueness",
          "trim-solver",
          "pitch-damping",
          "mesh-families",
          "adaptation"};
}

nlohmann::ordered_json run(const std::string& name, const Options& opt) {
  if (!opt.flux.empty() && name != "consistency" && name != "uniqueness")
    throw std::invalid_argument("--flux applies to the consistency and uniqueness checks, not to '" + name + "'");
  if ((!opt.out_dir.empty() || opt.order != 2) && name != "uniqueness")
    throw std::invalid_argument("--out and --order apply to the uniqueness check, not to '" + name + "'");
  if (name == "freestream-fixed") return freestream_fixed(opt);
  if (name == "mms") return mms(opt);
  if (name == "cone15") return cone(opt, 15.0);
  if (name == "cone20") return cone(opt, 20.0);
  if (name == "sphere") return sphere(opt);
  if (name == "freestream-moving") return freestream_moving(opt, false);
  if (name == "gcl") return freestream_moving(opt, true);
  if (name == "deformation-limit") return deformation_limit(opt);
  if (name == "temporal-order") return temporal_order(opt);
  if (name == "consistency") return consistency(opt);
  if (name == "frame-invariance") return frame_invariance(opt);
  if (name == "uniqueness") return uniqueness(opt);
  if (name == "trim-solver") return trim_solver(opt);
  if (name == "pitch-damping") return pitch_damping(opt);
  if (name == "mesh-families") return mesh_families(opt);
  if (name == "adaptation") return adaptation(opt);
  std::string known;
  for (const auto& n : names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown verification '" + name + "' (known: " + known + ")");
}

}  // namespace ft::verify
