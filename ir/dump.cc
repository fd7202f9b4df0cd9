// Printing of the IR in its stable text form.
#include "ir/dump.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace hpn::ir {

std::string format_number(double v) {
  if (v == std::floor(v) && std::fabs(v) < 1e15) {
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, static_cast<long long>(v));
    return std::string(buf, r.ptr);
  }
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string quote_string(const std::string& text) {
  std::string s = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') s += '\\';
    s += c;
  }
  return s + "\"";
}

namespace {

struct Printer {
  const Module& m;
  const std::vector<Slot>* slots;

  std::string var(uint32_t slot) const {
    if (slots && slot < slots->size()) return m.name((*slots)[slot].name);
    return "$" + std::to_string(slot);
  }

  std::string list(const std::vector<Expr>& xs, size_t from, size_t to) const {
    std::string out;
    for (size_t i = from; i < to && i < xs.size(); ++i) {
      if (i > from) out += ", ";
      out += expr(xs[i]);
    }
    return out;
  }

  std::string binary(const Expr& e, const char* op) const {
    return "(" + expr(e.kids[0]) + " " + op + " " + expr(e.kids[1]) + ")";
  }

  std::string expr(const Expr& e) const {
    switch (e.kind) {
      case ExprKind::kVar: return var(e.ref);
      case ExprKind::kBind: return "?" + var(e.ref);
      case ExprKind::kBool: return e.i ? "true" : "false";
      case ExprKind::kInt: return std::to_string(e.i);
      case ExprKind::kReal: return format_number(e.r);
      case ExprKind::kString: return quote_string(e.s);
      case ExprKind::kNothing: return "nothing";
      case ExprKind::kObject:
        return e.ref < m.problem.objects.size() ? m.name(m.problem.objects[e.ref].name) : "?obj";
      case ExprKind::kRegion:
        return e.ref < m.problem.world.regions.size() ? m.name(m.problem.world.regions[e.ref].name)
                                                      : "?region";
      case ExprKind::kUnresolved: return "@" + m.name(SymbolId(e.ref));
      case ExprKind::kStart: return "start";
      case ExprKind::kGoal: return "goal";
      case ExprKind::kHome: return "home";
      case ExprKind::kCall:
        return (e.ref < m.builtins.size() ? m.builtins[e.ref].name : "?builtin") + "(" +
               list(e.kids, 0, e.kids.size()) + ")";
      case ExprKind::kObjects:
        return "objects(" + (e.ref < m.entity_types.size() ? m.name(m.entity_types[e.ref].name) : "?") + ")";
      case ExprKind::kSetLit: return "{" + list(e.kids, 0, e.kids.size()) + "}";
      case ExprKind::kCandidates: return "candidates{" + list(e.kids, 0, e.kids.size()) + "}";
      case ExprKind::kCompr: {
        const Fluent& f = m.fluents[e.ref];
        size_t n = f.params.size();
        std::string out = "{" + expr(e.kids[0]) + " for " + m.name(f.name) + "(" + list(e.kids, 1, 1 + n) +
                          ") = " + expr(e.kids[1 + n]) + " in " + (e.i ? "start" : "goal");
        if (e.compr_has_cond(n)) out += " if " + expr(e.kids[2 + n]);
        return out + "}";
      }
      case ExprKind::kNot: return "(not " + expr(e.kids[0]) + ")";
      case ExprKind::kNeg: return "(-" + expr(e.kids[0]) + ")";
      case ExprKind::kUnion: return binary(e, "+set");
      case ExprKind::kDiff: return binary(e, "-set");
      case ExprKind::kIn: return binary(e, "in");
      case ExprKind::kNotIn: return binary(e, "not in");
      case ExprKind::kAnd: return binary(e, "and");
      case ExprKind::kOr: return binary(e, "or");
      case ExprKind::kEq: return binary(e, "==");
      case ExprKind::kNe: return binary(e, "!=");
      case ExprKind::kLt: return binary(e, "<");
      case ExprKind::kLe: return binary(e, "<=");
      case ExprKind::kGt: return binary(e, ">");
      case ExprKind::kGe: return binary(e, ">=");
      case ExprKind::kAdd: return binary(e, "+");
      case ExprKind::kSub: return binary(e, "-");
      case ExprKind::kMul: return binary(e, "*");
      case ExprKind::kDiv: return binary(e, "/");
    }
    return "?";
  }

  std::string literal(const Literal& l) const {
    return m.name(m.fluents[l.fluent.index()].name) + "(" + list(l.args, 0, l.args.size()) +
           ") = " + expr(l.value);
  }
};

const char* slot_kind_name(SlotKind k) {
  switch (k) {
    case SlotKind::kParam: return "param";
    case SlotKind::kDefine: return "define";
    case SlotKind::kExists: return "exists";
    case SlotKind::kQuantifier: return "forall";
    case SlotKind::kPattern: return "pattern";
  }
  return "?";
}

std::string polygon(const Polygon& p) {
  std::string out = "polygon(";
  for (size_t i = 0; i < p.pts.size(); ++i) {
    if (i) out += ", ";
    out += "(" + format_number(p.pts[i].x) + ", " + format_number(p.pts[i].y) + ")";
  }
  return out + ")";
}

std::string pose(const Pose& p) {
  return "(" + format_number(p.x) + ", " + format_number(p.y) + ", " + format_number(p.theta) + ")";
}

void dump_slots(std::ostringstream& os, const Module& m, const std::vector<Slot>& slots) {
  for (size_t i = 0; i < slots.size(); ++i) {
    os << "  slot $" << i << " " << m.name(slots[i].name) << ": " << m.type_name(slots[i].type) << " "
       << slot_kind_name(slots[i].kind) << "\n";
  }
}

}  // namespace

std::string expr_to_string(const Module& m, const Expr& e, const std::vector<Slot>* slots) {
  return Printer{m, slots}.expr(e);
}

std::string literal_to_string(const Module& m, const Literal& l, const std::vector<Slot>* slots) {
  return Printer{m, slots}.literal(l);
}

namespace {

void dump_declarations(std::ostringstream& os, const Module& m) {
  for (const auto& t : m.entity_types) {
    os << "type " << m.name(t.name);
    if (t.parent.valid()) os << " < " << m.name(m.entity_types[t.parent.index()].name);
    os << "\n";
  }
  for (const auto& b : m.builtins) {
    if (!b.declared()) continue;
    os << "builtin " << builtin_kind_name(b.kind) << " " << b.name << "(";
    for (size_t i = 0; i < b.params.size(); ++i)
      os << (i ? ", " : "") << b.params[i].name << ": " << b.params[i].type;
    os << ")" << (b.result.empty() ? "" : ": " + b.result) << "\n";
  }
  for (const auto& f : m.fluents) {
    os << "fluent " << m.name(f.name) << "(";
    for (size_t i = 0; i < f.params.size(); ++i) {
      if (i) os << ", ";
      os << m.name(f.params[i].name) << ": " << m.type_name(f.params[i].type);
    }
    os << "): " << m.type_name(f.value);
    if (f.computed) os << " = test " << m.builtins[f.test.index()].name;
    if (f.derived) os << " derived";
    os << "\n";
  }
  for (const auto& c : m.conflicts) {
    Printer p{m, &c.slots};
    os << "conflict ";
    for (size_t i = 0; i < c.lits.size(); ++i) os << (i ? ", " : "") << p.literal(c.lits[i]);
    if (c.has_when) os << " when " << p.expr(c.when);
    os << "\n";
  }
}

void dump_clause(std::ostringstream& os, const Module& m, const Printer& p, const Clause& c) {
  switch (c.kind) {
    case ClauseKind::kDefine: os << "  define $" << c.slot.index() << " = " << p.expr(c.expr) << "\n"; break;
    case ClauseKind::kExists: os << "  exists $" << c.slot.index() << " in " << p.expr(c.expr) << "\n"; break;
    case ClauseKind::kPre:
      os << "  pre " << c.level << (c.when_target ? " (of the target)" : "") << ": " << p.literal(c.lit)
         << "\n";
      break;
    case ClauseKind::kPreForall:
      os << "  pre " << c.level << ": forall $" << c.slot.index() << " in " << p.expr(c.expr) << ". "
         << p.literal(c.lit) << "\n";
      break;
    case ClauseKind::kEffect:
      os << "  effect " << p.literal(c.lit);
      for (size_t w = 0; w < c.when.size(); ++w) os << (w ? ", " : " when ") << p.literal(c.when[w]);
      os << "\n";
      break;
    case ClauseKind::kEffectForall:
      os << "  effect forall $" << c.slot.index() << ". " << p.literal(c.lit) << "\n";
      break;
    case ClauseKind::kPrim:
      os << "  prim " << m.name(c.prim) << "(" << p.list(c.args, 0, c.args.size()) << ")"
         << (c.prim_builtin.valid() ? " builtin" : " label") << "\n";
      break;
    case ClauseKind::kCost: os << "  cost " << p.expr(c.expr) << "\n"; break;
  }
}

void dump_operators(std::ostringstream& os, const Module& m) {
  for (const auto& o : m.operators) {
    Printer p{m, &o.slots};
    os << "operator " << m.name(o.name) << "(";
    for (uint32_t i = 0; i < o.num_params; ++i) {
      if (i) os << ", ";
      os << m.name(o.slots[i].name) << ": " << m.type_name(o.slots[i].type);
    }
    os << ")\n  achieves " << p.literal(o.target) << "\n  levels";
    if (o.levels.empty()) os << " none";
    for (auto l : o.levels) os << " " << l;
    os << (o.has_prim ? "" : "\n  definitional") << (o.wide ? "\n  wide (found for any of its effects)" : "")
       << "\n";
    dump_slots(os, m, o.slots);
    for (const auto& c : o.clauses) dump_clause(os, m, p, c);
  }
}

void dump_world(std::ostringstream& os, const Module& m) {
  const Problem& pr = m.problem;
  const WorldSpec& w = pr.world;
  if (w.present) {
    os << "world\n";
    if (w.has_workspace) os << "  workspace " << polygon(w.workspace) << "\n";
    if (w.has_robot) os << "  robot " << polygon(w.robot_shape) << " at " << pose(w.robot_pose) << "\n";
    if (w.has_home) os << "  home " << pose(w.home) << "\n";
    for (const auto& r : w.regions) os << "  region " << m.name(r.name) << " = " << polygon(r.area) << "\n";
    for (const auto& o : w.obstacles) os << "  obstacle " << polygon(o) << "\n";
    for (const auto& b : w.bodies) {
      os << "  body " << m.name(pr.objects[b.object.index()].name) << " " << polygon(b.shape) << " at "
         << pose(b.pose) << "\n";
    }
  }
}

void dump_problem(std::ostringstream& os, const Module& m) {
  const Problem& pr = m.problem;
  if (!pr.present) return;
  Printer p{m, nullptr};
  os << "problem " << m.name(pr.name) << " for " << m.name(pr.domain) << "\n";
  for (const auto& o : pr.objects) {
    os << "object " << m.name(o.name) << ": " << m.name(m.entity_types[o.type.index()].name) << "\n";
  }
  dump_world(os, m);
  for (const auto& l : pr.init) os << "init " << p.literal(l) << "\n";
  for (const auto& l : pr.goal) os << "goal " << p.literal(l) << "\n";
  for (const auto& a : pr.axioms) {
    os << "axiom " << a.stratum << ": " << p.literal(a.head) << (a.body.empty() ? " always" : " when");
    for (size_t i = 0; i < a.body.size(); ++i) os << (i ? ", " : " ") << p.literal(a.body[i]);
    os << "\n";
  }
}

}  // namespace

std::string dump_module(const Module& m) {
  std::ostringstream os;
  os << "domain " << m.name(m.domain_name) << "\n";
  dump_declarations(os, m);
  dump_operators(os, m);
  dump_problem(os, m);
  return os.str();
}

}  // namespace hpn::ir
