#pragma once
// Case files (JSON): read, validated against case_schema(), resolved with defaults, and turned
// into typed options (CaseOptions). Every error names the file and the key.
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "base/case_options.hpp"
#include "case_error.hpp"

namespace ft::io {

// The typed options (base/case_options.hpp) and every value in use, defaults filled in, in schema
// order (`resolved`: what runs echo to their folder and checkpoints record).
struct Case : CaseOptions {
  nlohmann::ordered_json resolved;
};

// The reference capsule (every default of the schema) at a mesh level: what the verifications
// and the benchmark use.
Case reference_capsule_case(const std::string& level);

// Read and validate a case file. Throws CaseError naming the file and the key.
Case load_case(const std::string& path);
// Validate a JSON text; `source` names it in messages.
Case parse_case(const std::string& text, const std::string& source);

// Closest name to `word` among `candidates` (edit distance), or "" if none is close.
std::string closest_name(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace ft::io

namespace ft::io {
// The value at a dotted key ("flow.mach") of a case's JSON, or nullptr where there is none.
const nlohmann::ordered_json* find_key(const nlohmann::ordered_json& root, const std::string& dotted_path);
// Use another named mesh level than the case file's (the command line's --level); the echo
// (Case::resolved) follows.
void override_mesh_level(Case& c, const std::string& level);
}  // namespace ft::io
