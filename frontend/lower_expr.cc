// Lowering of types, expressions and literals, with name resolution and type
// checking. Unknown things get the `unknown` type, which is compatible with
// everything, so one error is reported once.
#include <cctype>

#include "frontend/lower_internal.h"

namespace hpn::frontend {

using ir::ExprKind;
using ir::TypeKind;

// Variables are capitalised in .hpn and start with '?' in translated PDDL.
bool looks_like_variable(const std::string& n) {
  return !n.empty() && (std::isupper(static_cast<unsigned char>(n[0])) || n[0] == '?');
}

uint32_t Lowerer::line_of(ir::SourceLoc l) const {
  if (!sm_ || l.file >= sm_->size()) return 0;
  return sm_->file(l.file).line_col(l.offset).first;
}

const GlobalName* Lowerer::global(const std::string& name) const {
  auto it = globals_.find(name);
  return it == globals_.end() ? nullptr : &it->second;
}

std::vector<std::string> Lowerer::names_of(GlobalName::Kind k) const {
  std::vector<std::string> out;
  for (const auto& [n, g] : globals_) {
    if (g.kind == k) out.push_back(n);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> Lowerer::value_names(const Scope& s) const {
  std::vector<std::string> out;
  for (const auto& [n, slot] : s.visible) out.push_back(n);
  for (const auto& [n, g] : globals_) {
    if (g.kind == GlobalName::kObject || g.kind == GlobalName::kRegion) out.push_back(n);
  }
  std::sort(out.begin(), out.end());
  return out;
}

void Lowerer::check_assignable(ir::TypeRef from, ir::TypeRef to, ir::SourceLoc loc, const std::string& what) {
  if (!ir::assignable(m_.types, th_, from, to)) {
    diags_.report(DiagKind::TypeMismatch, loc, {what, tname(to), tname(from)});
  }
}

uint32_t Lowerer::add_slot(Scope& s, const std::string& name, ir::TypeRef type, ir::SlotKind kind,
                           ir::SourceLoc loc) {
  uint32_t id = static_cast<uint32_t>(s.slots->size());
  s.slots->push_back(ir::Slot{m_.symbols.intern(name), type, kind, loc});
  if (name != "_") s.visible[name] = id;
  return id;
}

// An entity type as a value type; `unknown` for a type whose ancestry is in error.
ir::TypeRef Lowerer::entity_type(uint32_t type) {
  if (type >= type_in_error_.size() || type_in_error_[type]) return t_unknown_;
  return m_.types.entity(ir::TypeId(type));
}

// Does the type contain `unknown` (an error reported where it was written)?
bool Lowerer::mentions_unknown(ir::TypeRef t) const {
  const auto& n = m_.types.node(t);
  switch (n.kind) {
    case TypeKind::kUnknown: return true;
    case TypeKind::kSet:
    case TypeKind::kSeq:
    case TypeKind::kOptional: return mentions_unknown(n.elem);
    default: return false;
  }
}

ir::TypeRef Lowerer::elem_type(ir::TypeRef c) {
  const auto& n = m_.types.node(c);
  if (n.kind == TypeKind::kSet || n.kind == TypeKind::kSeq) return n.elem;
  return t_unknown_;
}

// Signature types are written in .hpn syntax; `entity` is any entity type.
ir::TypeRef Lowerer::parse_sig_type(const std::string& text) {
  auto inner = [&](size_t prefix) { return parse_sig_type(text.substr(prefix, text.size() - prefix - 1)); };
  if (text.empty()) return t_unknown_;
  if (text.back() == '?') return m_.types.optional_of(parse_sig_type(text.substr(0, text.size() - 1)));
  if (text.rfind("set<", 0) == 0) return m_.types.set_of(inner(4));
  if (text.rfind("seq<", 0) == 0) return m_.types.seq_of(inner(4));
  static const std::map<std::string, TypeKind> scalars = {
      {"bool", TypeKind::kBool},     {"int", TypeKind::kInt},       {"real", TypeKind::kReal},
      {"string", TypeKind::kString}, {"region", TypeKind::kRegion}, {"pose", TypeKind::kPose},
      {"path", TypeKind::kPath},     {"state", TypeKind::kState},   {"entity", TypeKind::kAnyEntity}};
  auto it = scalars.find(text);
  return it == scalars.end() ? t_unknown_ : m_.types.get(it->second);
}

ir::TypeRef Lowerer::lower_type(const ast::TypeExpr& t) {
  switch (t.kind) {
    case ast::TypeExpr::kSet: return m_.types.set_of(lower_type(*t.elem));
    case ast::TypeExpr::kOptional: return m_.types.optional_of(lower_type(*t.elem));
    case ast::TypeExpr::kSeq:
      if (sig_types_) return m_.types.seq_of(lower_type(*t.elem));
      diags_.report(
          DiagKind::BadBuiltinDecl, t.loc,
          {"seq<T> is the type of a suggester's answer; it is written only in a 'builtin' declaration"});
      return t_unknown_;
    case ast::TypeExpr::kNamed: break;
  }
  if (sig_types_) {
    static const std::map<std::string, TypeKind> sig_only = {
        {"state", TypeKind::kState}, {"goal", TypeKind::kGoal}, {"entity", TypeKind::kAnyEntity}};
    auto s = sig_only.find(t.name);
    if (s != sig_only.end()) return m_.types.get(s->second);
  }
  static const std::map<std::string, TypeKind> scalars = {
      {"bool", TypeKind::kBool},     {"int", TypeKind::kInt},       {"real", TypeKind::kReal},
      {"string", TypeKind::kString}, {"region", TypeKind::kRegion}, {"pose", TypeKind::kPose},
      {"path", TypeKind::kPath}};
  auto it = scalars.find(t.name);
  if (it != scalars.end()) return m_.types.get(it->second);
  const GlobalName* g = global(t.name);
  if (g && g->kind == GlobalName::kType) return entity_type(g->index);
  std::vector<std::string> cands = names_of(GlobalName::kType);
  for (const auto& [n, k] : scalars) cands.push_back(n);
  cands.push_back("set");
  diags_.report(DiagKind::UnknownType, t.loc, {t.name, did_you_mean(t.name, cands)});
  return t_unknown_;
}

ir::Expr Lowerer::lower_name(const ast::Expr& e, Scope& s) {
  ir::Expr out;
  out.loc = e.loc;
  out.type = t_unknown_;
  auto v = s.visible.find(e.name);
  if (v != s.visible.end()) {
    out.kind = ExprKind::kVar;
    out.ref = v->second;
    out.type = (*s.slots)[v->second].type;
    return out;
  }
  const GlobalName* g = global(e.name);
  if (g && (g->kind == GlobalName::kObject || g->kind == GlobalName::kRegion)) {
    if (g->kind == GlobalName::kObject) {
      out.kind = ExprKind::kObject;
      out.ref = g->index;
      ir::TypeId t = m_.problem.objects[g->index].type;
      out.type = t.valid() ? entity_type(t.index()) : t_unknown_;
    } else {
      out.kind = ExprKind::kRegion;
      out.ref = g->index;
      out.type = t_region_;
    }
    return out;
  }
  out.kind = ExprKind::kNothing;
  if (g) {
    const char* what = g->kind == GlobalName::kType     ? "a type"
                       : g->kind == GlobalName::kFluent ? "a fluent"
                                                        : "a built-in";
    diags_.report(DiagKind::NotAValue, e.loc, {e.name, what});
    return out;
  }
  if (s.mode == Scope::kProblem) {
    diags_.report(DiagKind::NotConstant, e.loc, {"init and goal", e.name});
    return out;
  }
  auto later = s.bound_later.find(e.name);
  if (later != s.bound_later.end()) {
    diags_.report(DiagKind::UsedBeforeBound, e.loc, {e.name, std::to_string(later->second)});
    return out;
  }
  bool looks_variable = looks_like_variable(e.name);
  if (!has_problem_ && !looks_variable) {
    // A domain compiled alone: the problem will supply this object or region.
    out.kind = ExprKind::kUnresolved;
    out.ref = m_.symbols.intern(e.name).index();
    return out;
  }
  std::string hint = did_you_mean(e.name, value_names(s));
  if (looks_variable)
    diags_.report(DiagKind::UnboundVariable, e.loc, {e.name, hint});
  else if (hint.empty() && in_.problem != nullptr)
    // A name in a domain that its problem was to supply.
    diags_.report(
        DiagKind::UnknownName, e.loc,
        {e.name, "; problem '" + in_.problem->name + "' declares no object or region '" + e.name + "'"});
  else
    diags_.report(DiagKind::UnknownName, e.loc, {e.name, hint});
  return out;
}

ir::Expr Lowerer::lower_call(const ast::Expr& e, Scope& s) {
  ir::Expr out;
  out.loc = e.loc;
  out.type = t_unknown_;
  out.kind = ExprKind::kCall;
  if (s.mode == Scope::kProblem) {
    diags_.report(DiagKind::NotConstant, e.loc, {"init and goal", e.name});
    out.kind = ExprKind::kNothing;
    return out;
  }
  std::vector<ir::Expr> args;
  for (const auto& a : e.kids) args.push_back(lower_expr(*a, s));
  const GlobalName* g = global(e.name);
  if (!g || g->kind != GlobalName::kBuiltin) {
    out.kind = ExprKind::kNothing;
    if (g && g->kind == GlobalName::kFluent) {
      diags_.report(DiagKind::NotAValue, e.name_loc,
                    {e.name, "a fluent (use it in a 'pre' literal or a comprehension)"});
    } else {
      diags_.report(DiagKind::UnknownBuiltin, e.name_loc,
                    {e.name, did_you_mean(e.name, names_of(GlobalName::kBuiltin))});
    }
    return out;
  }
  const ir::BuiltinSig& sig = m_.builtins[g->index];
  if (sig.kind == ir::BuiltinKind::kPrimitive) {
    diags_.report(DiagKind::WrongBuiltinKind, e.name_loc,
                  {e.name, "primitive", "it can only be named by a 'prim' clause"});
    out.kind = ExprKind::kNothing;
    return out;
  }
  world_uses_.push_back({"built-in", e.name, e.name_loc, sig.declared()});
  out.ref = g->index;
  out.type = builtin_results_[g->index];
  const auto& params = builtin_params_[g->index];
  if (args.size() != params.size()) {
    diags_.report(DiagKind::Arity, e.loc,
                  {"built-in", e.name, std::to_string(params.size()), params.size() == 1 ? "" : "s",
                   std::to_string(args.size()), args.size() == 1 ? "was" : "were"});
  } else {
    for (size_t i = 0; i < args.size(); ++i) {
      check_assignable(
          args[i].type, params[i], args[i].loc,
          "argument " + std::to_string(i + 1) + " ('" + sig.params[i].name + "') of '" + e.name + "'");
    }
  }
  out.kids = std::move(args);
  return out;
}

// A pattern position of a comprehension: a fresh name binds, anything else matches.
ir::Expr Lowerer::lower_pattern(const ast::Expr& e, Scope& s, ir::TypeRef type,
                                std::vector<std::string>* fresh) {
  if (e.kind == ast::ExprKind::kName && !s.visible.count(e.name)) {
    const GlobalName* g = global(e.name);
    bool constant = g && (g->kind == GlobalName::kObject || g->kind == GlobalName::kRegion);
    bool deferred = !has_problem_ && !looks_like_variable(e.name) && e.name != "_";
    if (!constant && !deferred) {
      ir::Expr b;
      b.kind = ExprKind::kBind;
      b.loc = e.loc;
      b.type = type;
      b.ref = add_slot(s, e.name, type, ir::SlotKind::kPattern, e.loc);
      if (e.name != "_") fresh->push_back(e.name);
      return b;
    }
  }
  ir::Expr x = lower_expr(e, s);
  if (!ir::comparable(m_.types, th_, x.type, type)) {
    diags_.report(DiagKind::TypeMismatch, e.loc, {"pattern", tname(type), tname(x.type)});
  }
  return x;
}

ir::Expr Lowerer::lower_compr(const ast::Expr& e, Scope& s) {
  ir::Expr out;
  out.kind = ExprKind::kCompr;
  out.loc = e.loc;
  out.i = e.from_start ? 1 : 0;
  out.type = m_.types.set_of(t_unknown_);
  const GlobalName* g = global(e.name);
  if (!g || g->kind != GlobalName::kFluent) {
    diags_.report(DiagKind::UnknownFluent, e.name_loc,
                  {e.name, did_you_mean(e.name, names_of(GlobalName::kFluent))});
    out.kind = ExprKind::kNothing;
    return out;
  }
  const ir::Fluent& f = m_.fluents[g->index];
  out.ref = g->index;
  if (e.from_start && f.computed) {
    diags_.report(DiagKind::TypeMismatch, e.name_loc,
                  {"a comprehension over start", "a stored fluent", "computed fluent '" + e.name + "'"});
  }
  if (e.pattern_args.size() != f.params.size()) {
    diags_.report(DiagKind::Arity, e.name_loc,
                  {"fluent", e.name, std::to_string(f.params.size()), f.params.size() == 1 ? "" : "s",
                   std::to_string(e.pattern_args.size()), e.pattern_args.size() == 1 ? "was" : "were"});
    out.kind = ExprKind::kNothing;
    return out;
  }
  std::vector<std::string> fresh;
  std::vector<ir::Expr> parts;
  parts.emplace_back();  // the element, filled below
  for (size_t i = 0; i < f.params.size(); ++i) {
    parts.push_back(lower_pattern(*e.pattern_args[i], s, f.params[i].type, &fresh));
  }
  if (e.pattern_value) {
    parts.push_back(lower_pattern(*e.pattern_value, s, f.value, &fresh));
  } else {
    if (m_.types.kind(f.value) != TypeKind::kBool) {
      diags_.report(DiagKind::NotBoolFluent, e.name_loc, {e.name, tname(f.value), e.name + "(...)"});
    }
    ir::Expr t;
    t.kind = ExprKind::kBool;
    t.i = 1;
    t.type = t_bool_;
    t.loc = e.name_loc;
    parts.push_back(t);
  }
  parts[0] = lower_expr(*e.elem, s);
  if (e.cond) {
    parts.push_back(lower_expr(*e.cond, s));
    check_assignable(parts.back().type, t_bool_, parts.back().loc, "the condition of a comprehension");
  }
  out.type = m_.types.set_of(parts[0].type);
  out.kids = std::move(parts);
  for (const auto& n : fresh) s.visible.erase(n);
  return out;
}

ir::Expr Lowerer::lower_candidates(const ast::Expr& e, Scope& s) {
  ir::Expr out;
  out.kind = ExprKind::kCandidates;
  out.loc = e.loc;
  ir::TypeRef elem = t_unknown_;
  for (const auto& k : e.kids) {
    ir::Expr x = lower_expr(*k, s);
    ir::TypeRef t = x.type;
    if (ir::is_collection(m_.types, t) && m_.types.kind(t) != TypeKind::kUnknown) t = elem_type(t);
    t = ir::strip_optional(m_.types, t);
    if (m_.types.kind(t) == TypeKind::kNothing) t = t_unknown_;
    if (m_.types.kind(elem) == TypeKind::kUnknown) {
      elem = t;
    } else if (!ir::comparable(m_.types, th_, t, elem)) {
      diags_.report(DiagKind::TypeMismatch, x.loc, {"candidate", tname(elem), tname(t)});
    }
    out.kids.push_back(std::move(x));
  }
  out.type = m_.types.seq_of(elem);
  return out;
}

// `a + b` and `a - b` over sets: their union and difference; a union of
// two entity types' sets holds their nearest common ancestor.
void Lowerer::lower_set_op(bool add, const ir::Expr& a, const ir::Expr& b, ir::SourceLoc loc, ir::Expr* out) {
  out->kind = add ? ExprKind::kUnion : ExprKind::kDiff;
  if (!ir::is_collection(m_.types, a.type) || !ir::is_collection(m_.types, b.type)) {
    diags_.report(DiagKind::TypeMismatch, loc,
                  {std::string("operands of set '") + (add ? "+" : "-") + "'", "two sets",
                   tname(a.type) + " and " + tname(b.type)});
  }
  ir::TypeRef ea = elem_type(a.type);
  if (m_.types.kind(ea) == TypeKind::kUnknown) ea = elem_type(b.type);
  ir::TypeRef eb = elem_type(b.type);
  if (add && m_.types.kind(ea) == TypeKind::kEntity && m_.types.kind(eb) == TypeKind::kEntity) {
    ir::TypeId x = m_.types.node(ea).entity, y = m_.types.node(eb).entity;
    for (int guard = 0; x.valid() && !th_.is_subtype(y, x) && guard < 100000; ++guard) {
      x = x.index() < th_.parent.size() ? th_.parent[x.index()] : ir::TypeId();
    }
    if (x.valid()) ea = m_.types.entity(x);
  }
  out->type = m_.types.set_of(ea);
}

ir::Expr Lowerer::lower_binary(const ast::Expr& e, Scope& s) {
  ir::Expr out;
  out.loc = e.loc;
  ir::Expr a = lower_expr(*e.kids[0], s);
  ir::Expr b = lower_expr(*e.kids[1], s);
  auto need = [&](const ir::Expr& x, ir::TypeRef t, const char* what) {
    check_assignable(x.type, t, x.loc, std::string("operand of '") + what + "'");
  };
  switch (e.bin) {
    case ast::BinOp::kOr:
    case ast::BinOp::kAnd:
      out.kind = e.bin == ast::BinOp::kOr ? ExprKind::kOr : ExprKind::kAnd;
      need(a, t_bool_, e.bin == ast::BinOp::kOr ? "or" : "and");
      need(b, t_bool_, e.bin == ast::BinOp::kOr ? "or" : "and");
      out.type = t_bool_;
      break;
    case ast::BinOp::kEq:
    case ast::BinOp::kNe:
      out.kind = e.bin == ast::BinOp::kEq ? ExprKind::kEq : ExprKind::kNe;
      if (!ir::comparable(m_.types, th_, a.type, b.type)) {
        diags_.report(DiagKind::TypeMismatch, e.loc, {"comparison", tname(a.type), tname(b.type)});
      }
      out.type = t_bool_;
      break;
    case ast::BinOp::kLt:
    case ast::BinOp::kLe:
    case ast::BinOp::kGt:
    case ast::BinOp::kGe: {
      static const ExprKind kinds[] = {ExprKind::kLt, ExprKind::kLe, ExprKind::kGt, ExprKind::kGe};
      out.kind = kinds[static_cast<int>(e.bin) - static_cast<int>(ast::BinOp::kLt)];
      need(a, t_real_, "comparison");
      need(b, t_real_, "comparison");
      out.type = t_bool_;
      break;
    }
    case ast::BinOp::kIn:
    case ast::BinOp::kNotIn:
      out.kind = e.bin == ast::BinOp::kIn ? ExprKind::kIn : ExprKind::kNotIn;
      if (!ir::is_collection(m_.types, b.type)) {
        diags_.report(DiagKind::NotCollection, b.loc, {"'in'", tname(b.type)});
      } else if (!ir::comparable(m_.types, th_, a.type, elem_type(b.type))) {
        diags_.report(DiagKind::TypeMismatch, a.loc,
                      {"element of 'in'", tname(elem_type(b.type)), tname(a.type)});
      }
      out.type = t_bool_;
      break;
    case ast::BinOp::kAdd:
    case ast::BinOp::kSub: {
      bool add = e.bin == ast::BinOp::kAdd;
      auto ka = m_.types.kind(a.type), kb = m_.types.kind(b.type);
      bool sets =
          (ka == TypeKind::kSet || ka == TypeKind::kSeq) || (kb == TypeKind::kSet || kb == TypeKind::kSeq);
      if (sets) {
        lower_set_op(add, a, b, e.loc, &out);
      } else {
        out.kind = add ? ExprKind::kAdd : ExprKind::kSub;
        need(a, t_real_, add ? "+" : "-");
        need(b, t_real_, add ? "+" : "-");
        out.type = (ka == TypeKind::kInt && kb == TypeKind::kInt) ? t_int_ : t_real_;
      }
      break;
    }
    case ast::BinOp::kMul:
    case ast::BinOp::kDiv: {
      bool mul = e.bin == ast::BinOp::kMul;
      out.kind = mul ? ExprKind::kMul : ExprKind::kDiv;
      need(a, t_real_, mul ? "*" : "/");
      need(b, t_real_, mul ? "*" : "/");
      bool ints = m_.types.kind(a.type) == TypeKind::kInt && m_.types.kind(b.type) == TypeKind::kInt;
      out.type = (mul && ints) ? t_int_ : t_real_;
      break;
    }
  }
  out.kids.push_back(std::move(a));
  out.kids.push_back(std::move(b));
  return out;
}

// `start`, `goal` and `home`: what the planner or the world knows, never
// a problem's constant.
ir::Expr Lowerer::lower_context(const ast::Expr& e, Scope& s) {
  ir::Expr out;
  out.loc = e.loc;
  if (s.mode == Scope::kProblem) {
    diags_.report(DiagKind::NotConstant, e.loc,
                  {"init and goal", e.kind == ast::ExprKind::kStart  ? "start"
                                    : e.kind == ast::ExprKind::kGoal ? "goal"
                                                                     : "home"});
    out.kind = ExprKind::kNothing;
    out.type = t_unknown_;
    return out;
  }
  out.kind = e.kind == ast::ExprKind::kStart  ? ExprKind::kStart
             : e.kind == ast::ExprKind::kGoal ? ExprKind::kGoal
                                              : ExprKind::kHome;
  out.type = e.kind == ast::ExprKind::kStart ? t_state_ : e.kind == ast::ExprKind::kGoal ? t_goal_ : t_pose_;
  return out;
}

ir::Expr Lowerer::lower_objects(const ast::Expr& e) {
  ir::Expr out;
  out.loc = e.loc;
  const GlobalName* g = global(e.name);
  if (!g || g->kind != GlobalName::kType) {
    diags_.report(DiagKind::UnknownType, e.name_loc,
                  {e.name, did_you_mean(e.name, names_of(GlobalName::kType))});
    out.kind = ExprKind::kSetLit;
    out.type = m_.types.set_of(t_unknown_);
    return out;
  }
  out.kind = ExprKind::kObjects;
  out.ref = g->index;
  out.type = m_.types.set_of(entity_type(g->index));
  return out;
}

ir::Expr Lowerer::lower_set_literal(const ast::Expr& e, Scope& s) {
  ir::Expr out;
  out.loc = e.loc;
  out.kind = ExprKind::kSetLit;
  ir::TypeRef elem = t_unknown_;
  for (const auto& k : e.kids) {
    ir::Expr x = lower_expr(*k, s);
    if (m_.types.kind(elem) == TypeKind::kUnknown)
      elem = x.type;
    else if (!ir::comparable(m_.types, th_, x.type, elem)) {
      diags_.report(DiagKind::TypeMismatch, x.loc, {"set element", tname(elem), tname(x.type)});
    }
    out.kids.push_back(std::move(x));
  }
  out.type = m_.types.set_of(elem);
  return out;
}

ir::Expr Lowerer::lower_expr(const ast::Expr& e, Scope& s) {
  ir::Expr out;
  out.loc = e.loc;
  switch (e.kind) {
    case ast::ExprKind::kName: return lower_name(e, s);
    case ast::ExprKind::kBool:
      out.kind = ExprKind::kBool;
      out.i = e.bval;
      out.type = t_bool_;
      return out;
    case ast::ExprKind::kInt:
      out.kind = ExprKind::kInt;
      out.i = e.ival;
      out.r = e.rval;
      out.type = t_int_;
      return out;
    case ast::ExprKind::kReal:
      out.kind = ExprKind::kReal;
      out.r = e.rval;
      out.type = t_real_;
      return out;
    case ast::ExprKind::kString:
      out.kind = ExprKind::kString;
      out.s = e.name;
      out.type = t_string_;
      return out;
    case ast::ExprKind::kNothing:
      out.kind = ExprKind::kNothing;
      out.type = t_nothing_;
      return out;
    case ast::ExprKind::kStart:
    case ast::ExprKind::kGoal:
    case ast::ExprKind::kHome: return lower_context(e, s);
    case ast::ExprKind::kCall: return lower_call(e, s);
    case ast::ExprKind::kObjects: return lower_objects(e);
    case ast::ExprKind::kSetLit: return lower_set_literal(e, s);
    case ast::ExprKind::kCandidates: return lower_candidates(e, s);
    case ast::ExprKind::kCompr: return lower_compr(e, s);
    case ast::ExprKind::kBinary: return lower_binary(e, s);
    case ast::ExprKind::kUnary: {
      ir::Expr a = lower_expr(*e.kids[0], s);
      if (e.un == ast::UnOp::kNot) {
        out.kind = ExprKind::kNot;
        check_assignable(a.type, t_bool_, a.loc, "operand of 'not'");
        out.type = t_bool_;
      } else {
        out.kind = ExprKind::kNeg;
        check_assignable(a.type, t_real_, a.loc, "operand of unary '-'");
        out.type = m_.types.kind(a.type) == TypeKind::kInt ? t_int_ : t_real_;
      }
      out.kids.push_back(std::move(a));
      return out;
    }
  }
  return out;
}

ir::Literal Lowerer::lower_literal(const ast::Literal& l, Scope& s) {
  ir::Literal out;
  out.loc = l.loc;
  const GlobalName* g = global(l.fluent);
  if (!g || g->kind != GlobalName::kFluent) {
    if (g)
      diags_.report(DiagKind::NotAValue, l.fluent_loc, {l.fluent, "not a fluent"});
    else
      diags_.report(DiagKind::UnknownFluent, l.fluent_loc,
                    {l.fluent, did_you_mean(l.fluent, names_of(GlobalName::kFluent))});
    // Lower the parts anyway, for their own errors, and keep them: the
    // variables they use are used (an operator's target), and in a conflict a
    // fresh name binds as it would in a known fluent's literal.
    auto part = [&](const ast::Expr& e) {
      if (s.mode == Scope::kConflict && e.kind == ast::ExprKind::kName && !s.visible.count(e.name) &&
          !global(e.name)) {
        add_slot(s, e.name, t_unknown_, ir::SlotKind::kPattern, e.loc);
      }
      return lower_expr(e, s);
    };
    for (const auto& a : l.args) out.args.push_back(part(*a));
    if (l.value) out.value = part(*l.value);
    return out;
  }
  out.fluent = ir::FluentId(g->index);
  const ir::Fluent& f = m_.fluents[g->index];
  if (f.computed && s.mode != Scope::kConflict)
    world_uses_.push_back({"computed fluent", l.fluent, l.fluent_loc,
                           f.test.valid() && m_.builtins[f.test.index()].declared()});
  bool arity_ok = l.args.size() == f.params.size();
  if (!arity_ok) {
    diags_.report(DiagKind::Arity, l.loc,
                  {"fluent", l.fluent, std::to_string(f.params.size()), f.params.size() == 1 ? "" : "s",
                   std::to_string(l.args.size()), l.args.size() == 1 ? "was" : "were"});
  }
  for (size_t i = 0; i < l.args.size(); ++i) {
    ir::Expr a;
    if (s.mode == Scope::kConflict && l.args[i]->kind == ast::ExprKind::kName &&
        !s.visible.count(l.args[i]->name) && !global(l.args[i]->name) && i < f.params.size()) {
      // Conflict variables are bound by matching and typed by position.
      add_slot(s, l.args[i]->name, f.params[i].type, ir::SlotKind::kPattern, l.args[i]->loc);
    }
    a = lower_expr(*l.args[i], s);
    if (arity_ok) {
      check_assignable(a.type, f.params[i].type, a.loc,
                       "argument " + std::to_string(i + 1) + " ('" + m_.name(f.params[i].name) + "') of '" +
                           l.fluent + "'");
    }
    out.args.push_back(std::move(a));
  }
  if (!arity_ok) out.fluent = ir::FluentId();
  bool is_bool = m_.types.kind(f.value) == TypeKind::kBool;
  if (!l.value) {
    if (!is_bool) {
      diags_.report(DiagKind::NotBoolFluent, l.loc,
                    {l.fluent, tname(f.value), l.negated ? "not " + l.fluent + "(...)" : l.fluent + "(...)"});
    }
    out.value.kind = ExprKind::kBool;
    out.value.i = l.negated ? 0 : 1;
    out.value.type = t_bool_;
    out.value.loc = l.loc;
    return out;
  }
  if (s.mode == Scope::kConflict && l.value->kind == ast::ExprKind::kName &&
      !s.visible.count(l.value->name) && !global(l.value->name)) {
    add_slot(s, l.value->name, f.value, ir::SlotKind::kPattern, l.value->loc);
  }
  out.value = lower_expr(*l.value, s);
  check_assignable(out.value.type, f.value, out.value.loc, "value of '" + l.fluent + "'");
  return out;
}

}  // namespace hpn::frontend
