// Backtracking match of conflict patterns over printed literal arguments.
#include "frontend/conflict_match.h"

#include <algorithm>
#include <string>

#include "ir/dump.h"

namespace hpn::frontend {
namespace {

struct Matcher {
  const ir::Module& m;
  const ir::Conflict& c;
  const std::vector<const ir::Literal*>& lits;
  const std::vector<ir::Slot>* slots;
  std::vector<std::string> binding;  // conflict slot -> printed argument; "" unbound

  bool match_expr(const ir::Expr& pat, const ir::Expr& e) {
    std::string g = ir::expr_to_string(m, e, slots);
    if (pat.kind == ir::ExprKind::kVar) {
      std::string& b = binding[pat.ref];
      if (b.empty()) {
        b = g;
        return true;
      }
      return b == g;
    }
    return ir::expr_to_string(m, pat, nullptr) == g;
  }
  bool match(const ir::Literal& pat, const ir::Literal& l) {
    if (pat.fluent != l.fluent || pat.args.size() != l.args.size()) return false;
    for (size_t i = 0; i < pat.args.size(); ++i) {
      if (!match_expr(pat.args[i], l.args[i])) return false;
    }
    return match_expr(pat.value, l.value);
  }
  bool search(size_t k, std::vector<size_t>* used) {
    if (k == c.lits.size()) return true;
    for (size_t i = 0; i < lits.size(); ++i) {
      if (std::find(used->begin(), used->end(), i) != used->end()) continue;
      auto saved = binding;
      if (match(c.lits[k], *lits[i])) {
        used->push_back(i);
        if (search(k + 1, used)) return true;
        used->pop_back();
      }
      binding = std::move(saved);
    }
    return false;
  }
};

}  // namespace

bool conflict_matches(const ir::Module& m, const ir::Conflict& c, const std::vector<const ir::Literal*>& lits,
                      const std::vector<ir::Slot>* slots, std::vector<size_t>* used) {
  for (const auto& l : c.lits) {
    if (!l.fluent.valid()) return false;
  }
  Matcher mt{m, c, lits, slots, std::vector<std::string>(c.slots.size())};
  used->clear();
  return mt.search(0, used);
}

}  // namespace hpn::frontend
