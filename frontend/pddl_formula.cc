// ADL conditions in disjunctive normal form (pddl_formula.h).
#include "frontend/pddl_formula.h"

namespace hpn::frontend::pddl {
namespace {

using Dnf = std::vector<Conjunct>;

// Negation normal form: `not` only on literals, no `imply`.
Formula nnf(const Formula& f, bool neg) {
  Formula out;
  out.loc = f.loc;
  switch (f.kind) {
    case Formula::kLit:
      out.kind = Formula::kLit;
      out.lit = f.lit;
      out.lit.negated = f.lit.negated != neg;
      return out;
    case Formula::kAnd:
    case Formula::kOr:
      out.kind = (f.kind == Formula::kAnd) != neg ? Formula::kAnd : Formula::kOr;
      for (const auto& k : f.kids) out.kids.push_back(nnf(k, neg));
      return out;
    case Formula::kNot: return nnf(f.kids[0], !neg);
    case Formula::kImply:  // a -> b is (not a) or b
      out.kind = neg ? Formula::kAnd : Formula::kOr;
      out.kids.push_back(nnf(f.kids[0], !neg));
      out.kids.push_back(nnf(f.kids[1], neg));
      return out;
    case Formula::kForall:
    case Formula::kExists:
      out.kind = (f.kind == Formula::kForall) != neg ? Formula::kForall : Formula::kExists;
      out.vars = f.vars;
      out.kids.push_back(nnf(f.kids[0], neg));
      return out;
  }
  return out;
}

class Normalizer {
 public:
  explicit Normalizer(ExpansionContext& x) : x_(x) {}
  bool overflow = false;

  Dnf dnf(const Formula& f) {
    switch (f.kind) {
      case Formula::kLit: return literal(f.lit);
      case Formula::kAnd: {
        Dnf acc{Conjunct{}};
        for (const auto& k : f.kids) acc = product(acc, dnf(k));
        return acc;
      }
      case Formula::kOr: {
        Dnf acc;
        for (const auto& k : f.kids) {
          for (auto& c : dnf(k)) {
            // A disjunct that always holds makes the disjunction true.
            if (c.lits.empty() && c.locals.empty() && c.foralls.empty()) return {Conjunct{}};
            push(&acc, std::move(c));
          }
        }
        return acc;
      }
      case Formula::kExists: {
        if (x_.ground_quantifiers) return dnf(expanded(f, Formula::kOr));
        Formula body = f.kids[0];
        std::vector<TypedName> locals = rename(f.vars, &body);
        Dnf out = dnf(body);
        for (auto& c : out) c.locals.insert(c.locals.begin(), locals.begin(), locals.end());
        return out;
      }
      case Formula::kForall: return forall(f);
      default: return {};  // kNot, kImply: gone in NNF
    }
  }

 private:
  void push(Dnf* d, Conjunct c) {
    if (d->size() >= kMaxConjuncts) {
      overflow = true;
      return;
    }
    d->push_back(std::move(c));
  }

  Dnf product(const Dnf& a, const Dnf& b) {
    Dnf out;
    for (const auto& x : a) {
      for (const auto& y : b) {
        Conjunct c = x;
        c.lits.insert(c.lits.end(), y.lits.begin(), y.lits.end());
        c.locals.insert(c.locals.end(), y.locals.begin(), y.locals.end());
        c.foralls.insert(c.foralls.end(), y.foralls.begin(), y.foralls.end());
        push(&out, std::move(c));
      }
    }
    return out;
  }

  static bool ground(const Atom& a) {
    for (const auto& t : a.args) {
      if (t.var) return false;
    }
    return true;
  }

  // A literal, decided where it can be: an equality of constants, a ground
  // static atom against the initial state.
  Dnf literal(const Literal& l) {
    const Dnf yes{Conjunct{}}, no{};
    if (l.equality && ground(l.atom))
      return (l.atom.args[0].name == l.atom.args[1].name) != l.negated ? yes : no;
    if (!l.equality && x_.init && ground(l.atom) && x_.is_static(l.atom.pred)) {
      return x_.init->count(ground_text(l.atom)) != l.negated ? yes : no;
    }
    Conjunct c;
    c.lits.push_back(l);
    return {c};
  }

  std::string fresh(const std::string& name) {
    std::string n = name;
    for (int k = 1; x_.taken.count(n); ++k) n = name + "_" + std::to_string(k);
    x_.taken.insert(n);
    return n;
  }

  std::vector<TypedName> rename(const std::vector<TypedName>& vars, Formula* body) {
    std::vector<TypedName> out;
    std::map<std::string, Term> by;
    for (const auto& v : vars) {
      TypedName n = v;
      n.name = fresh(v.name);
      by[v.name] = Term{n.name, true, v.loc};
      out.push_back(n);
    }
    substitute(body, by);
    return out;
  }

  static bool plain(const Formula& f) { return f.kind == Formula::kLit && !f.lit.equality; }

  // The literals of a conjunction of plain literals (or of one); false otherwise.
  static bool literals_of(const Formula& f, std::vector<Literal>* out) {
    if (plain(f)) {
      out->push_back(f.lit);
      return true;
    }
    if (f.kind != Formula::kAnd) return false;
    for (const auto& k : f.kids) {
      if (!plain(k)) return false;
      out->push_back(k.lit);
    }
    return true;
  }

  // forall ?x L, or forall ?x ((not S) or L) with S static naming ?x once.
  bool quantified(const std::string& var, const Formula& body, const ForallLiteral& proto, Conjunct* c) {
    std::vector<Literal> lits;
    if (literals_of(body, &lits)) {
      for (auto& l : lits) c->foralls.push_back(ForallLiteral{proto.var, false, {}, l});
      return true;
    }
    if (body.kind != Formula::kOr || body.kids.size() != 2) return false;
    for (size_t g = 0; g < 2; ++g) {
      const Formula& guard = body.kids[g];
      if (!plain(guard) || !guard.lit.negated || !x_.is_static(guard.lit.atom.pred)) continue;
      int uses = 0;
      for (const auto& t : guard.lit.atom.args) uses += t.var && t.name == var;
      lits.clear();
      if (uses != 1 || !literals_of(body.kids[1 - g], &lits)) continue;
      for (auto& l : lits) c->foralls.push_back(ForallLiteral{proto.var, true, guard.lit.atom, l});
      return true;
    }
    return false;
  }

  Dnf forall(const Formula& f) {
    Formula body = f.kids[0];
    if (f.vars.size() == 1 && !x_.ground_quantifiers) {
      Formula renamed = body;
      std::vector<TypedName> var = rename(f.vars, &renamed);
      Conjunct c;
      if (quantified(var[0].name, renamed, ForallLiteral{var[0], false, {}, {}}, &c)) return {c};
    }
    return dnf(expanded(f, Formula::kAnd));
  }

  // A quantified formula over the objects: the conjunction (`forall`) or
  // disjunction (`exists`) of its instances.
  Formula expanded(const Formula& f, Formula::Kind kind) {
    const Formula& body = f.kids[0];
    Formula all;
    all.kind = kind;
    all.loc = f.loc;
    std::vector<std::map<std::string, Term>> bindings{{}};
    for (const auto& v : f.vars) {
      std::vector<std::map<std::string, Term>> next;
      for (const auto& b : bindings) {
        if (x_.objects) {
          for (const auto& [name, type] : *x_.objects) {
            if (!x_.types->is_a(type, v.type)) continue;
            auto nb = b;
            nb[v.name] = Term{name, false, v.loc};
            next.push_back(std::move(nb));
            if (next.size() > kMaxConjuncts * 16) overflow = true;
          }
        }
      }
      bindings = std::move(next);
      if (overflow) return all;
    }
    for (const auto& b : bindings) {
      Formula inst = body;
      substitute(&inst, b);
      all.kids.push_back(std::move(inst));
    }
    return all;
  }

  ExpansionContext& x_;
};

}  // namespace

Formula negation_normal_form(const Formula& f, bool negated) { return nnf(f, negated); }

void substitute(Formula* f, const std::map<std::string, Term>& by) {
  for (auto& t : f->lit.atom.args) {
    auto it = by.find(t.name);
    if (t.var && it != by.end()) t = Term{it->second.name, it->second.var, t.loc};
  }
  std::map<std::string, Term> inner = by;  // a quantifier's own variables shadow
  for (const auto& v : f->vars) inner.erase(v.name);
  for (auto& k : f->kids) substitute(&k, f->vars.empty() ? by : inner);
}

std::string ground_text(const Atom& a) {
  std::string s = "(" + a.pred;
  for (const auto& t : a.args) s += " " + t.name;
  return s + ")";
}

bool disjunctive_form(const Formula& f, ExpansionContext& x, std::vector<Conjunct>* out) {
  Normalizer n(x);
  *out = n.dnf(nnf(f, false));
  return !n.overflow;
}

}  // namespace hpn::frontend::pddl
