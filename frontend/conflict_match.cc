// Conflict patterns matched over literals as written (conflict_match.h),
// through the shared matcher of ir/conflict_match.h.
#include "frontend/conflict_match.h"

#include <cstdio>
#include <span>
#include <string>

#include "ir/conflict_match.h"
#include "ir/dump.h"

namespace hpn::frontend {
namespace {

// What an argument is compared as: numbers by kind and value, as the
// planner's values compare (1 and 1.0 are different values there too), and
// anything else (objects, regions, an operator's variables) by its printed
// form.
std::string key(const ir::Module& m, const ir::Expr& e, const std::vector<ir::Slot>* slots) {
  char buf[48];
  switch (e.kind) {
    case ir::ExprKind::kInt: return "#i" + std::to_string(e.i);
    case ir::ExprKind::kReal: std::snprintf(buf, sizeof buf, "#r%a", e.r); return buf;
    default: return ir::expr_to_string(m, e, slots);
  }
}

struct Side {
  const ir::Module& m;
  const ir::Conflict& c;
  const std::vector<const ir::Literal*>& lits;
  const std::vector<ir::Slot>* slots;
  std::vector<std::string> binding;  // conflict slot -> argument key; "" unbound
  std::vector<std::vector<std::string>> saved;
  std::vector<size_t> all;

  bool match_expr(const ir::Expr& pat, const ir::Expr& e) {
    std::string g = key(m, e, slots);
    if (pat.kind == ir::ExprKind::kVar) {
      std::string& b = binding[pat.ref];
      if (b.empty()) {
        b = g;
        return true;
      }
      return b == g;
    }
    return key(m, pat, nullptr) == g;
  }
  std::span<const size_t> candidates(size_t) const { return all; }
  bool match(size_t k, size_t i) {
    const ir::Literal& pat = c.lits[k];
    const ir::Literal& l = *lits[i];
    if (pat.fluent != l.fluent || pat.args.size() != l.args.size()) return false;
    for (size_t a = 0; a < pat.args.size(); ++a) {
      if (!match_expr(pat.args[a], l.args[a])) return false;
    }
    return match_expr(pat.value, l.value);
  }
  size_t mark() {
    saved.push_back(binding);
    return saved.size() - 1;
  }
  void undo(size_t mark) {
    binding = saved[mark];
    saved.resize(mark);
  }
  bool done() const { return true; }
};

}  // namespace

bool conflict_matches(const ir::Module& m, const ir::Conflict& c, const std::vector<const ir::Literal*>& lits,
                      const std::vector<ir::Slot>* slots, std::vector<size_t>* used) {
  for (const auto& l : c.lits) {
    if (!l.fluent.valid()) return false;
  }
  Side side{m, c, lits, slots, std::vector<std::string>(c.slots.size()), {}, {}};
  for (size_t i = 0; i < lits.size(); ++i) side.all.push_back(i);
  used->clear();
  return ir::match_conflict(side, c.lits.size(), used);
}

}  // namespace hpn::frontend
