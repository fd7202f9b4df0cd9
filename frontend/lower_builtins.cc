// Lowering of `builtin` declarations: external built-ins' signatures
// (docs/extending.md), appended to the module's registry after the stdlib's
// rows, so calls, computed fluents and `prim` clauses are checked against them
// exactly as against the stdlib's. What implements them (a plugin, Python) is
// decided when the problem is run, not here.
#include <set>

#include "frontend/lower_internal.h"

namespace hpn::frontend {

// Without reporting: does every type a declaration names exist here? A
// registration's built-in over types this domain lacks is one it cannot use.
bool Lowerer::type_resolves(const ast::TypeExpr& t) const {
  if (t.kind != ast::TypeExpr::kNamed) return type_resolves(*t.elem);
  static const std::set<std::string> builtin_types = {"bool", "int",  "real",  "string", "region",
                                                      "pose", "path", "state", "goal",   "entity"};
  if (builtin_types.count(t.name)) return true;
  const GlobalName* g = global(t.name);
  return g && g->kind == GlobalName::kType;
}

bool Lowerer::is_declared_builtin(const std::string& name) const {
  const GlobalName* g = global(name);
  return g && g->kind == GlobalName::kBuiltin && m_.builtins[g->index].declared();
}

void Lowerer::collect_builtins() {
  std::vector<const ast::Domain*> parts = in_.domain_parts;
  std::set<std::string> own;
  for (const auto* d : parts) {
    for (const auto& b : d->builtins) own.insert(b.name);
  }
  parts.insert(parts.end(), in_.registered.begin(), in_.registered.end());
  for (size_t part = 0; part < parts.size(); ++part) {
    bool registered = part >= in_.domain_parts.size();
    for (const auto& b : parts[part]->builtins) {
      if (registered && own.count(b.name)) continue;
      if (registered) {
        bool usable = !b.has_result || type_resolves(b.result);
        for (const auto& p : b.params) usable = usable && type_resolves(p.type);
        if (!usable) continue;
      }
      ir::BuiltinSig sig;
      sig.name = b.name;
      sig.loc = b.loc;
      if (!ir::builtin_kind_of(b.kind, &sig.kind)) {
        diags_.report(
            DiagKind::BadBuiltinDecl, b.kind_loc,
            {"'" + b.kind + "' is not a kind of built-in; write test, function, suggester or primitive" +
             did_you_mean(b.kind, {"test", "function", "suggester", "primitive"})});
        continue;
      }
      sig_types_ = true;
      std::vector<ir::TypeRef> ps;
      std::set<std::string> seen;
      for (const auto& p : b.params) {
        if (!seen.insert(p.name).second)
          diags_.report(DiagKind::DuplicateVariable, p.loc, {p.name, "built-in"});
        ps.push_back(lower_type(p.type));
        sig.params.push_back({p.name, tname(ps.back())});
      }
      ir::TypeRef result = b.has_result ? lower_type(b.result) : t_unknown_;
      sig_types_ = false;
      const auto& rn = m_.types.node(result);
      if (sig.kind == ir::BuiltinKind::kPrimitive && b.has_result) {
        diags_.report(DiagKind::BadBuiltinDecl, b.result.loc,
                      {"a primitive returns nothing; drop ': " + tname(result) + "'"});
      } else if (sig.kind != ir::BuiltinKind::kPrimitive && !b.has_result) {
        diags_.report(DiagKind::BadBuiltinDecl, b.decl_loc,
                      {"a " + b.kind + " needs a result type: write '): TYPE' after its parameters"});
      } else if (sig.kind == ir::BuiltinKind::kTest && result != t_bool_ && result != t_unknown_) {
        diags_.report(DiagKind::BadBuiltinDecl, b.result.loc, {"a test answers bool, not " + tname(result)});
      } else if (sig.kind == ir::BuiltinKind::kSuggester && rn.kind != ir::TypeKind::kSeq &&
                 result != t_unknown_) {
        diags_.report(DiagKind::BadBuiltinDecl, b.result.loc,
                      {"a suggester answers a sequence of candidates, seq<T>, not " + tname(result)});
      } else if (sig.kind == ir::BuiltinKind::kFunction && rn.kind == ir::TypeKind::kSeq) {
        diags_.report(DiagKind::BadBuiltinDecl, b.result.loc,
                      {"a function answers one value; a sequence of candidates is a suggester's answer"});
      }
      if (b.has_result && sig.kind != ir::BuiltinKind::kPrimitive) sig.result = tname(result);
      if (globals_.count(b.name)) {
        declare(b.name, GlobalName{GlobalName::kBuiltin, 0, b.loc});
        continue;
      }
      uint32_t index = static_cast<uint32_t>(m_.builtins.size());
      declare(b.name, GlobalName{GlobalName::kBuiltin, index, b.loc});
      sig.doc = registered ? "registered from outside the domain" : "declared in the domain";
      m_.builtins.push_back(std::move(sig));
      builtin_params_.push_back(std::move(ps));
      builtin_results_.push_back(result);
    }
  }
}

}  // namespace hpn::frontend
