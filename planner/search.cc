// The A* regression search.
#include "planner/search.h"

#include <algorithm>
#include <deque>
#include <queue>
#include <unordered_map>

#include "planner/conflicts.h"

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
  const uint64_t* lits;      // the goal: canonical literals, in the arena
  uint32_t n_lits;
  uint32_t h;
  size_t hash;
  double g;
  uint32_t parent;
  ir::OperatorId op;
  const ValueId* env;        // the instance's binding, rebuilt on extraction
  uint32_t n_env;
  bool superseded;           // a cheaper node of the same goal replaced it

  bool same_goal(const Goal& x) const {
    return x.hash() == hash && x.size() == n_lits && std::equal(lits, lits + n_lits, x.lits().begin());
  }
  void goal(Goal* out) const { out->assign_canonical(lits, n_lits, hash); }
};

struct OpenEntry {
  double f;
  uint32_t h;
  uint32_t id;
  bool operator>(const OpenEntry& o) const {
    if (f != o.f) return f > o.f;
    if (h != o.h) return h > o.h;
    return id > o.id;
  }
};

bool reads_goal(const ir::Expr& e) {
  if (e.kind == ir::ExprKind::kGoal || (e.kind == ir::ExprKind::kCompr && e.i == 0)) return true;
  for (const auto& k : e.kids) {
    if (reads_goal(k)) return true;
  }
  return false;
}

// Does any clause of the operator look at the goal being regressed? If not,
// its instances for a literal are the same in every node of one PLAN call.
bool goal_independent(const ir::Operator& o) {
  auto lit = [](const ir::Literal& l) {
    for (const auto& a : l.args) {
      if (reads_goal(a)) return true;
    }
    return reads_goal(l.value);
  };
  for (const auto& c : o.clauses) {
    if (reads_goal(c.expr) || lit(c.lit)) return false;
    for (const auto& a : c.args) {
      if (reads_goal(a)) return false;
    }
  }
  return !lit(o.target);
}

struct CacheKey {
  uint32_t op;
  uint64_t lit;
  bool operator==(const CacheKey& o) const { return op == o.op && lit == o.lit; }
};
struct CacheKeyHash {
  size_t operator()(const CacheKey& k) const { return std::hash<uint64_t>()(k.lit * 0x9E3779B97F4A7C15ull ^ k.op); }
};
struct CachedInstances {
  bool unified = false;
  std::vector<StepInstance> instances;
};

// The best node of each goal seen: open addressing with linear probing over
// (32 bits of hash, node id) pairs, 8 bytes a slot, so a probe touches one
// array and a goal's literals are compared only when the hashes agree. A
// goal is stored once, in its node; a cheaper path to it overwrites the
// slot's id. Never erased.
class GoalIndex {
 public:
  static constexpr uint32_t kEmpty = UINT32_MAX;
  struct Slot {
    uint32_t tag = 0;  // the hash's low 32 bits
    uint32_t id = kEmpty;
  };
  explicit GoalIndex(const std::deque<Node>& nodes) : nodes_(nodes), slots_(size_t{1} << bits_) {}

  // The slot holding g's node, or the empty slot where g would go.
  Slot& slot(const Goal& g) {
    size_t mask = slots_.size() - 1;
    for (size_t i = start(g.hash());; i = (i + 1) & mask) {
      Slot& s = slots_[i];
      if (s.id == kEmpty || (s.tag == static_cast<uint32_t>(g.hash()) && nodes_[s.id].same_goal(g))) return s;
    }
  }
  // Fills an empty slot returned by slot(); may grow, invalidating slots.
  void fill(Slot& s, const Goal& g, uint32_t id) {
    s.tag = static_cast<uint32_t>(g.hash());
    s.id = id;
    if (++count_ * 2 > slots_.size()) grow();
  }

 private:
  size_t start(uint64_t h) const { return static_cast<size_t>((h * 0x9E3779B97F4A7C15ull) >> (64 - bits_)); }
  void grow() {
    std::vector<Slot> old(size_t{1} << ++bits_);
    old.swap(slots_);
    size_t mask = slots_.size() - 1;
    for (const Slot& s : old) {
      if (s.id == kEmpty) continue;
      size_t i = start(nodes_[s.id].hash);
      while (slots_[i].id != kEmpty) i = (i + 1) & mask;
      slots_[i] = s;
    }
  }

  const std::deque<Node>& nodes_;
  unsigned bits_ = 10;
  std::vector<Slot> slots_;
  size_t count_ = 0;
};

uint32_t false_count(Task& task, World& world, const Goal& g) {
  uint32_t n = 0;
  for (size_t i = 0; i < g.size(); ++i) n += task.holds(g.at(i), world) ? 0 : 1;
  return n;
}

}  // namespace

std::vector<ValueId> Penalties::key(const StepInstance& s) {
  std::vector<ValueId> k{s.op.value};
  k.insert(k.end(), s.env.begin(), s.env.end());
  return k;
}

void Penalties::add(const StepInstance& s) { ++counts_[key(s)]; }

double Penalties::of(const StepInstance& s) const {
  auto it = counts_.find(key(s));
  return it == counts_.end() ? 0.0 : per * it->second;
}

PlanResult plan(Task& task, World& world, const Goal& root, const Levels& levels,
                const SearchLimits& limits) {
  PlanResult result;
  Rejections rejections;
  Instantiator inst(task, world, &rejections);
  ConflictChecker conflicts(task, world);
  const ir::Module& m = task.module;

  // Operators by target fluent, in declaration order.
  std::vector<std::vector<ir::OperatorId>> by_fluent(m.fluents.size());
  for (size_t o = 0; o < m.operators.size(); ++o) {
    by_fluent[m.operators[o].target.fluent.index()].push_back(ir::OperatorId(static_cast<uint32_t>(o)));
  }

  std::string why;
  if (conflicts.inconsistent(root, nullptr, &why)) {
    result.explanation.push_back("the goal is inconsistent: " + why);
    return result;
  }

  std::deque<Node> nodes;  // stable references while it grows
  Arena<uint64_t> goal_arena;
  Arena<ValueId> env_arena;
  auto add_node = [&](const Goal& goal, double g_cost, uint32_t h, uint32_t parent, ir::OperatorId op,
                      const std::vector<ValueId>& env) {
    nodes.push_back(Node{goal_arena.copy(goal.lits().data(), goal.size()), static_cast<uint32_t>(goal.size()), h,
                         goal.hash(), g_cost, parent, op, env_arena.copy(env.data(), env.size()),
                         static_cast<uint32_t>(env.size()), false});
  };
  GoalIndex best(nodes);
  std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<OpenEntry>> open;
  add_node(root, 0, false_count(task, world, root), UINT32_MAX, {}, {});
  best.fill(best.slot(root), root, 0);
  open.push({limits.weight * nodes[0].h, nodes[0].h, 0});
  std::vector<bool> root_unified(root.size(), false);
  std::vector<bool> cacheable;
  for (const auto& o : m.operators) cacheable.push_back(goal_independent(o));
  std::unordered_map<CacheKey, CachedInstances, CacheKeyHash> cache;
  uint64_t clock_tick = 0, calls_seen = task.world_calls();
  const bool penalised = limits.penalties && !limits.penalties->empty();
  Goal current;                // scratch: the goal being expanded
  Goal pre;                    // scratch: a candidate preimage
  std::vector<uint64_t> fresh;  // scratch: its literals new from the operator

  while (!open.empty()) {
    OpenEntry top = open.top();
    open.pop();
    uint32_t id = top.id;
    if (nodes[id].superseded) continue;  // a cheaper path to its goal was found
    if (nodes[id].h == 0) {
      // Extract: from the found node up to the root.
      for (uint32_t n = id; nodes[n].parent != UINT32_MAX; n = nodes[n].parent) {
        const Node& child = nodes[n];
        Goal parent_goal;
        nodes[child.parent].goal(&parent_goal);
        PlanStep step;
        std::vector<ValueId> env(child.env, child.env + child.n_env);
        if (!inst.rebuild(child.op, env, parent_goal, &step.inst)) {
          result.explanation.push_back("internal error: a plan step could not be rebuilt");
          result.status = PlanStatus::kNoPlan;
          return result;
        }
        step.goal = parent_goal;
        result.steps.push_back(std::move(step));
      }
      result.cost = nodes[id].g;
      result.status = PlanStatus::kFound;
      return result;
    }
    if (result.expansions >= limits.max_expansions) {
      result.status = PlanStatus::kExpansionLimit;
      result.explanation.push_back("the expansion limit of " + std::to_string(limits.max_expansions) +
                                   " was reached");
      return result;
    }
    if (Clock::now() > limits.deadline) {  // cheap next to an expansion
      result.status = PlanStatus::kTimeout;
      result.explanation.push_back("the time limit was reached");
      return result;
    }
    ++result.expansions;
    nodes[id].goal(&current);
    const Goal& g = current;
    double g_cost = nodes[id].g;
    for (size_t li = 0; li < g.size(); ++li) {
      Lit lit = g.at(li);
      ir::FluentId f = task.atoms.fluent(lit.atom);
      for (ir::OperatorId op : by_fluent[f.index()]) {
        // A large expansion stops early too: the clock is read after the
        // world was asked anything, else every 16 operators.
        bool asked = task.world_calls() != calls_seen;
        if ((asked || (++clock_tick & 15) == 0) && Clock::now() > limits.deadline) break;
        calls_seen = task.world_calls();
        auto successor = [&](StepInstance& s) {
          Lit clobbered;
          if (!inst.preimage(s, lit, g, levels, &pre, &clobbered)) {
            rejections.add(op, Rejections::kClobbers, clobbered);
            return;
          }
          double ng = g_cost + s.cost;
          if (penalised) ng += limits.penalties->of(s);
          GoalIndex::Slot& slot = best.slot(pre);
          uint32_t nid = static_cast<uint32_t>(nodes.size());
          uint32_t h;
          if (slot.id != GoalIndex::kEmpty) {
            // A goal seen before (so consistent): kept unless this path is cheaper.
            Node& old = nodes[slot.id];
            if (old.g <= ng) return;
            old.superseded = true;
            h = old.h;
            slot.id = nid;
            add_node(pre, ng, h, id, op, s.env);
          } else {
            // Only conflicts with a literal new to the preimage can be
            // violated: g itself is consistent.
            fresh.clear();
            for (const auto& [level, p] : s.pres) {
              if (levels.active(op, level) && !std::binary_search(g.lits().begin(), g.lits().end(), p.packed())) {
                fresh.push_back(p.packed());
              }
            }
            std::sort(fresh.begin(), fresh.end());
            if ((!fresh.empty() || pre.has_builtin_conflict()) && conflicts.inconsistent(pre, &fresh, nullptr)) {
              rejections.add(op, Rejections::kInconsistent);
              return;
            }
            h = false_count(task, world, pre);
            add_node(pre, ng, h, id, op, s.env);
            best.fill(slot, pre, nid);
          }
          ++result.generated;
          open.push({ng + limits.weight * h, h, nid});
        };
        bool unified;
        if (cacheable[op.index()]) {
          auto [it, fresh] = cache.try_emplace(CacheKey{op.value, lit.packed()});
          if (fresh) {
            it->second.unified = inst.instances(op, lit, g, [&](StepInstance& s) { it->second.instances.push_back(s); });
          }
          unified = it->second.unified;
          for (auto& s : it->second.instances) successor(s);
        } else {
          unified = inst.instances(op, lit, g, successor);
        }
        if (unified && id == 0) root_unified[li] = true;
      }
    }
  }
  // No plan: say why, starting with the root literals nothing can achieve.
  for (size_t i = 0; i < root.size(); ++i) {
    if (!root_unified[i] && !task.holds(root.at(i), world)) {
      result.explanation.push_back("no operator achieves " + task.print_lit(root.at(i)));
    }
  }
  for (auto& line : rejections.describe(task)) result.explanation.push_back(std::move(line));
  result.explanation.push_back("searched " + std::to_string(result.expansions) +
                               " goals; none of them holds in the current state");
  result.status = PlanStatus::kNoPlan;
  return result;
}

}  // namespace hpn::planner
