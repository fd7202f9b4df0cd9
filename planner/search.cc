// plan()'s choice of direction, the budgets both searches share, the g_i of
// a plan's steps, and the penalties of instances that missed their goal. The searches are
// eager_search.cc (regression) and forward_search.cc (progression).
#include "planner/search.h"

#include <algorithm>

#include "ir/memory.h"
#include "planner/conflicts.h"

namespace hpn::planner {

std::vector<ValueId> Penalties::key(const StepInstance& s) const {
  std::vector<ValueId> k{s.op.value};
  size_t n = params_of.empty() ? s.env.size() : std::min<size_t>(s.env.size(), params_of[s.op.index()]);
  k.insert(k.end(), s.env.begin(), s.env.begin() + static_cast<std::ptrdiff_t>(n));
  return k;
}

void Penalties::add(const StepInstance& s) { ++counts_[key(s)]; }

double Penalties::of(const StepInstance& s) const {
  auto it = counts_.find(key(s));
  return it == counts_.end() ? 0.0 : per * it->second;
}

namespace {

// `g` with each derived literal replaced by literals of other fluents that
// make it hold in `s` (where g holds).
Goal explained(const Axioms& axioms, const Goal& g, const Store& s) {
  std::vector<Lit> out;
  bool any = false;
  for (uint64_t x : g.lits()) {
    Lit l = Lit::unpack(x);
    if (!axioms.derived(l.atom)) {
      out.push_back(l);
      continue;
    }
    any = true;
    axioms.explain(l, s, &out);
  }
  if (!any) return g;
  std::vector<uint64_t> packed;
  packed.reserve(out.size());
  for (Lit l : out) packed.push_back(l.packed());
  return Goal(std::move(packed));
}

}  // namespace

bool regress_step_goals(Instantiator& inst, const Goal& goal, const Levels& levels,
                        std::vector<PlanStep>* steps, const Store* start, Goal* before_first) {
  // Steps with conditional effects are regressed through what they do in
  // the states the plan passes, simulated from `start`; derived literals
  // through what makes them hold there.
  const Axioms& axioms = inst.task().axioms;
  std::vector<Store> before;
  if (start && (!axioms.empty() || std::any_of(steps->begin(), steps->end(),
                                               [](const PlanStep& s) { return s.inst.conditional(); }))) {
    Store s = *start;
    for (const auto& st : *steps) {
      before.push_back(s);
      inst.apply_effects(st.inst, s);
    }
    before.push_back(s);  // the end
  }
  Goal g = goal;
  for (size_t k = steps->size(); k-- > 0;) {
    (*steps)[k].goal = g;
    if (!axioms.empty() && !before.empty()) g = explained(axioms, g, before[k + 1]);
    Goal pre;
    Lit clobbered;
    const StepInstance& s = (*steps)[k].inst;
    if (!before.empty() && s.conditional()) {
      if (!inst.preimage_in(s, g, levels, before[k], &pre)) return false;
    } else if (!inst.preimage(s, s.target, g, levels, &pre, &clobbered)) {
      return false;
    }
    g = pre;
  }
  if (before_first) *before_first = std::move(g);
  return true;
}

bool time_spent(const SearchLimits& limits, PlanResult* r) {
  if (Clock::now() <= limits.deadline) return false;
  r->status = PlanStatus::kTimeout;
  r->explanation.push_back("the time limit was reached");
  return true;
}

std::string expansion_limit_text(uint64_t max_expansions) {
  return "the expansion limit of " + std::to_string(max_expansions) + " was reached";
}

bool budget_spent(const SearchLimits& limits, uint64_t expansions, uint64_t world_calls, PlanResult* r) {
  if (expansions >= limits.max_expansions) {
    r->status = PlanStatus::kExpansionLimit;
    r->explanation.push_back(expansion_limit_text(limits.max_expansions));
    return true;
  }
  if (limits.max_world_calls != UINT64_MAX && world_calls > limits.max_world_calls) {
    r->status = PlanStatus::kExpansionLimit;
    r->explanation.push_back("the limit of " + std::to_string(limits.max_world_calls) +
                             " built-in calls was reached");
    return true;
  }
  if (time_spent(limits, r)) return true;  // cheap next to an expansion
  if (limits.memory_limit_mb && (expansions & 1023) == 0) {
    uint64_t mb = ir::resident_bytes() >> 20;
    if (mb > limits.memory_limit_mb) {
      r->status = PlanStatus::kMemoryLimit;
      r->explanation.push_back("the memory limit of " + std::to_string(limits.memory_limit_mb) +
                               " MB was reached (" + std::to_string(mb) + " MB resident after " +
                               std::to_string(expansions) + " expansions)");
      return true;
    }
  }
  return false;
}

namespace {

PlanResult plan_once(Task& task, World& world, const Goal& root, const Levels& levels,
                     const SearchLimits& limits) {
  // A root goal against a declared conflict is no goal to search forward
  // for: regression reports it at once, naming the conflict.
  if (limits.direction == Direction::kProgression && groundable(task, world) &&
      !ConflictChecker(task, world, levels.flat).inconsistent(root, nullptr, nullptr)) {
    // Where grounding may have missed an instance, "no plan" is not final:
    // the regression search decides.
    PlanResult r;
    if (progression_plan(task, world, root, levels, limits, &r) &&
        (r.status != PlanStatus::kNoPlan || grounds_completely(task, world))) {
      return r;
    }
    // Grounding ran out of time: no time is left to regress in.
    if (task.state.cut == Task::RunState::Cut::kTime) {
      r = PlanResult{};
      r.status = PlanStatus::kNoPlan;  // made a limit by timed_out_is_no_verdict
      return r;
    }
  }
  PlanResult r = regression_plan(task, world, root, levels, limits);
  // Regression through conditional effects misses some plans (an effect it
  // cannot keep off is a clobber), and it cannot achieve a derived fluent:
  // its "no plan" is decided forward, over the ground task, on the budget left.
  if (r.status == PlanStatus::kNoPlan && task.module.regression_incomplete() &&
      limits.direction == Direction::kRegression && groundable(task, world)) {
    PlanResult f;
    SearchLimits forward = limits;
    forward.direction = Direction::kProgression;
    if (progression_plan(task, world, root, levels, forward, &f)) {
      f.expansions += r.expansions;
      f.explanation.insert(
          f.explanation.begin(),
          "regression through conditional effects or derived fluents found no plan; the forward "
          "search decided:");
      return f;
    }
    r.status = PlanStatus::kExpansionLimit;  // no verdict
    r.explanation.insert(
        r.explanation.begin(),
        "regression through conditional effects or derived fluents is incomplete, and the task "
        "did not ground:");
  }
  return r;
}

// The last line of a "no plan": whether the search saw everything it could
// reach, and what cut it on the way.
void say_how_searched(PlanResult* r) {
  if (r->status != PlanStatus::kNoPlan) return;
  std::string line = r->exhaustive ? "the search was exhaustive" : "the search was not exhaustive";
  if (r->exhaustive) {
    std::string cuts;
    for (const auto& p : r->prunings) cuts += (cuts.empty() ? "" : ", ") + p;
    line += cuts.empty() ? " and pruned nothing" : "; it pruned by " + cuts;
  }
  r->explanation.push_back(line);
}

// Instantiation reads the call's deadline and memory limit (Task::RunState).
void set_limits(Task& task, Clock::time_point deadline, uint64_t memory_limit_mb) {
  task.state.deadline = deadline;
  task.state.memory_limit_mb = memory_limit_mb;
  if (Clock::now() <= deadline) task.state.cut = Task::RunState::Cut::kNone;
}

// A search that found no plan after instantiation ran out of time saw only
// some instances: that is the time limit, not "no plan".
void timed_out_is_no_verdict(const Task& task, PlanResult* r) {
  if (!task.state.cut_short() || r->status != PlanStatus::kNoPlan) return;
  bool time = task.state.cut == Task::RunState::Cut::kTime;
  r->status = time ? PlanStatus::kTimeout : PlanStatus::kMemoryLimit;
  r->explanation.push_back(time ? "the time limit was reached while instantiating operators"
                                : "the memory limit of " + std::to_string(task.state.memory_limit_mb) +
                                      " MB was reached while instantiating operators");
}

}  // namespace

SearchLimits restaged(const SearchLimits& base, SearchKind search, HeuristicKind heuristic, double weight) {
  SearchLimits out = base;
  out.search = search;
  out.heuristic = heuristic;
  out.weight = weight;
  return out;
}

void fold_stage(PlanResult* run, PlanResult stage, bool adopt) {
  stage.expansions += run->expansions;
  stage.generated += run->generated;
  if (adopt) {
    *run = std::move(stage);
  } else {
    run->expansions = stage.expansions;
    run->generated = stage.generated;
  }
}

PlanResult plan(Task& task, World& world, const Goal& root, const Levels& levels,
                const SearchLimits& limits) {
  const auto previous = task.state.deadline;
  set_limits(task, std::min(previous, limits.deadline), limits.memory_limit_mb);
  PlanResult r = plan_once(task, world, root, levels, limits);
  task.state.deadline = previous;
  timed_out_is_no_verdict(task, &r);
  if (r.status != PlanStatus::kNoPlan || !r.judged) {
    say_how_searched(&r);
    return r;
  }
  // The dead-end test judged goals through operators that read the goal:
  // "no plan" is reported only if a search without it finds none either.
  SearchLimits exact = limits;
  exact.dead_ends = false;
  set_limits(task, std::min(previous, limits.deadline), limits.memory_limit_mb);
  PlanResult c = plan_once(task, world, root, levels, exact);
  task.state.deadline = previous;
  timed_out_is_no_verdict(task, &c);
  fold_stage(&r, std::move(c));
  const char* note = r.status == PlanStatus::kNoPlan
                         ? "the dead-end test's verdict was confirmed by a search without it"
                         : "the dead-end test found no plan, which a search without it did not confirm:";
  r.explanation.insert(r.explanation.begin(), note);
  say_how_searched(&r);
  return r;
}

}  // namespace hpn::planner
