// Interned names. The front end interns every identifier once; later stages
// hold SymbolIds and only turn them back into text when printing.
#pragma once
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "ir/ids.h"

namespace hpn::ir {

// `s` in ASCII lower case: PDDL names and IPC plans compare case-insensitively.
inline std::string ascii_lower(std::string s) {
  for (auto& c : s) c = (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  return s;
}

// "1 step", "2 steps": a count and its noun, for messages.
inline std::string count_of(size_t n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

class SymbolTable {
 public:
  SymbolId intern(std::string_view name) {
    auto it = index_.find(std::string(name));
    if (it != index_.end()) return it->second;
    SymbolId id(static_cast<uint32_t>(names_.size()));
    names_.emplace_back(name);
    index_.emplace(names_.back(), id);
    return id;
  }
  const std::string& name(SymbolId id) const { return names_[id.index()]; }
  size_t size() const { return names_.size(); }

 private:
  std::vector<std::string> names_;
  std::unordered_map<std::string, SymbolId> index_;
};

}  // namespace hpn::ir
