// The check of a registration (registration.h): its declaration is compiled
// as the only declaration of a domain, so the parser and the lowering report
// what they would report in every domain it is used in.
#include "python/registration.h"

#include <algorithm>
#include <map>
#include <set>
#include <vector>

#include "frontend/compile.h"
#include "frontend/lexer.h"
#include "ir/builtin.h"

namespace hpn::python {
namespace {

using frontend::Compilation;
using frontend::Diagnostic;

const std::vector<std::string> kKinds = {"test", "function", "suggester", "primitive"};

// "" when `name` is one identifier, as a domain would write it.
std::string name_error(const std::string& name) {
  frontend::SourceManager sm;
  frontend::DiagEngine diags;
  uint32_t file = sm.add("name", name);
  frontend::Tokens toks = frontend::lex(sm, file, diags);
  bool one = toks.size() == 2 && toks[0].offset == 0 && toks[0].length == name.size() && !diags.has_errors();
  if (one && toks[0].kind == frontend::Tok::kIdent) return "";
  if (one && frontend::is_reserved(toks[0].kind))
    return "'" + name + "' is a reserved word of the language and cannot name a built-in";
  return "'" + name + "' is not a name: a built-in is named by one identifier (letters, digits and '_')";
}

// What an empty (or blank) signature lacks, with a signature of the kind's shape.
std::string empty_signature_error(ir::BuiltinKind k) {
  std::string what = "the signature is empty: write the parameters";
  switch (k) {
    case ir::BuiltinKind::kTest: return what + " and the result, as '(a: Town, b: Town): bool'";
    case ir::BuiltinKind::kFunction: return what + " and the result, as '(a: Town, b: Town): real'";
    case ir::BuiltinKind::kSuggester: return what + " and the result, as '(a: Town): seq<Town>'";
    case ir::BuiltinKind::kPrimitive: return what + ", as '(from: Town, to: Town)'";
  }
  return what;
}

// The errors, each with its line of the compiled text and a caret under it.
std::string render(const Compilation& c, const std::vector<const Diagnostic*>& errors) {
  std::string out;
  for (const Diagnostic* d : errors) {
    frontend::DiagView v = frontend::view_of(c.sources(), *d);
    if (!out.empty()) out += "\n";
    out += v.message;
    if (v.line == 0) continue;
    std::string line(c.sources().file(d->loc.file).line_text(v.line));
    size_t room = line.size() + 1 > v.column ? line.size() + 1 - v.column : 1;
    size_t width = std::max<size_t>(1, std::min<size_t>(d->loc.length, room));
    out += "\n    " + line + "\n    " + std::string(v.column - 1, ' ') + "^" + std::string(width - 1, '~');
  }
  return out;
}

std::vector<const Diagnostic*> errors_of(Compilation& c) {
  std::vector<const Diagnostic*> out;
  for (const auto& d : c.diags().diagnostics()) {
    if (d.severity == frontend::Severity::Error) out.push_back(&d);
  }
  return out;
}

// The named types of a declaration, by the offset where each is written.
void named_types(const frontend::ast::TypeExpr& t, std::map<uint32_t, std::string>* out) {
  if (t.kind == frontend::ast::TypeExpr::kNamed) {
    (*out)[t.loc.offset] = t.name;
  } else if (t.elem) {
    named_types(*t.elem, out);
  }
}

// "" when the domain holds exactly the one built-in `name`.
std::string shape_error(const frontend::ast::Domain& d, const std::string& name) {
  size_t n = d.imports.size() + d.types.size() + d.fluents.size() + d.builtins.size() + d.conflicts.size() +
             d.operators.size();
  if (n == 1 && d.builtins.size() == 1 && d.builtins[0].name == name) return "";
  return "the signature must be a parameter list and a result, as '(a: Town, b: Town): real', and nothing "
         "after them";
}

}  // namespace

std::string registration_error(const std::string& name, const std::string& kind,
                               const std::string& signature) {
  std::string why = name_error(name);
  if (!why.empty()) return why;
  ir::BuiltinKind k;
  if (!ir::builtin_kind_of(kind, &k)) {
    return "kind must be test, function, suggester or primitive, not '" + kind + "'" +
           frontend::did_you_mean(kind, kKinds);
  }
  if (signature.find_first_not_of(" \t\r\n") == std::string::npos) return empty_signature_error(k);
  const std::string text = "domain registration\nbuiltin " + kind + " " + name + signature + "\n";
  Compilation first("");
  first.compile_text(text, "");
  // The types it names that this domain lacks are left to the domains that
  // use it: they are declared below, and the declaration compiled again.
  if (!first.domain_ast()) return render(first, errors_of(first));
  std::map<uint32_t, std::string> types;
  const frontend::ast::Domain& domain = first.domain_ast()->domain;
  for (const auto& b : domain.builtins) {
    for (const auto& p : b.params) named_types(p.type, &types);
    if (b.has_result) named_types(b.result, &types);
  }
  std::set<std::string> stubs;
  std::vector<const Diagnostic*> errors;
  for (const Diagnostic* d : errors_of(first)) {
    auto t = types.find(d->loc.offset);
    if (d->kind == frontend::DiagKind::UnknownType && t != types.end())
      stubs.insert(t->second);
    else
      errors.push_back(d);
  }
  if (!errors.empty()) return render(first, errors);
  why = shape_error(domain, name);
  if (!why.empty() || stubs.empty()) return why;
  if (stubs.count(name)) return "'" + name + "' cannot name both the built-in and a type of its signature";
  std::string with_types = text;
  for (const auto& t : stubs) with_types += "type " + t + "\n";
  Compilation second("");
  second.compile_text(with_types, "");
  // A name that cannot be a type in any domain (a stdlib built-in's) is
  // refused on its `type` line, and then unknown where the signature names
  // it: only that second error is the registration's.
  errors.clear();
  for (const Diagnostic* d : errors_of(second)) {
    if (d->loc.offset < text.size()) errors.push_back(d);
  }
  return render(second, errors);
}

}  // namespace hpn::python
