// PDDL's types as a tree (pddl_types.h).
#include "frontend/pddl_types.h"

#include <algorithm>
#include <sstream>

namespace hpn::frontend::pddl {

std::string either_type(const std::vector<std::string>& alternatives) {
  std::string s = "(either";
  for (const auto& a : alternatives) s += " " + a;
  return s + ")";
}

std::vector<std::string> alternatives(const std::string& type) {
  if (type.rfind("(either", 0) != 0) return {type};
  std::istringstream words(type.substr(7, type.size() - 8));
  std::vector<std::string> out;
  for (std::string w; words >> w;) out.push_back(w);
  return out;
}

TypeTable::TypeTable(const Domain& d, const std::set<std::string>& values, DiagEngine* diags) {
  // Every parent each type is declared with, in order.
  std::map<std::string, std::vector<const TypedName*>> parents;
  std::vector<std::string> names;
  for (const auto& t : d.types) {
    if (t.name == "object") continue;
    if (!parents.count(t.name)) names.push_back(t.name);
    parents[t.name].push_back(&t);
  }
  auto below = [&](const std::string& a, const std::string& b) {  // a is b or under it
    auto up = ancestors(a);
    return std::find(up.begin(), up.end(), b) != up.end();
  };
  // Each type's first parent, then the narrowest of the others where they
  // are nested (an `object` parent says nothing).
  for (const auto& n : names) {
    parent_[n] = "object";
    for (const TypedName* t : parents[n]) {
      if (t->type == "object" || parents.count(t->type)) continue;
      if (diags) diags->report(DiagKind::PddlUndefined, t->where_type(), {"type", t->type, ""});
    }
  }
  for (const auto& n : names) {
    for (const TypedName* t : parents[n]) {
      if (parent_[n] == "object" && parents.count(t->type)) parent_[n] = t->type;
    }
  }
  for (const auto& n : names) {
    for (const TypedName* t : parents[n]) {
      const std::string& p = t->type;
      if (p == "object" || !parents.count(p) || below(parent_[n], p)) continue;
      if (below(p, parent_[n])) {
        parent_[n] = p;
      } else if (diags) {
        std::string what = "a type with two unrelated parents ('";
        what += n;
        what += " - ";
        what += parent_[n];
        what += "' and '";
        what += n;
        what += " - ";
        what += p;
        what += "')";
        diags->report(DiagKind::PddlUnsupported, t->where_type(), {what});
      }
    }
  }
  for (const auto& n : names) {
    if (ancestors(n).back() == "object") continue;
    if (diags)
      diags->report(DiagKind::PddlUnsupported, parents[n][0]->where_type(),
                    {"a cycle of types through '" + n + "'"});
    parent_[n] = "object";
  }
  // hpn's own value types, which a PDDL type may be named (flashfill's `string`).
  static const std::set<std::string> builtin = {"bool", "int",  "real",  "string", "region",
                                                "pose", "path", "state", "entity"};
  for (const auto& n : names) {
    order_.emplace_back(n, parent_[n]);
    if (!values.count(n) && !builtin.count(n)) continue;
    std::string fresh = n + "-type";
    for (int k = 2; values.count(fresh) || parent_.count(fresh); ++k) fresh = n + "-type" + std::to_string(k);
    rename_[n] = fresh;
  }
}

std::vector<std::string> TypeTable::ancestors(const std::string& t) const {
  std::vector<std::string> out{t};
  for (size_t guard = 0; guard <= parent_.size() && out.back() != "object"; ++guard) {
    auto it = parent_.find(out.back());
    if (it == parent_.end()) break;
    out.push_back(it->second);
  }
  return out;
}

std::string TypeTable::hpn_name(const std::string& type) const {
  auto it = rename_.find(type);
  return it == rename_.end() ? type : it->second;
}

std::string TypeTable::hpn_type(const std::string& type) const {
  std::vector<std::string> alts = alternatives(type);
  if (alts.empty()) return "object";
  std::vector<std::string> common = ancestors(alts[0]);
  for (size_t i = 1; i < alts.size(); ++i) {
    std::vector<std::string> up = ancestors(alts[i]);
    while (!common.empty() && std::find(up.begin(), up.end(), common.front()) == up.end()) {
      common.erase(common.begin());
    }
  }
  return hpn_name(common.empty() ? "object" : common.front());
}

bool TypeTable::is_a(const std::string& t, const std::string& want) const {
  for (const auto& w : alternatives(want)) {
    auto up = ancestors(t);
    if (w == "object" || std::find(up.begin(), up.end(), w) != up.end()) return true;
  }
  return false;
}

}  // namespace hpn::frontend::pddl
