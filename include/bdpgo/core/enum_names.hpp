// The name table behind each enum's ToString/FromString pair, so that help texts, parsers and
// printed output all read from one list.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace bdpgo {

template <typename Enum, std::size_t N>
using EnumNames = std::array<std::pair<Enum, const char*>, N>;

template <typename Enum, std::size_t N>
const char* NameOf(const EnumNames<Enum, N>& names, Enum value) {
  for (const auto& [v, name] : names) {
    if (v == value) return name;
  }
  return "unknown";
}

template <typename Enum, std::size_t N>
bool ValueOf(const EnumNames<Enum, N>& names, std::string_view name, Enum* value) {
  for (const auto& [v, known] : names) {
    if (name == known) {
      *value = v;
      return true;
    }
  }
  return false;
}

template <typename Enum, std::size_t N>
std::vector<std::string> AllNames(const EnumNames<Enum, N>& names) {
  std::vector<std::string> all;
  for (const auto& entry : names) all.emplace_back(entry.second);
  return all;
}

}  // namespace bdpgo
