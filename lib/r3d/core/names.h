// Names of enum values, for the parses at the edges (CLI options, the language, Python keywords,
// the editor's JSON): one table an enum, so the names an edge accepts and the list its error
// shows are written once. Private to the library's .cpp files.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace r3d {

template <class E>
struct Named {
  std::string_view name;
  E value;
  bool alias = false;  // accepted, but not listed in errors nor given back by name_of
};

template <class E, std::size_t N>
std::optional<E> find_named(const std::array<Named<E>, N>& table, std::string_view name) {
  for (const auto& n : table)
    if (n.name == name) return n.value;
  return std::nullopt;
}

template <class E, std::size_t N>
const char* name_of(const std::array<Named<E>, N>& table, E value) {
  for (const auto& n : table)
    if (n.value == value && !n.alias) return n.name.data();  // the tables hold literals
  return "?";
}

// The names for an error message: "'a', 'b' or 'c'" (aliases left out).
template <class E, std::size_t N>
std::string named_list(const std::array<Named<E>, N>& table, char quote = '\'') {
  std::vector<std::string_view> names;
  for (const auto& n : table)
    if (!n.alias) names.push_back(n.name);
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += quote;
    out += names[i];
    out += quote;
  }
  return out;
}

}  // namespace r3d
