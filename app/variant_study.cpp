#include "variant_study.hpp"

#include <set>

#include "io/case_file.hpp"
#include "io/input_file.hpp"
#include "io/json_input.hpp"
#include "mesh_study.hpp"

namespace ft::app {

namespace {
using json = nlohmann::ordered_json;

[[noreturn]] void bad(const std::string& file, const std::string& what) {
  throw io::CaseError(file + ": key \"variants\": " + what);
}
}  // namespace

std::vector<StudyVariant> study_variants(const std::string& path, const json& st) {
  if (!st.contains("variants") || !st["variants"].is_array() || st["variants"].empty())
    bad(path, "at least one variant is required for kind \"variants\", each {\"name\": ..., \"overrides\": {case keys}}");
  if (st["variants"].size() > 50) bad(path, "at most 50 variants");
  std::vector<StudyVariant> out;
  std::set<std::string> names;
  for (const auto& v : st["variants"]) {
    if (!v.is_object() || !v.contains("name") || !v["name"].is_string())
      bad(path, "each variant is an object with a \"name\" (a string) and \"overrides\" (an object of case keys)");
    for (const auto& [k, value] : v.items())
      if (k != "name" && k != "overrides") bad(path, "a variant holds \"name\" and \"overrides\" only, not \"" + io::cut(k) + "\"");
    StudyVariant s{v["name"], v.contains("overrides") ? v["overrides"] : json::object()};
    if (!s.overrides.is_object()) bad(path, "variant \"" + io::cut(s.name) + "\": \"overrides\" must be an object of case keys");
    if (const std::string why = io::not_a_plain_name(s.name); !why.empty())
      bad(path, "a variant's name must be a plain file name; \"" + io::cut(s.name) + "\" " + why);
    if (!names.insert(s.name).second) bad(path, "variant \"" + io::cut(s.name) + "\" appears twice");
    out.push_back(s);
  }
  return out;
}

json variant_study_rows(const std::vector<StudyVariant>& variants, const json& runs) {
  std::vector<MeshStudyLevel> as_levels;
  for (const auto& v : variants) as_levels.push_back({v.name, v.overrides});
  json rows = mesh_study_level_rows(as_levels, runs, "static");
  for (auto& row : rows) {
    json renamed{{"variant", row["level"]}, {"overrides", row["mesh"]}};
    for (const auto& [k, value] : row.items())
      if (k != "level" && k != "mesh") renamed[k] = value;
    row = renamed;
  }
  if (!rows.empty() && rows[0].contains("alpha_trim_deg"))
    for (auto& row : rows)
      if (row.contains("alpha_trim_deg"))
        row["trim_minus_first_deg"] = row["alpha_trim_deg"].get<double>() - rows[0]["alpha_trim_deg"].get<double>();
  return rows;
}

}  // namespace ft::app
