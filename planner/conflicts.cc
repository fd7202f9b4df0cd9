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
    c_.patterns.push_back(std::move(pats));
    const ir::Expr& w = c.when;
    bool ne = c.has_when && w.kind == ir::ExprKind::kNe && w.kids.size() == 2 &&
              w.kids[0].kind == ir::ExprKind::kVar && w.kids[1].kind == ir::ExprKind::kVar;
    c_.when_ne.emplace_back(ne ? w.kids[0].ref : UINT32_MAX, ne ? w.kids[1].ref : UINT32_MAX);
  }
  size_t nf = m.fluents.size();
  j_.fluents = nf;
  if (nf <= kDensePairFluents)
    j_.matrix.assign(nf * nf, false);
  else
    j_.partners.resize(nf);
  for (size_t c = 0; c < m.conflicts.size(); ++c) {
    bool pair = m.conflicts[c].lits.size() == 2;
    c_.is_pair.push_back(pair);
    if (!pair) {
      c_.has_general = true;
      continue;
    }
    c_.pair_list.push_back(c);
    size_t fa = m.conflicts[c].lits[0].fluent.index(), fb = m.conflicts[c].lits[1].fluent.index();
    if (j_.partners.empty()) {
      j_.matrix[fa * nf + fb] = j_.matrix[fb * nf + fa] = true;
    } else {
      j_.partners[fa].push_back(static_cast<uint32_t>(fb));
      j_.partners[fb].push_back(static_cast<uint32_t>(fa));
    }
  }
  for (auto& p : j_.partners) {
    std::sort(p.begin(), p.end());
    p.erase(std::unique(p.begin(), p.end()), p.end());
  }
  c_.by_fluent.resize(task.module.fluents.size());
  s_.buckets.resize(task.module.fluents.size());
  c_.relevant.assign(task.module.fluents.size(), false);
  for (size_t c = 0; c < task.module.conflicts.size(); ++c) {
    for (const auto& l : task.module.conflicts[c].lits) {
      auto& v = c_.by_fluent[l.fluent.index()];
      if (v.empty() || v.back() != c) v.push_back(c);
      c_.relevant[l.fluent.index()] = true;
    }
  }
}

void ConflictChecker::undo(size_t mark) {
  while (s_.trail.size() > mark) {
    s_.env[s_.trail.back()] = kNoValue;
    s_.trail.pop_back();
  }
}

bool ConflictChecker::match_arg(const PatArg& a, ValueId v) {
  switch (a.kind) {
    case PatArg::kSlot: {
      ValueId& slot = s_.env[a.slot];
      if (slot != kNoValue) return task_.values.equal(slot, v);
      if (a.check_type && !task_.has_type(v, a.expr->type)) return false;
      slot = v;
      s_.trail.push_back(a.slot);
      return true;
    }
    case PatArg::kConst: return task_.values.equal(a.value, v);
    case PatArg::kExpr: {
      Evaluator ev(task_, world_, nullptr, flat_start_);
      ValueId x = ev.eval(*a.expr, s_.env);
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
  auto [a, b] = c_.when_ne[conflict];
  if (a != UINT32_MAX && s_.env[a] != kNoValue && s_.env[b] != kNoValue)
    return !task_.values.equal(s_.env[a], s_.env[b]);
  Evaluator ev(task_, world_, nullptr, flat_start_);
  return ev.eval(c.when, s_.env) == kTrue;
}

bool ConflictChecker::pair_conflicts(Lit a, Lit b) {
  for (size_t c : c_.pair_list) {
    const std::vector<Pattern>& p = c_.patterns[c];
    for (int order = 0; order < 2; ++order) {
      Lit x = order ? b : a, y = order ? a : b;
      s_.env.assign(task_.module.conflicts[c].slots.size(), kNoValue);
      s_.trail.clear();
      if (match_lit(p[0], x) && match_lit(p[1], y) && when_holds(c)) return true;
    }
  }
  return false;
}

size_t ConflictChecker::memo_slot(uint64_t x, uint64_t y) const {
  uint64_t h = (x * 0x9E3779B97F4A7C15ull) ^ (y * 0xC2B2AE3D27D4EB4Full);
  return static_cast<size_t>(h >> 32) & (d_.memo.size() - 1);
}

bool ConflictChecker::pair_conflicts_memo(Lit a, Lit b) {
  if (d_.memo.empty()) d_.memo.resize(size_t{1} << 16);
  uint64_t x = std::min(a.packed(), b.packed()), y = std::max(a.packed(), b.packed());
  PairMemo& m = d_.memo[memo_slot(x, y)];
  if (m.state == 0 || m.a != x || m.b != y)
    m = PairMemo{x, y, static_cast<uint8_t>(pair_conflicts(a, b) ? 2 : 1)};
  return m.state == 2;
}

uint32_t ConflictChecker::dense_id(Lit l) {
  if (l.atom >= d_.atom_first.size()) d_.atom_first.resize(l.atom + 1, kNoDense);
  uint32_t* link = &d_.atom_first[l.atom];
  while (*link != kNoDense) {
    if (d_.dense[*link].first == l.value) return *link;
    link = &d_.dense[*link].second;
  }
  if (d_.dense.size() >= kMaxDense) return kNoDense;
  uint32_t id = static_cast<uint32_t>(d_.dense.size());
  *link = id;
  d_.dense.push_back({l.value, kNoDense});
  d_.dense_lit.push_back(l);
  if (d_.dense.size() > d_.cap) {
    size_t cap = std::max<size_t>(64, d_.cap * 2);
    std::vector<uint8_t> m(cap * cap, 0);
    for (size_t i = 0; i < d_.cap; ++i) std::copy_n(&d_.matrix[i * d_.cap], d_.cap, &m[i * cap]);
    d_.matrix.swap(m);
    d_.cap = cap;
  }
  return id;
}

bool ConflictChecker::pair_conflicts_dense(uint32_t i, uint32_t j) {
  uint8_t& cell = d_.matrix[i * d_.cap + j];
  if (cell == 0) cell = d_.matrix[j * d_.cap + i] = pair_conflicts(d_.dense_lit[i], d_.dense_lit[j]) ? 2 : 1;
  return cell == 2;
}

// Pair conflicts among s_.lits with at least one fresh literal: each fresh
// literal against every other literal whose fluent a pair conflict joins to
// its own (two fresh literals are checked once).
bool ConflictChecker::pairs_inconsistent(const std::vector<uint64_t>& fresh) {
  s_.lit_dense.clear();
  for (const Lit& l : s_.lits) s_.lit_dense.push_back(dense_id(l));
  for (size_t i = 0; i < s_.lits.size(); ++i) {
    if (!std::binary_search(fresh.begin(), fresh.end(), s_.lits[i].packed())) continue;
    for (size_t j = 0; j < s_.lits.size(); ++j) {
      if (j == i || !joined(s_.lit_fluent[i], s_.lit_fluent[j])) continue;
      if (j < i && std::binary_search(fresh.begin(), fresh.end(), s_.lits[j].packed())) continue;
      bool conflict = s_.lit_dense[i] != kNoDense && s_.lit_dense[j] != kNoDense
                          ? pair_conflicts_dense(s_.lit_dense[i], s_.lit_dense[j])
                          : pair_conflicts_memo(s_.lits[i], s_.lits[j]);
      if (conflict) return true;
    }
  }
  return false;
}

// The goal's literals as the shared matcher sees them: conflict literal
// `anchor_pos` tries only the fresh literal `anchor`, the others their
// fluent's bucket; arguments bind in s_.env and are taken back through the trail.
struct ConflictChecker::Side {
  ConflictChecker& cc;
  size_t conflict, anchor_pos, anchor;
  std::span<const size_t> candidates(size_t k) const {
    if (k == anchor_pos) return {&anchor, 1};
    return cc.bucket(cc.c_.patterns[conflict][k].fluent);
  }
  bool match(size_t k, size_t i) { return cc.match_lit(cc.c_.patterns[conflict][k], cc.s_.lits[i]); }
  size_t mark() const { return cc.s_.trail.size(); }
  void undo(size_t mark) { cc.undo(mark); }
  bool done() { return cc.when_holds(conflict); }
};

bool ConflictChecker::match_from(size_t conflict, size_t anchor_pos, size_t anchor_lit) {
  Side side{*this, conflict, anchor_pos, anchor_lit};
  return ir::match_conflict(side, c_.patterns[conflict].size(), &s_.used);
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
  std::vector<Lit>& lits = s_.lits;
  lits.clear();
  s_.lit_fluent.clear();
  for (size_t i = 0; i < g.size(); ++i) {
    lits.push_back(g.at(i));
    s_.lit_fluent.push_back(task_.atoms.fluent(lits.back().atom).index());
  }
  // With fresh literals, pair conflicts go through the pair memo; the
  // general matcher (and its buckets) is needed only for the others.
  bool fast = fresh && !why && !c_.pair_list.empty();
  if (fast && pairs_inconsistent(*fresh)) return true;
  if (fast && !c_.has_general) return false;
  for (uint32_t f : s_.touched) s_.buckets[f].clear();
  s_.touched.clear();
  for (size_t i = 0; i < g.size(); ++i) {
    uint32_t f = s_.lit_fluent[i];
    if (!c_.relevant[f]) continue;
    if (s_.buckets[f].empty()) s_.touched.push_back(f);
    s_.buckets[f].push_back(i);
  }
  for (size_t li = 0; li < lits.size(); ++li) {
    if (fresh && !std::binary_search(fresh->begin(), fresh->end(), lits[li].packed())) continue;
    ir::FluentId f = task_.atoms.fluent(lits[li].atom);
    if (!c_.relevant[f.index()]) continue;
    for (size_t c : c_.by_fluent[f.index()]) {
      if (fast && c_.is_pair[c]) continue;
      const ir::Conflict& con = task_.module.conflicts[c];
      for (size_t k = 0; k < con.lits.size(); ++k) {
        if (con.lits[k].fluent != f) continue;
        s_.env.assign(con.slots.size(), kNoValue);
        s_.trail.clear();
        s_.used.clear();
        if (match_from(c, k, li)) {
          if (!why) return true;
          std::string s;
          for (size_t u = 0; u < s_.used.size(); ++u)
            s += (u ? " and " : "") + task_.print_lit(lits[s_.used[u]]);
          *why = s + " conflict";
          return true;
        }
      }
    }
  }
  return false;
}

}  // namespace hpn::planner
