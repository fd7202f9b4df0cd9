// Reading PDDL: an s-expression reader (iterative, so no input can overflow
// the stack; nesting deeper than 256 levels is a diagnostic) and the
// interpretation of domains and problems.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <memory>
#include <span>
#include <string_view>
#include <unordered_set>

#include "frontend/parser.h"
#include "frontend/pddl.h"
#include "frontend/pddl_types.h"
#include "ir/deadline.h"
#include "ir/symbols.h"

namespace hpn::frontend::pddl {
namespace {

// A node of the s-expression tree. Nodes, their children's arrays and their
// text live in the Tree that read them and are freed with it at once (a 9 MB
// problem is 3 million nodes: allocating and freeing each one took most of
// the reading, and freeing them ran past --timeout).
struct Node {
  bool list = false;
  std::string_view text;  // atom, lower case
  ir::SourceLoc loc;
  std::span<Node* const> kids;
};

class Tree {
 public:
  explicit Tree(const std::string& src) : lowered_(ir::ascii_lower(src)) {}
  Tree(const Tree&) = delete;
  Tree& operator=(const Tree&) = delete;

  Node* node() {
    if (nodes_.empty() || used_ == kNodeChunk) {
      nodes_.push_back(std::make_unique<Node[]>(kNodeChunk));
      used_ = 0;
    }
    return &nodes_.back()[used_++];
  }
  // A stable copy of [first, first + n), a list's children.
  std::span<Node* const> kids(Node* const* first, size_t n) {
    if (n == 0) return {};
    if (kids_.empty() || kid_room_ < n) {
      size_t size = std::max(kKidChunk, n);
      kids_.push_back(std::make_unique<Node*[]>(size));
      kid_next_ = kids_.back().get();
      kid_room_ = size;
    }
    Node** out = kid_next_;
    std::copy(first, first + n, out);
    kid_next_ += n;
    kid_room_ -= n;
    return {out, n};
  }
  std::string_view text(size_t offset, size_t length) const {
    return std::string_view(lowered_).substr(offset, length);
  }

 private:
  static constexpr size_t kNodeChunk = 4096;
  static constexpr size_t kKidChunk = 1 << 16;
  std::string lowered_;
  std::vector<std::unique_ptr<Node[]>> nodes_;
  size_t used_ = 0;
  std::vector<std::unique_ptr<Node*[]>> kids_;
  Node** kid_next_ = nullptr;
  size_t kid_room_ = 0;
};

struct Failed {};

// The largest cost or function value read: a plan of 10^8 steps of it, or a
// relaxed plan of as many facts, still sums to a finite double.
constexpr double kMaxCost = 1e300;

// The limit reached while reading `path`: E0811 or E0812, and the file is given up.
[[noreturn]] void out_of_time(DiagEngine& d, const ir::Deadline& limit, const std::string& path) {
  d.report_limit(limit, "reading " + path);
  throw Failed{};
}

class Reader {
 public:
  Reader(const SourceManager& sm, uint32_t file, DiagEngine& d, ir::Deadline* deadline, Tree* tree)
      : src_(sm.file(file).text),
        path_(sm.file(file).path),
        file_(file),
        d_(d),
        deadline_(*deadline),
        tree_(*tree) {}

  // The root: a list of the file's top-level expressions.
  const Node* read() {
    Node* root = tree_.node();
    root->list = true;
    std::vector<Node*> open{root};  // the lists not yet closed
    std::vector<size_t> first{0};   // where each one's children start in `kids`
    std::vector<Node*> kids;        // the open lists' children so far
    while (true) {
      skip();
      if (i_ >= src_.size()) break;
      if (deadline_.passed()) out_of_time(d_, deadline_, path_);
      char c = src_[i_];
      if (c == '(') {
        if (open.size() > static_cast<size_t>(kMaxNesting)) {
          d_.report(DiagKind::NestingTooDeep, loc(i_, 1));
          throw Failed{};
        }
        Node* n = tree_.node();
        n->list = true;
        n->loc = loc(i_, 1);
        kids.push_back(n);
        open.push_back(n);
        first.push_back(kids.size());
        ++i_;
      } else if (c == ')') {
        if (open.size() == 1) {
          d_.report(DiagKind::Expected, loc(i_, 1), {"'(' or end of file", "')'"});
          throw Failed{};
        }
        close(open.back(), &kids, first.back());
        open.pop_back();
        first.pop_back();
        ++i_;
      } else {
        size_t start = i_;
        // A '?' starts a variable wherever it stands, as Fast Downward's
        // reader takes it: `(aircraft?a)` is `(aircraft ?a)` (zenotravel).
        while (i_ < src_.size() && !std::isspace(static_cast<unsigned char>(src_[i_])) && src_[i_] != '(' &&
               src_[i_] != ')' && src_[i_] != ';' && (src_[i_] != '?' || i_ == start)) {
          auto u = static_cast<unsigned char>(src_[i_]);
          if (u < 0x21 || u >= 0x7f) {
            d_.report(u == 0 ? DiagKind::NotText : DiagKind::UnexpectedChar, loc(i_, 1),
                      {std::string(1, static_cast<char>(u))});
            throw Failed{};
          }
          ++i_;
        }
        Node* n = tree_.node();
        n->text = tree_.text(start, i_ - start);
        n->loc = loc(start, i_ - start);
        kids.push_back(n);
      }
    }
    if (open.size() > 1) {
      d_.report(DiagKind::Unclosed, open.back()->loc, {"("});
      throw Failed{};
    }
    root->kids = tree_.kids(kids.data(), kids.size());
    return root;
  }

 private:
  // At a list's ')': its children move from `kids` into the tree.
  void close(Node* n, std::vector<Node*>* kids, size_t from) {
    n->loc.length = static_cast<uint32_t>(i_ + 1 - n->loc.offset);
    n->kids = tree_.kids(kids->data() + from, kids->size() - from);
    kids->resize(from);
  }
  void skip() {
    while (i_ < src_.size()) {
      if (std::isspace(static_cast<unsigned char>(src_[i_])))
        ++i_;
      else if (src_[i_] == ';')
        while (i_ < src_.size() && src_[i_] != '\n') ++i_;
      else
        break;
    }
  }
  ir::SourceLoc loc(size_t off, size_t len) const {
    return ir::SourceLoc::make(file_, static_cast<uint32_t>(off),
                               static_cast<uint32_t>(std::max<size_t>(1, len)));
  }
  const std::string& src_;
  const std::string& path_;
  uint32_t file_;
  DiagEngine& d_;
  ir::Deadline& deadline_;
  Tree& tree_;
  size_t i_ = 0;
};

class Interpreter {
 public:
  Interpreter(DiagEngine& d, ir::Deadline* deadline, const std::string& path)
      : d_(d), deadline_(*deadline), path_(path) {}

  [[noreturn]] void expected(const Node& at, const std::string& what) {
    d_.report(DiagKind::Expected, at.loc, {what, at.list ? "a list" : "'" + std::string(at.text) + "'"});
    throw Failed{};
  }
  std::string word(const Node& n, const std::string& what) {
    if (n.list || n.text.empty()) expected(n, what);
    return std::string(n.text);
  }
  const Node& list(const Node& n, const std::string& what) {
    if (!n.list) expected(n, what);
    return n;
  }

  // (either a b ...), spelled as pddl_types.h says.
  std::string either(const Node& t) {
    if (t.kids.size() < 2 || t.kids[0]->list || t.kids[0]->text != "either")
      expected(t, "a type or (either TYPE ...)");
    std::vector<std::string> alts;
    for (size_t k = 1; k < t.kids.size(); ++k) alts.push_back(word(*t.kids[k], "a type"));
    return either_type(alts);
  }

  // "a b - t c - u d" -> typed names (untyped ones are objects).
  std::vector<TypedName> typed_list(const Node& n, size_t from, bool vars) {
    std::vector<TypedName> out;
    size_t pending = 0;
    for (size_t i = from; i < n.kids.size(); ++i) {
      if (deadline_.passed()) out_of_time(d_, deadline_, path_);  // 90,000 objects take 0.1 s
      const Node& k = *n.kids[i];
      if (!k.list && k.text == "-") {
        if (i + 1 >= n.kids.size()) expected(k, "a type after '-'");
        const Node& t = *n.kids[++i];
        std::string type = t.list ? either(t) : std::string(t.text);
        for (size_t j = out.size() - pending; j < out.size(); ++j) {
          out[j].type = type;
          out[j].type_loc = t.loc;
        }
        pending = 0;
        continue;
      }
      const std::string& w = word(k, vars ? "a variable" : "a name");
      if (vars && w[0] != '?') expected(k, "a variable (?name)");
      out.push_back(TypedName{w, "object", k.loc, {}});
      ++pending;
    }
    return out;
  }

  static bool is_total_cost(const Node& n) {
    return n.list && n.kids.size() == 1 && !n.kids[0]->list && n.kids[0]->text == "total-cost";
  }

  double number(const Node& n) {
    const std::string& w = word(n, "a non-negative number");
    char* end = nullptr;
    double v = std::strtod(w.c_str(), &end);
    if (!end || *end || !(v >= 0) || !std::isfinite(v)) expected(n, "a non-negative number");
    // Costs are summed in floating point: two of 1e308 would make an
    // infinite cost, which reads as unreachable.
    if (v > kMaxCost) {
      d_.report(DiagKind::BadNumber, n.loc, {"a cost above 1e300 (sums of costs must stay finite)"});
      throw Failed{};
    }
    return v;
  }

  // (:functions (f ?a - t) - number ...): every function but total-cost.
  void functions(const Node& sec, Domain* d) {
    for (size_t j = 1; j < sec.kids.size(); ++j) {
      const Node& k = *sec.kids[j];
      if (!k.list && k.text == "-") {
        if (j + 1 >= sec.kids.size()) expected(k, "a type after '-'");
        const Node& t = *sec.kids[++j];
        if (t.list || t.text != "number") {
          d_.report(DiagKind::PddlUnsupported, t.loc, {"a function of another type than number"});
          throw Failed{};
        }
        continue;
      }
      const Node& f = list(k, "(function ?args)");
      if (f.kids.empty()) expected(f, "a function name");
      const std::string& name = word(*f.kids[0], "a function name");
      if (name != "total-cost") d->functions.push_back(Predicate{name, typed_list(f, 1, true), f.loc});
    }
  }

  Term term(const Node& n) {
    const std::string& w = word(n, "a term");
    return Term{w, w[0] == '?', n.loc};
  }

  Atom atom(const Node& n) {
    const Node& l = list(n, "an atom");
    if (l.kids.empty()) expected(l, "a predicate");
    Atom a;
    a.pred = word(*l.kids[0], "a predicate");
    a.loc = l.loc;
    for (size_t i = 1; i < l.kids.size(); ++i) a.args.push_back(term(*l.kids[i]));
    return a;
  }

  // A literal: an atom, (not ATOM), (= a b) or (not (= a b)).
  Literal literal(const Node& l, bool effect) {
    Literal lit;
    const Node* body = &l;
    if (!l.kids.empty() && !l.kids[0]->list && l.kids[0]->text == "not") {
      if (l.kids.size() != 2) expected(l, "(not ATOM)");
      lit.negated = true;
      body = &list(*l.kids[1], "an atom");
    }
    if (!body->kids.empty() && !body->kids[0]->list && body->kids[0]->text == "=") {
      if (effect) {
        d_.report(DiagKind::PddlUnsupported, body->loc, {"equality in an effect"});
        throw Failed{};
      }
      if (body->kids.size() != 3) expected(*body, "(= TERM TERM)");
      lit.equality = true;
      lit.atom.pred = "=";
      lit.atom.loc = body->loc;
      lit.atom.args = {term(*body->kids[1]), term(*body->kids[2])};
    } else {
      lit.atom = atom(*body);
    }
    return lit;
  }

  // A precondition or goal: and, or, not, imply, forall, exists over literals.
  Formula condition(const Node& n) {
    const Node& l = list(n, "a condition");
    Formula f;
    f.loc = l.loc;
    if (l.kids.empty()) return f;  // (): true
    const Node& head = *l.kids[0];
    const std::string h(head.list ? "" : head.text);
    auto kids = [&](size_t from) {
      for (size_t i = from; i < l.kids.size(); ++i) f.kids.push_back(condition(*l.kids[i]));
    };
    if (h == "and" || h == "or") {
      f.kind = h == "and" ? Formula::kAnd : Formula::kOr;
      kids(1);
    } else if (h == "imply") {
      if (l.kids.size() != 3) expected(l, "(imply CONDITION CONDITION)");
      f.kind = Formula::kImply;
      kids(1);
    } else if (h == "forall" || h == "exists") {
      if (l.kids.size() != 3) expected(l, "(" + h + " (?VARIABLES) CONDITION)");
      f.kind = h == "forall" ? Formula::kForall : Formula::kExists;
      f.vars = typed_list(list(*l.kids[1], "a list of variables"), 0, true);
      kids(2);
    } else if (h == "not" && l.kids.size() == 2 && l.kids[1]->list && !l.kids[1]->kids.empty() &&
               !l.kids[1]->kids[0]->list &&
               (l.kids[1]->kids[0]->text == "and" || l.kids[1]->kids[0]->text == "or" ||
                l.kids[1]->kids[0]->text == "not" || l.kids[1]->kids[0]->text == "imply" ||
                l.kids[1]->kids[0]->text == "forall" || l.kids[1]->kids[0]->text == "exists")) {
      f.kind = Formula::kNot;
      kids(1);
    } else if (h == "when") {
      d_.report(DiagKind::PddlUnsupported, head.loc, {"'when' in a condition"});
      throw Failed{};
    } else if (h == "<" || h == ">" || h == "<=" || h == ">=" ||
               (h == "=" && l.kids.size() == 3 && (l.kids[1]->list || l.kids[2]->list))) {
      d_.report(DiagKind::PddlUnsupported, head.loc, {"a numeric condition ('" + h + "')"});
      throw Failed{};
    } else {
      f.kind = Formula::kLit;
      f.lit = literal(l, false);
    }
    return f;
  }

  // The literals of a condition that is a conjunction of literals; false otherwise.
  static bool flatten(const Formula& f, std::vector<Literal>* out) {
    if (f.kind == Formula::kLit) {
      out->push_back(f.lit);
      return true;
    }
    if (f.kind != Formula::kAnd) return false;
    for (const auto& k : f.kids) {
      if (!flatten(k, out)) return false;
    }
    return true;
  }

  // An effect: a conjunction of literals, cost increases, and (in `scope`)
  // literals under `forall` and `when`.
  void effects(const Node& n, std::vector<Literal>* out, Action* act,
               const ConditionalEffect* scope = nullptr) {
    const Node& l = list(n, "an effect");
    if (l.kids.empty()) return;  // ()
    const Node& head = *l.kids[0];
    if (!head.list && head.text == "and") {
      for (size_t i = 1; i < l.kids.size(); ++i) effects(*l.kids[i], out, act, scope);
      return;
    }
    if (!head.list && (head.text == "forall" || head.text == "when")) {
      ConditionalEffect inner = scope ? *scope : ConditionalEffect{};
      if (head.text == "forall") {
        if (l.kids.size() != 3) expected(l, "(forall (?VARIABLES) EFFECT)");
        for (auto& v : typed_list(list(*l.kids[1], "a list of variables"), 0, true)) inner.vars.push_back(v);
      } else {
        if (l.kids.size() != 3) expected(l, "(when CONDITION EFFECT)");
        inner.when.push_back(condition(*l.kids[1]));
      }
      return effects(*l.kids[2], out, act, &inner);
    }
    if (!head.list && (head.text == "or" || head.text == "imply" || head.text == "exists")) {
      d_.report(DiagKind::PddlUnsupported, head.loc, {"'" + std::string(head.text) + "' in an effect"});
      throw Failed{};
    }
    if (scope && !head.list && head.text == "increase") {
      d_.report(DiagKind::PddlUnsupported, head.loc, {"a cost under 'forall' or 'when'"});
      throw Failed{};
    }
    if (!head.list && (head.text == "decrease" || head.text == "assign" || head.text == "scale-up" ||
                       head.text == "scale-down")) {
      d_.report(DiagKind::PddlUnsupported, head.loc, {"the numeric effect '" + std::string(head.text) + "'"});
      throw Failed{};
    }
    if (!head.list && (head.text == "increase")) {
      if (l.kids.size() != 3) expected(l, "(increase (total-cost) COST)");
      if (!is_total_cost(*l.kids[1])) {
        d_.report(DiagKind::PddlUnsupported, l.kids[1]->loc,
                  {"a numeric effect on another fluent than total-cost"});
        throw Failed{};
      }
      if (l.kids[2]->list) {
        const Node& c = *l.kids[2];
        bool arithmetic = !c.kids.empty() && !c.kids[0]->list &&
                          (c.kids[0]->text == "+" || c.kids[0]->text == "-" || c.kids[0]->text == "*" ||
                           c.kids[0]->text == "/");
        for (size_t k = arithmetic ? 0 : 1; k < c.kids.size(); ++k) {
          if (arithmetic || c.kids[k]->list) {
            d_.report(DiagKind::PddlUnsupported, c.loc, {"a cost other than a number or a function's value"});
            throw Failed{};
          }
        }
        act->cost_terms.push_back(atom(c));
      } else {
        act->cost += number(*l.kids[2]);
      }
      act->has_cost = true;
      return;
    }
    if (!scope) return out->push_back(literal(l, true));
    ConditionalEffect c = *scope;
    c.eff = literal(l, true);
    act->cond_eff.push_back(std::move(c));
  }

  // (:predicates (p ?a - t) ...); one declared twice is an error.
  void predicates(const Node& sec, Domain* d) {
    std::unordered_set<std::string> declared;
    for (const auto& q : d->predicates) declared.insert(q.name);
    for (size_t j = 1; j < sec.kids.size(); ++j) {
      const Node& p = list(*sec.kids[j], "(predicate ?args)");
      if (p.kids.empty()) expected(p, "a predicate name");
      std::string name = word(*p.kids[0], "a predicate name");
      // Declared twice: every later use would be checked against one of
      // the two, so the file is given up here.
      if (!declared.insert(name).second) {
        d_.report(DiagKind::Duplicate, p.kids[0]->loc, {name, "a predicate"});
        throw Failed{};
      }
      d->predicates.push_back(Predicate{std::move(name), typed_list(p, 1, true), p.loc});
    }
  }

  void domain(const Node& root, Domain* d) {
    d->loc = root.loc;
    d->name_loc = root.kids[1]->loc;
    d->name = word(*list(*root.kids[1], "(domain NAME)").kids.back(), "the domain's name");
    for (size_t i = 2; i < root.kids.size(); ++i) {
      if (deadline_.passed()) out_of_time(d_, deadline_, path_);
      const Node& sec = list(*root.kids[i], "a domain section");
      if (sec.kids.empty()) expected(sec, "a section keyword");
      const std::string& key = word(*sec.kids[0], "a section keyword");
      if (key == ":requirements") {
        for (size_t j = 1; j < sec.kids.size(); ++j) {
          const std::string& r = word(*sec.kids[j], "a requirement");
          if (r == ":strips" || r == ":typing" || r == ":negative-preconditions" || r == ":equality" ||
              r == ":disjunctive-preconditions" || r == ":existential-preconditions" ||
              r == ":universal-preconditions" || r == ":quantified-preconditions" || r == ":adl" ||
              r == ":conditional-effects" || r == ":derived-predicates")
            continue;
          if (r == ":action-costs") {
            d->action_costs = true;
            continue;
          }
          d_.report(DiagKind::PddlRequirement, sec.kids[j]->loc, {r});
        }
      } else if (key == ":types") {
        for (auto& t : typed_list(sec, 1, false)) d->types.push_back(t);
      } else if (key == ":constants") {
        for (auto& c : typed_list(sec, 1, false)) d->constants.push_back(c);
      } else if (key == ":predicates") {
        predicates(sec, d);
      } else if (key == ":functions") {
        functions(sec, d);
      } else if (key == ":action") {
        Action a;
        a.loc = sec.loc;
        if (sec.kids.size() < 2) expected(sec, "an action name");
        a.name = word(*sec.kids[1], "an action name");
        for (size_t j = 2; j + 1 < sec.kids.size(); j += 2) {
          const std::string& k = word(*sec.kids[j], ":parameters, :precondition or :effect");
          const Node& v = *sec.kids[j + 1];
          if (k == ":parameters")
            a.params = typed_list(list(v, "a parameter list"), 0, true);
          else if (k == ":precondition") {
            a.precondition = condition(v);
            a.adl = !flatten(a.precondition, &a.pre);
            if (a.adl) a.pre.clear();
          } else if (k == ":effect")
            effects(v, &a.eff, &a);
          else
            expected(*sec.kids[j], ":parameters, :precondition or :effect");
        }
        if ((sec.kids.size() - 2) % 2 != 0) {
          const Node& last = *sec.kids.back();  // a keyword without its value, or a value without its keyword
          expected(last, last.list ? ":parameters, :precondition or :effect"
                                   : "a value after " + std::string(last.text));
        }
        d->actions.push_back(std::move(a));
      } else if (key == ":derived") {
        if (sec.kids.size() != 3) expected(sec, "(:derived (PREDICATE ?ARGS) CONDITION)");
        const Node& h = list(*sec.kids[1], "(PREDICATE ?ARGS)");
        if (h.kids.empty()) expected(h, "a predicate name");
        DerivedRule r;
        r.loc = sec.loc;
        r.head.pred = word(*h.kids[0], "a predicate name");
        r.head.loc = h.loc;
        r.params = typed_list(h, 1, true);
        for (const auto& p : r.params) r.head.args.push_back(Term{p.name, true, p.loc});
        r.body = condition(*sec.kids[2]);
        d->derived.push_back(std::move(r));
      } else if (key == ":durative-action" || key == ":constraints") {
        d_.report(DiagKind::PddlUnsupported, sec.kids[0]->loc, {"'" + key + "'"});
      } else {
        expected(*sec.kids[0],
                 "a domain section (:requirements, :types, :constants, :predicates, :functions, :action, "
                 ":derived)");
      }
    }
    no_derived_effects(*d);
  }

  // A derived predicate holds by its rules alone: no action sets it.
  void no_derived_effects(const Domain& d) {
    std::unordered_set<std::string> derived;
    for (const auto& r : d.derived) derived.insert(r.head.pred);
    if (derived.empty()) return;
    auto check = [&](const Literal& l) {
      if (!derived.count(l.atom.pred)) return;
      d_.report(DiagKind::PddlUnsupported, l.atom.loc,
                {"the derived predicate '" + l.atom.pred + "' as an action's effect"});
      throw Failed{};
    };
    for (const auto& a : d.actions) {
      for (const auto& l : a.eff) check(l);
      for (const auto& c : a.cond_eff) check(c.eff);
    }
  }

  void problem(const Node& root, Problem* p) {
    p->loc = root.loc;
    p->name_loc = root.kids[1]->loc;
    p->name = word(*list(*root.kids[1], "(problem NAME)").kids.back(), "the problem's name");
    bool has_goal = false;
    for (size_t i = 2; i < root.kids.size(); ++i) {
      const Node& sec = list(*root.kids[i], "a problem section");
      if (sec.kids.empty()) expected(sec, "a section keyword");
      const std::string& key = word(*sec.kids[0], "a section keyword");
      if (key == ":domain") {
        if (sec.kids.size() != 2) expected(sec, "(:domain NAME)");
        p->domain = word(*sec.kids[1], "the domain's name");
        p->domain_loc = sec.kids[1]->loc;
      } else if (key == ":objects") {
        for (auto& o : typed_list(sec, 1, false)) p->objects.push_back(o);
      } else if (key == ":init") {
        for (size_t j = 1; j < sec.kids.size(); ++j) {
          if (deadline_.passed()) out_of_time(d_, deadline_, path_);
          const Node& a = list(*sec.kids[j], "an atom");
          if (!a.kids.empty() && !a.kids[0]->list && a.kids[0]->text == "=") {
            if (a.kids.size() != 3) expected(a, "(= (FUNCTION ARGS) NUMBER)");
            if (is_total_cost(*a.kids[1])) continue;  // (= (total-cost) 0)
            p->values.push_back(Assignment{atom(*a.kids[1]), number(*a.kids[2])});
            continue;
          }
          p->init.push_back(atom(a));
        }
      } else if (key == ":goal") {
        if (sec.kids.size() != 2) expected(sec, "(:goal CONDITION)");
        if (has_goal) expected(*sec.kids[0], "one (:goal CONDITION) section");
        has_goal = true;
        p->goal_formula = condition(*sec.kids[1]);
        p->adl_goal = !flatten(p->goal_formula, &p->goal);
        if (p->adl_goal) p->goal.clear();
      } else if (key == ":metric" || key == ":requirements") {
        continue;
      } else {
        expected(*sec.kids[0], "a problem section (:domain, :objects, :init, :goal, :metric)");
      }
    }
    if (!has_goal) {
      d_.report(DiagKind::Expected, root.kids[0]->loc, {"a (:goal CONDITION) section", "none"});
      throw Failed{};
    }
  }

 private:
  DiagEngine& d_;
  ir::Deadline& deadline_;
  const std::string& path_;
};

}  // namespace

bool looks_like_pddl(const std::string& text) {
  size_t i = 0;
  while (i < text.size()) {
    if (std::isspace(static_cast<unsigned char>(text[i])))
      ++i;
    else if (text[i] == ';')
      while (i < text.size() && text[i] != '\n') ++i;
    else
      return text[i] == '(';
  }
  return false;
}

File parse(const SourceManager& sm, uint32_t file, DiagEngine& diags,
           std::chrono::steady_clock::time_point deadline) {
  File f;
  ir::Deadline limit(deadline);
  try {
    Tree tree(sm.file(file).text);
    const Node* root = Reader(sm, file, diags, &limit, &tree).read();
    if (root->kids.empty()) {
      diags.report(DiagKind::EmptyFile, ir::SourceLoc::make(file, 0, 1),
                   {"(define (domain NAME) ...) or (define (problem NAME) ...)"});
      return f;
    }
    const Node& def = *root->kids[0];
    Interpreter in(diags, &limit, sm.file(file).path);
    if (!def.list || def.kids.size() < 2 || def.kids[0]->list || def.kids[0]->text != "define" ||
        !def.kids[1]->list || def.kids[1]->kids.size() != 2) {
      in.expected(def, "(define (domain NAME) ...) or (define (problem NAME) ...)");
    }
    const std::string& what = in.word(*def.kids[1]->kids[0], "domain or problem");
    if (what == "domain") {
      f.kind = File::kDomain;
      in.domain(def, &f.domain);
    } else if (what == "problem") {
      f.kind = File::kProblem;
      in.problem(def, &f.problem);
    } else {
      in.expected(*def.kids[1]->kids[0], "'domain' or 'problem'");
    }
    if (root->kids.size() > 1) in.expected(*root->kids[1], "end of file");
  } catch (const Failed&) {
  }
  return f;
}

}  // namespace hpn::frontend::pddl
