// The serialization pass of serialize.h: a greedy list schedule of the plan's
// steps, each choice checked by regressing the goal through the whole order.
#include "planner/serialize.h"

#include <algorithm>
#include <cstddef>
#include <set>

#include "planner/instantiate.h"

namespace hpn::planner {

namespace {

// The value of the step's first operator parameter, or kNoValue.
ValueId subject(const Task& task, const StepInstance& s) {
  if (task.module.op(s.op).num_params == 0 || s.env.empty()) return kNoValue;
  return s.env[0];
}

class Serializer {
 public:
  Serializer(Task& task, World& world, const Goal& goal, const Levels& levels, const Penalties* charged)
      : task_(task),
        world_(world),
        goal_(goal),
        levels_(levels),
        charged_(charged),
        inst_(task, world, nullptr),
        expanders_(task.module.fluents.size()) {
    // The definitional operators that choose nothing (no `exists`:
    // instantiating them calls no suggester), by target fluent, in
    // declaration order: the ones in_the_way looks through.
    for (size_t o = 0; o < task.module.operators.size(); ++o) {
      ir::OperatorId id(static_cast<uint32_t>(o));
      const ir::Operator& op = task.module.op(id);
      bool chooses = false;
      for (const ir::Clause& c : op.clauses) chooses = chooses || c.kind == ir::ClauseKind::kExists;
      if (!op.has_prim && !chooses) expanders_[op.target.fluent.index()].push_back(id);
    }
  }

  bool run(std::vector<PlanStep>* steps) {
    std::vector<PlanStep> done, left = *steps;
    bool changed = false;
    while (!left.empty()) {
      size_t pick = choose(done, left);
      changed = changed || pick != 0;
      done.push_back(left[pick]);
      left.erase(left.begin() + static_cast<std::ptrdiff_t>(pick));
    }
    if (!changed || !valid(&done)) return false;
    *steps = std::move(done);
    return true;
  }

 private:
  size_t choose(const std::vector<PlanStep>& done, const std::vector<PlanStep>& left) {
    if (done.empty()) return first(left);
    ValueId prev = subject(task_, done.back().inst);
    if (prev != kNoValue) {
      for (size_t i = 0; i < left.size(); ++i) {
        if (subject(task_, left[i].inst) != prev) continue;
        if (i == 0 || valid_with(done, left, i)) return i;
        break;  // the next step on it cannot come yet: keep the order
      }
    }
    if (size_t i = unblocking(done, left); i != 0) return i;
    for (size_t i = 0; i < left.size(); ++i) {
      if (all_pres_hold(left[i].inst)) {
        if (i == 0 || valid_with(done, left, i)) return i;
        break;
      }
    }
    return by_move_order(done, left);
  }

  // The step to do first: the plan's own when all its preconditions hold
  // now; else the earliest step that may come first and all of whose
  // preconditions, at every level, hold now, unless it was charged as a
  // first step that did not work (HPN's "orders that did not work"); else
  // the plan's own.
  size_t first(const std::vector<PlanStep>& left) {
    if (all_pres_hold(left[0].inst)) return 0;
    if (size_t i = unblocking({}, left); i != 0) return i;
    for (size_t i = 1; i < left.size(); ++i) {
      if (charged_ != nullptr && charged_->of(left[i].inst) > 0) continue;
      if (all_pres_hold(left[i].inst) && valid_with({}, left, i)) return i;
    }
    if (size_t i = by_move_order({}, left); i != 0) return i;
    return least_obstructed(left);
  }

  // The world's order of moving bodies, where the next step's subject is a
  // body: the earliest step on the body that order puts first, if earlier
  // than the next step's and it may come now. Paths to a body cross only
  // bodies earlier in the order where they can, so a body done in that
  // order is not moved aside first (a box in a doorway is washed before the
  // box behind it). Else 0.
  size_t by_move_order(const std::vector<PlanStep>& done, const std::vector<PlanStep>& left) {
    int own = order_of(left[0].inst);
    if (own < 0) return 0;
    std::vector<std::pair<int, size_t>> earlier;  // (order, step), each body's earliest step
    std::set<int> seen;
    for (size_t i = 1; i < left.size(); ++i) {
      int r = order_of(left[i].inst);
      if (r < 0 || r >= own || !seen.insert(r).second) continue;
      if (charged_ != nullptr && charged_->of(left[i].inst) > 0) continue;
      earlier.emplace_back(r, i);
    }
    std::sort(earlier.begin(), earlier.end());
    for (const auto& [r, i] : earlier) {
      if (valid_with(done, left, i)) return i;
    }
    return 0;
  }

  int order_of(const StepInstance& s) const {
    ValueId v = subject(task_, s);
    return v == kNoValue ? -1 : world_.move_order(v);
  }

  // Where no step may come first with everything it needs in place: the
  // step with the fewest things in its way now, if strictly fewer than the
  // plan's first step has and it may come first (the earliest of equals).
  // Of two rooms with boxes on their floors, the one with fewer is cleaned
  // first: its boxes, parked in the other, are moved again when that one's
  // turn comes (bench/lower_bound.py counts the same).
  size_t least_obstructed(const std::vector<PlanStep>& left) {
    size_t best = 0, fewest = obstructions(left[0].inst);
    for (size_t i = 1; i < left.size(); ++i) {
      if (charged_ != nullptr && charged_->of(left[i].inst) > 0) continue;
      size_t n = obstructions(left[i].inst);
      if (n < fewest && valid_with({}, left, i)) {
        best = i;
        fewest = n;
      }
    }
    return best;
  }

  // The preconditions of `s` (at every level) that fail now, each that a
  // definitional instance choosing nothing achieves counted as the
  // preconditions of it that fail (ClearX of a room: the bodies on it).
  size_t obstructions(const StepInstance& s) {
    std::set<uint64_t> failing;
    for (const auto& [level, p] : s.pres) {
      if (task_.holds(p, world_)) continue;
      bool expanded = false;
      for (ir::OperatorId op : expanders_[task_.atoms.fluent(p.atom).index()]) {
        inst_.instances(op, p, goal_, [&](StepInstance& d) {
          if (d.has_prim) return;
          expanded = true;
          for (const auto& [l2, q] : d.pres) {
            if (!task_.holds(q, world_)) failing.insert(q.packed());
          }
        });
      }
      if (!expanded) failing.insert(p.packed());
    }
    return failing.size();
  }

  // Where the next step has another step's subject in its way (a body to
  // be washed later stands on the path of this one to the washer), the
  // earliest step on that subject, if it may come now and the next step's
  // subject is not in its own way: done first, the body is not moved aside
  // only to be picked again later. That step's own blockers are followed
  // the same way (a box in the doorway before the box it blocks, before the
  // box that one blocks). Else 0.
  size_t unblocking(const std::vector<PlanStep>& done, const std::vector<PlanStep>& left) {
    std::set<ValueId> subjects;
    for (const PlanStep& st : left) subjects.insert(subject(task_, st.inst));
    subjects.erase(kNoValue);
    size_t at = 0;
    std::set<ValueId> chain;
    for (;;) {
      ValueId own = subject(task_, left[at].inst);
      if (own == kNoValue || !chain.insert(own).second) break;
      std::set<ValueId> blockers = in_the_way(left[at].inst, subjects);
      std::set<ValueId> tried;
      size_t next = 0;
      for (size_t i = 0; i < left.size() && next == 0; ++i) {
        ValueId b = subject(task_, left[i].inst);
        if (i == at || chain.count(b) != 0 || blockers.count(b) == 0 || !tried.insert(b).second) continue;
        if (charged_ != nullptr && charged_->of(left[i].inst) > 0) continue;
        if (in_the_way(left[i].inst, subjects).count(own) == 0 && valid_with(done, left, i)) next = i;
      }
      if (next == 0) break;
      at = next;
    }
    return at;
  }

  // The `subjects` that stand in the way of `s` now: named in a
  // precondition of s (at any level) that does not hold, or in one that does
  // not hold of a definitional instance that chooses nothing (Clear: the
  // bodies on a region) achieving such a precondition. Its own subject is
  // left out.
  std::set<ValueId> in_the_way(const StepInstance& s, const std::set<ValueId>& subjects) {
    std::set<ValueId> out;
    auto note = [&](Lit l) {
      for (ValueId v : task_.atoms.get(l.atom).args) {
        if (subjects.count(v) != 0) out.insert(v);
      }
    };
    for (const auto& [level, p] : s.pres) {
      if (task_.holds(p, world_)) continue;
      note(p);
      for (ir::OperatorId op : expanders_[task_.atoms.fluent(p.atom).index()]) {
        inst_.instances(op, p, goal_, [&](StepInstance& d) {
          if (d.has_prim) return;
          for (const auto& [l2, q] : d.pres) {
            if (!task_.holds(q, world_)) note(q);
          }
        });
      }
    }
    out.erase(subject(task_, s));
    return out;
  }

  bool all_pres_hold(const StepInstance& s) {
    for (const auto& [level, p] : s.pres) {
      if (!task_.holds(p, world_)) return false;
    }
    return true;
  }

  // done + left[i] + the rest of left in order: still a plan?
  bool valid_with(const std::vector<PlanStep>& done, const std::vector<PlanStep>& left, size_t i) {
    std::vector<PlanStep> order = done;
    order.push_back(left[i]);
    for (size_t k = 0; k < left.size(); ++k) {
      if (k != i) order.push_back(left[k]);
    }
    return valid(&order);
  }

  // Sets the g_i of `order`; true when it is a plan for the goal from now.
  bool valid(std::vector<PlanStep>* order) {
    if (!regress_step_goals(inst_, goal_, levels_, order)) return false;
    Goal pre;
    Lit clobbered;
    const PlanStep& first = order->front();
    if (!inst_.preimage(first.inst, first.inst.target, first.goal, levels_, &pre, &clobbered)) return false;
    return task_.holds_all(pre, world_);
  }

  Task& task_;
  World& world_;
  const Goal& goal_;
  const Levels& levels_;
  const Penalties* charged_;
  Instantiator inst_;
  std::vector<std::vector<ir::OperatorId>> expanders_;  // by FluentId
};

}  // namespace

bool serialize_steps(Task& task, World& world, const Goal& goal, const Levels& levels,
                     const Penalties* charged, std::vector<PlanStep>* steps) {
  if (steps->size() < 3) return false;
  // Plans with definitional steps (Clear, Vacate, Stow: the bodies in the
  // way of one step, moved aside) are left alone: their order is how the
  // parking places are chosen, one after the other.
  for (const PlanStep& st : *steps) {
    if (!st.inst.has_prim) return false;
  }
  return Serializer(task, world, goal, levels, charged).run(steps);
}

}  // namespace hpn::planner
