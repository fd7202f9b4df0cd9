// The language server's answers to requests about a position or a document
// (hover, definition, references, symbols, completion, signature help,
// rename, formatting, semantic tokens, quick fixes, folding).
#include <algorithm>
#include <cctype>
#include <regex>
#include <set>

#include "frontend/format.h"
#include "frontend/lower.h"
#include "ir/stdlib_signatures.h"
#include "lsp/server.h"

namespace hpn::lsp {

using frontend::Tok;

namespace {

// LSP's SymbolKind and CompletionItemKind numbers.
int symbol_kind(SymKind k) {
  switch (k) {
    case SymKind::kDomain: return 2;     // Module
    case SymKind::kProblem: return 2;    // Module
    case SymKind::kType: return 5;       // Class
    case SymKind::kFluent: return 7;     // Property
    case SymKind::kOperator: return 12;  // Function
    case SymKind::kBuiltin: return 12;   // Function
    case SymKind::kObject: return 14;    // Constant
    case SymKind::kRegion: return 14;    // Constant
    case SymKind::kVariable: return 13;  // Variable
  }
  return 13;
}

int completion_kind(SymKind k) {
  switch (k) {
    case SymKind::kDomain:
    case SymKind::kProblem: return 9;  // Module
    case SymKind::kType: return 7;     // Class
    case SymKind::kFluent: return 10;  // Property
    case SymKind::kOperator:
    case SymKind::kBuiltin: return 3;  // Function
    case SymKind::kObject:
    case SymKind::kRegion: return 21;   // Constant
    case SymKind::kVariable: return 6;  // Variable
  }
  return 1;
}

// The types the language knows without declarations.
const std::set<std::string>& builtin_types() {
  static const std::set<std::string> t = {"bool", "int",   "real",   "string", "region", "pose",
                                          "path", "state", "entity", "set",    "seq"};
  return t;
}

// Words that are keywords only where they stand (problems and worlds).
const std::set<std::string>& contextual_keywords() {
  static const std::set<std::string> k = {"object", "workspace", "robot",   "obstacle", "body",
                                          "rect",   "box",       "polygon", "at"};
  return k;
}

json markdown(const std::string& code, const std::string& doc) {
  std::string v = "```hpn\n" + code + "\n```";
  if (!doc.empty()) v += "\n\n" + doc;
  return {{"kind", "markdown"}, {"value", v}};
}

std::string hover_code(const Symbol& s) {
  if (s.kind == SymKind::kBuiltin) return "(" + s.builtin_kind + ") " + s.detail;
  if (s.kind == SymKind::kVariable) return "(variable) " + s.detail;
  return s.detail;
}

}  // namespace

json Server::hover(const json& params) {
  At w;
  if (!at(params, &w) || !w.occurrence) return nullptr;
  const auto& sf = *w.source;
  const Occurrence* o = w.occurrence;
  Analysis& a = *w.analysis;
  json range = range_json(sf, o->offset, o->length);
  if (o->symbol < 0) {
    std::string word = sf.text.substr(o->offset, o->length);
    if (builtin_types().count(word))
      return {{"contents", markdown("(type) " + word, "a built-in type")}, {"range", range}};
    return nullptr;
  }
  const Symbol& s = a.index()->symbols()[static_cast<size_t>(o->symbol)];
  return {{"contents", markdown(hover_code(s), s.doc)}, {"range", range}};
}

json Server::definition(const json& params) {
  At w;
  if (!at(params, &w) || !w.occurrence || w.occurrence->symbol < 0) return nullptr;
  Analysis& a = *w.analysis;
  const auto& sm = a.compilation->sources();
  const Occurrence* o = w.occurrence;
  const Symbol& s = a.index()->symbols()[static_cast<size_t>(o->symbol)];
  if (s.path.empty()) return nullptr;  // a built-in: no source
  return {{"uri", path_to_uri(s.path)}, {"range", range_json(sm.file(s.file), s.offset, s.length)}};
}

json Server::references(const json& params) {
  At w;
  if (!at(params, &w) || !w.occurrence || w.occurrence->symbol < 0) return json::array();
  Analysis& a = *w.analysis;
  const Occurrence* o = w.occurrence;
  bool with_decl = params.value("context", json::object()).value("includeDeclaration", true);
  std::string key = a.index()->key(o->symbol);
  std::set<std::string> seen;
  json out = json::array();
  for (Analysis* r : related(a)) {
    int sym = r->index()->find_key(key);
    if (sym < 0) continue;
    const auto& sm = r->compilation->sources();
    for (const auto& occ : r->index()->occurrences_of(sym)) {
      if (occ.declaration && !with_decl) continue;
      std::string path = normal_path(sm.file(occ.file).path);
      if (!seen.insert(path + ":" + std::to_string(occ.offset)).second) continue;
      out.push_back(
          {{"uri", path_to_uri(path)}, {"range", range_json(sm.file(occ.file), occ.offset, occ.length)}});
    }
  }
  return out;
}

json Server::document_symbols(const json& params) {
  At w;
  json out = json::array();
  if (!at(params, &w)) return out;
  const Document* d = w.doc;
  Analysis& a = *w.analysis;
  const auto f = w.file;
  const auto& sf = *w.source;
  const auto& syms = a.index()->symbols();
  auto item = [&](const Symbol& s) {
    return json{{"name", s.name},
                {"detail", s.detail},
                {"kind", symbol_kind(s.kind)},
                {"range", range_json(sf, s.extent_begin, s.extent_end - s.extent_begin)},
                {"selectionRange", range_json(sf, s.offset, s.length)}};
  };
  for (size_t i = 0; i < syms.size(); ++i) {
    const Symbol& s = syms[i];
    if (s.file != f || s.path != d->path || s.length == 0 || s.kind == SymKind::kVariable) continue;
    json j = item(s);
    if (s.kind == SymKind::kOperator) {
      json kids = json::array();
      for (size_t v = 0; v < syms.size(); ++v) {
        if (syms[v].kind == SymKind::kVariable && syms[v].container == static_cast<int>(i))
          kids.push_back(item(syms[v]));
      }
      j["children"] = kids;
    }
    out.push_back(j);
  }
  return out;
}

json Server::workspace_symbols(const json& params) {
  std::string query = params.value("query", std::string());
  std::transform(query.begin(), query.end(), query.begin(), [](unsigned char c) { return std::tolower(c); });
  json out = json::array();
  std::set<std::string> seen;
  std::vector<std::string> paths;
  for (const auto& [path, d] : docs_) paths.push_back(path);
  for (const auto& path : paths) {
    Analysis& a = analysis(path);
    const auto& sm = a.compilation->sources();
    const auto& syms = a.index()->symbols();
    for (size_t i = 0; i < syms.size(); ++i) {
      const Symbol& s = syms[i];
      if (s.path.empty() || s.length == 0 || s.kind == SymKind::kVariable) continue;
      std::string low = s.name;
      std::transform(low.begin(), low.end(), low.begin(), [](unsigned char c) { return std::tolower(c); });
      if (low.find(query) == std::string::npos) continue;
      if (!seen.insert(a.index()->key(static_cast<int>(i))).second) continue;
      out.push_back(
          {{"name", s.name},
           {"kind", symbol_kind(s.kind)},
           {"containerName", sym_kind_name(s.kind)},
           {"location",
            {{"uri", path_to_uri(s.path)}, {"range", range_json(sm.file(s.file), s.offset, s.length)}}}});
    }
  }
  return out;
}

namespace {

// What precedes the cursor at `off`: the tokens (not comments, not the
// identifier being typed), whether it is inside the '(' of a name, and
// whether it starts a line.
struct Before {
  std::vector<const frontend::Token*> toks;
  bool in_args = false;
  bool line_start = false;
  Tok prev(size_t k) const { return toks.size() > k ? toks[toks.size() - 1 - k]->kind : Tok::kEof; }
};

Before tokens_before(const frontend::Tokens& toks, const frontend::SourceFile& sf, uint32_t off) {
  Before b;
  for (const auto& t : toks) {
    if (t.kind == Tok::kEof || t.offset >= off) break;
    if (t.kind == Tok::kComment) continue;
    b.toks.push_back(&t);
  }
  if (!b.toks.empty() && b.toks.back()->kind == Tok::kIdent &&
      b.toks.back()->offset + b.toks.back()->length >= off)
    b.toks.pop_back();
  int depth = 0;
  for (size_t i = b.toks.size(); i-- > 0;) {
    if (b.toks[i]->kind == Tok::kRParen) ++depth;
    if (b.toks[i]->kind == Tok::kLParen && depth-- == 0) {
      b.in_args = true;
      break;
    }
  }
  b.line_start =
      b.toks.empty() || toks.empty() || sf.line_col(off).first != sf.line_col(b.toks.back()->offset).first;
  return b;
}

}  // namespace

json Server::completion(const json& params) {
  json items = json::array();
  auto add = [&](const std::string& label, int kind, const std::string& detail,
                 const std::string& doc_text = "") {
    json it = {{"label", label}, {"kind", kind}};
    if (!detail.empty()) it["detail"] = detail;
    if (!doc_text.empty()) it["documentation"] = {{"kind", "markdown"}, {"value", doc_text}};
    items.push_back(it);
  };
  auto snippet = [&](const std::string& label, const std::string& body, const std::string& detail) {
    items.push_back(
        {{"label", label}, {"kind", 15}, {"insertText", body}, {"insertTextFormat", 2}, {"detail", detail}});
  };
  At w;
  if (!at(params, &w)) return {{"isIncomplete", false}, {"items", items}};
  Analysis& a = *w.analysis;
  const auto file = w.file;
  const uint32_t off = w.offset;
  const Before before = tokens_before(a.index()->tokens(file), *w.source, off);
  int container = a.index()->container_at(file, off);
  const auto& syms = a.index()->symbols();
  auto globals = [&](std::initializer_list<SymKind> kinds, const std::string& builtin_kind = "") {
    std::set<std::string> seen;
    for (const auto& s : syms) {
      if (std::find(kinds.begin(), kinds.end(), s.kind) == kinds.end() || (s.length == 0 && !s.path.empty()))
        continue;
      if (s.kind == SymKind::kBuiltin && !builtin_kind.empty() && s.builtin_kind != builtin_kind) continue;
      if (s.kind == SymKind::kOperator && s.name == "conflict") continue;
      if (!seen.insert(s.name).second) continue;
      add(s.name, completion_kind(s.kind), hover_code(s), s.doc);
    }
  };
  auto variables = [&]() {
    for (int v : a.index()->variables_at(file, off)) {
      const Symbol& s = syms[static_cast<size_t>(v)];
      add(s.name, 6, s.detail);
    }
  };
  if (before.prev(0) == Tok::kPrim) {
    globals({SymKind::kBuiltin}, "primitive");
    add("none", 14, "a definitional operator: no primitive");
  } else if (before.prev(0) == Tok::kTest) {
    globals({SymKind::kBuiltin}, "test");
  } else if (before.prev(0) == Tok::kColon && before.prev(1) == Tok::kInt && before.prev(2) == Tok::kPre) {
    globals({SymKind::kFluent});
    add("forall", 14, "forall X in SET. LITERAL");
  } else if (before.prev(0) == Tok::kEffect || before.prev(0) == Tok::kAchieves ||
             before.prev(0) == Tok::kInit || before.prev(0) == Tok::kGoal ||
             (before.prev(0) == Tok::kAnd && !before.in_args)) {
    globals({SymKind::kFluent});
    if (before.prev(0) == Tok::kEffect) add("forall", 14, "forall X: TYPE. LITERAL");
  } else if (before.prev(0) == Tok::kColon || before.prev(0) == Tok::kLt) {
    globals({SymKind::kType});
    for (const auto& t : builtin_types()) add(t, 7, "built-in type");
  } else if (before.in_args || before.prev(0) == Tok::kAssign || before.prev(0) == Tok::kIn ||
             before.prev(0) == Tok::kEqEq || before.prev(0) == Tok::kComma ||
             before.prev(0) == Tok::kLBrace) {
    variables();
    globals({SymKind::kObject, SymKind::kRegion});
    globals({SymKind::kBuiltin}, "function");
    globals({SymKind::kBuiltin}, "suggester");
    for (const char* k : {"start", "goal", "home", "nothing", "true", "false", "objects"}) add(k, 14, "");
  } else if (before.line_start && container >= 0) {
    for (const char* k : {"define", "exists", "pre", "effect", "prim", "cost"}) add(k, 14, "clause");
    snippet("pre", "pre ${1:0}: ${2:Fluent}(${3})", "a precondition at a level");
  } else if (before.line_start) {
    for (const char* k :
         {"import", "type", "fluent", "operator", "conflict", "object", "init", "goal", "world"})
      add(k, 14, "declaration");
    snippet("operator",
            "operator ${1:Name}(${2:X}: ${3:Type})\n  achieves ${4:Fluent}(${2:X})\n{\n  pre 0: $0\n  prim "
            "none\n}",
            "an operator with one precondition");
    snippet("fluent", "fluent ${1:Name}(${2:x}: ${3:Type}): bool", "a boolean fluent");
  } else {
    variables();
    globals({SymKind::kFluent, SymKind::kObject, SymKind::kRegion, SymKind::kType});
  }
  return {{"isIncomplete", false}, {"items", items}};
}

json Server::signature_help(const json& params) {
  At w;
  if (!at(params, &w)) return nullptr;
  Analysis& a = *w.analysis;
  const uint32_t off = w.offset;
  const auto& toks = a.index()->tokens(w.file);
  std::vector<const frontend::Token*> before;
  for (const auto& t : toks) {
    if (t.kind == Tok::kEof || t.offset >= off) break;
    if (t.kind != Tok::kComment) before.push_back(&t);
  }
  int depth = 0, commas = 0;
  for (size_t i = before.size(); i-- > 0;) {
    Tok k = before[i]->kind;
    if (k == Tok::kRParen || k == Tok::kRBrace) ++depth;
    if ((k == Tok::kLParen || k == Tok::kLBrace) && depth-- == 0) {
      if (k != Tok::kLParen || i == 0 || before[i - 1]->kind != Tok::kIdent) return nullptr;
      const Occurrence* o = a.index()->occurrence_at(w.doc->path, before[i - 1]->offset);
      if (!o || o->symbol < 0) return nullptr;
      const Symbol& s = a.index()->symbols()[static_cast<size_t>(o->symbol)];
      std::string label;
      if (s.kind == SymKind::kBuiltin)
        label = s.detail;
      else if (s.kind == SymKind::kFluent)
        label = s.detail.substr(std::string("fluent ").size());
      else
        return nullptr;
      // Parameters: the label's top-level comma-separated parts between its first parentheses.
      json ps = json::array();
      size_t open = label.find('('), close = open;
      int dd = 0;
      for (size_t j = open; j < label.size(); ++j) {
        if (label[j] == '(' || label[j] == '<') ++dd;
        if (label[j] == ')' || label[j] == '>') --dd;
        if (dd == 0) {
          close = j;
          break;
        }
      }
      size_t start = open + 1;
      dd = 0;
      for (size_t j = open + 1; j <= close && open != std::string::npos; ++j) {
        if (label[j] == '(' || label[j] == '<') ++dd;
        if (label[j] == ')' || label[j] == '>') --dd;
        if ((label[j] == ',' && dd == 0) || j == close) {
          if (j > start) ps.push_back({{"label", {start, j}}});
          start = j + 2;
        }
      }
      return {{"signatures", {{{"label", label}, {"parameters", ps}, {"documentation", s.doc}}}},
              {"activeSignature", 0},
              {"activeParameter", commas}};
    }
    if (k == Tok::kComma && depth == 0) ++commas;
  }
  return nullptr;
}

json Server::prepare_rename(const json& params) {
  At w;
  if (!at(params, &w)) return nullptr;
  const Occurrence* o = w.occurrence;
  if (!o || o->symbol < 0) throw std::runtime_error("nothing to rename here");
  const Symbol& s = w.analysis->index()->symbols()[static_cast<size_t>(o->symbol)];
  const auto& sf = *w.source;
  if (s.kind == SymKind::kBuiltin) throw std::runtime_error("'" + s.name + "' is a built-in");
  return {{"range", range_json(sf, o->offset, o->length)}, {"placeholder", s.name}};
}

json Server::rename(const json& params) {
  At w;
  if (!at(params, &w)) return nullptr;
  Analysis& a = *w.analysis;
  const Occurrence* o = w.occurrence;
  std::string to = params.value("newName", std::string());
  if (!o || o->symbol < 0) throw std::runtime_error("nothing to rename here");
  const Symbol s = a.index()->symbols()[static_cast<size_t>(o->symbol)];
  if (s.kind == SymKind::kBuiltin)
    throw std::runtime_error("'" + s.name + "' is a built-in: it cannot be renamed");
  if (!stdlib_dir_.empty() && s.path.rfind(normal_path(stdlib_dir_) + "/", 0) == 0)
    throw std::runtime_error("'" + s.name + "' is declared in the standard library (" + s.path + ")");
  // The new name must lex as one identifier, and keep its role.
  frontend::SourceManager sm;
  frontend::DiagEngine scratch;
  auto toks = frontend::lex(sm, sm.add("name", to), scratch);
  if (scratch.has_errors() || toks.size() != 2 || toks[0].kind != Tok::kIdent || toks[0].text != to)
    throw std::runtime_error("'" + to + "' is not a name (a keyword, or not an identifier)");
  if (s.kind == SymKind::kVariable && !frontend::looks_like_variable(to))
    throw std::runtime_error("a variable's name starts with a capital letter or '?': '" + to +
                             "' would name a constant");
  if (s.kind != SymKind::kVariable && s.kind != SymKind::kOperator && frontend::looks_like_variable(to) &&
      (s.kind == SymKind::kObject || s.kind == SymKind::kRegion))
    throw std::runtime_error("'" + to +
                             "' looks like a variable: objects and regions start with a lower-case letter");
  if (to == s.name) return {{"changes", json::object()}};
  std::vector<Analysis*> all = related(a);
  std::string key = a.index()->key(o->symbol);
  for (Analysis* r : all) {
    // A clash: the new name already declared where the renamed one is visible.
    for (const auto& other : r->index()->symbols()) {
      if (other.name != to || other.length == 0) continue;
      bool same_space = s.kind == SymKind::kVariable
                            ? (other.kind == SymKind::kVariable && other.path == s.path &&
                               r->index()->symbols().size() > 0 && other.container >= 0 &&
                               r->index()->key(other.container) == a.index()->key(s.container)) ||
                                  (other.kind != SymKind::kVariable && other.kind != SymKind::kOperator)
                            : (s.kind == SymKind::kOperator) == (other.kind == SymKind::kOperator) &&
                                  other.kind != SymKind::kVariable;
      if (same_space)
        throw std::runtime_error("'" + to + "' is already declared as a " + sym_kind_name(other.kind) +
                                 (other.path.empty() ? "" : " in " + other.path));
    }
  }
  json changes = json::object();
  std::set<std::string> seen;
  for (Analysis* r : all) {
    int sym = r->index()->find_key(key);
    if (sym < 0) continue;
    const auto& rsm = r->compilation->sources();
    for (const auto& occ : r->index()->occurrences_of(sym)) {
      std::string path = normal_path(rsm.file(occ.file).path);
      if (!seen.insert(path + ":" + std::to_string(occ.offset)).second) continue;
      changes[path_to_uri(path)].push_back(
          {{"range", range_json(rsm.file(occ.file), occ.offset, occ.length)}, {"newText", to}});
    }
  }
  return {{"changes", changes}};
}

json Server::formatting(const json& params) {
  const Document* d = doc(params);
  if (!d) return nullptr;
  if (frontend::pddl::looks_like_pddl(d->text)) return json::array();
  frontend::SourceManager sm;
  frontend::DiagEngine diags;
  uint32_t f = sm.add(d->path, d->text);
  std::string out;
  if (!frontend::format_source(sm, f, diags, &out))
    throw std::runtime_error("the file does not lex cleanly: fix its errors first");
  if (out == d->text) return json::array();
  return {{{"range", range_json(sm.file(f), 0, static_cast<uint32_t>(d->text.size()))}, {"newText", out}}};
}

namespace {

// The legend's token types, in its order (initialize).
enum SemanticType {
  kKeyword,
  kType,
  kFunction,
  kVariable,
  kParameter,
  kProperty,
  kEnumMember,
  kComment,
  kString,
  kNumber,
  kNamespace,
  kMacro
};

// A resolved name's token type; a built-in also gets modifier 2 (defaultLibrary).
int token_type(const Symbol& s, int* mods) {
  switch (s.kind) {
    case SymKind::kDomain:
    case SymKind::kProblem: return kNamespace;
    case SymKind::kType: return kType;
    case SymKind::kFluent: return kProperty;
    case SymKind::kOperator: return kFunction;
    case SymKind::kBuiltin: *mods |= 2; return kMacro;
    case SymKind::kObject:
    case SymKind::kRegion: return kEnumMember;
    case SymKind::kVariable: return s.detail.rfind("parameter", 0) == 0 ? kParameter : kVariable;
  }
  return -1;
}

}  // namespace

json Server::semantic_tokens(const json& params) {
  const Document* d = doc(params);
  if (!d) return nullptr;
  Analysis& a = analysis(d->path);
  int f = a.index()->file_of(d->path);
  json data = json::array();
  if (f < 0) return {{"data", data}};
  auto file = static_cast<uint32_t>(f);
  const auto& sf = a.compilation->sources().file(file);
  const auto& toks = a.index()->tokens(file);
  const auto& occs = a.index()->occurrences();
  uint32_t last_line = 0, last_char = 0;
  size_t oi = std::lower_bound(occs.begin(), occs.end(), file,
                               [](const Occurrence& o, uint32_t fl) { return o.file < fl; }) -
              occs.begin();
  for (const auto& t : toks) {
    if (t.kind == Tok::kEof) break;
    int type = -1, mods = 0;
    if (t.kind == Tok::kComment)
      type = kComment;
    else if (t.kind == Tok::kString)
      type = kString;
    else if (t.kind == Tok::kInt || t.kind == Tok::kReal)
      type = kNumber;
    else if (frontend::is_reserved(t.kind))
      type = kKeyword;
    else if (t.kind == Tok::kIdent) {
      while (oi < occs.size() && occs[oi].file == file && occs[oi].offset < t.offset) ++oi;
      const Occurrence* o =
          oi < occs.size() && occs[oi].file == file && occs[oi].offset == t.offset ? &occs[oi] : nullptr;
      if (o && o->symbol >= 0) {
        const Symbol& s = a.index()->symbols()[static_cast<size_t>(o->symbol)];
        if (o->declaration) mods |= 1;
        type = token_type(s, &mods);
      } else if (builtin_types().count(t.text)) {
        type = kType;
        mods |= 2;
      } else if (contextual_keywords().count(t.text) || t.text == "region") {
        type = kKeyword;
      }
    }
    if (type < 0) continue;
    // One token per line: a comment never spans lines; others cannot.
    Position p = position_of(sf, t.offset);
    Position e = position_of(sf, t.offset + t.length);
    uint32_t len = e.line == p.line ? e.character - p.character : 1;
    data.push_back(p.line - last_line);
    data.push_back(p.line == last_line ? p.character - last_char : p.character);
    data.push_back(len);
    data.push_back(type);
    data.push_back(mods);
    last_line = p.line;
    last_char = p.character;
  }
  return {{"data", data}};
}

json Server::code_actions(const json& params) {
  const Document* d = doc(params);
  json out = json::array();
  if (!d) return out;
  const json& ctx = params.value("context", json::object());
  const json& diags = ctx.value("diagnostics", json::array());
  if (!diags.is_array()) return out;
  static const std::regex mean("did you mean '([^']+)'");
  for (const auto& dg : diags) {
    if (!dg.is_object() || !dg.contains("message") || !dg["message"].is_string() || !dg.contains("range"))
      continue;
    std::smatch m;
    const std::string msg = dg["message"];
    if (!std::regex_search(msg, m, mean)) continue;
    std::string fix = m[1];
    out.push_back({{"title", "Change to '" + fix + "'"},
                   {"kind", "quickfix"},
                   {"diagnostics", {dg}},
                   {"isPreferred", true},
                   {"edit", {{"changes", {{d->uri, {{{"range", dg["range"]}, {"newText", fix}}}}}}}}});
  }
  return out;
}

json Server::folding_ranges(const json& params) {
  const Document* d = doc(params);
  json out = json::array();
  if (!d) return out;
  Analysis& a = analysis(d->path);
  int f = a.index()->file_of(d->path);
  if (f < 0) return out;
  auto file = static_cast<uint32_t>(f);
  const auto& sf = a.compilation->sources().file(file);
  for (const auto& s : a.index()->symbols()) {
    if (s.file != file || s.path != d->path || s.length == 0 || s.kind == SymKind::kVariable) continue;
    uint32_t l0 = position_of(sf, s.extent_begin).line, l1 = position_of(sf, s.extent_end).line;
    if (l1 > l0) out.push_back({{"startLine", l0}, {"endLine", l1}});
  }
  // The world block, and runs of comment lines.
  const auto& toks = a.index()->tokens(file);
  for (size_t i = 0; i < toks.size(); ++i) {
    if (toks[i].kind == Tok::kWorld) {
      int depth = 0;
      for (size_t j = i + 1; j < toks.size(); ++j) {
        if (toks[j].kind == Tok::kLBrace) ++depth;
        if (toks[j].kind == Tok::kRBrace && --depth == 0) {
          uint32_t l0 = position_of(sf, toks[i].offset).line, l1 = position_of(sf, toks[j].offset).line;
          if (l1 > l0) out.push_back({{"startLine", l0}, {"endLine", l1}});
          break;
        }
      }
    }
    if (toks[i].kind == Tok::kComment &&
        (i == 0 || toks[i - 1].kind != Tok::kComment || toks[i].newlines_before != 1)) {
      size_t j = i;
      while (j + 1 < toks.size() && toks[j + 1].kind == Tok::kComment && toks[j + 1].newlines_before == 1)
        ++j;
      uint32_t l0 = position_of(sf, toks[i].offset).line, l1 = position_of(sf, toks[j].offset).line;
      if (l1 > l0) out.push_back({{"startLine", l0}, {"endLine", l1}, {"kind", "comment"}});
    }
  }
  return out;
}

}  // namespace hpn::lsp
