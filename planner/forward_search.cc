// The best-first progression search behind plan() for tasks that ground
// (grounding.h): one short method per step (initialize, next_node,
// evaluate, expand, extract), as eager_search.cc, with eager or lazy
// evaluation, and the improvement after the first plan
// (progression_plan). A node is a state, a bitset over the ground task's
// facts kept in chunked storage; the best node of each state is found
// through an open-addressed table; the open lists (open_lists.h) are binary
// heaps of (f, h, id), the second for successors through the relaxed plan's
// applicable actions (preferred, as LAMA's). With landmarks, a second
// pair of lists ordered by the landmark count, each node's reached
// landmarks kept beside its state, and the pairs popped in turn.
#include <algorithm>
#include <memory>
#include <string>

#include "planner/forward_relaxed.h"
#include "planner/landmarks.h"
#include "planner/node_index.h"
#include "planner/open_lists.h"
#include "planner/search.h"

namespace hpn::planner {
namespace {

constexpr uint32_t kRoot = UINT32_MAX;
constexpr uint64_t kImproveRatio = 20;
// The landmarks' label entries computed at most (about 0.2 s here).
constexpr uint64_t kLandmarkWork = 50000000;
// SearchConfig::landmarks_after, the work after which a greedy search
// restarts with landmarks, is about two seconds here. Measured: with them
// from the start, 5 of the 37 shared IPC instances (docs/results.md) got
// plans over 1.1x lama-first's (gripper-20: 167 steps against 125), none of
// which needs a tenth of that; adding them to the running search instead
// left an IPC parcprinter instance unsolved in 30 s that they solve in 1 s
// from the start.

class ForwardSearch {
 public:
  // Landmarks (limits.landmarks, greedy search only) from the start when
  // `landmarks_from_start`, else a stop for a restart with them once the
  // work passes limits.landmarks_after.
  ForwardSearch(Task& task, Instantiator& inst, const Goal& root, const Levels& levels,
                const SearchLimits& limits, const GroundTask& ground, double cost_bound, uint64_t max_work,
                bool landmarks_from_start = false)
      : task_(task),
        inst_(inst),
        root_(root),
        levels_(levels),
        limits_(limits),
        t_(ground),
        cost_bound_(cost_bound),
        max_work_(max_work),
        words_((t_.facts.size() + 63) / 64 + 1),  // at least one word, so a state has an address
        // A greedy search's estimates count actions, not their costs, as
        // lama-first's do (measured: flashfill, docs/planner.md).
        heuristic_(make_state_heuristic(limits.heuristic, t_, limits.search == SearchKind::kGbfs)),
        index_(12),
        open_(limits.preferred),
        lm_open_(limits.preferred),
        scratch_(words_, 0) {
    if (limits.landmarks && limits.search == SearchKind::kGbfs) {
      if (landmarks_from_start) {
        lm_ = std::make_unique<Landmarks>(t_, kLandmarkWork, limits.deadline);
        if (lm_->size() == 0) lm_.reset();
      } else {
        landmarks_after_ = limits.landmarks_after;
      }
    }
    std::vector<std::vector<uint32_t>> by_first(t_.facts.size());
    for (uint32_t a = 0; a < t_.actions.size(); ++a) {
      if (t_.actions[a].pre.empty()) {
        no_pre_.push_back(a);
      } else {
        by_first[t_.actions[a].pre[0]].push_back(a);
      }
    }
    first_begin_.push_back(0);
    for (const auto& v : by_first) {
      first_.insert(first_.end(), v.begin(), v.end());
      first_begin_.push_back(static_cast<uint32_t>(first_.size()));
    }
  }

  PlanResult run() {
    calls0_ = task_.world_calls();
    // Grounding may have spent the time: the first estimate alone walks the
    // whole relaxed task (30,000 layers of a path took 20 ms past the limit).
    if (time_spent(limits_, &result_) || !initialize()) return std::move(result_);
    uint32_t id;
    while (next_node(&id)) {
      if (goal_holds(state(id))) {
        extract(id);
        return std::move(result_);
      }
      if (landmarks_after_ != UINT64_MAX && work() > landmarks_after_) {
        restart_ = true;  // with landmarks from the start (progression_plan)
        return std::move(result_);
      }
      if (limits_.progress) (*limits_.progress)(result_.expansions);
      if (budget_spent(limits_, result_.expansions, task_.world_calls() - calls0_, &result_)) {
        return std::move(result_);
      }
      if (work() > max_work_) {
        result_.status = PlanStatus::kExpansionLimit;
        result_.explanation.push_back("the work budget was spent");
        return std::move(result_);
      }
      expand(id);
    }
    result_.status = PlanStatus::kNoPlan;
    result_.explanation.push_back(
        "searched " + std::to_string(result_.expansions) + " states forward from the current one (" +
        std::to_string(dead_ends_) +
        " more from which even the relaxed goal is unreachable); none satisfies the goal");
    result_.exhaustive = true;
    if (dead_ends_ > 0) result_.prunings.push_back("relaxed dead ends (" + std::to_string(dead_ends_) + "x)");
    return std::move(result_);
  }

  uint64_t work() const { return heuristic_->work() + scans_; }
  // Whether the search stopped to be restarted with landmarks.
  bool restart() const { return restart_; }
  // Counts on from an earlier search's expansions and successors.
  void count_from(const PlanResult& earlier) {
    result_.expansions = earlier.expansions;
    result_.generated = earlier.generated;
  }

 private:
  struct Node {
    double g;
    double h;         // its estimate; with lazy evaluation, its parent's until it is popped
    double hl;        // its landmark count (with landmarks)
    uint32_t parent;  // kRoot for the start state
    uint32_t action;  // the ground action from the parent
    bool expanded;
    bool evaluated;  // h is the node's own
  };

  const uint64_t* state(uint32_t id) const {
    return &states_[id / kChunkStates][static_cast<size_t>(id % kChunkStates) * words_];
  }
  static bool has(const uint64_t* s, uint32_t f) { return (s[f / 64] >> (f % 64)) & 1; }
  bool goal_holds(const uint64_t* s) const {
    return std::all_of(t_.goal.begin(), t_.goal.end(), [&](uint32_t f) { return has(s, f); });
  }
  double f_of(double g, double h) const { return priority(limits_.search, limits_.weight, g, h); }
  static size_t hash_of(const uint64_t* s, size_t n) {
    size_t h = 0x9E3779B97F4A7C15ull;
    for (size_t i = 0; i < n; ++i) h = (h ^ s[i]) * 0xBF58476D1CE4E5B9ull;
    return h ^ (h >> 31);
  }

  // The index's questions: is node id's state s, and the hash of node id's state.
  auto same_as(const uint64_t* s) const {
    return [this, s](uint32_t id) { return std::equal(s, s + words_, state(id)); };
  }
  auto rehash() const {
    return [this](uint32_t id) { return hash_of(state(id), words_); };
  }

  uint32_t add_node(const uint64_t* s, double g, double h, uint32_t parent, uint32_t action) {
    uint32_t id = static_cast<uint32_t>(nodes_.size());
    nodes_.push_back(Node{g, h, 0, parent, action, false, !limits_.lazy_evaluation});
    if (id % kChunkStates == 0)
      states_.push_back(std::make_unique_for_overwrite<uint64_t[]>(kChunkStates * words_));
    std::copy(s, s + words_, &states_.back()[static_cast<size_t>(id % kChunkStates) * words_]);
    if (lm_) add_reached(id, s, parent);
    return id;
  }

  // The node's reached landmarks (its parent's, and what holds in s) and
  // its landmark count.
  uint64_t* reached(uint32_t id) {
    return &reached_[id / kChunkStates][static_cast<size_t>(id % kChunkStates) * lm_->words()];
  }
  void add_reached(uint32_t id, const uint64_t* s, uint32_t parent) {
    if (id % kChunkStates == 0)
      reached_.push_back(std::make_unique_for_overwrite<uint64_t[]>(kChunkStates * lm_->words()));
    if (parent == kRoot) {
      lm_->initial(s, reached(id));
    } else {
      lm_->progress(reached(parent), s, reached(id));
    }
    nodes_[id].hl = lm_->estimate(s, reached(id));
  }

  void push(uint32_t id, bool preferred) {
    const Node& n = nodes_[id];
    OpenEntry e{f_of(n.g, n.h), n.h, id};
    open_.push(e, preferred);
    if (n.evaluated) open_.seen_h(n.h);
    if (!lm_) return;
    lm_open_.push(OpenEntry{n.hl, n.h, id}, preferred);
    lm_open_.seen_h(n.hl);
  }

  // The next entry, from the landmarks' lists and h's in turn (when both
  // have one); `from_lm` says which.
  bool pop(OpenEntry* e, bool* from_lm) {
    lm_turn_ = lm_ && !lm_turn_;
    *from_lm = lm_turn_;
    if (*from_lm ? lm_open_.pop(e) : open_.pop(e)) return true;
    *from_lm = !*from_lm && lm_;
    return *from_lm ? lm_open_.pop(e) : open_.pop(e);
  }

  // The start state's node; false (with the explanation) when even the
  // relaxed goal is unreachable from it.
  bool initialize() {
    std::fill(scratch_.begin(), scratch_.end(), 0);
    for (uint32_t f = 0; f < t_.facts.size(); ++f) {
      if (t_.initial[f]) scratch_[f / 64] |= uint64_t{1} << (f % 64);
    }
    double h = heuristic_->estimate(scratch_.data(), nullptr);
    if (h == kInfiniteCost) {
      result_.status = PlanStatus::kNoPlan;
      result_.exhaustive = true;
      for (uint32_t f : heuristic_->unreachable_goal(scratch_.data())) {
        result_.explanation.push_back("no sequence of actions from the current state achieves " +
                                      task_.print_lit(Lit::unpack(t_.facts[f])) +
                                      ", even ignoring what actions undo");
      }
      return false;
    }
    uint32_t id = add_node(scratch_.data(), 0, h, kRoot, 0);
    nodes_[id].evaluated = true;
    size_t hash = hash_of(state(id), words_);
    index_.fill(index_.slot(hash, same_as(state(id))), hash, id, rehash());
    push(id, false);
    return true;
  }

  // The best open node not yet expanded, from the list whose turn it is;
  // false when both are empty.
  bool next_node(uint32_t* id) {
    OpenEntry e;
    bool from_lm = false;
    while (pop(&e, &from_lm)) {
      Node& n = nodes_[e.id];
      if (n.expanded || (!from_lm && e.f != f_of(n.g, n.h))) continue;  // done, or reached more cheaply since
      n.expanded = true;
      if (n.evaluated || evaluate(e.id)) {  // a dead end found now is dropped
        *id = e.id;
        return true;
      }
    }
    return false;
  }

  // Lazy evaluation: a node's own estimate, once it is popped (with its
  // preferred actions); false for a dead end.
  bool evaluate(uint32_t id) {
    Node& n = nodes_[id];
    n.h = heuristic_->estimate(state(id), limits_.preferred ? &preferred_ : nullptr);
    n.evaluated = true;
    have_preferred_ = true;
    if (n.h == kInfiniteCost) {
      ++dead_ends_;
      return false;
    }
    open_.seen_h(n.h);
    return true;
  }

  // Every applicable action's successor, as a new node unless its state
  // has a node at least as cheap (or, evaluated eagerly, from which the goal
  // is unreachable).
  void expand(uint32_t id) {
    ++result_.expansions;
    scans_ +=
        t_.actions.size() / 8;  // an expansion's fixed cost in work units (kImproveWork was set with it)
    if (limits_.preferred && !have_preferred_) heuristic_->estimate(state(id), &preferred_);
    have_preferred_ = false;
    applicable(state(id), &applicable_);
    for (uint32_t a : applicable_) {
      const GroundAction& act = t_.actions[a];
      const uint64_t* s = state(id);
      std::copy(s, s + words_, scratch_.begin());
      if (act.cond.empty()) {
        for (uint32_t c : act.changed) scratch_[c / 64] &= ~(uint64_t{1} << (c % 64));
        for (uint32_t e : act.add) scratch_[e / 64] |= uint64_t{1} << (e % 64);
      } else {
        apply_conditional(act, s);
      }
      if (!t_.rules.empty()) derive_facts(t_, scratch_.data());
      double g = nodes_[id].g + act.inst.cost;
      if (limits_.penalties) g += limits_.penalties->of(act.inst);
      if (nodes_[id].parent == kRoot && limits_.first_penalties) g += limits_.first_penalties->of(act.inst);
      if (g >= cost_bound_) continue;  // no cheaper than the plan to improve on
      bool preferred = limits_.preferred && std::binary_search(preferred_.begin(), preferred_.end(), a);
      size_t hash = hash_of(scratch_.data(), words_);
      NodeIndex::Slot& at = index_.slot(hash, same_as(scratch_.data()));
      if (at.id != NodeIndex::kEmpty) {
        uint32_t seen = at.id;
        Node& old = nodes_[seen];
        if (limits_.search == SearchKind::kGbfs || old.g <= g) continue;
        old.g = g;  // reopened through a cheaper path
        old.parent = id;
        old.action = a;
        old.expanded = false;
        push(seen, preferred);
        continue;
      }
      double h = nodes_[id].h;
      if (!limits_.lazy_evaluation) {
        h = heuristic_->estimate(scratch_.data(), nullptr);
        if (h == kInfiniteCost) {
          ++dead_ends_;
          continue;
        }
      }
      uint32_t nid = add_node(scratch_.data(), g, h, id, a);
      ++result_.generated;
      push(nid, preferred);
      index_.fill(at, hash, nid, rehash());
    }
  }

  // Into scratch_ (a copy of s): PDDL's rule, the conditions read in s and
  // every delete applied before every add.
  void apply_conditional(const GroundAction& act, const uint64_t* s) {
    auto clear = [&](const std::vector<uint32_t>& facts) {
      for (uint32_t c : facts) scratch_[c / 64] &= ~(uint64_t{1} << (c % 64));
    };
    auto set = [&](uint32_t e) { scratch_[e / 64] |= uint64_t{1} << (e % 64); };
    auto deletes = [&](uint32_t e) { return Lit::unpack(t_.facts[e]).value == kFalse; };
    fired_.clear();
    for (uint32_t i = 0; i < act.cond.size(); ++i) {
      const auto& w = act.cond[i].when;
      if (std::all_of(w.begin(), w.end(), [&](uint32_t f) { return has(s, f); })) fired_.push_back(i);
    }
    clear(act.changed);
    for (uint32_t e : act.add) {
      if (deletes(e)) set(e);
    }
    for (uint32_t i : fired_) {
      if (!act.cond[i].deletes) continue;
      clear(act.cond[i].changed);
      set(act.cond[i].add);
    }
    for (uint32_t e : act.add) {
      if (deletes(e)) continue;
      clear(facts_of_atom(act, e));  // a conditional delete's among them
      set(e);
    }
    for (uint32_t i : fired_) {
      if (act.cond[i].deletes) continue;
      clear(act.cond[i].changed);
      set(act.cond[i].add);
    }
  }

  // The action's `changed` facts of e's atom.
  std::vector<uint32_t>& facts_of_atom(const GroundAction& act, uint32_t e) {
    atom_facts_.clear();
    AtomId atom = Lit::unpack(t_.facts[e]).atom;
    for (uint32_t c : act.changed) {
      if (Lit::unpack(t_.facts[c]).atom == atom) atom_facts_.push_back(c);
    }
    return atom_facts_;
  }

  // The actions applicable in s, ascending: those without preconditions,
  // and those whose first precondition holds and then the rest.
  void applicable(const uint64_t* s, std::vector<uint32_t>* out) {
    out->assign(no_pre_.begin(), no_pre_.end());
    for (size_t w = 0; w + 1 < words_; ++w) {
      for (uint64_t bits = s[w]; bits; bits &= bits - 1) {
        uint32_t f = static_cast<uint32_t>(w * 64 + static_cast<size_t>(__builtin_ctzll(bits)));
        for (uint32_t i = first_begin_[f]; i < first_begin_[f + 1]; ++i) {
          uint32_t a = first_[i];
          const auto& pre = t_.actions[a].pre;
          scans_ += pre.size();
          if (std::all_of(pre.begin() + 1, pre.end(), [&](uint32_t p) { return has(s, p); }))
            out->push_back(a);
        }
      }
    }
    std::sort(out->begin(), out->end());
  }

  // The plan: the actions from the start to the found node, each step's
  // g_i regressed from the goal through the steps after it.
  void extract(uint32_t id) {
    std::vector<uint32_t> actions;
    for (uint32_t n = id; nodes_[n].parent != kRoot; n = nodes_[n].parent)
      actions.push_back(nodes_[n].action);
    std::reverse(actions.begin(), actions.end());
    result_.steps.resize(actions.size());
    for (size_t i = 0; i < actions.size(); ++i) result_.steps[i].inst = t_.actions[actions[i]].inst;
    if (!regress_step_goals(inst_, root_, levels_, &result_.steps, &task_.state.store)) {
      result_.steps.clear();
      result_.explanation.push_back("internal error: a forward plan's step goals could not be regressed");
      result_.status = PlanStatus::kNoPlan;
      return;
    }
    result_.cost = nodes_[id].g;
    result_.status = PlanStatus::kFound;
  }

  Task& task_;
  Instantiator& inst_;  // for the plan's g_i
  const Goal& root_;
  const Levels& levels_;
  const SearchLimits& limits_;
  PlanResult result_;
  const GroundTask& t_;
  double cost_bound_;  // successors that cost this much are pruned
  uint64_t max_work_;
  uint64_t scans_ = 0;  // preconditions tested for applicability
  // By fact, the actions whose first precondition it is (first_ from
  // first_begin_[f] to first_begin_[f + 1]); those without any.
  std::vector<uint32_t> first_, first_begin_, no_pre_;
  std::vector<uint32_t> applicable_;  // scratch of expand()
  std::vector<uint32_t> fired_;       // scratch of apply_conditional(): the conditional effects that happen
  std::vector<uint32_t> atom_facts_;  // scratch of facts_of_atom()
  size_t words_;
  std::unique_ptr<StateHeuristic> heuristic_;
  std::vector<Node> nodes_;
  // words_ per node, in chunks of kChunkStates: never moved once written
  // (a growing vector's copies took a quarter of depot p10's time), and left
  // uninitialised, so a page is touched when a state is stored in it
  // (zeroing one chunk of 60,000-fact states took 40 ms).
  static constexpr uint32_t kChunkStates = 4096;
  std::vector<std::unique_ptr<uint64_t[]>> states_;
  NodeIndex index_;            // node ids by state
  OpenLists<OpenEntry> open_;  // every node; the successors through preferred actions
  // The work after which the search stops for a restart with landmarks
  // (UINT64_MAX: never); null without landmarks, or where there are none.
  uint64_t landmarks_after_ = UINT64_MAX;
  bool restart_ = false;
  std::unique_ptr<Landmarks> lm_;
  OpenLists<OpenEntry> lm_open_;                      // the same, by landmark count
  bool lm_turn_ = false;                              // the landmarks' lists were popped last
  std::vector<std::unique_ptr<uint64_t[]>> reached_;  // by node, as states_: its reached landmarks
  std::vector<uint64_t> scratch_;                     // a successor's state
  std::vector<uint32_t> preferred_;                   // the expanded state's preferred actions
  bool have_preferred_ = false;                       // computed by evaluate() for the node popped
  uint64_t dead_ends_ = 0;
  uint64_t calls0_ = 0;
};

}  // namespace

bool progression_plan(Task& task, World& world, const Goal& root, const Levels& levels,
                      const SearchLimits& limits, PlanResult* out) {
  Rejections rejections;
  Instantiator inst(task, world, &rejections, levels.flat);
  InstanceCache cache(task, inst, /*keep=*/false);  // each (operator, literal) is asked once
  GroundTask ground_task;
  if (!ground(task, world, levels, root, cache, &ground_task, kForwardGroundLimits)) return false;
  auto first = std::make_unique<ForwardSearch>(task, inst, root, levels, limits, ground_task, kInfiniteCost,
                                               UINT64_MAX);
  *out = first->run();
  if (first->restart()) {
    first.reset();  // its nodes go before the new search's come
    first = std::make_unique<ForwardSearch>(task, inst, root, levels, limits, ground_task, kInfiniteCost,
                                            UINT64_MAX, /*landmarks_from_start=*/true);
    first->count_from(*out);  // so --max-expansions bounds both
    *out = first->run();
  }
  if (out->status == PlanStatus::kNoPlan) {
    // Why grounding dropped instances: a static precondition false, say.
    for (auto& line : rejections.describe(task)) out->explanation.push_back(std::move(line));
    if (uint64_t n = rejections.total(Rejections::kNeverHolds))
      out->prunings.push_back("statics (" + std::to_string(n) + "x)");
  }
  // The improvement's budget: at most improve_work in all, and at most
  // kImproveRatio times what the first plan cost, so a plan found at once
  // is not followed by a long search for one that may not exist.
  uint64_t budget = std::min(limits.improve_work, kImproveRatio * first->work());
  if (out->status != PlanStatus::kFound || first->work() >= budget) return true;
  // A cheaper plan, sought on what is left of the improvement's budget.
  SearchLimits better = restaged(limits, SearchKind::kWastar, limits.heuristic, kImproveWeight);
  better.landmarks = false;
  ForwardSearch second(task, inst, root, levels, better, ground_task, out->cost, budget - first->work());
  PlanResult q = second.run();
  bool cheaper = q.status == PlanStatus::kFound;
  fold_stage(out, std::move(q), cheaper);
  return true;
}

}  // namespace hpn::planner
