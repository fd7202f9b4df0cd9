// h^2 reachability over the goal's closure, and the mutex test of a goal.
#include "planner/mutex.h"

#include <algorithm>
#include <map>

namespace hpn::planner {

MutexPairs::MutexPairs(Task& task, World& world, const Levels& levels, const Goal& root,
                       InstanceCache& instances) {
  if (!task.module.effects_mirrored || world.geometric()) return;
  if (!build(task, world, levels, root, instances)) return;
  fixpoint();
  enabled_ = true;
}

bool MutexPairs::build(Task& task, World& world, const Levels& levels, const Goal& root,
                       InstanceCache& instances) {
  auto fact = [&](uint64_t lit) {
    auto [it, fresh] = index_.try_emplace(lit, static_cast<uint32_t>(facts_.size()));
    if (fresh) {
      facts_.push_back(lit);
      initial_.push_back(task.holds(Lit::unpack(lit), world));
    }
    return it->second;
  };
  for (uint64_t l : root.lits()) fact(l);
  std::map<std::vector<ValueId>, bool> seen;  // (primitive, arguments) of the actions kept
  std::vector<ValueId> key;
  bool ok = true;
  for (size_t next = 0; next < facts_.size() && ok; ++next) {
    if (facts_.size() > kMutexMaxFacts || actions_.size() > kMutexMaxInstances) return false;
    Lit lit = Lit::unpack(facts_[next]);
    for (ir::OperatorId op : instances.achievers(task.atoms.fluent(lit.atom))) {
      instances.instances(op, lit, root, [&](StepInstance& s) {
        // The sibling operators of one PDDL action give the same action.
        key.assign(1, s.has_prim ? s.prim.value : UINT32_MAX - op.value);
        key.insert(key.end(), s.prim_args.begin(), s.prim_args.end());
        if (!s.has_prim) key.insert(key.end(), s.env.begin(), s.env.end());
        if (!seen.emplace(key, true).second) return;
        Action a;
        for (const auto& [level, p] : s.pres) {
          if (levels.active(op, level)) a.pre.push_back(fact(p.packed()));
        }
        a.add.push_back(fact(s.target.packed()));
        for (const auto& e : s.effects) {
          for (ValueId v : e.args) ok = ok && v != kNoValue;  // a quantified effect: not handled
          if (!ok) return;
          AtomId atom = task.atoms.intern(e.fluent, e.args);
          a.add.push_back(fact(Lit{atom, e.value}.packed()));
        }
        std::sort(a.pre.begin(), a.pre.end());
        a.pre.erase(std::unique(a.pre.begin(), a.pre.end()), a.pre.end());
        std::sort(a.add.begin(), a.add.end());
        a.add.erase(std::unique(a.add.begin(), a.add.end()), a.add.end());
        actions_.push_back(std::move(a));
      });
    }
  }
  if (!ok) return false;
  // Which facts each action changes: every value of the atoms it sets.
  std::unordered_map<AtomId, std::vector<uint32_t>> by_atom;
  for (uint32_t f = 0; f < facts_.size(); ++f) by_atom[Lit::unpack(facts_[f]).atom].push_back(f);
  for (auto& a : actions_) {
    for (uint32_t e : a.add) {
      const auto& same = by_atom[Lit::unpack(facts_[e]).atom];
      a.changed.insert(a.changed.end(), same.begin(), same.end());
    }
  }
  return true;
}

void MutexPairs::fixpoint() {
  const size_t n = facts_.size();
  words_ = (n + 63) / 64;
  rows_.assign(n * words_, 0);
  reach1_.assign(n, false);
  auto set2 = [&](uint32_t a, uint32_t b) {
    uint64_t& w = rows_[a * words_ + b / 64];
    uint64_t bit = uint64_t{1} << (b % 64);
    if (w & bit) return false;
    w |= bit;
    rows_[b * words_ + a / 64] |= uint64_t{1} << (a % 64);
    return true;
  };
  for (uint32_t a = 0; a < n; ++a) {
    if (!initial_[a]) continue;
    reach1_[a] = true;
    for (uint32_t b = 0; b < n; ++b) {
      if (initial_[b]) set2(a, b);
    }
  }
  std::vector<uint64_t> mask(words_);
  for (bool changed = true; changed;) {
    changed = false;
    for (const Action& act : actions_) {
      bool applicable = true;
      for (size_t i = 0; i < act.pre.size() && applicable; ++i) {
        applicable = reach1_[act.pre[i]];
        for (size_t j = i + 1; j < act.pre.size() && applicable; ++j)
          applicable = reach2(act.pre[i], act.pre[j]);
      }
      if (!applicable) continue;
      for (uint32_t e : act.add) {
        if (!reach1_[e]) {
          reach1_[e] = true;
          changed = true;
        }
        for (uint32_t e2 : act.add) changed = set2(e, e2) || changed;
      }
      // The facts that may hold beside all preconditions and that the action
      // leaves alone hold beside each of its effects afterwards.
      std::fill(mask.begin(), mask.end(), ~uint64_t{0});
      if (n % 64) mask.back() = (uint64_t{1} << (n % 64)) - 1;
      for (uint32_t p : act.pre) {
        const uint64_t* row = &rows_[p * words_];
        for (size_t w = 0; w < words_; ++w) mask[w] &= row[w];
      }
      if (act.pre.empty()) {
        for (uint32_t f = 0; f < n; ++f) {
          if (!reach1_[f]) mask[f / 64] &= ~(uint64_t{1} << (f % 64));
        }
      }
      for (uint32_t c : act.changed) mask[c / 64] &= ~(uint64_t{1} << (c % 64));
      for (size_t w = 0; w < words_; ++w) {
        for (uint64_t bits = mask[w]; bits; bits &= bits - 1) {
          uint32_t f = static_cast<uint32_t>(w * 64 + static_cast<size_t>(__builtin_ctzll(bits)));
          for (uint32_t e : act.add) changed = set2(e, f) || changed;
        }
      }
    }
  }
}

bool MutexPairs::violated(const Goal& g, const std::vector<uint64_t>& fresh) const {
  if (!enabled_) return false;
  ids_.clear();
  for (uint64_t y : g.lits()) {
    int32_t b = id(y);
    if (b >= 0) ids_.push_back(static_cast<uint32_t>(b));
  }
  for (uint64_t x : fresh) {
    int32_t a = id(x);
    if (a < 0) continue;
    if (!reach1_[static_cast<size_t>(a)]) return true;
    for (uint32_t b : ids_) {
      if (b != static_cast<uint32_t>(a) && !reach2(static_cast<uint32_t>(a), b)) return true;
    }
  }
  return false;
}

uint64_t MutexPairs::count() const {
  uint64_t n = 0;
  for (uint32_t a = 0; a < facts_.size(); ++a) {
    for (uint32_t b = a + 1; b < facts_.size(); ++b) n += reach1_[a] && reach1_[b] && !reach2(a, b);
  }
  return n;
}

}  // namespace hpn::planner
