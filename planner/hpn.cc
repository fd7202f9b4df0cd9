// The HPN recursion: a frame plans (hpn_plan.cc), post-processes its plan
// (hpn_postprocess.cc), executes its concrete steps (hpn_execute.cc) and
// refines its abstract ones, checks each step's g_i, and replans when the
// world did something else; the tree records each frame.
#include "planner/hpn.h"

#include <algorithm>
#include <cstdio>

#include "ir/memory.h"
#include "planner/hpn_execute.h"
#include "planner/hpn_plan.h"
#include "planner/hpn_postprocess.h"
#include "planner/run_text.h"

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

// How many literals of a goal an explanation names (the rest are counted).
constexpr size_t kNamedLiterals = 16;

std::string join(const std::vector<std::string>& xs) {
  std::string s;
  for (size_t i = 0; i < xs.size(); ++i) s += (i ? ", " : "") + xs[i];
  return s;
}

std::string join_lines(const std::vector<std::string>& xs) {
  std::string s;
  for (size_t i = 0; i < xs.size(); ++i) s += (i ? "\n  " : "") + xs[i];
  return s;
}

class Hpn {
 public:
  Hpn(Task& task, World& world, const HpnOptions& opt)
      : task_(task),
        world_(world),
        opt_(opt),
        exec_(task, world, opt, result_),
        planner_(task, world, opt, result_.stats),
        post_(task, world, opt, result_.stats, first_penalties_) {
    task_.state.rng.seed(opt.seed);
    for (const auto& o : task_.module.operators) first_penalties_.params_of.push_back(o.num_params);
    start_ = Clock::now();
    double t = std::min(opt.timeout_seconds, 1e7);
    deadline_ = (opt.started == Clock::time_point{} ? start_ : opt.started) +
                std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t));
  }

  RunResult run() {
    Goal top = goal_of(task_.goal);
    Levels alpha;
    alpha.of.assign(task_.module.operators.size(), 0);
    alpha.flat = opt_.flat;
    std::string why;
    exec_.start();
    result_.peephole_enabled = opt_.peephole;
    Ret r = hpn(top, alpha, 0, result_.tree, &why);
    if (r == Ret::kBudget && no_plan_left(top, alpha, &why)) r = Ret::kNoPlan;
    result_.final_holds = true;
    for (Lit l : task_.goal) {
      result_.final_literals.push_back(l);
      result_.final_holds = result_.final_holds && task_.holds(l, world_);
    }
    std::string unobserved;
    if (world_.partially_observed()) unobserved = check_truth_and_belief();
    switch (r) {
      case Ret::kOk:
        result_.status = result_.final_holds && unobserved.empty() ? Outcome::kSolved : Outcome::kFailed;
        if (!unobserved.empty())
          result_.explanation = unobserved;
        else if (!result_.final_holds)
          result_.explanation = "the goal does not hold in the world after execution";
        break;
      case Ret::kNoPlan: result_.status = Outcome::kNoPlan; break;
      case Ret::kBudget: result_.status = Outcome::kFailed; break;
      case Ret::kLimit: result_.status = Outcome::kLimit; break;
    }
    if (r != Ret::kOk) result_.explanation = why;
    result_.stats.seconds = std::chrono::duration<double>(Clock::now() - start_).count();
    result_.stats.peak_memory_mb = static_cast<double>(ir::peak_resident_bytes()) / (1 << 20);
    return std::move(result_);
  }

 private:
  // What a frame keeps between its plans: where its steps began, and the
  // two things a deviation changes about how it plans next.
  struct Frame {
    const Goal& goal;
    const Levels& alpha;
    int depth;
    TreeNode& node;
    std::string* why;
    size_t start = 0;
    // After a repeating cycle, the frame plans flat: every precondition at
    // once, so no commitment to an abstract order can send it round again.
    bool go_flat = false;
    // A flat plan from the peephole that deviated is not tried again here:
    // the abstract plan's subgoals, refined in the state as it then is, are
    // what copes with a world that did something else (a slip).
    bool try_peephole = true;
    Ret ends(Ret r, NodeOutcome o, std::string reason) {
      *why = std::move(reason);
      node.outcome = o;
      return r;
    }
  };

  Goal goal_of(const std::vector<Lit>& lits) {
    std::vector<uint64_t> p;
    p.reserve(lits.size());
    for (Lit l : lits) p.push_back(l.packed());
    return Goal(std::move(p));
  }

  bool holds(const Goal& g) { return task_.holds_all(g, world_); }

  // In a partially observed world (BELIEF.md) a run is solved only when the
  // goal holds in the true world and the belief gives it at least the
  // confidence (the product of its literals' probabilities): "" when both
  // hold, else which failed.
  std::string check_truth_and_belief() {
    std::vector<Lit> untrue;
    double p = 1;
    bool stored_hold = true;
    for (Lit l : task_.goal) {
      const Atom& a = task_.atoms.get(l.atom);
      const ir::Fluent& f = task_.module.fluent(a.fluent);
      if (!f.computed) {
        stored_hold = stored_hold && task_.holds(l, world_);
        continue;
      }
      std::vector<ValueId> args = a.args;
      ValueId v = world_.test_true(f.test, args);
      if (v == kNoValue || !task_.values.equal(v, l.value)) untrue.push_back(l);
      double q = world_.believed(f.test, args);
      p *= l.value == kTrue ? q : 1 - q;
    }
    result_.believed = p;
    // "holds" is the true world's answer, as for a world that knows its state.
    result_.final_holds = stored_hold && untrue.empty();
    if (!untrue.empty())
      return "the goal is believed but does not hold in the true world: " +
             join_lines(lits_text(task_, untrue));
    if (p + 1e-9 < task_.module.problem.world.belief.confidence) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "%.3f, below the confidence %.3g", p,
                    task_.module.problem.world.belief.confidence);
      return std::string("the goal holds in the true world but is believed only with probability ") + buf;
    }
    return "";
  }

  // When the replanning budget is spent, a flat PLAN call for the top goal
  // in the current state: if it finds no plan, the run ends no-plan (a
  // target walled in, a body no grip can take) with that search's reasons,
  // rather than "failed" as though the world had kept deviating. If it
  // finds one, or stops at a limit, the run ends as it would have.
  bool no_plan_left(const Goal& top, const Levels& alpha, std::string* why) {
    Levels flat = alpha;
    flat.flat = true;
    PlanResult q = planner_.search(top, flat, frame_limits());
    result_.stats.expansions += q.expansions;
    if (q.status != PlanStatus::kNoPlan) return false;
    *why = "no plan for the top goal {" + join(print_goal(top)) +
           "} in the current state (a flat search):\n  " + join_lines(q.explanation) + "\n  (before that, " +
           why->substr(0, why->find(" (")) + ")";
    return true;
  }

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

  SearchLimits frame_limits() {
    SearchLimits limits;
    static_cast<SearchConfig&>(limits) = opt_;
    limits.dead_ends = false;  // FramePlanner::search asks for it in flat calls
    limits.deadline = deadline_;
    limits.penalties = &penalties_;
    limits.first_penalties = &first_penalties_;
    if (opt_.progress) limits.progress = &opt_.progress;
    return limits;
  }

  // HPN(s, γ, α): plan, post-process, run the plan; on a deviation replan,
  // within the frame's and the run's budgets.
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
    const SearchLimits limits = frame_limits();
    Frame f{goal, alpha, depth, node, why};
    f.start = exec_.position();
    for (int local = 0;; ++local) {
      Levels planned;
      uint64_t calls0 = task_.world_calls();
      PlanResult p = planner_.plan(goal, alpha, depth, limits, &f.go_flat, &planned);
      uint64_t calls = task_.world_calls() - calls0;
      result_.stats.expansions += p.expansions;
      ++node.plans;
      Ret r;
      if (!found(f, p, &r)) return r;
      bool adopted = false;
      Levels used = post_.run(goal, planned, limits, calls, f.try_peephole, p, node, &adopted);
      record(node, alpha, used, p);
      std::string deviation;
      const size_t tried = result_.steps.size();
      const uint64_t state = exec_.state_fingerprint();
      if (run_plan(f, p, used, &deviation, &r)) return r;
      if (deviation.empty()) {
        node.outcome = NodeOutcome::kAchieved;
        return Ret::kOk;
      }
      if (adopted) f.try_peephole = false;
      // Nothing was tried and nothing changed (a refinement found no plan
      // before any step ran): the same plan would fail the same way, so in
      // a symbolic world the frame plans flat, where a no-plan is final.
      if (!world_.geometric() && result_.steps.size() == tried && exec_.state_fingerprint() == state)
        f.go_flat = true;
      if (after_deviation(f, local, deviation, &r)) return r;
      ++result_.stats.replans;
    }
  }

  // Whether PLAN found a plan; else how the frame ends, in `*r`.
  bool found(Frame& f, const PlanResult& p, Ret* r) {
    // A goal of thousands of literals is named by its first ones.
    std::vector<std::string> lits = lits_text(task_, f.node.goal);
    if (lits.size() > kNamedLiterals) {
      size_t more = lits.size() - kNamedLiterals;
      lits.resize(kNamedLiterals);
      lits.push_back("... (" + std::to_string(more) + " more)");
    }
    std::string where = (f.depth == 0 ? "the top goal {" : "the subgoal {") + join(lits) + "}";
    if (p.status == PlanStatus::kExpansionLimit || p.status == PlanStatus::kTimeout ||
        p.status == PlanStatus::kMemoryLimit) {
      *r = f.ends(Ret::kLimit, NodeOutcome::kLimit,
                  "planning for " + where + ": " + join_lines(p.explanation));
      return false;
    }
    if (p.status == PlanStatus::kNoPlan) {
      *r = f.ends(Ret::kNoPlan, NodeOutcome::kNoPlan,
                  "no plan for " + where + ":\n  " + join_lines(p.explanation));
      return false;
    }
    return true;
  }

  // The plan in the tree: its steps, abstract ones marked, and the level of
  // each of its operators.
  void record(TreeNode& node, const Levels& alpha, const Levels& used, const PlanResult& p) {
    ++result_.stats.problems;
    result_.stats.longest = std::max<uint64_t>(result_.stats.longest, p.steps.size());
    node.plan.clear();
    node.levels.clear();
    std::vector<bool> seen(task_.module.operators.size(), false);  // each operator once, in plan order
    for (const auto& st : p.steps) {
      const ir::Operator& o = task_.module.op(st.inst.op);
      node.plan.push_back(planned_step(st.inst, !concrete(task_.module, used, st.inst.op)));
      uint32_t level = used.flat ? o.max_level() : alpha.of[st.inst.op.index()];
      if (!seen[st.inst.op.index()]) node.levels.emplace_back(st.inst.op, level);
      seen[st.inst.op.index()] = true;
    }
  }

  // Runs the plan's steps in order, executing concrete ones and refining
  // abstract ones, and checks each step's g_i. True when the frame ends
  // (with `*r`); else `*deviation` says what went wrong, or is empty when
  // every step's goal held.
  bool run_plan(Frame& f, const PlanResult& p, const Levels& used, std::string* deviation, Ret* r) {
    for (const auto& st : p.steps) {
      if (Clock::now() > deadline_) {
        *r = f.ends(Ret::kLimit, NodeOutcome::kLimit, "the time limit was reached while executing");
        return true;
      }
      bool ran = false;  // a primitive ran and the world accepted it
      if (concrete(task_.module, used, st.inst.op)) {
        exec_.last_failure().clear();
        ran = exec_.execute(st.inst, f.depth);
      } else if (refine(f, st, r)) {
        return true;
      }
      bool stuck = false;
      if (exec_.own_cycle(f.start, penalties_, deviation, &stuck)) {
        if (stuck) {
          *r = f.ends(f.depth == 0 ? Ret::kBudget : Ret::kNoPlan, NodeOutcome::kNoProgress,
                      "no progress on {" + join(lits_text(task_, f.node.goal)) + "}: " + *deviation);
          return true;
        }
        f.go_flat = true;
        return false;
      }
      if (exec_.cycle_pending()) {
        // A cycle that began before this frame: its owner, a caller, handles it.
        *r = f.ends(Ret::kNoPlan, NodeOutcome::kFailed,
                    "a cycle began before {" + join(lits_text(task_, f.node.goal)) + "}");
        return true;
      }
      if (!holds(st.goal)) {
        if (ran) penalties_.add(st.inst);
        if (!concrete(task_.module, used, st.inst.op)) first_penalties_.add(st.inst);
        const std::string& failure = exec_.last_failure();
        *deviation = "after " + planned_call(task_, planned_step(st.inst, false)) + ", {" +
                     join(print_goal(st.goal)) + "} does not hold" +
                     (failure.empty() ? "" : " (" + failure + ")");
        return false;
      }
    }
    return false;
  }

  // HPN(s, g_i, next(α, o)) for an abstract step. True when the frame ends
  // with it (a limit or the run's budget, in `*r`); a subgoal that found no
  // plan is a deviation here.
  bool refine(Frame& f, const PlanStep& st, Ret* r) {
    Levels refined = f.alpha;
    refined.of[st.inst.op.index()] = next_level(task_.module, f.alpha, st.inst.op);
    f.node.children.emplace_back();
    std::string sub_why;
    ancestors_.push_back(&st.goal);
    Ret sub = hpn(st.goal, refined, f.depth + 1, f.node.children.back(), &sub_why);
    ancestors_.pop_back();
    if (sub == Ret::kLimit || sub == Ret::kBudget) {
      *r = f.ends(sub, sub == Ret::kLimit ? NodeOutcome::kLimit : NodeOutcome::kFailed, sub_why);
      return true;
    }
    if (sub == Ret::kNoPlan) exec_.last_failure() = sub_why;
    return false;
  }

  // After a deviation: true when the frame ends (`*r`) rather than replans.
  bool after_deviation(Frame& f, int local, const std::string& deviation, Ret* r) {
    // What an enclosing plan needs of its current step may hold although
    // this plan's own step did not work out (a body that slipped off its
    // parking place is still out of the way): then that plan goes on, and
    // this one and those between return to it rather than replan.
    for (const Goal* g : ancestors_) {
      if (holds(*g)) {
        f.node.outcome = NodeOutcome::kAchievedAbove;
        *r = Ret::kOk;
        return true;
      }
    }
    if (f.depth > 0 && local >= kLocalReplans) {
      *r = f.ends(Ret::kNoPlan, NodeOutcome::kFailed,
                  "the subgoal {" + join(lits_text(task_, f.node.goal)) + "} kept failing: " + deviation);
      return true;
    }
    if (result_.stats.replans >= opt_.max_replans) {
      *r = f.ends(Ret::kBudget, NodeOutcome::kFailed,
                  "the replanning budget of " + std::to_string(opt_.max_replans) +
                      " is spent; last deviation: " + deviation);
      return true;
    }
    return false;
  }

  Task& task_;
  World& world_;
  const HpnOptions& opt_;
  RunResult result_;
  Penalties penalties_;        // instances that ran but missed their step's goal
  Penalties first_penalties_;  // abstract steps whose refinement missed its goal
  Executor exec_;
  FramePlanner planner_;
  PostProcessor post_;
  Clock::time_point start_, deadline_;
  std::vector<const Goal*> ancestors_;  // the goals of the steps being refined, outermost first
};

}  // namespace

RunResult run_hpn(Task& task, World& world, const HpnOptions& options) {
  return Hpn(task, world, options).run();
}

}  // namespace hpn::planner
