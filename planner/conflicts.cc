// Matching of conflict declarations against goals.
#include "planner/conflicts.h"

#include <algorithm>

#include "planner/eval.h"

namespace hpn::planner {

ConflictChecker::ConflictChecker(Task& task, World& world) : task_(task), world_(world) {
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

bool ConflictChecker::match_lit(const ir::Literal& pat, Lit lit) {
  const Atom& a = task_.atoms.get(lit.atom);
  if (a.fluent != pat.fluent) return false;
  auto one = [&](const ir::Expr& e, ValueId v) {
    if (e.kind == ir::ExprKind::kVar) {
      ValueId& slot = env_[e.ref];
      if (slot == kNoValue) {
        if (!task_.has_type(v, e.type)) return false;
        slot = v;
        trail_.push_back(e.ref);
        return true;
      }
      return task_.values.equal(slot, v);
    }
    Evaluator ev(task_, world_, nullptr);
    ValueId x = ev.eval(e, env_);
    return x != kNoValue && task_.values.equal(x, v);
  };
  for (size_t i = 0; i < a.args.size(); ++i) {
    if (!one(pat.args[i], a.args[i])) return false;
  }
  return one(pat.value, lit.value);
}

bool ConflictChecker::match_from(size_t conflict, size_t k, size_t anchor_pos, size_t anchor_lit) {
  const ir::Conflict& c = task_.module.conflicts[conflict];
  if (k == c.lits.size()) {
    if (!c.has_when) return true;
    Evaluator ev(task_, world_, nullptr);
    return ev.eval(c.when, env_) == kTrue;
  }
  auto try_one = [&](size_t i) {
    if (std::find(used_.begin(), used_.end(), i) != used_.end()) return false;
    size_t mark = trail_.size();
    if (match_lit(c.lits[k], lits_[i])) {
      used_.push_back(i);
      if (match_from(conflict, k + 1, anchor_pos, anchor_lit)) return true;
      used_.pop_back();
    }
    undo(mark);
    return false;
  };
  if (k == anchor_pos) return try_one(anchor_lit);
  for (size_t i : bucket(c.lits[k].fluent)) {
    if (try_one(i)) return true;
  }
  return false;
}

bool ConflictChecker::inconsistent(const Goal& g, const std::vector<uint64_t>* fresh,
                                   std::string* why) {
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
  for (uint32_t f : touched_) buckets_[f].clear();
  touched_.clear();
  for (size_t i = 0; i < g.size(); ++i) {
    lits.push_back(g.at(i));
    uint32_t f = task_.atoms.get(lits.back().atom).fluent.index();
    if (!relevant_[f]) continue;
    if (buckets_[f].empty()) touched_.push_back(f);
    buckets_[f].push_back(i);
  }
  for (size_t li = 0; li < lits.size(); ++li) {
    if (fresh && !std::binary_search(fresh->begin(), fresh->end(), lits[li].packed())) continue;
    ir::FluentId f = task_.atoms.get(lits[li].atom).fluent;
    if (!relevant_[f.index()]) continue;
    for (size_t c : by_fluent_[f.index()]) {
      const ir::Conflict& con = task_.module.conflicts[c];
      for (size_t k = 0; k < con.lits.size(); ++k) {
        if (con.lits[k].fluent != f) continue;
        env_.assign(con.slots.size(), kNoValue);
        trail_.clear();
        used_.clear();
        if (match_from(c, 0, k, li)) {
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
