// The eager best-first regression search behind plan(): one short method per
// step (initialize, next_node, expand, generate, extract), after Fast
// Downward's eager_search.cc. Nodes live in a deque with their goals and
// bindings in arenas; the best node of each goal is found through an
// open-addressed table; the open lists are binary heaps of (f, h, id).
#include <algorithm>
#include <deque>
#include <iterator>

#include "planner/conflicts.h"
#include "planner/mutex.h"
#include "planner/node_index.h"
#include "planner/open_lists.h"
#include "planner/search.h"

namespace hpn::planner {
namespace {

// Append-only storage in fixed chunks, so pointers into it stay valid: the
// nodes' goals and bindings live here, not in a vector each.
template <class T>
class Arena {
 public:
  const T* copy(const T* src, size_t n) {
    if (chunks_.empty() || used_ + n > chunks_.back().size()) {
      chunks_.emplace_back(std::max(n, kChunk));
      used_ = 0;
    }
    T* out = chunks_.back().data() + used_;
    std::copy(src, src + n, out);
    used_ += n;
    return out;
  }

 private:
  static constexpr size_t kChunk = size_t{1} << 16;
  std::vector<std::vector<T>> chunks_;
  size_t used_ = 0;
};

struct Node {
  // The goal, canonical literals in the arena: all of them (a snapshot), or
  // what it drops from its parent's (n_removed) then what it adds.
  const uint64_t* lits;
  size_t hash;
  double g;
  double h;
  const ValueId* env;  // the instance's binding, rebuilt on extraction
  uint32_t n_lits;     // the goal's size
  uint32_t n_stored;   // of `lits`
  uint32_t n_removed;  // of a delta
  uint32_t parent;
  ir::OperatorId op;
  uint32_t n_env;
  uint8_t chain;    // deltas since the last snapshot up the parents (0: a snapshot)
  bool superseded;  // a cheaper node of the same goal replaced it
  bool expanded;    // popped from some open list already
  bool satisfied;   // the goal holds in the start state
  bool deferred;    // its literals that hold now are still to be regressed
};

constexpr uint32_t kNoParent = UINT32_MAX;

class EagerSearch {
 public:
  EagerSearch(Task& task, World& world, const Goal& root, const Levels& levels, const SearchLimits& limits)
      : task_(task),
        world_(world),
        root_(root),
        levels_(levels),
        limits_(limits),
        inst_(task, world, &rejections_, levels.flat),
        cache_(task, inst_),
        conflicts_(task, world, levels.flat),
        heuristic_(make_heuristic(limits.heuristic, task, world, levels, root, cache_)),
        mutexes_(task, world, levels, root, cache_, limits.mutexes),
        best_(10),
        open_(limits.preferred),
        root_unified_(root.size(), false),
        calls_seen_(task.world_calls()),
        penalised_(limits.penalties && !limits.penalties->empty()) {}

  PlanResult run() {
    world_calls0_ = task_.world_calls();
    if (!initialize()) return std::move(result_);
    uint32_t id;
    while (next_node(&id)) {
      if (nodes_[id].satisfied) {
        extract(id);
        return std::move(result_);
      }
      if (out_of_budget()) {
        explain_unreached();
        return std::move(result_);
      }
      if (limits_.unreachable_expansions > 0 && nodes_[0].h == kInfiniteCost &&
          result_.expansions >= limits_.unreachable_expansions) {
        result_.status = PlanStatus::kExpansionLimit;
        result_.root_unreachable = true;  // the caller searches again (hpn_plan.cc)
        return std::move(result_);
      }
      expand(id);
    }
    explain_no_plan();
    return std::move(result_);
  }

 private:
  double f_of(double g, double h) const { return priority(limits_.search, limits_.weight, g, h); }
  // The index's questions: is node id's goal g, and the hash of node id's goal.
  auto same_as(const Goal& g) {
    return [this, &g](uint32_t id) {
      const Node& n = nodes_[id];
      if (g.hash() != n.hash || g.size() != n.n_lits) return false;
      if (n.chain == 0) return std::equal(n.lits, n.lits + n.n_lits, g.lits().begin());
      goal_of(id, &probe_);
      return probe_.lits() == g.lits();
    };
  }
  // Node id's goal, rebuilt from the snapshot up its parents through the
  // deltas down to it: in clutter a subgoal keeps 350 literals, and its
  // successors a million goals that each differ from their parent's in a
  // few (2.7 GB of goals stored whole, at 7,400 expansions).
  void goal_of(uint32_t id, Goal* out) {
    chain_.clear();
    uint32_t k = id;
    for (; nodes_[k].chain != 0; k = nodes_[k].parent) chain_.push_back(k);
    rebuilt_.assign(nodes_[k].lits, nodes_[k].lits + nodes_[k].n_stored);
    for (size_t c = chain_.size(); c-- > 0;) {
      const Node& n = nodes_[chain_[c]];
      const uint64_t* removed = n.lits;
      const uint64_t* added = n.lits + n.n_removed;
      merged_.clear();
      // What the parent keeps (it has every removed literal), merged with what is added.
      size_t r = 0, a = 0, n_added = n.n_stored - n.n_removed;
      for (uint64_t x : rebuilt_) {
        if (r < n.n_removed && removed[r] == x) {
          ++r;
          continue;
        }
        while (a < n_added && added[a] < x) merged_.push_back(added[a++]);
        merged_.push_back(x);
      }
      while (a < n_added) merged_.push_back(added[a++]);
      rebuilt_.swap(merged_);
    }
    out->assign_canonical(rebuilt_.data(), rebuilt_.size(), nodes_[id].hash);
  }
  auto rehash() const {
    return [this](uint32_t id) { return nodes_[id].hash; };
  }

  // Every estimate is 0 on a goal that holds, so only those are checked.
  bool satisfied(const Goal& g, double h) { return h == 0 && task_.holds_all(g, world_); }

  // `from`: the parent's goal (null for the root). A goal is stored as its
  // difference from the parent's where that is small, else whole, and whole
  // at least every kChain generations, so rebuilding one is a few merges.
  uint32_t add_node(const Goal& goal, double g, double h, bool sat, uint32_t parent, ir::OperatorId op,
                    const std::vector<ValueId>& env, const Goal* from) {
    uint32_t id = static_cast<uint32_t>(nodes_.size());
    uint8_t chain = 0;
    const uint64_t* lits = nullptr;
    uint32_t n_stored = static_cast<uint32_t>(goal.size()), n_removed = 0;
    if (from && nodes_[parent].chain + 1 < kChain) {
      delta_.clear();
      const auto& a = from->lits();
      const auto& b = goal.lits();
      std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(delta_));
      n_removed = static_cast<uint32_t>(delta_.size());
      std::set_difference(b.begin(), b.end(), a.begin(), a.end(), std::back_inserter(delta_));
      if (2 * delta_.size() < goal.size()) {
        chain = static_cast<uint8_t>(nodes_[parent].chain + 1);
        n_stored = static_cast<uint32_t>(delta_.size());
        lits = goal_arena_.copy(delta_.data(), delta_.size());
      }
    }
    if (chain == 0) {
      n_removed = 0;
      lits = goal_arena_.copy(goal.lits().data(), goal.size());
    }
    nodes_.push_back(Node{lits, goal.hash(), g, h, env_arena_.copy(env.data(), env.size()),
                          static_cast<uint32_t>(goal.size()), n_stored, n_removed, parent, op,
                          static_cast<uint32_t>(env.size()), chain, false, false, sat, false});
    return id;
  }

  void push(uint32_t id, bool preferred) {
    const Node& n = nodes_[id];
    OpenEntry e{f_of(n.g, n.h), n.h, id};
    open_.push(e, preferred);
    open_.seen_h(n.h);
  }

  // The root node; false (with the explanation) when the root is inconsistent.
  bool initialize() {
    std::string why;
    if (conflicts_.inconsistent(root_, nullptr, &why)) {
      result_.explanation.push_back("the goal is inconsistent: " + why);
      result_.exhaustive = true;
      result_.prunings.push_back("conflicts (the goal itself)");
      return false;
    }
    double h = heuristic_->estimate(root_);
    uint32_t id = add_node(root_, 0, h, satisfied(root_, h), kNoParent, {}, {}, nullptr);
    best_.fill(best_.slot(root_.hash(), same_as(root_)), root_.hash(), id, rehash());
    push(id, false);
    return true;
  }

  // The best open node not yet expanded nor superseded, from the list whose
  // turn it is, or the rest of a node's expansion; false when both are empty.
  bool next_node(uint32_t* id) {
    for (;;) {
      OpenEntry e;
      if (!open_.pop(&e)) return false;
      Node& n = nodes_[e.id];
      *id = e.id;
      if (e.rest) {
        if (n.superseded || !n.deferred) continue;
        n.deferred = false;
        expanding_held_ = true;
        return true;
      }
      if (n.superseded || n.expanded) continue;
      n.expanded = true;
      expanding_held_ = false;
      return true;
    }
  }

  bool out_of_budget() {
    if (limits_.progress) (*limits_.progress)(result_.expansions);
    return budget_spent(limits_, result_.expansions, task_.world_calls() - world_calls0_, &result_);
  }

  // Every operator instance regressing a literal of the node's goal, in two
  // halves (a partial expansion): first those false now, the ones a plan
  // must achieve; the literals that hold now need achieving only where an
  // earlier step undoes them, so their half waits in the open list at the
  // node's f plus one step (or at its f, behind every other node of that f,
  // where h is admissible), and runs only if the search gets there. A
  // subgoal of 180 literals with 170 holding made 580 successors an
  // expansion, nearly all of them achieving what already held.
  void expand(uint32_t id) {
    if (!expanding_held_) ++result_.expansions;  // a node counts once
    goal_of(id, &current_);
    if (limits_.dead_ends && !expanding_held_ && dead_end(current_)) {
      ++dead_ends_;
      return;
    }
    bool held_left = false;
    for (size_t li = 0; li < current_.size(); ++li) {
      Lit lit = current_.at(li);
      if (limits_.partial_expansion && task_.holds(lit, world_) != expanding_held_) {
        held_left = held_left || !expanding_held_;
        continue;
      }
      for (ir::OperatorId op : cache_.achievers(task_.atoms.fluent(lit.atom))) {
        // A large expansion stops early too: the clock is read after the
        // world was asked anything, else every 16 operators.
        bool asked = task_.world_calls() != calls_seen_;
        if ((asked || (++clock_tick_ & 15) == 0) && Clock::now() > limits_.deadline) return;
        calls_seen_ = task_.world_calls();
        // Each instance costs a conflict check against the goal: the clock is
        // read every 64 of them too, and past the deadline the rest are skipped.
        bool unified = cache_.instances(op, lit, current_, [&](StepInstance& s) {
          if (late_ || ((++clock_tick_ & 63) == 0 && (late_ = Clock::now() > limits_.deadline))) return;
          generate(id, lit, op, s);
        });
        if (late_) return;
        if (unified && id == 0) root_unified_[li] = true;
      }
    }
    if (held_left) {
      Node& n = nodes_[id];
      n.deferred = true;
      double step = limits_.heuristic == HeuristicKind::kHmax ? 0 : 1;
      open_.push(OpenEntry{f_of(n.g + step, n.h), n.h, id, true}, false);
    }
  }

  // Is some literal of g, false now, out of every operator's reach in g: no
  // instance achieves it, or each that does is definitional and needs a
  // literal false now that none achieves? Then no plan passes through g.
  // The verdict is a proof when no side effect may set the literals it
  // looked at (regression could reach them through a step taken for
  // another literal) and no achiever reads the goal (an instance ruled out
  // by g's literals, a parking place g leaves none of, comes back where a
  // step before undoes them); otherwise it is a judgement, which plan()
  // confirms by a search without the test before it reports "no plan".
  // A* on h_max promises the cheapest plan, which a judgement could cut:
  // there only proofs prune.
  bool dead_end(const Goal& g) {
    const bool optimal = limits_.search == SearchKind::kAstar && limits_.heuristic == HeuristicKind::kHmax &&
                         limits_.weight <= 1;
    for (size_t li = 0; li < g.size(); ++li) {
      judged_ = false;
      if (reachable(g.at(li), g, 1)) continue;
      if (!judged_) return true;
      if (optimal) continue;
      ++judged_dead_ends_;
      return true;
    }
    return false;
  }

  bool reachable(Lit lit, const Goal& g, int depth) {
    if (task_.holds(lit, world_)) return true;
    judged_ = judged_ || cache_.side_effect_may_set(lit);
    bool any = false;
    for (ir::OperatorId op : cache_.achievers(task_.atoms.fluent(lit.atom))) {
      judged_ = judged_ || !cache_.cacheable(op);  // its instances depend on g
      cache_.instances(op, lit, g, [&](StepInstance& s) {
        if (any) return;
        if (s.has_prim || depth == 0) {
          any = true;
          return;
        }
        StepInstance def = s;  // reachable() may instantiate again
        bool all = true;
        for (const auto& [level, p] : def.pres) {
          if (levels_.active(op, level) && !reachable(p, g, depth - 1)) {
            all = false;
            break;
          }
        }
        any = all;
      });
      if (any) return true;
    }
    return false;
  }

  // The preimage of the expanded goal through `s`, as a new node unless a
  // node of the same goal is at least as cheap, or it is inconsistent.
  void generate(uint32_t parent, Lit lit, ir::OperatorId op, StepInstance& s) {
    const Goal& g = current_;
    Lit clobbered;
    if (!inst_.preimage(s, lit, g, levels_, &pre_, &clobbered)) {
      rejections_.add(op, Rejections::kClobbers, clobbered);
      return;
    }
    double ng = nodes_[parent].g + s.cost;
    if (penalised_) ng += limits_.penalties->of(s);
    NodeIndex::Slot& slot = best_.slot(pre_.hash(), same_as(pre_));
    uint32_t nid;
    if (slot.id != NodeIndex::kEmpty) {
      // A goal seen before (so consistent): kept unless this path is cheaper.
      Node& old = nodes_[slot.id];
      if (old.satisfied) ng += first_penalty(s);
      if (old.g <= ng || limits_.search == SearchKind::kGbfs) return;
      old.superseded = true;
      double h = old.h;
      bool sat = old.satisfied;
      nid = add_node(pre_, ng, h, sat, parent, op, s.env, &g);
      slot.id = nid;
    } else {
      // Only conflicts with a literal new to the preimage can be violated:
      // g itself is consistent.
      fresh_.clear();
      for (const auto& [level, p] : s.pres) {
        if (levels_.active(op, level) && !std::binary_search(g.lits().begin(), g.lits().end(), p.packed())) {
          fresh_.push_back(p.packed());
        }
      }
      std::sort(fresh_.begin(), fresh_.end());
      if ((!fresh_.empty() || pre_.has_builtin_conflict()) &&
          conflicts_.inconsistent(pre_, &fresh_, nullptr)) {
        rejections_.add(op, Rejections::kInconsistent);
        return;
      }
      if (mutexes_.violated(pre_, fresh_)) {
        rejections_.add(op, Rejections::kMutex);
        return;
      }
      double h = heuristic_->estimate(pre_);
      bool sat = satisfied(pre_, h);
      if (sat) ng += first_penalty(s);
      nid = add_node(pre_, ng, h, sat, parent, op, s.env, &g);
      best_.fill(slot, pre_.hash(), nid, rehash());
    }
    ++result_.generated;
    push(nid, limits_.preferred && heuristic_->helpful(lit, s));
  }

  double first_penalty(const StepInstance& s) const {
    return limits_.first_penalties && !limits_.first_penalties->empty() ? limits_.first_penalties->of(s)
                                                                        : 0.0;
  }

  // The plan: from the found node up to the root, each step with g_i.
  void extract(uint32_t id) {
    for (uint32_t n = id; nodes_[n].parent != kNoParent; n = nodes_[n].parent) {
      const Node& child = nodes_[n];
      Goal parent_goal;
      goal_of(child.parent, &parent_goal);
      PlanStep step;
      std::vector<ValueId> env(child.env, child.env + child.n_env);
      if (!inst_.rebuild(child.op, env, parent_goal, &step.inst)) {
        result_.steps.clear();
        if (task_.state.cut_short()) {           // instantiation stopped at the time or memory limit
          result_.status = PlanStatus::kNoPlan;  // made a limit by plan() (timed_out_is_no_verdict)
          return;
        }
        result_.explanation.push_back("internal error: a plan step could not be rebuilt");
        result_.status = PlanStatus::kNoPlan;
        return;
      }
      step.goal = parent_goal;
      result_.steps.push_back(std::move(step));
    }
    result_.cost = nodes_[id].g;
    result_.status = PlanStatus::kFound;
  }

  // A limit reached on a root the heuristic found unreachable: why, where
  // it can say (a cycle of literals each needed for the one before).
  void explain_unreached() {
    if (nodes_.empty() || nodes_[0].h != kInfiniteCost) return;
    for (auto& line : heuristic_->why_unreached(root_)) result_.explanation.push_back(std::move(line));
  }

  // No plan: say why, starting with the root literals nothing can achieve.
  void explain_no_plan() {
    for (size_t i = 0; i < root_.size(); ++i) {
      if (!root_unified_[i] && !task_.holds(root_.at(i), world_)) {
        // Operators with this target whose instances were all rejected say
        // why below; with none, nothing in the domain achieves it.
        bool targeted = false;
        for (ir::OperatorId op : cache_.achievers(task_.atoms.fluent(root_.at(i).atom)))
          targeted = targeted || rejections_.rejected(op);
        result_.explanation.push_back(
            (targeted ? "no instance of an operator achieves " : "no operator achieves ") +
            task_.print_lit(root_.at(i)));
      }
    }
    for (auto& line : rejections_.describe(task_)) result_.explanation.push_back(std::move(line));
    if (dead_ends_ > 0) {
      result_.explanation.push_back(std::to_string(dead_ends_) +
                                    (dead_ends_ == 1 ? " goal was dropped: a literal of it"
                                                     : " goals were dropped: a literal of each") +
                                    ", false now, has no achiever there");
    }
    result_.explanation.push_back(
        "searched " + std::to_string(result_.expansions) +
        (result_.expansions == 1 ? " goal; it does not hold" : " goals; none of them holds") +
        " in the current state");
    result_.status = PlanStatus::kNoPlan;
    result_.exhaustive = true;
    result_.judged = judged_dead_ends_ > 0;
    auto pruned = [&](const char* what, uint64_t n) {
      if (n > 0) result_.prunings.push_back(std::string(what) + " (" + std::to_string(n) + "x)");
    };
    pruned("conflicts", rejections_.total(Rejections::kInconsistent));
    pruned("mutexes", rejections_.total(Rejections::kMutex));
    pruned("statics", rejections_.total(Rejections::kNeverHolds));
    pruned("dead ends", dead_ends_);
  }

  Task& task_;
  World& world_;
  const Goal& root_;
  const Levels& levels_;
  const SearchLimits& limits_;
  PlanResult result_;
  Rejections rejections_;
  Instantiator inst_;
  InstanceCache cache_;
  ConflictChecker conflicts_;
  std::unique_ptr<Heuristic> heuristic_;
  MutexPairs mutexes_;
  std::deque<Node> nodes_;  // stable references while it grows
  Arena<uint64_t> goal_arena_;
  Arena<ValueId> env_arena_;
  NodeIndex best_;             // the best node of each goal seen
  OpenLists<OpenEntry> open_;  // every node; the successors through helpful operators
  std::vector<bool> root_unified_;
  uint64_t clock_tick_ = 0, calls_seen_;
  bool late_ = false;  // the deadline passed inside an expansion
  uint64_t dead_ends_ = 0;
  uint64_t judged_dead_ends_ = 0;  // of them, those decided by goal-reading operators
  bool judged_ = false;            // dead_end's verdict looked at one
  uint64_t world_calls0_ = 0;      // Task::world_calls when run() began
  const bool penalised_;
  Goal current_;                 // the goal being expanded
  bool expanding_held_ = false;  // its half of literals holding now (expand)
  Goal pre_;                     // scratch: a candidate preimage
  static constexpr uint8_t kChain = 8;
  Goal probe_;                                      // scratch: same_as's rebuilt goal
  std::vector<uint32_t> chain_;                     // scratch: goal_of's nodes up to a snapshot
  std::vector<uint64_t> rebuilt_, merged_, delta_;  // scratch: goal_of's and add_node's literals
  std::vector<uint64_t> fresh_;                     // scratch: its literals new from the operator
};

}  // namespace

PlanResult regression_plan(Task& task, World& world, const Goal& root, const Levels& levels,
                           const SearchLimits& limits) {
  return EagerSearch(task, world, root, levels, limits).run();
}

}  // namespace hpn::planner
