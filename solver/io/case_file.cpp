#include "case_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "case_schema.hpp"
#include "input_file.hpp"
#include "json_input.hpp"

namespace ft::io {

namespace {
using J = nlohmann::ordered_json;

std::string in_quotes(const std::string& s) { return "\"" + s + "\""; }

[[noreturn]] void fail(const std::string& source, const std::string& path, const std::string& what) {
  // Keys come from the file: a long one is cut, as values are (show below).
  throw CaseError(cut(source, 200) + ": key " + in_quotes(cut(path)) + ": " + what);
}

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string child_of(const std::string& path, const std::string& prefix) {
  // The name directly below `prefix` on the way to `path`, or "" if path is not below prefix.
  const std::string head = prefix.empty() ? "" : prefix + ".";
  if (path.compare(0, head.size(), head) != 0) return "";
  const std::string rest = path.substr(head.size());
  return rest.substr(0, rest.find('.'));
}

bool is_section(const std::string& path) {
  for (const auto& k : case_schema())
    if (k.path.size() > path.size() && k.path.compare(0, path.size() + 1, path + ".") == 0) return true;
  return false;
}

std::string show(const J& v) {
  std::string s = v.dump();
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

void check_value(const SchemaKey& k, const J& v, const std::string& source) {
  const std::string expected = "expected " + describe_type(k) + ", got " + show(v);
  auto check_range = [&](double x) {
    const bool low = k.min_exclusive ? !(x > k.min) : !(x >= k.min);
    if (!std::isfinite(x) || low || !(x <= k.max)) fail(source, k.path, expected);
  };
  switch (k.type) {
    case KeyType::Number:
      if (!v.is_number()) fail(source, k.path, expected);
      check_range(v.get<double>());
      break;
    case KeyType::Integer:
      if (!v.is_number_integer()) fail(source, k.path, expected);
      check_range(v.get<double>());
      break;
    case KeyType::String:
      if (!v.is_string()) fail(source, k.path, expected);
      break;
    case KeyType::OptionalString:
      if (!v.is_string() && !v.is_null()) fail(source, k.path, expected);
      break;
    case KeyType::OptionalNumber:
      if (v.is_null()) break;
      if (!v.is_number()) fail(source, k.path, expected);
      check_range(v.get<double>());
      break;
    case KeyType::Bool:
      if (!v.is_boolean()) fail(source, k.path, expected);
      break;
    case KeyType::Vec3:
      if (!v.is_array() || v.size() != 3) fail(source, k.path, expected);
      for (const auto& x : v)
        if (!x.is_number() || !std::isfinite(x.get<double>())) fail(source, k.path, expected);
      break;
    case KeyType::NumberOrChoice:
      if (v.is_number()) {
        check_range(v.get<double>());
        break;
      }
      [[fallthrough]];
    case KeyType::Choice: {
      if (!v.is_string()) fail(source, k.path, expected);
      const auto s = v.get<std::string>();
      if (std::find(k.choices.begin(), k.choices.end(), s) == k.choices.end()) {
        std::string hint = closest_name(s, k.choices);
        fail(source, k.path, expected + (hint.empty() ? "" : " (did you mean " + in_quotes(hint) + "?)"));
      }
      break;
    }
  }
}

void validate_object(const J& obj, const std::string& prefix, const std::string& source) {
  for (const auto& [key, value] : obj.items()) {
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    if (const SchemaKey* k = find_schema_key(path)) {
      check_value(*k, value, source);
    } else if (is_section(path)) {
      if (!value.is_object()) fail(source, path, "expected an object (a section), got " + show(value));
      validate_object(value, path, source);
    } else {
      std::set<std::string> siblings;
      for (const auto& entry : case_schema()) {
        const std::string c = child_of(entry.path, prefix);
        if (!c.empty()) siblings.insert(c);
      }
      const std::string hint = closest_name(key, {siblings.begin(), siblings.end()});
      std::string where = prefix.empty() ? "at the top level" : "in section " + in_quotes(prefix);
      fail(source, path, "unknown key " + where + (hint.empty() ? "" : " (did you mean " + in_quotes(hint) + "?)"));
    }
  }
}

// The typed options from the resolved case, each key into its member (the schema's read).
Case from_resolved(const J& r, const std::string& source) {
  Case c;
  for (const auto& k : case_schema()) k.read(*find_key(r, k.path), c);
  c.source = source;
  c.resolved = r;
  return c;
}
}  // namespace

std::string closest_name(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  if (word.size() > 64) return best;  // no key is that long (and the distance costs its square)
  size_t best_d = std::max<size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const size_t d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

Case parse_case(const std::string& text, const std::string& source) {
  const J in = parse_json_input(text, source);
  if (!in.is_object()) throw CaseError(source + ": a case file must hold a JSON object");
  validate_object(in, "", source);

  J resolved = J::object();
  for (const auto& k : case_schema()) {
    const J* given = find_key(in, k.path);
    if (!given && k.required) fail(source, k.path, "missing; it must be given (" + describe_type(k) + "): " + k.doc);
    place_key(resolved, k.path) = given ? *given : k.default_value;
  }
  // Derived values, so that the echo holds what is actually used.
  // The name is the default output folder's last part: a name, never a path.
  if (const std::string why = not_a_plain_name(resolved["name"].get<std::string>());
      !why.empty() && !resolved["name"].get<std::string>().empty())
    fail(source, "name", "a run's name must be a plain file name; this one " + why);
  if (resolved["name"].get<std::string>().empty()) {
    const std::string stem = std::filesystem::path(source).stem().string();
    resolved["name"] = stem.empty() || stem == "<string>" ? "case" : stem;
  }
  const std::string level = resolved["mesh"]["level"];
  if (level != word(MeshLevel::Custom)) {
    // A run's echoed case.json holds the level's own scale: that reads back; another value is an error.
    if (const J* given = find_key(in, "mesh.size_scale");
        given && *given != J(mesh_level_scale(*from_word<MeshLevel>(level))))
      fail(source, "mesh.size_scale", "only used with mesh.level \"custom\" (the level is " + in_quotes(level) + ")");
    resolved["mesh"]["size_scale"] = mesh_level_scale(*from_word<MeshLevel>(level));
  }
  if (resolved["mesh"]["shock_alpha_min_deg"].get<double>() > resolved["mesh"]["shock_alpha_max_deg"].get<double>())
    fail(source, "mesh.shock_alpha_min_deg", "must not exceed mesh.shock_alpha_max_deg");
  if (resolved["mesh"]["shoulder_edges"].get<double>() > 0 && resolved["geometry"]["body"] != "capsule")
    fail(source, "mesh.shoulder_edges",
         "only a capsule has a shoulder (the body is " + in_quotes(resolved["geometry"]["body"].get<std::string>()) +
             ")");
  if (resolved["mesh"]["generator"] == "gmsh") {
    // Keys of CGAL's optimisers and of the cut domain: a value other than the default is refused,
    // never silently left unused.
    for (const char* key : {"mesh.odt_iterations", "mesh.sliver_bound_deg", "mesh.outflow_plane_x"})
      if (const J* given = find_key(in, key); given && *given != find_schema_key(key)->default_value)
        fail(source, key, "a CGAL mesher key; mesh.generator \"gmsh\" does not use it");
  }
  if (resolved["flow"]["limiter_switches"] == "smooth" &&
      (resolved["flow"]["limiter"] != "venkatakrishnan" || resolved["flow"]["limiter_scope"] != "cell"))
    fail(source, "flow.limiter_switches",
         "\"smooth\" smooths the cell-scope Venkatakrishnan limiter's minima and maxima; it needs "
         "flow.limiter \"venkatakrishnan\" and flow.limiter_scope \"cell\" (they are " +
             in_quotes(resolved["flow"]["limiter"].get<std::string>()) + " and " +
             in_quotes(resolved["flow"]["limiter_scope"].get<std::string>()) + ")");
  if (resolved["dynamics"]["mode"] == "trim" && resolved["steady"]["start_from"].is_string())
    fail(source, "steady.start_from",
         "not taken with dynamics.mode \"trim\" (its run starts from the free stream at its first angle)");
  if (resolved["mesh"]["file"].is_string() && resolved["mesh"]["size_field"].is_string())
    fail(source, "mesh.size_field", "sizes a generated mesh; mesh.file names a mesh to read");
  // A relative mesh or size-field file is relative to the case file's folder.
  for (const char* key : {"file", "size_field"})
    if (resolved["mesh"][key].is_string() && source != "<string>") {
      const std::filesystem::path file = resolved["mesh"][key].get<std::string>();
      if (file.is_relative())
        resolved["mesh"][key] = (std::filesystem::path(source).parent_path() / file).lexically_normal().string();
    }
  if (resolved["output"]["dir"].is_null())
    resolved["output"]["dir"] = "reports/runs/" + resolved["name"].get<std::string>();
  return from_resolved(resolved, source);
}

Case load_case(const std::string& path) {
  // Through read_json_input: a regular file of bounded size, parsed to a bounded depth.
  return parse_case(read_json_input(path, "case file").dump(), path);
}

}  // namespace ft::io

namespace ft::io {
const nlohmann::ordered_json* find_key(const nlohmann::ordered_json& root, const std::string& dotted_path) {
  const nlohmann::ordered_json* node = &root;
  std::istringstream parts(dotted_path);
  for (std::string part; std::getline(parts, part, '.');) {
    if (!node->is_object() || !node->contains(part)) return nullptr;
    node = &(*node)[part];
  }
  return node;
}

void override_mesh_level(Case& c, const std::string& level) {
  const std::optional<MeshLevel> named = from_word<MeshLevel>(level);
  if (!named || *named == MeshLevel::Custom) throw CaseError("--level " + level + ": expected coarse, medium or fine");
  c.mesh.level = *named;
  c.mesh.size_scale = mesh_level_scale(*named);
  c.resolved["mesh"]["level"] = level;
  c.resolved["mesh"]["size_scale"] = c.mesh.size_scale;
}
}  // namespace ft::io

namespace ft::io {
Case reference_capsule_case(const std::string& level) {
  return parse_case(R"({"mesh": {"level": ")" + level + R"("}, "flow": {"reference_velocity": "freestream"}})",
                    "reference capsule (" + level + " mesh)");
}
}  // namespace ft::io
