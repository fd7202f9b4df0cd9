// Learning operators from transitions (learner.h).
#include "learn/learner.h"

#include <algorithm>
#include <functional>
#include <set>

#include "learn/invariants.h"
#include "learn/types.h"

namespace hpn::learn {
namespace {

bool read_signatures(const Records& r, const Types& types, LearnedDomain* d, std::string* error) {
  auto see = [&](const Literal& l, const Episode& ep) {
    auto [it, fresh] = d->fluents.emplace(l.fluent, Signature{});
    Signature& s = it->second;
    if (fresh) {
      s.params.assign(l.args.size(), "");
      s.value = l.boolean ? "bool" : "";
    }
    if (s.params.size() != l.args.size() || (s.value == "bool") != l.boolean) {
      *error = "fluent '" + l.fluent + "' is recorded with " + std::to_string(l.args.size()) +
               " arguments or values of another kind than before (" + ep.file + ")";
      return false;
    }
    for (size_t i = 0; i < l.args.size(); ++i)
      s.params[i] = types.common(s.params[i], ep.object_type.at(l.args[i]));
    if (l.value == "nothing")
      s.optional = true;
    else if (!l.boolean)
      s.value = types.common(s.value, ep.object_type.at(l.value));
    return true;
  };
  for (const auto& t : r.transitions) {
    const Episode& ep = r.episodes[t.episode];
    for (const auto* lits : {&t.before, &t.after}) {
      for (const auto& l : *lits) {
        if (!see(l, ep)) return false;
      }
    }
  }
  for (auto& [name, s] : d->fluents) {
    if (s.value.empty()) s.value = types.root();  // only ever `nothing`
  }
  return true;
}

// One transition lifted: its objects as variables (the primitive's
// arguments first, then the other objects its effects name, in the order of
// its sorted effects), its lifted effects, and the lifted literals that held
// before it (those whose objects are all variables).
struct Lifted {
  std::vector<std::string> objects;  // by variable
  std::vector<int> prim_args;
  std::vector<LiftedLiteral> effects;
  std::set<LiftedLiteral> before;
  std::string key;  // primitive, argument pattern and effects: the cluster
};

std::string text_of(const LiftedLiteral& l) {
  std::string s = l.fluent + "(";
  for (size_t i = 0; i < l.args.size(); ++i) s += (i ? "," : "") + std::to_string(l.args[i]);
  return s + ")=" + (l.var >= 0 ? "#" + std::to_string(l.var) : l.value);
}

Lifted lift(const Transition& t) {
  Lifted out;
  std::map<std::string, int> var;
  auto var_of = [&](const std::string& o) {
    auto [it, fresh] = var.emplace(o, static_cast<int>(out.objects.size()));
    if (fresh) out.objects.push_back(o);
    return it->second;
  };
  for (const auto& a : t.step.args) out.prim_args.push_back(var_of(a));
  // Effects: every atom whose value differs after.
  using Atom = std::pair<std::string, std::vector<std::string>>;
  std::map<Atom, const Literal*> before, after;
  for (const auto& l : t.before) before[{l.fluent, l.args}] = &l;
  for (const auto& l : t.after) after[{l.fluent, l.args}] = &l;
  std::vector<Literal> changed;
  for (const auto& [atom, l] : after) {
    auto b = before.find(atom);
    if (b == before.end() || b->second->value != l->value) changed.push_back(*l);
  }
  for (const auto& [atom, l] : before) {
    if (l->boolean && !after.count(atom)) changed.push_back(Literal{l->fluent, l->args, "false", true});
  }
  // The order aux variables are numbered in: by fluent, then by the
  // arguments already variables, so that it does not depend on names.
  auto shape = [&](const Literal& l) {
    std::vector<int> a;
    for (const auto& o : l.args) a.push_back(var.count(o) ? var.at(o) : 1 << 20);
    return std::make_tuple(l.fluent, a, l.boolean ? l.value : "");
  };
  std::stable_sort(changed.begin(), changed.end(),
                   [&](const Literal& a, const Literal& b) { return shape(a) < shape(b); });
  for (const auto& l : changed) {
    LiftedLiteral e{l.fluent, {}, -1, ""};
    for (const auto& o : l.args) e.args.push_back(var_of(o));
    if (l.boolean || l.value == "nothing")
      e.value = l.value;
    else
      e.var = var_of(l.value);
    out.effects.push_back(e);
  }
  std::sort(out.effects.begin(), out.effects.end());
  for (const auto& l : t.before) {
    LiftedLiteral p{l.fluent, {}, -1, ""};
    bool all = true;
    for (const auto& o : l.args) {
      auto it = var.find(o);
      if (it == var.end())
        all = false;
      else
        p.args.push_back(it->second);
    }
    if (l.boolean || l.value == "nothing")
      p.value = l.value;
    else if (var.count(l.value))
      p.var = var.at(l.value);
    else
      all = false;
    if (all) out.before.insert(p);
  }
  out.key = t.step.prim + "(";
  for (int a : out.prim_args) out.key += std::to_string(a) + ",";
  out.key += ")";
  for (const auto& e : out.effects) out.key += " " + text_of(e);
  return out;
}

// A cluster of transitions with the same lifted effects, becoming one
// learned operator.
struct Cluster {
  LearnedOperator op;
  std::set<LiftedLiteral> pre;
  std::vector<size_t> train, held;  // transition indices
  std::vector<Lifted> lifted_held;
  std::vector<std::set<LiftedLiteral>> befores;   // every transition's lifted state before
  std::vector<size_t> members;                    // every transition, in order (as befores)
  std::vector<std::vector<std::string>> objects;  // each one's objects, by variable
};

// Does `pre` admit primitive step `s` in state `state` (a refused one), for
// some binding of the variables its arguments leave free?
bool admits(const Cluster& c, const std::set<LiftedLiteral>& pre, const Step& s,
            const std::set<Literal>& state, const Episode& ep, const Types& types) {
  const LearnedOperator& op = c.op;
  if (s.prim != op.prim || s.args.size() != op.prim_args.size()) return false;
  std::vector<std::string> bound(op.types.size());
  for (size_t k = 0; k < s.args.size(); ++k) {
    std::string& b = bound[op.prim_args[k]];
    if (!b.empty() && b != s.args[k]) return false;
    if (!types.is_a(ep.object_type.at(s.args[k]), op.types[op.prim_args[k]])) return false;
    b = s.args[k];
  }
  std::function<bool(size_t)> bind = [&](size_t v) -> bool {
    if (v == bound.size()) {
      for (const auto& p : pre) {
        // A precondition `= false` of a bool: its atom must not hold.
        bool negative = p.var < 0 && p.value == "false";
        Literal l{p.fluent,
                  {},
                  negative     ? "true"
                  : p.var >= 0 ? bound[p.var]
                               : p.value,
                  p.var < 0 && p.value != "nothing"};
        for (int a : p.args) l.args.push_back(bound[a]);
        if (state.count(l) == negative) return false;
      }
      return true;
    }
    if (!bound[v].empty()) return bind(v + 1);
    for (const auto& o : ep.objects) {
      if (!types.is_a(ep.object_type.at(o), op.types[v])) continue;
      if (std::find(bound.begin(), bound.end(), o) != bound.end()) continue;  // distinct objects
      bound[v] = o;
      if (bind(v + 1)) return true;
    }
    bound[v].clear();
    return false;
  };
  return bind(0);
}

size_t admitted_refusals(const Cluster& c, const std::set<LiftedLiteral>& pre, const Records& r,
                         const std::vector<std::set<Literal>>& states, const Types& types) {
  size_t n = 0;
  for (size_t i = 0; i < r.transitions.size(); ++i) {
    const Transition& t = r.transitions[i];
    for (const auto& s : t.refused) n += admits(c, pre, s, states[i], r.episodes[t.episode], types);
  }
  return n;
}

std::string source_of(const Records& r, size_t i) {
  const Transition& t = r.transitions[i];
  std::string f = r.episodes[t.episode].file;
  auto slash = f.find_last_of('/');
  if (slash != std::string::npos) f = f.substr(slash + 1);
  return f + ":" + std::to_string(t.line);
}

// The steps of learn_domain, over one set of records.
class Learner {
 public:
  Learner(const Records& r, const LearnSettings& s, LearnedDomain* d) : r_(r), s_(s), d_(d), types_(r) {
    for (const auto& t : r.transitions) states_.emplace_back(t.before.begin(), t.before.end());
  }

  bool run(std::string* error) {
    d_->types = r_.types;
    d_->root = types_.root();
    d_->type_parent = r_.type_parent;
    d_->transitions = r_.transitions.size();
    for (const auto& ep : r_.episodes) d_->files.push_back(ep.file);
    d_->name = s_.name;
    if (d_->name.empty())
      d_->name = (r_.episodes.empty() ? std::string("domain") : r_.episodes[0].domain) + "_learned";
    if (!read_signatures(r_, types_, d_, error)) return false;
    cluster();
    for (Cluster& c : clusters_) prune(c);
    count_refusals();
    order();
    if (s_.conflicts) d_->conflicts = learn_conflicts(r_, d_->fluents, d_->operators, types_);
    return true;
  }

 private:
  static void intersect(std::set<LiftedLiteral>& pre, const std::set<LiftedLiteral>& with) {
    std::set<LiftedLiteral> both;
    std::set_intersection(pre.begin(), pre.end(), with.begin(), with.end(),
                          std::inserter(both, both.begin()));
    pre = std::move(both);
  }

  // Lifts every transition into its cluster: training ones intersect the
  // preconditions, held-out ones wait for prune().
  void cluster() {
    std::map<std::string, size_t> index;  // cluster key -> clusters_
    for (size_t i = 0; i < r_.transitions.size(); ++i) {
      const Transition& t = r_.transitions[i];
      if (std::find(prims_.begin(), prims_.end(), t.step.prim) == prims_.end()) prims_.push_back(t.step.prim);
      Lifted l = lift(t);
      auto [it, fresh] = index.emplace(l.key, clusters_.size());
      if (fresh) {
        clusters_.emplace_back();
        Cluster& c = clusters_.back();
        c.op.prim = t.step.prim;
        c.op.prim_args = l.prim_args;
        c.op.effects = l.effects;
        c.op.types.assign(l.objects.size(), "");
      }
      Cluster& c = clusters_[it->second];
      c.befores.push_back(l.before);
      c.members.push_back(i);
      c.objects.push_back(l.objects);
      const Episode& ep = r_.episodes[t.episode];
      for (size_t v = 0; v < l.objects.size(); ++v)
        c.op.types[v] = types_.common(c.op.types[v], ep.object_type.at(l.objects[v]));
      if (s_.holdout > 0 && i % s_.holdout == s_.holdout - 1) {
        c.held.push_back(i);
        c.lifted_held.push_back(std::move(l));
        continue;
      }
      if (c.train.empty())
        c.pre = l.before;
      else
        intersect(c.pre, l.before);
      c.train.push_back(i);
    }
  }

  // Held-out transitions drop the preconditions they lack, unless a
  // refused step would then be admitted.
  void prune(Cluster& c) {
    if (c.train.empty()) {  // seen only in held-out data: learned from it
      c.pre = c.lifted_held[0].before;
      for (const auto& l : c.lifted_held) intersect(c.pre, l.before);
      c.train = c.held;
      c.held.clear();
    } else {
      d_->held_out += c.held.size();
      size_t admitted = admitted_refusals(c, c.pre, r_, states_, types_);
      for (const auto& h : c.lifted_held) {
        bool covered = true;
        std::vector<LiftedLiteral> missing;
        for (const auto& p : c.pre) {
          if (!h.before.count(p)) missing.push_back(p);
        }
        for (const auto& m : missing) {
          std::set<LiftedLiteral> fewer = c.pre;
          fewer.erase(m);
          if (admitted_refusals(c, fewer, r_, states_, types_) > admitted) {
            ++c.op.kept_by_refusal;
            covered = false;
            continue;
          }
          c.pre = std::move(fewer);
          ++c.op.dropped;
        }
        d_->held_out_covered += covered;
      }
    }
    negatives(c);
    c.op.pre.assign(c.pre.begin(), c.pre.end());
    if (s_.levels) propose_levels(c);
    c.op.support = c.train.size() + c.held.size();
    for (size_t k = 0; k < c.train.size() && k < 3; ++k) c.op.sources.push_back(source_of(r_, c.train[k]));
  }

  // Preconditions that must be false, for the refused steps the operator
  // would still take: among the bool literals over its variables that held
  // before none of its transitions, greedily the one that refuses the most
  // of them, until none refuses more.
  void negatives(Cluster& c) {
    std::vector<std::pair<size_t, const Step*>> admitted;
    for (size_t i = 0; i < r_.transitions.size(); ++i) {
      for (const auto& st : r_.transitions[i].refused) {
        if (admits(c, c.pre, st, states_[i], r_.episodes[r_.transitions[i].episode], types_))
          admitted.push_back({i, &st});
      }
    }
    if (admitted.empty()) return;
    std::vector<LiftedLiteral> candidates;
    const int k = static_cast<int>(c.op.types.size());
    for (const auto& entry : d_->fluents) {
      const std::string& name = entry.first;
      const Signature& sig = entry.second;
      if (sig.value != "bool") continue;
      std::vector<int> args(sig.params.size(), 0);
      std::function<void(size_t)> each = [&](size_t i) {
        if (i == args.size()) {
          LiftedLiteral l{name, args, -1, "true"};
          bool never = true;
          for (const auto& b : c.befores) never = never && !b.count(l);
          l.value = "false";
          if (never) candidates.push_back(l);
          return;
        }
        for (int v = 0; v < k; ++v) {
          if (!types_.is_a(c.op.types[v], sig.params[i])) continue;
          args[i] = v;
          each(i + 1);
        }
      };
      each(0);
    }
    while (!admitted.empty()) {
      size_t best = 0, refused = 0;
      for (size_t j = 0; j < candidates.size(); ++j) {
        std::set<LiftedLiteral> more = c.pre;
        more.insert(candidates[j]);
        size_t n = 0;
        for (auto [i, st] : admitted)
          n += !admits(c, more, *st, states_[i], r_.episodes[r_.transitions[i].episode], types_);
        if (n > refused) best = j, refused = n;
      }
      if (refused == 0) break;
      c.pre.insert(candidates[best]);
      ++c.op.negatives;
      std::set<LiftedLiteral>& pre = c.pre;
      admitted.erase(std::remove_if(admitted.begin(), admitted.end(),
                                    [&](const std::pair<size_t, const Step*>& a) {
                                      return !admits(c, pre, *a.second, states_[a.first],
                                                     r_.episodes[r_.transitions[a.first].episode], types_);
                                    }),
                     admitted.end());
    }
  }

  // Abstraction levels, proposed from the data: a precondition that
  // already held a few steps before most of the cluster's transitions (the
  // state kLookback transitions earlier in the same walk) is one the world
  // is usually in, postponed to level 1, as HPN's domains postpone an empty
  // hand; the others stay at level 0. Negative ones stay at 0.
  void propose_levels(Cluster& c) {
    constexpr size_t kLookback = 3;
    c.op.pre_levels.assign(c.op.pre.size(), 0);
    for (size_t k = 0; k < c.op.pre.size(); ++k) {
      const LiftedLiteral& p = c.op.pre[k];
      if (p.var < 0 && p.value == "false") continue;
      size_t counted = 0, held = 0;
      for (size_t m = 0; m < c.members.size(); ++m) {
        size_t i = c.members[m];
        if (i < kLookback || r_.transitions[i - kLookback].episode != r_.transitions[i].episode) continue;
        const std::vector<std::string>& obj = c.objects[m];
        Literal l{p.fluent, {}, p.var >= 0 ? obj[p.var] : p.value, p.var < 0 && p.value == "true"};
        for (int a : p.args) l.args.push_back(obj[a]);
        ++counted;
        held += states_[i - kLookback].count(l) > 0;
      }
      if (counted && 2 * held >= counted) c.op.pre_levels[k] = 1;
    }
  }

  // Refused steps some learned operator would take: preconditions the data
  // could not show.
  void count_refusals() {
    for (size_t i = 0; i < r_.transitions.size(); ++i) {
      const Transition& t = r_.transitions[i];
      d_->refusals += t.refused.size();
      for (const auto& st : t.refused) {
        for (const Cluster& c : clusters_) {
          if (admits(c, c.pre, st, states_[i], r_.episodes[t.episode], types_)) {
            ++d_->refusals_admitted;
            break;
          }
        }
      }
    }
  }

  // By primitive in first-seen order, then by support, descending.
  void order() {
    for (const auto& p : prims_) {
      std::vector<const Cluster*> of;
      for (const auto& c : clusters_) {
        if (c.op.prim == p) of.push_back(&c);
      }
      std::stable_sort(of.begin(), of.end(),
                       [](const Cluster* a, const Cluster* b) { return a->op.support > b->op.support; });
      for (const Cluster* c : of) d_->operators.push_back(c->op);
    }
  }

  const Records& r_;
  const LearnSettings& s_;
  LearnedDomain* d_;
  Types types_;
  std::vector<std::set<Literal>> states_;  // each transition's state before
  std::vector<Cluster> clusters_;
  std::vector<std::string> prims_;  // in first-seen order
};

}  // namespace

bool learn_domain(const Records& r, const LearnSettings& s, LearnedDomain* d, std::string* error) {
  return Learner(r, s, d).run(error);
}

}  // namespace hpn::learn
