// Learned invariants (invariants.h).
#include "learn/invariants.h"

#include <functional>
#include <set>

namespace hpn::learn {
namespace {

// A literal over terms: an operator's variables (>= 0), objects other than
// those (< 0, distinct from them and, by number, from each other), and
// kNothing.
constexpr int kNothing = -1000;
constexpr int kUnbound = -2000;

struct TermLit {
  std::string fluent;
  std::vector<int> args;
  int value = kUnbound;  // a term, for an entity-valued literal
  bool boolean = false;
  bool truth = true;  // for a bool one
};

TermLit of(const LiftedLiteral& l) {
  TermLit t{l.fluent, l.args, kUnbound, false, true};
  if (l.var >= 0)
    t.value = l.var;
  else if (l.value == "nothing")
    t.value = kNothing;
  else {
    t.boolean = true;
    t.truth = l.value == "true";
  }
  return t;
}

class Synthesis {
 public:
  Synthesis(const Records& r, const std::map<std::string, Signature>& fluents,
            const std::vector<LearnedOperator>& ops, const Types& types)
      : records_(r), fluents_(fluents), ops_(ops), types_(types) {}

  std::vector<LearnedConflict> run() {
    generate();
    filter_by_data();
    for (bool changed = true; changed;) {
      changed = false;
      for (size_t i = 0; i < cands_.size(); ++i) {
        if (alive_[i] && !kept(cands_[i])) {
          alive_[i] = false;
          changed = true;
        }
      }
    }
    std::vector<LearnedConflict> out;
    std::set<std::string> seen;
    for (size_t i = 0; i < cands_.size(); ++i) {
      if (alive_[i] && seen.insert(canonical(cands_[i])).second) out.push_back(cands_[i]);
    }
    return out;
  }

 private:
  bool compatible(const std::string& a, const std::string& b) const {
    return types_.is_a(a, b) || types_.is_a(b, a);
  }

  // The same text for a conflict and for its literals swapped: the smaller
  // of the two renderings, variables numbered by first appearance.
  static std::string canonical(const LearnedConflict& c) {
    auto render = [&](const LiftedLiteral& x, const LiftedLiteral& y) {
      std::map<int, int> num;
      std::string out;
      auto var = [&](int v) {
        return std::to_string(num.emplace(v, static_cast<int>(num.size())).first->second);
      };
      for (const auto* l : {&x, &y}) {
        out += l->fluent + "(";
        for (int a : l->args) out += var(a) + ",";
        out += ")=" + (l->var >= 0 ? "#" + var(l->var) : l->value) + ";";
      }
      std::set<std::string> pairs;
      for (auto [u, w] : c.distinct) {
        std::string a = var(u), b = var(w);
        pairs.insert(std::min(a, b) + "!=" + std::max(a, b));
      }
      for (const auto& p : pairs) out += p + ";";
      return out;
    };
    return std::min(render(c.a, c.b), render(c.b, c.a));
  }

  // Every pair (A, B): A is fluent F over fresh variables (and its value a
  // variable, for an entity-valued F); each slot of B is one of A's
  // variables or, in at most one slot, a fresh one. Two literals of one
  // fluent differ in exactly one slot, an argument.
  void generate() {
    std::vector<std::string> names;
    for (const auto& [n, s] : fluents_) names.push_back(n);
    // A fluent no learned operator changes keeps its initial value: a
    // "conflict" over it would say only what the recorded problems' inits
    // happened to hold, which a fresh problem need not.
    // Nor would one over two fluents no operator makes hold (a key only
    // ever picked up, a door only unlocked): only the inits would keep it.
    std::set<std::string> changed, made;
    for (const auto& op : ops_) {
      for (const auto& e : op.effects) {
        changed.insert(e.fluent);
        if (e.value != "false") made.insert(e.fluent);
      }
    }
    // Both orders of two fluents: a variable takes the type of its first
    // place, so A's type must fit B's place (conflicts equal but for their
    // order are written once, unique()).
    for (const auto& f : names) {
      for (const auto& g : names) {
        if (changed.count(f) && changed.count(g) && (made.count(f) || made.count(g))) generate_pair(f, g);
      }
    }
  }

  void generate_pair(const std::string& f, const std::string& g) {
    const Signature& F = fluents_.at(f);
    const Signature& G = fluents_.at(g);
    LearnedConflict base;
    base.a.fluent = f;
    for (size_t k = 0; k < F.params.size(); ++k) {
      base.a.args.push_back(static_cast<int>(k));
      base.types.push_back(F.params[k]);
    }
    if (F.value == "bool")
      base.a.value = "true";
    else {
      base.a.var = static_cast<int>(base.types.size());
      base.types.push_back(F.value);
    }
    std::vector<std::string> slots = G.params;
    if (G.value != "bool") slots.push_back(G.value);
    const int n = static_cast<int>(base.types.size());
    std::vector<int> choice(slots.size(), -1);  // A's variable, or n: fresh
    std::function<void(size_t, int)> pick = [&](size_t s, int fresh) {
      if (s == slots.size()) {
        add(base, g, G, slots, choice, fresh, f == g);
        return;
      }
      for (int v = 0; v <= n; ++v) {
        if (v == n && fresh) continue;
        if (v < n && !types_.is_a(base.types[v], slots[s])) continue;
        choice[s] = v;
        pick(s + 1, fresh + (v == n));
      }
    };
    pick(0, 0);
  }

  void add(LearnedConflict c, const std::string& g, const Signature& G, const std::vector<std::string>& slots,
           const std::vector<int>& choice, int fresh, bool same) {
    const int n = static_cast<int>(c.types.size());
    if (same) {
      // B differs from A in one argument: a fresh variable where A has its own.
      if (fresh != 1) return;
      for (size_t s = 0; s < choice.size(); ++s) {
        bool value_slot = G.value != "bool" && s + 1 == slots.size();
        if (choice[s] == n && value_slot) return;  // a value: the built-in conflict
        if (choice[s] != n && choice[s] != static_cast<int>(s)) return;
      }
    }
    c.b.fluent = g;
    std::vector<std::string> types = c.types;
    int fresh_var = -1;
    for (size_t s = 0; s < choice.size(); ++s) {
      int v = choice[s];
      if (v == n) {
        fresh_var = n;
        types.push_back(slots[s]);
      }
      bool value_slot = G.value != "bool" && s + 1 == slots.size();
      if (value_slot)
        c.b.var = v;
      else
        c.b.args.push_back(v);
    }
    if (G.value == "bool") c.b.value = "true";
    // A variable twice in one literal (On(X, X)) says little: left out.
    std::set<int> in_b(c.b.args.begin(), c.b.args.end());
    if (in_b.size() < c.b.args.size()) return;
    c.types = types;
    if (same) {
      for (size_t s = 0; s < c.b.args.size(); ++s) {
        if (c.b.args[s] == fresh_var) c.distinct.push_back({c.a.args[s], fresh_var});
      }
    }
    cands_.push_back(c);
    alive_.push_back(true);
  }

  // Kept only where no recorded state has both literals.
  void filter_by_data() {
    std::set<std::vector<Literal>> seen;
    for (const auto& t : records_.transitions) {
      for (const auto* state : {&t.before, &t.after}) {
        if (!seen.insert(*state).second) continue;
        std::map<std::string, std::vector<const Literal*>> by;
        for (const auto& l : *state) by[l.fluent].push_back(&l);
        for (size_t i = 0; i < cands_.size(); ++i) {
          if (alive_[i] && both_hold(cands_[i], by)) alive_[i] = false;
        }
      }
    }
  }

  static bool bind(const LiftedLiteral& p, const Literal& l, std::vector<std::string>& b) {
    auto one = [&](int v, const std::string& o) {
      if (!b[v].empty() && b[v] != o) return false;
      b[v] = o;
      return true;
    };
    for (size_t k = 0; k < p.args.size(); ++k) {
      if (!one(p.args[k], l.args[k])) return false;
    }
    if (p.var >= 0) return !l.boolean && one(p.var, l.value);
    return l.value == p.value;
  }

  static bool both_hold(const LearnedConflict& c, std::map<std::string, std::vector<const Literal*>>& by) {
    for (const Literal* la : by[c.a.fluent]) {
      std::vector<std::string> b(c.types.size());
      if (!bind(c.a, *la, b)) continue;
      for (const Literal* lb : by[c.b.fluent]) {
        std::vector<std::string> bb = b;
        if (!bind(c.b, *lb, bb)) continue;
        bool differ = true;
        for (auto [x, y] : c.distinct) differ = differ && bb[x] != bb[y];
        if (differ) return true;
      }
    }
    return false;
  }

  // The type of a term in the operator being checked.
  std::string type_of(int term, const LearnedOperator& op) const {
    if (term >= 0) return op.types[term];
    auto it = other_types_.find(term);
    return it == other_types_.end() ? std::string() : it->second;
  }

  // Does conflict c match (l1, l2), its variables bound to terms?
  bool matches(const LearnedConflict& c, const TermLit& l1, const TermLit& l2,
               const LearnedOperator& op) const {
    std::vector<int> b(c.types.size(), kUnbound);
    auto one = [&](int v, int term) {
      if (b[v] != kUnbound && b[v] != term) return false;
      if (term != kNothing && !types_.is_a(type_of(term, op), c.types[v])) return false;
      b[v] = term;
      return true;
    };
    auto lit = [&](const LiftedLiteral& p, const TermLit& l) {
      if (p.fluent != l.fluent || p.args.size() != l.args.size()) return false;
      for (size_t k = 0; k < p.args.size(); ++k) {
        if (!one(p.args[k], l.args[k])) return false;
      }
      if (p.var >= 0) return !l.boolean && one(p.var, l.value);
      if (l.boolean) return p.value == "true" && l.truth;
      return p.value == "nothing" && l.value == kNothing;
    };
    if (!lit(c.a, l1) || !lit(c.b, l2)) return false;
    for (auto [x, y] : c.distinct) {
      if (b[x] == b[y]) return false;
    }
    return true;
  }

  bool mutex(const TermLit& p, const TermLit& y, const LearnedOperator& op) const {
    if (p.fluent == y.fluent && p.args == y.args) {
      if (y.boolean) return false;  // p holds: so does y
      return p.value != y.value;    // a function has one value
    }
    for (size_t i = 0; i < cands_.size(); ++i) {
      if (alive_[i] && (matches(cands_[i], p, y, op) || matches(cands_[i], y, p, op))) return true;
    }
    return false;
  }

  // After `op` made x hold, does y (its instance) fail? False: a violation.
  bool fails_after(const TermLit& y, const LearnedOperator& op) const {
    for (const auto& e : op.effects) {
      TermLit f = of(e);
      if (f.fluent != y.fluent || f.args != y.args) continue;
      if (y.boolean) return !f.truth;
      return f.value != y.value;
    }
    for (const auto& p : op.pre) {
      if (mutex(of(p), y, op)) return true;
    }
    return false;
  }

  // Does every learned operator keep c, in both orientations?
  bool kept(const LearnedConflict& c) {
    for (const auto& op : ops_) {
      for (int side = 0; side < 2; ++side) {
        const LiftedLiteral& x = side ? c.b : c.a;
        const LiftedLiteral& y = side ? c.a : c.b;
        for (const auto& e : op.effects) {
          if (!keeps(c, x, y, of(e), op)) return false;
        }
      }
    }
    return true;
  }

  bool keeps(const LearnedConflict& c, const LiftedLiteral& x, const LiftedLiteral& y, const TermLit& e,
             const LearnedOperator& op) {
    if (e.fluent != x.fluent) return true;
    std::vector<int> b(c.types.size(), kUnbound);
    for (size_t k = 0; k < x.args.size(); ++k) {
      int v = x.args[k];
      if ((b[v] != kUnbound && b[v] != e.args[k]) || !compatible(op.types[e.args[k]], c.types[v]))
        return true;
      b[v] = e.args[k];
    }
    if (x.var >= 0) {
      if (e.boolean || e.value == kNothing) return true;
      if ((b[x.var] != kUnbound && b[x.var] != e.value) || !compatible(op.types[e.value], c.types[x.var]))
        return true;
      b[x.var] = e.value;
    } else if (!e.boolean || !e.truth) {
      return true;  // e does not make x hold
    }
    std::vector<int> free;
    for (size_t v = 0; v < b.size(); ++v) {
      if (b[v] == kUnbound) free.push_back(static_cast<int>(v));
    }
    // Each free variable: one of op's variables, or another object (a
    // set partition of the others: restricted growth).
    std::function<bool(size_t, int)> each = [&](size_t i, int others) -> bool {
      if (i == free.size()) return instance_kept(c, y, b, op);
      int v = free[i];
      for (size_t t = 0; t < op.types.size(); ++t) {
        if (!compatible(op.types[t], c.types[v])) continue;
        b[v] = static_cast<int>(t);
        if (!each(i + 1, others)) return false;
      }
      for (int k = 1; k <= others + 1; ++k) {
        b[v] = -k;
        other_types_[-k] = c.types[v];
        if (!each(i + 1, std::max(others, k))) return false;
      }
      b[v] = kUnbound;
      return true;
    };
    return each(0, 0);
  }

  bool instance_kept(const LearnedConflict& c, const LiftedLiteral& y, const std::vector<int>& b,
                     const LearnedOperator& op) const {
    for (auto [u, w] : c.distinct) {
      if (b[u] == b[w]) return true;  // not an instance of c
    }
    TermLit yi{y.fluent, {}, kUnbound, y.var < 0 && y.value != "nothing", true};
    for (int a : y.args) yi.args.push_back(b[a]);
    if (y.var >= 0)
      yi.value = b[y.var];
    else if (y.value == "nothing")
      yi.value = kNothing;
    return fails_after(yi, op);
  }

  const Records& records_;
  const std::map<std::string, Signature>& fluents_;
  const std::vector<LearnedOperator>& ops_;
  const Types& types_;
  std::vector<LearnedConflict> cands_;
  std::vector<bool> alive_;
  std::map<int, std::string> other_types_;
};

}  // namespace

std::vector<LearnedConflict> learn_conflicts(const Records& r,
                                             const std::map<std::string, Signature>& fluents,
                                             const std::vector<LearnedOperator>& ops, const Types& types) {
  return Synthesis(r, fluents, ops, types).run();
}

}  // namespace hpn::learn
