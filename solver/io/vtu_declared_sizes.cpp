#include "vtu_declared_sizes.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mesh/raw_mesh.hpp"

namespace ft::io {

using mesh::MeshError;

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// Every value of attribute `name` in the text, as written between its quotes (XML allows either
// quote and spaces around '='). A match inside a comment counts too: only stricter.
std::vector<std::string_view> attribute_values(std::string_view text, std::string_view name) {
  std::vector<std::string_view> values;
  for (size_t at = text.find(name); at != std::string_view::npos; at = text.find(name, at + 1)) {
    if (at == 0 || !is_space(text[at - 1])) continue;  // a longer name ending in this one
    size_t i = at + name.size();
    while (i < text.size() && is_space(text[i])) ++i;
    if (i >= text.size() || text[i] != '=') continue;
    ++i;
    while (i < text.size() && is_space(text[i])) ++i;
    if (i >= text.size() || (text[i] != '"' && text[i] != '\'')) continue;
    const char quote = text[i++];
    const size_t end = text.find(quote, i);
    if (end == std::string_view::npos) continue;  // unterminated: VTK's parser refuses the file
    values.push_back(text.substr(i, end - i));
  }
  return values;
}

// A count as VTK would read it, or nothing if it is not a plain decimal integer below 2^62
// (a sign, spaces, an entity or an exponent are refused: no writer puts them in a count).
std::optional<uint64_t> plain_count(std::string_view v) {
  if (v.empty() || v.size() > 40) return std::nullopt;
  uint64_t n = 0;
  for (const char c : v) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
    n = n * 10 + uint64_t(c - '0');
    if (n >= (uint64_t(1) << 62)) return std::nullopt;
  }
  return n;
}

}  // namespace

void check_vtu_declared_sizes(std::string_view text, const std::string& path) {
  const bool compressed = !attribute_values(text, "compressor").empty();
  const uint64_t bytes = text.size();
  const uint64_t most_values = compressed ? bytes * 1032 : bytes;
  auto counts = [&](std::string_view name) {
    uint64_t largest = 0;
    for (const std::string_view v : attribute_values(text, name)) {
      const auto n = plain_count(v);
      if (!n)
        throw MeshError(path + ": corrupt .vtu: " + std::string(name) + "=\"" + std::string(v.substr(0, 40)) +
                        "\" is not a count");
      largest = std::max(largest, *n);
    }
    return largest;
  };
  auto too_many = [&](std::string_view what, uint64_t values) {
    if (values > most_values)
      throw MeshError(path + ": corrupt .vtu: " + std::string(what) + " declare " + std::to_string(values) +
                      " values, more than its " + std::to_string(bytes) + " bytes can hold" +
                      (compressed ? " compressed" : ""));
  };
  const uint64_t points = counts("NumberOfPoints"), cells = counts("NumberOfCells");
  const uint64_t tuples = counts("NumberOfTuples");
  for (const std::string_view v : attribute_values(text, "NumberOfComponents"))
    if (const auto n = plain_count(v); !n || *n == 0)
      throw MeshError(path + ": corrupt .vtu: NumberOfComponents=\"" + std::string(v.substr(0, 40)) +
                      "\" is not a number of components (1 or more)");
  const uint64_t components = std::max<uint64_t>(1, counts("NumberOfComponents"));
  too_many("its points (NumberOfPoints x 3)", points * 3);
  too_many("its cells (NumberOfCells)", cells);
  // A product saturates rather than wrapping round (points x 3 cannot wrap: a count is below 2^62).
  auto product = [](uint64_t a, uint64_t b) { return a != 0 && b > UINT64_MAX / a ? UINT64_MAX : a * b; };
  too_many("its arrays (NumberOfComponents x the largest count)", product(components, std::max(points, cells)));
  too_many("its arrays (NumberOfTuples x NumberOfComponents)", product(components, tuples));
}

}  // namespace ft::io
