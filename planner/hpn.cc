// The HPN recursion with execution monitoring and replanning.
#include "planner/hpn.h"

#include <algorithm>
#include <unordered_map>

#include "planner/action_elimination.h"
#include "planner/instantiate.h"
#include "planner/memory.h"
#include "planner/run_text.h"
#include "planner/serialize.h"

namespace hpn::planner {

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::kSolved: return "solved";
    case Outcome::kNoPlan: return "no-plan";
    case Outcome::kFailed: return "failed";
    case Outcome::kLimit: return "limit";
  }
  return "?";
}

namespace {

enum class Ret { kOk, kNoPlan, kBudget, kLimit };

// A refinement (depth > 0) that keeps deviating replans locally this many
// times, then fails to its caller, which replans at its more abstract level
// from the state the world is really in (a slipped body, say).
constexpr int kLocalReplans = 2;

// The peephole's budget: as many expansions and world calls (new built-in
// calls: suggesters and motion planning, the cost of a geometric search) as
// the abstract plan took, and at least these many (docs/planner.md).
constexpr uint64_t kPeepholeExpansions = 10000;
constexpr uint64_t kPeepholeWorldCalls = 20;
constexpr double kPeepholeWeight = 1.5;  // its second, informed try

// A run that comes back to a state it has left has gone round a cycle. Once
// is ordinary in HPN (a block picked up, stacked, and taken off again when a
// later subgoal needs it); a state reached a third time is a cycle that
// repeats: its steps are charged and the frame that owns it replans, flat,
// within a bound (else at its own level). Reached a fifth time, there is no
// progress: that frame fails to its caller, and at the top the run ends,
// naming the cycle.
constexpr size_t kRepeatVisits = 3;
constexpr size_t kMaxVisits = 5;
constexpr uint64_t kCycleFlatExpansions = 20000;
constexpr uint64_t kCycleFlatWorldCalls = 200;

class Hpn {
 public:
  Hpn(Task& task, World& world, const HpnOptions& opt)
      : task_(task), world_(world), opt_(opt), inst_(task, world, nullptr) {
    task_.state.rng.seed(opt.seed);
    for (const auto& o : task_.module.operators) first_penalties_.params_of.push_back(o.num_params);
    start_ = Clock::now();
    double t = std::min(opt.timeout_seconds, 1e7);
    deadline_ = start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t));
  }

  RunResult run() {
    Goal top = goal_of(task_.goal);
    Levels alpha;
    alpha.of.assign(task_.module.operators.size(), 0);
    alpha.flat = opt_.flat;
    std::string why;
    seen_[state_fingerprint()].push_back(0);
    result_.peephole_enabled = opt_.peephole;
    Ret r = hpn(top, alpha, 0, result_.tree, &why);
    result_.final_holds = true;
    for (Lit l : task_.goal) {
      result_.final_literals.push_back(l);
      result_.final_holds = result_.final_holds && task_.holds(l, world_);
    }
    switch (r) {
      case Ret::kOk:
        result_.status = result_.final_holds ? Outcome::kSolved : Outcome::kFailed;
        if (!result_.final_holds) result_.explanation = "the goal does not hold in the world after execution";
        break;
      case Ret::kNoPlan: result_.status = Outcome::kNoPlan; break;
      case Ret::kBudget: result_.status = Outcome::kFailed; break;
      case Ret::kLimit: result_.status = Outcome::kLimit; break;
    }
    if (r != Ret::kOk) result_.explanation = why;
    result_.stats.seconds = std::chrono::duration<double>(Clock::now() - start_).count();
    result_.stats.peak_memory_mb = static_cast<double>(peak_resident_bytes()) / (1 << 20);
    return std::move(result_);
  }

 private:
  Goal goal_of(const std::vector<Lit>& lits) {
    std::vector<uint64_t> p;
    p.reserve(lits.size());
    for (Lit l : lits) p.push_back(l.packed());
    return Goal(std::move(p));
  }

  bool holds(const Goal& g) { return task_.holds_all(g, world_); }

  std::vector<std::string> print_goal(const Goal& g) {
    std::vector<Lit> lits;
    lits.reserve(g.size());
    for (size_t i = 0; i < g.size(); ++i) lits.push_back(g.at(i));
    return lits_text(task_, lits);
  }

  // A planned step as it was chosen: the operator and its parameters.
  PlannedStep planned_step(const StepInstance& s, bool abstract) const {
    const ir::Operator& o = task_.module.op(s.op);
    return {s.op, {s.env.begin(), s.env.begin() + o.num_params}, abstract};
  }

  bool concrete(const Levels& a, ir::OperatorId op) const {
    return a.flat || a.of[op.index()] >= task_.module.op(op).max_level();
  }

  // Does `a` leave some operator's preconditions to a finer level?
  bool abstract(const Levels& a) const {
    for (size_t o = 0; o < task_.module.operators.size(); ++o) {
      if (!concrete(a, ir::OperatorId(static_cast<uint32_t>(o)))) return true;
    }
    return false;
  }

  uint32_t next_level(const Levels& a, ir::OperatorId op) const {
    for (uint32_t l : task_.module.op(op).levels) {
      if (l > a.of[op.index()]) return l;
    }
    return task_.module.op(op).max_level();
  }

  // PLAN with the run's search; with a fallback, the first search stops
  // after `after` expansions and the fallback's gets the rest of the budget.
  PlanResult search(const Goal& goal, const Levels& levels, const SearchLimits& run_limits) {
    SearchLimits limits = run_limits;
    limits.dead_ends = opt_.dead_ends && levels.flat;
    // The stages: the run's search, then each fallback from the expansion
    // count it names (the flat one for flat PLAN calls only).
    std::vector<const HpnOptions::Fallback*> stages;
    if (opt_.fallback.after > 0) stages.push_back(&opt_.fallback);
    if (levels.flat && opt_.flat_fallback.after > 0) stages.push_back(&opt_.flat_fallback);
    PlanResult total;
    uint64_t spent = 0;
    for (size_t i = 0; i <= stages.size(); ++i) {
      SearchLimits stage = limits;
      if (i > 0) {
        stage.search = stages[i - 1]->search;
        stage.heuristic = stages[i - 1]->heuristic;
        stage.weight = stages[i - 1]->weight;
      }
      uint64_t until = i < stages.size() ? stages[i]->after : limits.max_expansions;
      if (until <= spent) continue;
      bool last = until >= limits.max_expansions;
      stage.max_expansions = std::min(until, limits.max_expansions) - spent;
      PlanResult p = plan(task_, world_, goal, levels, stage);
      p.expansions += total.expansions;
      p.generated += total.generated;
      spent = p.expansions;
      total = std::move(p);
      if (total.status != PlanStatus::kExpansionLimit || last) break;
    }
    return total;
  }

  bool all_pres_hold(const StepInstance& s) {
    for (const auto& [level, p] : s.pres) {
      if (!task_.holds(p, world_)) return false;
    }
    return true;
  }

  void execute(const StepInstance& s, int depth) {
    if (!s.has_prim) {
      // A definitional step is achieved once its preconditions hold.
      if (all_pres_hold(s)) inst_.apply_effects(s);
      return;
    }
    ExecutedStep rec;
    rec.op = s.op;
    rec.prim = s.prim;
    rec.args = s.prim_args;
    for (ValueId a : s.prim_args) {
      if (rec.path == kNoValue && task_.values.get(a).kind == VKind::kPath) rec.path = a;
    }
    rec.depth = depth;
    const std::string prim = task_.module.name(s.prim);
    ++result_.stats.steps;
    bool fault = opt_.fail_rate > 0 && task_.state.uniform() < opt_.fail_rate;
    if (fault) {
      rec.ok = false;
      last_failure_ = prim + " failed (injected fault)";
    } else {
      ExecResult r = world_.execute(s);
      rec.ok = r.ok;
      if (!r.ok) last_failure_ = prim + " was refused by the world: " + r.reason;
    }
    if (rec.ok) inst_.apply_effects(s);
    std::string printed = step_call(task_, rec);
    bool ok = rec.ok;
    result_.steps.push_back(std::move(rec));
    if (opt_.on_step) opt_.on_step(result_.steps.back());
    if (!ok) return;
    history_.push_back({s, printed});
    std::vector<size_t>& visits = seen_[state_fingerprint()];
    if (visits.size() + 1 >= kRepeatVisits && !cycle_.pending) {
      cycle_ = Cycle{true, visits.back(), history_.size(), visits.size() + 1};
    }
    visits.push_back(history_.size());
  }

  // The store (unset and false alike) and the world's own state, hashed.
  uint64_t state_fingerprint() const {
    uint64_t h = world_.fingerprint() ^ 0x9e3779b97f4a7c15ull;
    const auto& raw = task_.state.store.raw();
    for (size_t a = 0; a < raw.size(); ++a) {
      if (raw[a] == kNoValue || raw[a] == kFalse) continue;
      h = (h ^ (a * 0x100000001b3ull + raw[a])) * 0x100000001b3ull;
    }
    return h;
  }

  // Handles a cycle found while this frame (whose steps began at history
  // position `start`) executed: true when it is this frame's to handle, with
  // `deviation` set to replan, or `stuck` when the state came back too often.
  bool own_cycle(size_t start, std::string* deviation, bool* stuck) {
    if (!cycle_.pending || cycle_.from < start) return false;
    std::string steps;
    for (size_t i = cycle_.from; i < cycle_.to; ++i) {
      penalties_.add(history_[i].inst);
      steps += (i > cycle_.from ? ", " : "") + history_[i].printed;
    }
    *stuck = cycle_.visits >= kMaxVisits;
    *deviation = "the run came back to a state it had left (visit " + std::to_string(cycle_.visits) +
                 "), after " + steps;
    cycle_.pending = false;
    return true;
  }

  Ret hpn(const Goal& goal, const Levels& alpha, int depth, TreeNode& node, std::string* why) {
    node.first_step = result_.steps.size();
    struct StepRange {
      TreeNode& node;
      const std::vector<ExecutedStep>& steps;
      ~StepRange() { node.end_step = steps.size(); }
    } range{node, result_.steps};
    node.goal.clear();
    for (size_t i = 0; i < goal.size(); ++i) node.goal.push_back(goal.at(i));
    if (holds(goal)) {
      node.outcome = NodeOutcome::kHolds;
      return Ret::kOk;
    }
    SearchLimits limits{opt_.max_expansions, deadline_,      opt_.weight,    &penalties_,
                        opt_.search,         opt_.heuristic, opt_.preferred, opt_.memory_limit_mb};
    limits.partial_expansion = opt_.partial_expansion;
    limits.mutexes = opt_.mutexes;
    limits.direction = opt_.direction;
    limits.lazy_evaluation = opt_.lazy_evaluation;
    limits.improve_work = opt_.improve_work;
    limits.first_penalties = &first_penalties_;
    if (opt_.progress) limits.progress = &opt_.progress;
    const size_t start = history_.size();
    // After a repeating cycle, this frame plans flat: every precondition at
    // once, so no commitment to an abstract order can send it round again.
    bool go_flat = false;
    // A flat plan from the peephole that deviated is not tried again here:
    // the abstract plan's subgoals, refined in the state as it then is, are
    // what copes with a world that did something else (a slip).
    bool try_peephole = true;
    for (int local = 0;; ++local) {
      Levels planned = alpha;
      planned.flat = alpha.flat || go_flat;
      uint64_t calls0 = task_.world_calls();
      PlanResult p;
      if (go_flat && !alpha.flat) {
        // On a bounded budget: where flat planning is out of reach (a large
        // geometric problem), the frame plans at its own level as before.
        SearchLimits bounded = limits;
        bounded.max_expansions = std::min(limits.max_expansions, kCycleFlatExpansions);
        bounded.max_world_calls = kCycleFlatWorldCalls;
        p = search(goal, planned, bounded);
        // A flat "no plan" proves little in a world whose suggesters answer
        // for the start state only: the frame's own level refines later.
        if (p.status == PlanStatus::kExpansionLimit || p.status == PlanStatus::kNoPlan) {
          result_.stats.expansions += p.expansions;
          planned.flat = false;
          go_flat = false;
          p = search(goal, planned, limits);
        }
      } else {
        p = search(goal, planned, limits);
      }
      if (p.status == PlanStatus::kNoPlan && depth == 0 && !planned.flat && abstract(planned)) {
        // No plan for the top goal at abstract levels proves none at all
        // only where abstraction is a relaxation; it is not where a literal
        // only a side effect sets is reached through a precondition left to
        // a finer level. A flat search decides.
        Levels flat = planned;
        flat.flat = true;
        PlanResult q = search(goal, flat, limits);
        q.expansions += p.expansions;
        if (q.status == PlanStatus::kFound) planned = flat;
        if (q.status != PlanStatus::kFound && q.status != PlanStatus::kNoPlan) {
          q.explanation.insert(q.explanation.begin(),
                               "no plan at the abstract levels, and a flat search, which may find one they "
                               "cannot, stopped:");
        }
        p = std::move(q);
      }
      uint64_t calls = task_.world_calls() - calls0;
      result_.stats.expansions += p.expansions;
      ++node.plans;
      std::string where =
          (depth == 0 ? "the top goal {" : "the subgoal {") + join(lits_text(task_, node.goal)) + "}";
      if (p.status == PlanStatus::kExpansionLimit || p.status == PlanStatus::kTimeout ||
          p.status == PlanStatus::kMemoryLimit) {
        *why = "planning for " + where + ": " + join_lines(p.explanation);
        node.outcome = NodeOutcome::kLimit;
        return Ret::kLimit;
      }
      if (p.status == PlanStatus::kNoPlan) {
        *why = "no plan for " + where + ":\n  " + join_lines(p.explanation);
        node.outcome = NodeOutcome::kNoPlan;
        return Ret::kNoPlan;
      }
      Levels used = planned;
      bool adopted = try_peephole && peephole(goal, planned, limits, calls, p, node);
      if (adopted) used.flat = true;
      const Levels& alpha_used = used;
      std::vector<bool> concrete_ops(task_.module.operators.size());
      for (size_t o = 0; o < concrete_ops.size(); ++o)
        concrete_ops[o] = concrete(alpha_used, ir::OperatorId(static_cast<uint32_t>(o)));
      if (opt_.eliminate) eliminate_redundant_steps(task_, world_, goal, alpha_used, concrete_ops, &p.steps);
      if (opt_.serialize && !alpha_used.flat &&
          std::any_of(p.steps.begin(), p.steps.end(),
                      [&](const PlanStep& st) { return !concrete_ops[st.inst.op.index()]; }))
        serialize_steps(task_, world_, goal, alpha_used, &first_penalties_, &p.steps);
      ++result_.stats.problems;
      result_.stats.longest = std::max<uint64_t>(result_.stats.longest, p.steps.size());
      node.plan.clear();
      node.levels.clear();
      for (const auto& st : p.steps) {
        const ir::Operator& o = task_.module.op(st.inst.op);
        node.plan.push_back(planned_step(st.inst, !concrete(alpha_used, st.inst.op)));
        uint32_t level = alpha_used.flat ? o.max_level() : alpha.of[st.inst.op.index()];
        bool seen = false;
        for (const auto& [op, l] : node.levels) seen = seen || op == st.inst.op;
        if (!seen) node.levels.emplace_back(st.inst.op, level);
      }
      std::string deviation;
      for (const auto& st : p.steps) {
        if (Clock::now() > deadline_) {
          *why = "the time limit was reached while executing";
          node.outcome = NodeOutcome::kLimit;
          return Ret::kLimit;
        }
        bool ran = false;  // a primitive ran and the world accepted it
        if (concrete(alpha_used, st.inst.op)) {
          last_failure_.clear();
          size_t before = result_.steps.size();
          execute(st.inst, depth);
          ran = result_.steps.size() > before && result_.steps.back().ok;
        } else {
          Levels refined = alpha;
          refined.of[st.inst.op.index()] = next_level(alpha, st.inst.op);
          node.children.emplace_back();
          std::string sub_why;
          ancestors_.push_back(&st.goal);
          Ret r = hpn(st.goal, refined, depth + 1, node.children.back(), &sub_why);
          ancestors_.pop_back();
          if (r == Ret::kLimit || r == Ret::kBudget) {
            *why = sub_why;
            node.outcome = r == Ret::kLimit ? NodeOutcome::kLimit : NodeOutcome::kFailed;
            return r;
          }
          if (r == Ret::kNoPlan) last_failure_ = sub_why;
        }
        bool stuck = false;
        if (own_cycle(start, &deviation, &stuck)) {
          if (stuck) {
            *why = "no progress on {" + join(lits_text(task_, node.goal)) + "}: " + deviation;
            node.outcome = NodeOutcome::kNoProgress;
            return depth == 0 ? Ret::kBudget : Ret::kNoPlan;
          }
          go_flat = true;
          break;
        }
        if (cycle_.pending) {
          // A cycle that began before this frame: its owner, a caller, handles it.
          *why = "a cycle began before {" + join(lits_text(task_, node.goal)) + "}";
          node.outcome = NodeOutcome::kFailed;
          return Ret::kNoPlan;
        }
        if (!holds(st.goal)) {
          if (ran) penalties_.add(st.inst);
          if (!concrete(alpha_used, st.inst.op)) first_penalties_.add(st.inst);
          deviation = "after " + planned_call(task_, planned_step(st.inst, false)) + ", {" +
                      join(print_goal(st.goal)) + "} does not hold" +
                      (last_failure_.empty() ? "" : " (" + last_failure_ + ")");
          break;
        }
      }
      if (deviation.empty()) {
        node.outcome = NodeOutcome::kAchieved;
        return Ret::kOk;
      }
      if (adopted) try_peephole = false;
      // What an enclosing plan needs of its current step may hold although
      // this plan's own step did not work out (a body that slipped off its
      // parking place is still out of the way): then that plan goes on, and
      // this one and those between return to it rather than replan.
      for (const Goal* g : ancestors_) {
        if (holds(*g)) {
          node.outcome = NodeOutcome::kAchievedAbove;
          return Ret::kOk;
        }
      }
      if (depth > 0 && local >= kLocalReplans) {
        *why = "the subgoal {" + join(lits_text(task_, node.goal)) + "} kept failing: " + deviation;
        node.outcome = NodeOutcome::kFailed;
        return Ret::kNoPlan;
      }
      if (result_.stats.replans >= opt_.max_replans) {
        *why = "the replanning budget of " + std::to_string(opt_.max_replans) +
               " is spent; last deviation: " + deviation;
        node.outcome = NodeOutcome::kFailed;
        return Ret::kBudget;
      }
      ++result_.stats.replans;
    }
  }

  // A flat plan for `goal` from the state as it is, sought when the plan `p`
  // found at `alpha` has abstract steps: HPN's commitments to an abstract
  // order can cost steps (the Sussman anomaly), which a flat plan does not
  // pay. Found within the budget, it replaces `p` and true is returned.
  bool peephole(const Goal& goal, const Levels& alpha, const SearchLimits& limits, uint64_t world_calls,
                PlanResult& p, TreeNode& node) {
    if (!opt_.peephole || alpha.flat || p.steps.size() < 2) return false;
    bool abstract = false;
    for (const auto& st : p.steps) abstract = abstract || !concrete(alpha, st.inst.op);
    if (!abstract) return false;
    Levels flat = alpha;
    flat.flat = true;
    SearchLimits budget = limits;
    budget.max_expansions = std::min(limits.max_expansions, std::max(kPeepholeExpansions, p.expansions));
    budget.max_world_calls = std::max(kPeepholeWorldCalls, world_calls);
    auto t0 = Clock::now();
    PlanResult q = plan(task_, world_, goal, flat, budget);
    if (q.status == PlanStatus::kExpansionLimit && opt_.fallback.after > 0) {
      // With the default search, a second try on the same budget: weighted
      // A* (w = 1.5) on h_FF, which finds a short flat plan where A* on goal
      // count spends the budget on a plateau (9 blocks: 30,407 expansions
      // against 2,690, for 20 steps where the optimum is 18).
      SearchLimits informed = budget;
      informed.search = SearchKind::kWastar;
      informed.heuristic = HeuristicKind::kHff;
      informed.weight = kPeepholeWeight;
      PlanResult r = plan(task_, world_, goal, flat, informed);
      r.expansions += q.expansions;
      q = std::move(r);
    }
    PeepholeStats& ps = result_.stats.peephole;
    ++ps.plans;
    ps.expansions += q.expansions;
    ps.seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    result_.stats.expansions += q.expansions;
    node.peephole_expansions += q.expansions;
    if (q.status != PlanStatus::kFound) {
      node.peephole = PeepholeResult::kNone;
      return false;
    }
    node.peephole = PeepholeResult::kAdopted;
    ++ps.adopted;
    p = std::move(q);
    return true;
  }

  static std::string join(const std::vector<std::string>& xs) {
    std::string s;
    for (size_t i = 0; i < xs.size(); ++i) s += (i ? ", " : "") + xs[i];
    return s;
  }
  static std::string join_lines(const std::vector<std::string>& xs) {
    std::string s;
    for (size_t i = 0; i < xs.size(); ++i) s += (i ? "\n  " : "") + xs[i];
    return s;
  }

  Task& task_;
  World& world_;
  const HpnOptions& opt_;
  Instantiator inst_;
  RunResult result_;
  Clock::time_point start_, deadline_;
  std::string last_failure_;
  std::vector<const Goal*> ancestors_;  // the goals of the steps being refined, outermost first
  struct Done {
    StepInstance inst;
    std::string printed;
  };
  std::vector<Done> history_;  // the primitives the world accepted, in order
  // State fingerprint -> the history positions at which the run was in it.
  std::unordered_map<uint64_t, std::vector<size_t>> seen_;
  struct Cycle {
    bool pending = false;
    size_t from = 0, to = 0;  // history_[from, to) led back to the state at `from`
    size_t visits = 0;        // how many times that state has now been reached
  };
  Cycle cycle_;
  Penalties penalties_;        // instances that ran but missed their step's goal
  Penalties first_penalties_;  // abstract steps whose refinement missed its goal
};

}  // namespace

RunResult run_hpn(Task& task, World& world, const HpnOptions& options) {
  return Hpn(task, world, options).run();
}

}  // namespace hpn::planner
