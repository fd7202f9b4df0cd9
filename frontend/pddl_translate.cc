// PDDL to the .hpn AST: types, predicates as bool stored fluents, one
// operator per effect literal (per conjunct of an ADL precondition),
// static-predicate filters for the parameters a target does not bind,
// equality filters, costs; the invariants come from pddl_invariants.cc.
#include <algorithm>
#include <functional>
#include <map>
#include <set>

#include "frontend/pddl.h"
#include "frontend/pddl_ast.h"
#include "frontend/pddl_formula.h"
#include "frontend/pddl_invariants.h"
#include "frontend/pddl_types.h"
#include "ir/deadline.h"

namespace hpn::frontend::pddl {
namespace {

using ast::ExprPtr;

// At most this many instances of an action's `forall` effects.
constexpr size_t kMaxEffectInstances = 20000;
// At most this many ground rules of derived predicates.
constexpr size_t kMaxAxioms = 200000;
// At most this many effect clauses in all the operators of a domain.
constexpr size_t kMaxEffectClauses = 2000000;
// An action of more effects is one operator, not one per effect (emit_wide).
constexpr size_t kWideEffects = 64;

class Translator {
 public:
  Translator(const Domain& d, const Problem* p, DiagEngine& diags,
             std::chrono::steady_clock::time_point deadline)
      : d_(d),
        diags_(diags),
        deadline_(deadline),
        types_(d, value_names(d, p), &diags),
        pred_index_(predicate_index(d)),
        static_(static_predicates(d, pred_index_)) {
    for (size_t i = 0; i < d.functions.size(); ++i) func_index_[d.functions[i].name] = i;
    for (const auto& c : d.constants) objects_.emplace(c.name, c.type);
    if (p) {
      has_problem_ = true;
      for (const auto& o : p->objects) objects_.emplace(o.name, o.type);
      for (const auto& a : p->init) {
        if (out_of_time("translating the PDDL problem's init", true)) break;
        init_.insert(ground_text(a));
      }
    }
  }

  static std::set<std::string> value_names(const Domain& d, const Problem* p) {
    std::set<std::string> out;
    for (const auto& c : d.constants) out.insert(c.name);
    if (p) {
      for (const auto& o : p->objects) out.insert(o.name);
    }
    return out;
  }

  // The hpn type of a parameter's PDDL type; an unknown alternative of an
  // `either` is reported here (a plain unknown type by the lowering).
  ast::TypeExpr type_of(const std::string& type, ir::SourceLoc loc) {
    std::vector<std::string> alts = alternatives(type);
    if (alts.size() > 1) {
      for (const auto& a : alts) {
        if (!types_.known(a)) diags_.report(DiagKind::PddlUndefined, loc, {"type", a, ""});
      }
    }
    return named_type(types_.hpn_type(type), loc);
  }

  // objects(T), or objects(A) + objects(B) for (either A B).
  ExprPtr objects_expr(const std::string& type, ir::SourceLoc loc) const {
    ExprPtr out;
    for (const auto& a : alternatives(type)) {
      ExprPtr one = objects_of(types_.hpn_name(a), loc);
      if (!out) {
        out = std::move(one);
        continue;
      }
      auto plus = std::make_unique<ast::Expr>();
      plus->kind = ast::ExprKind::kBinary;
      plus->bin = ast::BinOp::kAdd;
      plus->loc = loc;
      plus->kids.push_back(std::move(out));
      plus->kids.push_back(std::move(one));
      out = std::move(plus);
    }
    return out;
  }

  // A predicate's atom (a function's, with `function`) whose variables are in `vars`.
  bool check_atom(const Atom& a, const std::map<std::string, std::string>* vars, bool function = false) {
    const auto& index = function ? func_index_ : pred_index_;
    const auto& decls = function ? d_.functions : d_.predicates;
    auto it = index.find(a.pred);
    if (it == index.end()) {
      std::vector<std::string> names;
      names.reserve(decls.size());
      for (const auto& p : decls) names.push_back(p.name);
      diags_.report(DiagKind::PddlUndefined, a.loc,
                    {function ? "function" : "predicate", a.pred, did_you_mean(a.pred, names)});
      return false;
    }
    const Predicate& p = decls[it->second];
    if (p.params.size() != a.args.size()) {
      diags_.report(DiagKind::PddlArity, a.loc,
                    {a.pred, std::to_string(p.params.size()), p.params.size() == 1 ? "" : "s",
                     std::to_string(a.args.size()), a.args.size() == 1 ? "was" : "were"});
      return false;
    }
    bool ok = true;
    for (const auto& t : a.args) {
      if (t.var && vars && !vars->count(t.name)) {
        diags_.report(DiagKind::PddlUndefined, t.loc, {"variable", t.name, ""});
        ok = false;
      }
    }
    return ok;
  }

  void domain(ast::Domain* out) {
    out->name = d_.name;
    out->name_loc = d_.name_loc;
    out->loc = d_.loc;
    out->types.push_back(ast::TypeDecl{d_.loc, "object", "", {}});
    for (const auto& [name, parent] : types_.tree()) {
      ir::SourceLoc loc;
      for (const auto& t : d_.types) {
        if (t.name == name && !loc.valid) loc = t.loc;
        if (t.type.rfind("(either", 0) == 0)
          diags_.report(DiagKind::PddlUnsupported, t.where_type(), {"an 'either' type as a type's parent"});
      }
      out->types.push_back(ast::TypeDecl{loc, types_.hpn_name(name), types_.hpn_name(parent), loc});
    }
    std::set<std::string> derived;
    for (const auto& r : d_.derived) {
      derived.insert(r.head.pred);
      std::map<std::string, std::string> vars;
      for (const auto& p : r.params) vars[p.name] = p.type;
      if (check_atom(r.head, &vars)) check_formula(r.body, vars);
    }
    for (const auto& p : d_.predicates) {
      ast::FluentDecl f = fluent_of(p);
      f.value = named_type("bool", p.loc);
      f.derived = derived.count(p.name) > 0;
      out->fluents.push_back(std::move(f));
    }
    for (const auto& fn : d_.functions) out->fluents.push_back(function(fn));
    for (const auto& a : d_.actions) {
      if (out_of_time("translating the PDDL domain's actions")) break;
      action(a, out);
    }
    // The strata, with or without a problem (the lifted rules' included).
    strata_ok_ = strata(&strata_);
    for (const auto& p : lifted_preds_) {
      ast::FluentDecl f = fluent_of(p);
      f.value = named_type("bool", p.loc);
      f.derived = true;
      out->fluents.push_back(std::move(f));
    }
    if (uses_eq_) {
      ast::FluentDecl f;
      f.loc = d_.loc;
      f.name = "_eq";
      for (const char* n : {"a", "b"})
        f.params.push_back(ast::ParamDecl{d_.loc, n, named_type("object", d_.loc)});
      f.value = named_type("bool", d_.loc);
      out->fluents.push_back(std::move(f));
    }
  }

  // The fluent of a predicate or function, its value type still to set.
  ast::FluentDecl fluent_of(const Predicate& p) {
    ast::FluentDecl f;
    f.loc = p.loc;
    f.name = p.name;
    std::set<std::string> used;
    for (const auto& a : p.params) {
      std::string n = a.name;  // (in ?obj ?obj) is sloppy but common: number the repeats
      for (int k = 2; !used.insert(n).second; ++k) n = a.name + "_" + std::to_string(k);
      f.params.push_back(ast::ParamDecl{a.loc, n, type_of(a.type, a.where_type())});
    }
    return f;
  }

  // A numeric function of the objects: a stored fluent `f(args): real?`,
  // `nothing` where the problem gives it no value.
  ast::FluentDecl function(const Predicate& fn) {
    ast::FluentDecl f = fluent_of(fn);
    f.value.kind = ast::TypeExpr::kOptional;
    f.value.loc = fn.loc;
    f.value.elem = std::make_unique<ast::TypeExpr>(named_type("real", fn.loc));
    return f;
  }

  // The operator's cost: the action's constant part plus each function term,
  // bound by `exists _costK in { _costKv for f(args) = _costKv in start }`
  // (one candidate: the function's value; none where it has no value, which
  // makes the instance inapplicable).
  void cost(const Action& a, ast::OperatorDecl* o) {
    auto sum = std::make_unique<ast::Expr>();
    sum->kind = ast::ExprKind::kReal;
    sum->rval = a.cost;
    sum->loc = a.loc;
    int k = 0;
    for (const auto& t : a.cost_terms) {
      std::string var = "_cost" + std::to_string(++k);
      auto e = std::make_unique<ast::Expr>();
      e->kind = ast::ExprKind::kCompr;
      e->loc = t.loc;
      e->name = t.pred;
      e->name_loc = t.loc;
      e->from_start = true;
      e->elem = name_expr(var + "v", t.loc);
      e->pattern_value = name_expr(var + "v", t.loc);
      for (const auto& arg : t.args) e->pattern_args.push_back(name_expr(arg.name, arg.loc));
      ast::Clause c;
      c.kind = ast::ClauseKind::kExists;
      c.loc = t.loc;
      c.var = var;
      c.var_loc = t.loc;
      c.expr = std::move(e);
      o->clauses.push_back(std::move(c));
      if (k == 1 && a.cost == 0) {
        sum = name_expr(var, t.loc);
        continue;
      }
      auto plus = std::make_unique<ast::Expr>();
      plus->kind = ast::ExprKind::kBinary;
      plus->bin = ast::BinOp::kAdd;
      plus->loc = t.loc;
      plus->kids.push_back(std::move(sum));
      plus->kids.push_back(name_expr(var, t.loc));
      sum = std::move(plus);
    }
    ast::Clause c;
    c.kind = ast::ClauseKind::kCost;
    c.loc = a.loc;
    c.expr = std::move(sum);
    o->clauses.push_back(std::move(c));
  }

  // A fresh derived predicate of a lifted condition (a PDDL name starts with a letter).
  static bool lifted(const std::string& pred) { return pred.rfind("_cond", 0) == 0; }

  bool is_static(const std::string& pred) const {
    auto it = pred_index_.find(pred);
    return it != pred_index_.end() && static_[it->second];
  }

  ExpansionContext expansion() const {
    ExpansionContext x;
    x.types = &types_;
    x.is_static = [this](const std::string& pred) { return is_static(pred); };
    x.objects = &objects_;
    x.init = has_problem_ ? &init_ : nullptr;
    return x;
  }

  // The atoms of a condition, with its variables (and its quantifiers') in `vars`.
  bool check_formula(const Formula& f, std::map<std::string, std::string> vars) {
    if (f.kind == Formula::kLit) {
      if (!f.lit.equality) return check_atom(f.lit.atom, &vars);
      bool ok = true;
      for (const auto& t : f.lit.atom.args) {
        if (t.var && !vars.count(t.name)) {
          diags_.report(DiagKind::PddlUndefined, t.loc, {"variable", t.name, ""});
          ok = false;
        }
      }
      return ok;
    }
    for (const auto& v : f.vars) vars[v.name] = v.type;
    bool ok = true;
    for (const auto& k : f.kids) ok = check_formula(k, vars) && ok;
    return ok;
  }

  // The domain's derived rules, then those of lifted conditions.
  std::vector<const DerivedRule*> all_rules() const {
    std::vector<const DerivedRule*> out;
    for (const auto& r : d_.derived) out.push_back(&r);
    for (const auto& r : lifted_rules_) out.push_back(&r);
    return out;
  }

  // Each derived predicate's stratum: at least that of every derived
  // predicate its rules use, and above that of every one they negate.
  // False (reported) when no such numbering exists.
  bool strata(std::map<std::string, uint32_t>* out) {
    struct Use {
      std::string head, used;
      bool negated;
      ir::SourceLoc loc;
    };
    std::vector<Use> uses;
    std::set<std::string> derived;
    for (const DerivedRule* r : all_rules()) derived.insert(r->head.pred);
    std::function<void(const Formula&, const std::string&, bool)> walk =
        [&](const Formula& f, const std::string& head, bool neg) {
          if (f.kind == Formula::kLit) {
            if (!f.lit.equality && derived.count(f.lit.atom.pred))
              uses.push_back({head, f.lit.atom.pred, neg != f.lit.negated, f.lit.atom.loc});
            return;
          }
          for (size_t i = 0; i < f.kids.size(); ++i) {
            bool flip = f.kind == Formula::kNot || (f.kind == Formula::kImply && i == 0);
            walk(f.kids[i], head, neg != flip);
          }
        };
    for (const DerivedRule* r : all_rules()) walk(r->body, r->head.pred, false);
    for (const auto& p : derived) (*out)[p] = 0;
    for (size_t round = 0; round <= derived.size(); ++round) {
      bool changed = false;
      for (const auto& u : uses) {
        uint32_t need = (*out)[u.used] + (u.negated ? 1 : 0);
        if ((*out)[u.head] < need) {
          (*out)[u.head] = need;
          changed = true;
        }
      }
      if (!changed) return true;
    }
    for (const auto& u : uses) {
      if (u.negated && (*out)[u.head] <= (*out)[u.used]) {
        diags_.report(DiagKind::PddlUnsupported, u.loc,
                      {"a derived predicate that depends on its own negation"});
        return false;
      }
    }
    diags_.report(DiagKind::PddlUnsupported, all_rules()[0]->loc,
                  {"derived predicates that are not stratified"});
    return false;
  }

  // The ground rules of the derived predicates: each rule for each value of
  // its parameters, its condition in disjunctive normal form with every
  // quantifier expanded, one rule per disjunct.
  void axioms(ast::Problem* out) {
    if (all_rules().empty() || !strata_ok_) return;
    const std::map<std::string, uint32_t>& stratum = strata_;
    for (const DerivedRule* rule : all_rules()) {
      const DerivedRule& r = *rule;
      auto known = pred_index_.find(r.head.pred);
      const Predicate* decl = known == pred_index_.end() ? nullptr : &d_.predicates[known->second];
      if (!lifted(r.head.pred) && (!decl || decl->params.size() != r.params.size()))
        continue;  // reported by domain()
      std::vector<std::map<std::string, Term>> bindings{{}};
      for (size_t i = 0; i < r.params.size(); ++i) {
        const TypedName& v = r.params[i];
        // An untyped parameter has the predicate's type there.
        const std::string& type = v.type == "object" && decl ? decl->params[i].type : v.type;
        std::vector<std::map<std::string, Term>> next;
        for (const auto& b : bindings) {
          for (const auto& o : objects_of_type(type)) {
            auto nb = b;
            nb[v.name] = Term{o, false, v.loc};
            next.push_back(std::move(nb));
          }
        }
        bindings = std::move(next);
      }
      for (const auto& b : bindings) {
        if (out_of_time("grounding the derived predicates' rules")) return;
        Formula body = r.body;
        substitute(&body, b);
        Atom head = r.head;
        for (auto& t : head.args) t = b.at(t.name);
        ExpansionContext x = expansion();
        x.ground_quantifiers = true;
        std::vector<Conjunct> dnf;
        if (!disjunctive_form(body, x, &dnf) || out->axioms.size() + dnf.size() > kMaxAxioms) {
          diags_.report(DiagKind::PddlUnsupported, r.loc,
                        {"a derived predicate of more than " + std::to_string(kMaxConjuncts) +
                         " disjuncts, or more than " + std::to_string(kMaxAxioms) + " ground rules in all"});
          return;
        }
        for (const auto& c : dnf) {
          ast::Axiom a;
          a.loc = r.loc;
          a.head = to_literal(head, false);
          for (const auto& l : c.lits) a.body.push_back(to_literal(l.atom, l.negated));
          a.stratum = stratum.at(r.head.pred);
          out->axioms.push_back(std::move(a));
        }
      }
    }
    std::stable_sort(out->axioms.begin(), out->axioms.end(),
                     [](const ast::Axiom& a, const ast::Axiom& b) { return a.stratum < b.stratum; });
  }

  // ---- Conditions too large for their disjunctive normal form, as Fast
  // Downward's translator takes them: each disjunction, `forall` and
  // `exists` under a conjunction becomes an atom of a fresh derived
  // predicate over the variables it uses, so the condition is one
  // conjunction and each rule's condition is small (a `forall`'s rule is the
  // conjunction of its instances, each disjunction in them an atom again).

  // The variables of `f` that it does not bind itself, in order of use.
  static void free_vars(const Formula& f, std::set<std::string> bound, std::vector<std::string>* out) {
    for (const auto& t : f.lit.atom.args) {
      if (f.kind == Formula::kLit && t.var && !bound.count(t.name) &&
          std::find(out->begin(), out->end(), t.name) == out->end())
        out->push_back(t.name);
    }
    for (const auto& v : f.vars) bound.insert(v.name);
    for (const auto& k : f.kids) free_vars(k, bound, out);
  }

  // A fresh derived predicate over f's free variables, with `body` its rule:
  // its atom.
  Literal lifted_atom(const Formula& f, Formula body, const std::map<std::string, std::string>& vars) {
    std::vector<std::string> free;
    free_vars(f, {}, &free);
    Predicate p;
    p.name = "_cond" + std::to_string(lifted_preds_.size() + 1);
    p.loc = f.loc;
    DerivedRule r;
    r.loc = f.loc;
    r.head.pred = p.name;
    r.head.loc = f.loc;
    for (const auto& v : free) {
      auto it = vars.find(v);
      TypedName t{v, it == vars.end() ? "object" : it->second, f.loc, {}};
      p.params.push_back(t);
      r.params.push_back(t);
      r.head.args.push_back(Term{v, true, f.loc});
    }
    r.body = std::move(body);
    lifted_preds_.push_back(p);
    lifted_rules_.push_back(std::move(r));
    Literal l;
    l.atom = lifted_rules_.back().head;
    return l;
  }

  // An NNF condition as a conjunction of literals, some of fresh derived predicates.
  Formula lift_conjunction(const Formula& f, const std::map<std::string, std::string>& vars) {
    Formula out;
    out.kind = Formula::kAnd;
    out.loc = f.loc;
    if (f.kind != Formula::kAnd) {
      out.kids.push_back(lift_part(f, vars));
      return out;
    }
    for (const auto& k : f.kids) out.kids.push_back(lift_part(k, vars));
    return out;
  }

  Formula lift_part(const Formula& f, const std::map<std::string, std::string>& vars) {
    if (f.kind == Formula::kLit) return f;
    if (f.kind == Formula::kAnd) return lift_conjunction(f, vars);
    Formula body;
    body.loc = f.loc;
    Formula atom;
    atom.kind = Formula::kLit;
    atom.loc = f.loc;
    auto inner = vars;
    for (const auto& v : f.vars) inner[v.name] = v.type;
    if (f.kind == Formula::kOr) {
      body.kind = Formula::kOr;
      for (const auto& k : f.kids) body.kids.push_back(lift_conjunction(k, vars));
      atom.lit = lifted_atom(f, std::move(body), vars);
    } else if (f.kind == Formula::kExists) {
      body.kind = Formula::kExists;
      body.vars = f.vars;
      body.kids.push_back(lift_conjunction(f.kids[0], inner));
      atom.lit = lifted_atom(f, std::move(body), vars);
    } else {  // kForall: its instances' conjunction, each lifted to one atom (an `or` is)
      body.kind = Formula::kForall;
      body.vars = f.vars;
      body.kids.push_back(lift_conjunction(f.kids[0], inner));
      atom.lit = lifted_atom(f, std::move(body), vars);
    }
    return atom;
  }

  // The disjunctive normal form of a condition, lifted into derived
  // predicates when it has more than kMaxConjuncts disjuncts.
  bool condition_form(const Formula& f, const std::map<std::string, std::string>& vars, ExpansionContext& x,
                      std::vector<Conjunct>* dnf) {
    if (disjunctive_form(f, x, dnf)) return true;
    Formula lifted = lift_conjunction(negation_normal_form(f), vars);
    return disjunctive_form(lifted, x, dnf);
  }

  // An effect literal that happens when its condition (literals) holds.
  struct WhenEffect {
    std::vector<Literal> when;
    Literal eff;
  };
  using WhenEffects = std::vector<WhenEffect>;

  // The objects of a type (with `either`), sorted by name.
  std::vector<std::string> objects_of_type(const std::string& type) const {
    std::vector<std::string> out;
    for (const auto& [name, t] : objects_) {
      if (types_.is_a(t, type)) out.push_back(name);
    }
    return out;
  }

  // An action's effects under `forall` and `when`, grounded in their forall
  // variables over the objects and with each condition in disjunctive normal
  // form (a disjunct each); one whose condition always holds joins the
  // unconditional effects. False (reported) beyond the limits.
  bool expand_effects(const Action& a, std::vector<Literal>* plain, WhenEffects* out) {
    std::set<std::string> seen;
    for (const auto& l : *plain) seen.insert((l.negated ? "-" : "+") + ground_text(l.atom));
    size_t made = 0;
    for (const auto& ce : a.cond_eff) {
      // Checked as written: an instance dropped below is no excuse.
      std::map<std::string, std::string> scope;
      for (const auto& p : a.params) scope[p.name] = p.type;
      for (const auto& v : ce.vars) scope[v.name] = v.type;
      bool ok = check_atom(ce.eff.atom, &scope);
      for (const auto& w : ce.when) ok = check_formula(w, scope) && ok;
      if (!ok) return false;
      std::vector<std::map<std::string, Term>> bindings{{}};
      for (const auto& v : ce.vars) {
        std::vector<std::map<std::string, Term>> next;
        for (const auto& b : bindings) {
          for (const auto& o : objects_of_type(v.type)) {
            auto nb = b;
            nb[v.name] = Term{o, false, v.loc};
            next.push_back(std::move(nb));
          }
        }
        bindings = std::move(next);
      }
      made += bindings.size();
      if (made > kMaxEffectInstances) {
        diags_.report(DiagKind::PddlUnsupported, ce.eff.atom.loc,
                      {"effects with more than " + std::to_string(kMaxEffectInstances) + " instances"});
        return false;
      }
      for (const auto& b : bindings) {
        Literal eff = ce.eff;
        for (auto& t : eff.atom.args) {
          auto it = b.find(t.name);
          if (t.var && it != b.end()) t = Term{it->second.name, false, t.loc};
        }
        Formula cond;
        cond.kind = Formula::kAnd;
        cond.loc = ce.eff.atom.loc;
        cond.kids = ce.when;
        substitute(&cond, b);
        ExpansionContext x = expansion();
        x.ground_quantifiers = true;
        std::vector<Conjunct> dnf;
        std::map<std::string, std::string> vars;
        for (const auto& p : a.params) vars[p.name] = p.type;
        if (!condition_form(cond, vars, x, &dnf)) {
          diags_.report(
              DiagKind::PddlUnsupported, ce.when.empty() ? ce.eff.atom.loc : ce.when[0].loc,
              {"a condition of an effect of more than " + std::to_string(kMaxConjuncts) + " disjuncts"});
          return false;
        }
        for (auto& c : dnf) {
          // An equality in a condition is an atom of the static `_eq`, which
          // holds of each object with itself (a PDDL name starts with a
          // letter: `_eq` is no domain's).
          for (auto& l : c.lits) {
            if (!l.equality) continue;
            l.equality = false;
            l.atom.pred = "_eq";
            uses_eq_ = true;
          }
          if (c.lits.empty()) {
            if (seen.insert((eff.negated ? "-" : "+") + ground_text(eff.atom)).second) plain->push_back(eff);
          } else {
            out->push_back(WhenEffect{std::move(c.lits), eff});
          }
        }
      }
    }
    return true;
  }

  // An action; one whose precondition is more than a conjunction of
  // literals as one action per conjunct of its disjunctive normal form.
  void action(const Action& a, ast::Domain* out) {
    WhenEffects when;
    Action with = a;
    if (!a.cond_eff.empty() && !expand_effects(a, &with.eff, &when)) return;
    if (!a.adl) return emit(with, a.name, when, out);
    ExpansionContext x = expansion();
    std::map<std::string, std::string> vars;
    for (const auto& p : a.params) {
      x.taken.insert(p.name);
      vars[p.name] = p.type;
    }
    std::vector<Conjunct> dnf;
    if (!condition_form(a.precondition, vars, x, &dnf)) {
      diags_.report(DiagKind::PddlUnsupported, a.precondition.loc,
                    {"a precondition of more than " + std::to_string(kMaxConjuncts) + " disjuncts"});
      return;
    }
    for (size_t v = 0; v < dnf.size(); ++v) {
      Action b = with;
      b.pre = std::move(dnf[v].lits);
      b.locals = std::move(dnf[v].locals);
      b.foralls = std::move(dnf[v].foralls);
      emit(b, dnf.size() > 1 ? a.name + "/or" + std::to_string(v + 1) : a.name, when, out);
    }
  }

  // A precondition or effect clause of a literal.
  static ast::Clause literal_clause(ast::ClauseKind kind, const Literal& l) {
    ast::Clause c;
    c.kind = kind;
    c.loc = l.atom.loc;
    c.lit = to_literal(l.atom, l.negated);
    return c;
  }

  // The operators of one action (of one conjunct of its precondition): one
  // per effect, the unconditional ones first.
  void emit(const Action& a, const std::string& base, const WhenEffects& when, ast::Domain* out) {
    std::map<std::string, std::string> vars;
    for (const auto& p : a.params) vars[p.name] = p.type;
    for (const auto& p : a.locals) vars[p.name] = p.type;
    bool ok = true;
    for (const auto& f : a.foralls) {
      auto with = vars;
      with[f.var.name] = f.var.type;
      if (f.guarded) ok = check_atom(f.guard, &with) && ok;
      ok = check_atom(f.body.atom, &with) && ok;
    }
    for (const auto& l : a.pre) {
      if (l.equality) {
        for (const auto& t : l.atom.args) {
          if (t.var && !vars.count(t.name)) {
            diags_.report(DiagKind::PddlUndefined, t.loc, {"variable", t.name, ""});
            ok = false;
          }
        }
      } else if (!lifted(l.atom.pred)) {
        ok = check_atom(l.atom, &vars) && ok;
      }
    }
    for (const auto& l : a.eff) ok = (a.definitional || check_atom(l.atom, &vars)) && ok;
    for (const auto& w : when) {
      ok = check_atom(w.eff.atom, &vars) && ok;
      for (const auto& l : w.when)
        ok = (l.atom.pred == "_eq" || lifted(l.atom.pred) || check_atom(l.atom, &vars)) && ok;
    }
    for (const auto& t : a.cost_terms) ok = check_atom(t, &vars, true) && ok;
    if (!ok) return;
    const size_t n = a.eff.size() + when.size();
    if (n > kWideEffects) return emit_wide(a, base, when, out);
    // One operator per effect, the others its side effects: n^2 clauses.
    effect_clauses_ += n * n;
    if (effect_clauses_ > kMaxEffectClauses) {
      if (!too_many_effects_)
        diags_.report(DiagKind::PddlUnsupported, a.loc,
                      {"action '" + a.name + "' with its " + std::to_string(n) +
                       " effects (hpn writes one operator per effect, with the others as its side effects; " +
                       "at most " + std::to_string(kMaxEffectClauses) + " such clauses in a domain)"});
      too_many_effects_ = true;
      return;
    }
    for (size_t e = 0; e < n; ++e) {
      out->operators.push_back(
          effect_operator(a, n > 1 ? base + "/" + std::to_string(e + 1) : base, when, e));
    }
  }

  // An action of more than kWideEffects effects (rubiks-cube's 2,016, under
  // `forall` and `when`) as one operator: its target an add (an
  // unconditional one if there is one), every other effect a side effect,
  // marked `wide` so that grounding finds it for any of its effects; an
  // instance where the target's static condition fails stands for the
  // others (Instantiator::walk). Regression finds it for its target only, so
  // its "no plan" is decided forward.
  void emit_wide(const Action& a, const std::string& base, const WhenEffects& when, ast::Domain* out) {
    size_t pick = SIZE_MAX;
    for (size_t e = 0; e < a.eff.size() && pick == SIZE_MAX; ++e) {
      if (!a.eff[e].negated) pick = e;
    }
    for (size_t w = 0; w < when.size() && pick == SIZE_MAX; ++w) {
      if (!when[w].eff.negated) pick = a.eff.size() + w;
    }
    if (pick == SIZE_MAX) {
      diags_.report(
          DiagKind::PddlUnsupported, a.loc,
          {"action '" + a.name + "' with its " + std::to_string(a.eff.size() + when.size()) +
           " effects, none of them an add (hpn writes an action of more than " +
           std::to_string(kWideEffects) + " effects as one operator that achieves one of its adds)"});
      return;
    }
    ast::OperatorDecl o = effect_operator(a, base, when, pick);
    o.wide = true;
    out->operators.push_back(std::move(o));
  }

  // The operator of effect `e` of an action (a.eff, then `when`), its other
  // effects its side effects.
  ast::OperatorDecl effect_operator(const Action& a, const std::string& name, const WhenEffects& when,
                                    size_t e) {
    std::map<std::string, std::string> vars;
    for (const auto& p : a.params) vars[p.name] = p.type;
    for (const auto& p : a.locals) vars[p.name] = p.type;
    const size_t n = a.eff.size() + when.size();
    const bool conditional = e >= a.eff.size();
    const Literal& target = conditional ? when[e - a.eff.size()].eff : a.eff[e];
    ast::OperatorDecl o;
    o.loc = a.loc;
    o.name = name;
    o.name_loc = a.loc;
    std::set<std::string> bound;
    for (const auto& t : target.atom.args) {
      if (t.var && bound.insert(t.name).second) {
        o.params.push_back(ast::ParamDecl{t.loc, t.name, type_of(vars[t.name], t.loc)});
      }
    }
    o.target = to_literal(target.atom, target.negated);
    bind_rest(a, &bound, &o);
    for (const auto& l : a.pre) {
      if (!l.equality) o.clauses.push_back(literal_clause(ast::ClauseKind::kPre, l));
    }
    for (const auto& f : a.foralls) o.clauses.push_back(forall_pre(f));
    if (conditional) {
      for (const auto& l : when[e - a.eff.size()].when) {
        o.clauses.push_back(literal_clause(ast::ClauseKind::kPre, l));
        o.clauses.back().when_target = true;
      }
    }
    for (size_t j = 0; j < n; ++j) {
      if (j == e) continue;
      if (j < a.eff.size()) {
        o.clauses.push_back(literal_clause(ast::ClauseKind::kEffect, a.eff[j]));
        continue;
      }
      const WhenEffect& w = when[j - a.eff.size()];
      o.clauses.push_back(literal_clause(ast::ClauseKind::kEffect, w.eff));
      for (const auto& l : w.when) o.clauses.back().when.push_back(to_literal(l.atom, l.negated));
    }
    ast::Clause prim;
    prim.kind = ast::ClauseKind::kPrim;
    prim.loc = a.loc;
    prim.prim = a.definitional ? "" : a.name;
    prim.prim_loc = a.loc;
    for (const auto& p : a.params) prim.args.push_back(name_expr(p.name, p.loc));
    o.clauses.push_back(std::move(prim));
    if (d_.action_costs || a.definitional) cost(a, &o);
    return o;
  }

  // { ?x for S(args) in start }: the values of `var` among a static predicate's atoms.
  static ExprPtr atoms_of(const Atom& filter, const std::string& var, ir::SourceLoc loc) {
    auto e = std::make_unique<ast::Expr>();
    e->kind = ast::ExprKind::kCompr;
    e->loc = filter.loc;
    e->name = filter.pred;
    e->name_loc = filter.loc;
    e->from_start = true;
    e->elem = name_expr(var, loc);
    for (const auto& t : filter.args) e->pattern_args.push_back(name_expr(t.name, t.loc));
    return e;
  }

  // The values of a variable of type `type` among a static filter's atoms,
  // kept to the type where the predicate's position is wider.
  ExprPtr filtered(const Atom& filter, const TypedName& p) {
    const Predicate& sp = d_.predicates[pred_index_.at(filter.pred)];
    std::string ptype;
    for (size_t i = 0; i < filter.args.size(); ++i) {
      if (filter.args[i].name == p.name) ptype = sp.params[i].type;
    }
    if (ptype != p.type && p.type != "object") {
      return minus(objects_expr(p.type, p.loc),
                   minus(objects_expr(p.type, p.loc), atoms_of(filter, p.name, p.loc)));
    }
    return atoms_of(filter, p.name, p.loc);
  }

  // pre: forall X in SET. L
  ast::Clause forall_pre(const ForallLiteral& f) {
    ast::Clause c;
    c.kind = ast::ClauseKind::kPre;
    c.loc = f.body.atom.loc;
    c.forall = true;
    c.var = f.var.name;
    c.var_loc = f.var.loc;
    c.expr = f.guarded ? filtered(f.guard, f.var) : objects_expr(f.var.type, f.var.loc);
    c.lit = to_literal(f.body.atom, f.body.negated);
    return c;
  }

  // A parameter of an `either` type that the target binds with the
  // alternatives' common type keeps to their objects:
  // exists _typeN in {?p} - ({?p} - (objects(A) + objects(B))).
  ExprPtr singleton(const TypedName& p) const {
    std::vector<ExprPtr> one;
    one.push_back(name_expr(p.name, p.loc));
    return set_of(std::move(one), p.loc);
  }
  ast::Clause either_filter(const TypedName& p, int n) const {
    ast::Clause c;
    c.kind = ast::ClauseKind::kExists;
    c.loc = p.loc;
    c.var = "_type" + std::to_string(n);
    c.var_loc = p.loc;
    c.expr = minus(singleton(p), minus(singleton(p), objects_expr(p.type, p.loc)));
    return c;
  }

  // Parameters the target leaves free: over a static predicate's atoms in the
  // start state when a precondition allows, else over their type; then the
  // equality filters.
  void bind_rest(const Action& a, std::set<std::string>* bound, ast::OperatorDecl* o) {
    std::vector<const TypedName*> rest;
    int n = 0;
    for (const auto& p : a.locals) rest.push_back(&p);
    for (const auto& p : a.params) {
      if (!bound->count(p.name)) {
        rest.push_back(&p);
      } else if (alternatives(p.type).size() > 1) {
        o->clauses.push_back(either_filter(p, ++n));
      }
    }
    while (!rest.empty()) {
      size_t pick = 0;
      const Atom* filter = nullptr;
      for (size_t r = 0; r < rest.size() && !filter; ++r) {
        for (const auto& l : a.pre) {
          if (l.negated || l.equality || !is_static(l.atom.pred)) continue;
          // The parameter once (a pattern binds it once), every other
          // variable bound already.
          int has = 0;
          bool others_bound = true;
          for (const auto& t : l.atom.args) {
            if (t.name == rest[r]->name)
              ++has;
            else if (t.var && !bound->count(t.name))
              others_bound = false;
          }
          if (has == 1 && others_bound) {
            pick = r;
            filter = &l.atom;
            break;
          }
        }
      }
      const TypedName& p = *rest[pick];
      ast::Clause c;
      c.kind = ast::ClauseKind::kExists;
      c.loc = p.loc;
      c.var = p.name;
      c.var_loc = p.loc;
      if (filter) {
        c.expr = filtered(*filter, p);
      } else {
        c.expr = objects_expr(p.type, p.loc);
      }
      o->clauses.push_back(std::move(c));
      bound->insert(p.name);
      rest.erase(rest.begin() + static_cast<long>(pick));
    }
    n = 0;
    for (const auto& l : a.pre) {
      if (!l.equality) continue;
      // (not (= x y)): {x} - {y} has one element exactly when they differ;
      // (= x y): {x} - ({x} - {y}) has one exactly when they are equal.
      auto one = [&](const Term& t) {
        std::vector<ExprPtr> v;
        v.push_back(name_expr(t.name, t.loc));
        return set_of(std::move(v), t.loc);
      };
      const Term& x = l.atom.args[0];
      const Term& y = l.atom.args[1];
      ast::Clause c;
      c.kind = ast::ClauseKind::kExists;
      c.loc = l.atom.loc;
      c.var = "_eq" + std::to_string(++n);
      c.var_loc = l.atom.loc;
      c.expr = l.negated ? minus(one(x), one(y)) : minus(one(x), minus(one(x), one(y)));
      o->clauses.push_back(std::move(c));
    }
  }

  void problem(const Problem& p, ast::Domain* out_domain, ast::Problem* out) {
    out->loc = p.loc;
    out->name = p.name;
    out->name_loc = p.name_loc;
    out->domain = p.domain;
    out->domain_loc = p.domain_loc;
    std::set<std::string> seen;
    auto add_object = [&](const TypedName& o) {
      if (!seen.insert(o.name).second) return;
      ast::ObjectDecl d;
      d.loc = o.loc;
      d.names.emplace_back(o.name, o.loc);
      if (alternatives(o.type).size() > 1)
        diags_.report(DiagKind::PddlUnsupported, o.where_type(), {"an 'either' type of an object"});
      d.type = named_type(types_.hpn_name(o.type), o.where_type());
      out->objects.push_back(std::move(d));
    };
    for (const auto& c : d_.constants) add_object(c);
    for (const auto& o : p.objects) add_object(o);
    for (const auto& a : p.init) {
      if (out_of_time("translating the PDDL problem's init", true)) return;
      if (check_atom(a, nullptr)) out->init.push_back(to_literal(a, false));
    }
    if (uses_eq_) {
      for (const auto& [name, type] : objects_) {
        Atom same{"_eq", {Term{name, false, p.loc}, Term{name, false, p.loc}}, p.loc};
        out->init.push_back(to_literal(same, false));
      }
    }
    for (const auto& v : p.values) {
      if (!check_atom(v.atom, nullptr, true)) continue;
      ast::Literal l = to_literal(v.atom, false);
      l.value = std::make_unique<ast::Expr>();
      l.value->kind = ast::ExprKind::kReal;
      l.value->rval = v.value;
      l.value->loc = v.atom.loc;
      out->init.push_back(std::move(l));
    }
    axioms(out);
    bool equality = false;
    for (const auto& l : p.goal) equality = equality || l.equality;
    if (p.adl_goal || equality) return goal_action(p, out_domain, out);
    for (const auto& l : p.goal) {
      if (check_atom(l.atom, nullptr)) out->goal.push_back(to_literal(l.atom, l.negated));
    }
  }

  // A goal that is more than a conjunction of literals, as Fast Downward's
  // translator takes it: a definitional action (prim none, cost 0) whose
  // precondition is the goal achieves `_goal()`, and `_goal()` is the goal.
  // (A PDDL name starts with a letter: `_goal` is no domain's.)
  void goal_action(const Problem& p, ast::Domain* out_domain, ast::Problem* out) {
    Action g;
    g.name = "_goal";
    g.loc = p.loc;
    g.precondition = p.goal_formula;
    g.adl = true;
    g.definitional = true;
    Literal reached;
    reached.atom.pred = "_goal";
    reached.atom.loc = p.loc;
    g.eff = {reached};
    ast::FluentDecl f;
    f.loc = p.loc;
    f.name = "_goal";
    f.value = named_type("bool", p.loc);
    out_domain->fluents.push_back(std::move(f));
    action(g, out_domain);
    out->goal.push_back(to_literal(reached.atom, false));
  }

  // Past the deadline: reported once (E0811), and the translation stops.
  // `often`: in a loop over small items, where the clock is read now and then.
  bool out_of_time(const char* what, bool often = false) {
    if (!out_of_time_ && (often ? deadline_.passed() : deadline_.passed_now())) {
      diags_.report_limit(deadline_, what);
      out_of_time_ = true;
    }
    return out_of_time_;
  }

 private:
  const Domain& d_;
  DiagEngine& diags_;
  ir::Deadline deadline_;
  TypeTable types_;
  std::map<std::string, std::string> objects_;  // constants and the problem's objects, with their types
  std::set<std::string> init_;                  // the problem's initial atoms, "(p a b)"
  bool has_problem_ = false;
  size_t effect_clauses_ = 0;  // written so far, against kMaxEffectClauses
  bool out_of_time_ = false;
  bool too_many_effects_ = false;
  bool uses_eq_ = false;
  std::vector<Predicate> lifted_preds_;  // fresh derived predicates of conditions too large (`_condN`)
  std::vector<DerivedRule> lifted_rules_;
  std::map<std::string, uint32_t> strata_;  // of every derived predicate, by domain()
  bool strata_ok_ = false;                  // a condition of an effect has an equality: `_eq` is declared
  std::map<std::string, size_t> pred_index_;
  std::vector<bool> static_;
  std::map<std::string, size_t> func_index_;
};

}  // namespace

void translate(const Domain& d, const Problem* p, ast::Domain* out_domain, ast::Problem* out_problem,
               DiagEngine& diags, std::chrono::steady_clock::time_point deadline) {
  Translator t(d, p, diags, deadline);
  t.domain(out_domain);
  if (t.out_of_time("translating the PDDL domain")) return;
  // An invariant is monotone by the actions and true at the start: without a
  // problem the second half cannot be checked, so a domain alone gets none.
  if (!p) return;
  Invariants inv(d);
  std::vector<Group> groups;
  for (auto& g : inv.monotone_groups()) {
    if (t.out_of_time("checking the invariants in the PDDL problem's init")) return;
    if (inv.holds_in(g, p->init)) groups.push_back(std::move(g));
  }
  t.problem(*p, out_domain, out_problem);
  if (t.out_of_time("translating the PDDL problem")) return;
  inv.conflicts(Invariants::maximal(groups), out_domain);
}

}  // namespace hpn::frontend::pddl
