// The entity types of recorded walks (records.h), with the two queries
// learning needs: the most specific type above two, and subtyping.
#pragma once
#include <map>
#include <set>
#include <string>

#include "learn/records.h"

namespace hpn::learn {

class Types {
 public:
  explicit Types(const Records& r) : parent_(r.type_parent) {}
  // The most specific common ancestor; kRoot when the two have none. An
  // empty `a` stands for no type yet.
  std::string common(const std::string& a, const std::string& b) const {
    if (a.empty() || a == b) return b;
    if (a == kRoot || b == kRoot) return kRoot;
    std::set<std::string> up;
    for (std::string t = a; !t.empty(); t = parent_.at(t)) up.insert(t);
    for (std::string t = b; !t.empty(); t = parent_.at(t)) {
      if (up.count(t)) return t;
    }
    return kRoot;
  }
  bool is_a(const std::string& t, const std::string& ancestor) const {
    if (ancestor == kRoot) return true;
    if (t == kRoot) return false;
    for (std::string u = t; !u.empty(); u = parent_.at(u)) {
      if (u == ancestor) return true;
    }
    return false;
  }
  // Stands for a type above two unrelated roots (write_domain declares it).
  static constexpr const char* kRoot = "Thing";

 private:
  const std::map<std::string, std::string>& parent_;
};

}  // namespace hpn::learn
