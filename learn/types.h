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
  explicit Types(const Records& r) : parent_(r.type_parent), root_("Thing") {
    while (parent_.count(root_)) root_ += "_";  // a name no recorded type has
  }
  // The most specific common ancestor; root() when the two have none. An
  // empty `a` stands for no type yet.
  std::string common(const std::string& a, const std::string& b) const {
    if (a.empty() || a == b) return b;
    if (a == root_ || b == root_) return root_;
    std::set<std::string> up;
    for (std::string t = a; !t.empty(); t = parent_.at(t)) up.insert(t);
    for (std::string t = b; !t.empty(); t = parent_.at(t)) {
      if (up.count(t)) return t;
    }
    return root_;
  }
  bool is_a(const std::string& t, const std::string& ancestor) const {
    if (ancestor == root_) return true;
    if (t == root_) return false;
    for (std::string u = t; !u.empty(); u = parent_.at(u)) {
      if (u == ancestor) return true;
    }
    return false;
  }
  // Stands for a type above two unrelated roots (write_domain declares it
  // where it is used): "Thing", or as many underscores after it as make it
  // a name no recorded type has.
  const std::string& root() const { return root_; }

 private:
  const std::map<std::string, std::string>& parent_;
  std::string root_;
};

}  // namespace hpn::learn
