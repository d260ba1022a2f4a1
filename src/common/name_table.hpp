#pragma once
// What every table of names (planners, budget modes, controllers, fault kinds) offers: its names in order,
// joined for a message or a help text, and the entry of a name. An entry has `name` and `description`.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace pfdrive {

// The names of a table, in its order ("lanekeep", "pf", ...).
template <typename Table>
std::vector<std::string_view> namesOf(const Table& table) {
  std::vector<std::string_view> out;
  for (const auto& e : table) out.push_back(e.name);
  return out;
}

// The names joined by `separator`: "lanekeep, pf, rrt, sst, rrtstar".
template <typename Table>
std::string joinedNames(const Table& table, std::string_view separator = ", ") {
  std::string out;
  for (const auto& e : table) {
    if (!out.empty()) out += separator;
    out += e.name;
  }
  return out;
}

// Each name with its description, for --help: "nmpc (Ipopt ...) or feedforward (...)".
template <typename Table>
std::string describedNames(const Table& table, std::string_view separator = ", ") {
  std::string out;
  for (const auto& e : table) {
    if (!out.empty()) out += separator;
    out += std::string(e.name) + " (" + std::string(e.description) + ")";
  }
  return out;
}

// The entry named `name`; nullptr when there is none.
template <typename Table>
const typename Table::value_type* findByName(const Table& table, std::string_view name) {
  for (const auto& e : table) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

}  // namespace pfdrive
