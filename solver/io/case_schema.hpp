#pragma once
// The case-file schema: every key a case file may hold, its type, its default, its valid range,
// its meaning and the member of CaseOptions it fills. This table is the one place where a key is
// declared; validation, the typed options, the echoed case and `freetrim schema` are all
// generated from it.
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "base/case_options.hpp"

namespace ft::io {

// NumberOrChoice: a number in the key's range or one of its choices (dynamics.damping).
enum class KeyType { Number, Integer, String, Bool, Choice, Vec3, OptionalString, OptionalNumber, NumberOrChoice };

struct SchemaKey {
  std::string path;  // dotted: "flow.mach"
  KeyType type;
  nlohmann::ordered_json default_value;  // null with required = true: the key must be given
  bool required = false;
  double min = -1e300, max = 1e300;  // numbers and integers
  bool min_exclusive = false;
  std::vector<std::string> choices;  // Choice, NumberOrChoice
  std::string doc;
  // The value that is the note's method (the engineering note's scheme, its case 3 and its eq. 13),
  // for the keys whose value the note fixes; null where the note leaves the key open.
  nlohmann::ordered_json note_value;
  // The member the key fills: read stores a checked value there, write gives the member's value
  // back as the key's JSON (the typed options echoed: case_json).
  std::function<void(const nlohmann::ordered_json&, CaseOptions&)> read;
  std::function<nlohmann::ordered_json(const CaseOptions&)> write;
};

const std::vector<SchemaKey>& case_schema();
const SchemaKey* find_schema_key(const std::string& path);
// The note's method as case keys: {"flow": {"limiter": "minmod", ...}, ...}, every key with a
// note_value (freetrim schema --note).
nlohmann::ordered_json note_settings();
std::string describe_type(const SchemaKey& k);  // "number > 0", "one of {a, b}", ...
// The node at a dotted key ("flow.mach") of root, made where there is none.
nlohmann::ordered_json& place_key(nlohmann::ordered_json& root, const std::string& dotted_path);
// The typed options as a case file's JSON, every key of the schema (its write): what identifies a
// mesh (the mesh cache) and what a parsed case reads back as.
nlohmann::ordered_json case_json(const CaseOptions& c);

}  // namespace ft::io

namespace ft::io {
// Size factor of a named mesh level: each level has about twice the cells of the coarser one,
// so sizes differ by 2^(1/3) ~ 1.26 (the refinement ratio of the mesh-sensitivity study).
double mesh_level_scale(MeshLevel level);
}  // namespace ft::io
