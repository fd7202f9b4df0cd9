// PDDL's types as hpn's tree of types: a type declared with several parents
// (`area - object` and `area - surface`) keeps the most specific one when
// they are nested, `(either a b)` stands for the union of its alternatives,
// and a type named like an object or constant (tidybot's `cart - cart`) or
// like one of hpn's value types (`string`) is renamed, since in hpn one name
// is a type or a value, not both.
#pragma once
#include <map>
#include <set>
#include <string>
#include <vector>

#include "frontend/diagnostics.h"
#include "frontend/pddl.h"

namespace hpn::frontend::pddl {

// The spelling of `(either a b)` in TypedName::type.
std::string either_type(const std::vector<std::string>& alternatives);
// {a, b} for "(either a b)", {t} for any other type t.
std::vector<std::string> alternatives(const std::string& type);

class TypeTable {
 public:
  // `values`: the names of the objects and constants, which no type may take.
  // Reports unknown parents and parents that are not nested.
  TypeTable(const Domain& d, const std::set<std::string>& values, DiagEngine* diags);

  // Every declared type but `object`, in order, with its one parent (PDDL names).
  const std::vector<std::pair<std::string, std::string>>& tree() const { return order_; }
  // The hpn name of a PDDL type: renamed where it is a value's name.
  std::string hpn_name(const std::string& type) const;
  // The narrowest hpn type that holds every alternative of `type`.
  std::string hpn_type(const std::string& type) const;
  bool known(const std::string& type) const { return type == "object" || parent_.count(type); }
  // Whether an object of type `t` is of `want` (either alternatives included).
  bool is_a(const std::string& t, const std::string& want) const;

 private:
  std::vector<std::string> ancestors(const std::string& t) const;  // t first, `object` last
  std::map<std::string, std::string> parent_;
  std::map<std::string, std::string> rename_;
  std::vector<std::pair<std::string, std::string>> order_;
};

}  // namespace hpn::frontend::pddl
