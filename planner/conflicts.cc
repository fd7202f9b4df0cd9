// Matching of conflict declarations against goals.
#include "planner/conflicts.h"

#include <algorithm>
#include <span>

#include "ir/conflict_match.h"
#include "planner/eval.h"

namespace hpn::planner {

ConflictChecker::PatArg ConflictChecker::compile(const ir::Expr& e, ir::TypeRef declared) {
  PatArg a;
  if (e.kind == ir::ExprKind::kVar) {
    a.kind = PatArg::kSlot;
    a.slot = e.ref;
    a.check_type = e.type != declared;
    a.expr = &e;
    return a;
  }
  a.value = constant_value(task_, e);
  a.kind = a.value != kNoValue ? PatArg::kConst : PatArg::kExpr;
  a.expr = &e;
  return a;
}

ConflictChecker::ConflictChecker(Task& task, World& world, bool flat_start)
    : task_(task), world_(world), flat_start_(flat_start) {
  const ir::Module& m = task.module;
  for (const auto& c : m.conflicts) {
    std::vector<Pattern> pats;
    for (const auto& l : c.lits) {
      Pattern p{l.fluent, {}};
      const ir::Fluent& f = m.fluent(l.fluent);
      for (size_t i = 0; i < l.args.size(); ++i) {
        p.args.push_back(compile(l.args[i], i < f.params.size() ? f.params[i].type : ir::TypeRef()));
      }
      p.args.push_back(compile(l.value, f.value));
      pats.push_back(std::move(p));
    }
    patterns_.push_back(std::move(pats));
    const ir::Expr& w = c.when;
    bool ne = c.has_when && w.kind == ir::ExprKind::kNe && w.kids.size() == 2 &&
              w.kids[0].kind == ir::ExprKind::kVar && w.kids[1].kind == ir::ExprKind::kVar;
    when_ne_.emplace_back(ne ? w.kids[0].ref : UINT32_MAX, ne ? w.kids[1].ref : UINT32_MAX);
  }
  size_t nf = m.fluents.size();
  fluents_ = nf;
  if (nf <= kDensePairFluents)
    pair_fluents_.assign(nf * nf, false);
  else
    partners_.resize(nf);
  for (size_t c = 0; c < m.conflicts.size(); ++c) {
    bool pair = m.conflicts[c].lits.size() == 2;
    is_pair_.push_back(pair);
    if (!pair) {
      has_general_ = true;
      continue;
    }
    pair_list_.push_back(c);
    size_t fa = m.conflicts[c].lits[0].fluent.index(), fb = m.conflicts[c].lits[1].fluent.index();
    if (partners_.empty()) {
      pair_fluents_[fa * nf + fb] = pair_fluents_[fb * nf + fa] = true;
    } else {
      partners_[fa].push_back(static_cast<uint32_t>(fb));
      partners_[fb].push_back(static_cast<uint32_t>(fa));
    }
  }
  for (auto& p : partners_) {
    std::sort(p.begin(), p.end());
    p.erase(std::unique(p.begin(), p.end()), p.end());
  }
  by_fluent_.resize(task.module.fluents.size());
  buckets_.resize(task.module.fluents.size());
  relevant_.assign(task.module.fluents.size(), false);
  for (size_t c = 0; c < task.module.conflicts.size(); ++c) {
    for (const auto& l : task.module.conflicts[c].lits) {
      auto& v = by_fluent_[l.fluent.index()];
      if (v.empty() || v.back() != c) v.push_back(c);
      relevant_[l.fluent.index()] = true;
    }
  }
}

void ConflictChecker::undo(size_t mark) {
  while (trail_.size() > mark) {
    env_[trail_.back()] = kNoValue;
    trail_.pop_back();
  }
}

bool ConflictChecker::match_arg(const PatArg& a, ValueId v) {
  switch (a.kind) {
    case PatArg::kSlot: {
      ValueId& slot = env_[a.slot];
      if (slot != kNoValue) return task_.values.equal(slot, v);
      if (a.check_type && !task_.has_type(v, a.expr->type)) return false;
      slot = v;
      trail_.push_back(a.slot);
      return true;
    }
    case PatArg::kConst: return task_.values.equal(a.value, v);
    case PatArg::kExpr: {
      Evaluator ev(task_, world_, nullptr, flat_start_);
      ValueId x = ev.eval(*a.expr, env_);
      return x != kNoValue && task_.values.equal(x, v);
    }
  }
  return false;
}

bool ConflictChecker::match_lit(const Pattern& pat, Lit lit) {
  if (task_.atoms.fluent(lit.atom) != pat.fluent) return false;
  const Atom& a = task_.atoms.get(lit.atom);
  for (size_t i = 0; i < a.args.size(); ++i) {
    if (!match_arg(pat.args[i], a.args[i])) return false;
  }
  return match_arg(pat.args.back(), lit.value);
}

bool ConflictChecker::when_holds(size_t conflict) {
  const ir::Conflict& c = task_.module.conflicts[conflict];
  if (!c.has_when) return true;
  auto [a, b] = when_ne_[conflict];
  if (a != UINT32_MAX && env_[a] != kNoValue && env_[b] != kNoValue)
    return !task_.values.equal(env_[a], env_[b]);
  Evaluator ev(task_, world_, nullptr, flat_start_);
  return ev.eval(c.when, env_) == kTrue;
}

bool ConflictChecker::pair_conflicts(Lit a, Lit b) {
  for (size_t c : pair_list_) {
    const std::vector<Pattern>& p = patterns_[c];
    for (int order = 0; order < 2; ++order) {
      Lit x = order ? b : a, y = order ? a : b;
      env_.assign(task_.module.conflicts[c].slots.size(), kNoValue);
      trail_.clear();
      if (match_lit(p[0], x) && match_lit(p[1], y) && when_holds(c)) return true;
    }
  }
  return false;
}

size_t ConflictChecker::memo_slot(uint64_t x, uint64_t y) const {
  uint64_t h = (x * 0x9E3779B97F4A7C15ull) ^ (y * 0xC2B2AE3D27D4EB4Full);
  return static_cast<size_t>(h >> 32) & (pair_memo_.size() - 1);
}

bool ConflictChecker::pair_conflicts_memo(Lit a, Lit b) {
  if (pair_memo_.empty()) pair_memo_.resize(size_t{1} << 16);
  uint64_t x = std::min(a.packed(), b.packed()), y = std::max(a.packed(), b.packed());
  PairMemo& m = pair_memo_[memo_slot(x, y)];
  if (m.state == 0 || m.a != x || m.b != y)
    m = PairMemo{x, y, static_cast<uint8_t>(pair_conflicts(a, b) ? 2 : 1)};
  return m.state == 2;
}

uint32_t ConflictChecker::dense_id(Lit l) {
  if (l.atom >= atom_first_.size()) atom_first_.resize(l.atom + 1, kNoDense);
  uint32_t* link = &atom_first_[l.atom];
  while (*link != kNoDense) {
    if (dense_[*link].first == l.value) return *link;
    link = &dense_[*link].second;
  }
  if (dense_.size() >= kMaxDense) return kNoDense;
  uint32_t id = static_cast<uint32_t>(dense_.size());
  *link = id;
  dense_.push_back({l.value, kNoDense});
  dense_lit_.push_back(l);
  if (dense_.size() > cap_) {
    size_t cap = std::max<size_t>(64, cap_ * 2);
    std::vector<uint8_t> m(cap * cap, 0);
    for (size_t i = 0; i < cap_; ++i) std::copy_n(&matrix_[i * cap_], cap_, &m[i * cap]);
    matrix_.swap(m);
    cap_ = cap;
  }
  return id;
}

bool ConflictChecker::pair_conflicts_dense(uint32_t i, uint32_t j) {
  uint8_t& cell = matrix_[i * cap_ + j];
  if (cell == 0) cell = matrix_[j * cap_ + i] = pair_conflicts(dense_lit_[i], dense_lit_[j]) ? 2 : 1;
  return cell == 2;
}

// Pair conflicts among lits_ with at least one fresh literal: each fresh
// literal against every other literal whose fluent a pair conflict joins to
// its own (two fresh literals are checked once).
bool ConflictChecker::pairs_inconsistent(const std::vector<uint64_t>& fresh) {
  lit_dense_.clear();
  for (const Lit& l : lits_) lit_dense_.push_back(dense_id(l));
  for (size_t i = 0; i < lits_.size(); ++i) {
    if (!std::binary_search(fresh.begin(), fresh.end(), lits_[i].packed())) continue;
    for (size_t j = 0; j < lits_.size(); ++j) {
      if (j == i || !joined(lit_fluent_[i], lit_fluent_[j])) continue;
      if (j < i && std::binary_search(fresh.begin(), fresh.end(), lits_[j].packed())) continue;
      bool conflict = lit_dense_[i] != kNoDense && lit_dense_[j] != kNoDense
                          ? pair_conflicts_dense(lit_dense_[i], lit_dense_[j])
                          : pair_conflicts_memo(lits_[i], lits_[j]);
      if (conflict) return true;
    }
  }
  return false;
}

// The goal's literals as the shared matcher sees them: conflict literal
// `anchor_pos` tries only the fresh literal `anchor`, the others their
// fluent's bucket; arguments bind in env_ and are taken back through the trail.
struct ConflictChecker::Side {
  ConflictChecker& cc;
  size_t conflict, anchor_pos, anchor;
  std::span<const size_t> candidates(size_t k) const {
    if (k == anchor_pos) return {&anchor, 1};
    return cc.bucket(cc.patterns_[conflict][k].fluent);
  }
  bool match(size_t k, size_t i) { return cc.match_lit(cc.patterns_[conflict][k], cc.lits_[i]); }
  size_t mark() const { return cc.trail_.size(); }
  void undo(size_t mark) { cc.undo(mark); }
  bool done() { return cc.when_holds(conflict); }
};

bool ConflictChecker::match_from(size_t conflict, size_t anchor_pos, size_t anchor_lit) {
  Side side{*this, conflict, anchor_pos, anchor_lit};
  return ir::match_conflict(side, patterns_[conflict].size(), &used_);
}

bool ConflictChecker::inconsistent(const Goal& g, const std::vector<uint64_t>* fresh, std::string* why) {
  if (g.has_builtin_conflict()) {
    for (size_t i = 1; why && i < g.size(); ++i) {
      if (g.at(i).atom == g.at(i - 1).atom) {
        *why = task_.print_lit(g.at(i - 1)) + " and " + task_.print_lit(g.at(i)) + " cannot both hold";
        break;
      }
    }
    return true;
  }
  if (task_.module.conflicts.empty()) return false;
  std::vector<Lit>& lits = lits_;
  lits.clear();
  lit_fluent_.clear();
  for (size_t i = 0; i < g.size(); ++i) {
    lits.push_back(g.at(i));
    lit_fluent_.push_back(task_.atoms.fluent(lits.back().atom).index());
  }
  // With fresh literals, pair conflicts go through the pair memo; the
  // general matcher (and its buckets) is needed only for the others.
  bool fast = fresh && !why && !pair_list_.empty();
  if (fast && pairs_inconsistent(*fresh)) return true;
  if (fast && !has_general_) return false;
  for (uint32_t f : touched_) buckets_[f].clear();
  touched_.clear();
  for (size_t i = 0; i < g.size(); ++i) {
    uint32_t f = lit_fluent_[i];
    if (!relevant_[f]) continue;
    if (buckets_[f].empty()) touched_.push_back(f);
    buckets_[f].push_back(i);
  }
  for (size_t li = 0; li < lits.size(); ++li) {
    if (fresh && !std::binary_search(fresh->begin(), fresh->end(), lits[li].packed())) continue;
    ir::FluentId f = task_.atoms.fluent(lits[li].atom);
    if (!relevant_[f.index()]) continue;
    for (size_t c : by_fluent_[f.index()]) {
      if (fast && is_pair_[c]) continue;
      const ir::Conflict& con = task_.module.conflicts[c];
      for (size_t k = 0; k < con.lits.size(); ++k) {
        if (con.lits[k].fluent != f) continue;
        env_.assign(con.slots.size(), kNoValue);
        trail_.clear();
        used_.clear();
        if (match_from(c, k, li)) {
          if (!why) return true;
          std::string s;
          for (size_t u = 0; u < used_.size(); ++u) s += (u ? " and " : "") + task_.print_lit(lits[used_[u]]);
          *why = s + " conflict";
          return true;
        }
      }
    }
  }
  return false;
}

}  // namespace hpn::planner
