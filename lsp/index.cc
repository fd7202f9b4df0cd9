// Building the symbol index of a compilation (see index.h).
#include "lsp/index.h"

#include <algorithm>
#include <cctype>
#include <set>

#include "frontend/lower.h"
#include "ir/stdlib_signatures.h"
#include "lsp/protocol.h"

namespace hpn::lsp {

namespace ast = frontend::ast;
using frontend::Tok;

const char* sym_kind_name(SymKind k) {
  switch (k) {
    case SymKind::kDomain: return "domain";
    case SymKind::kProblem: return "problem";
    case SymKind::kType: return "type";
    case SymKind::kFluent: return "fluent";
    case SymKind::kOperator: return "operator";
    case SymKind::kBuiltin: return "built-in";
    case SymKind::kObject: return "object";
    case SymKind::kRegion: return "region";
    case SymKind::kVariable: return "variable";
  }
  return "";
}

namespace {

// The source text of [begin, end) with runs of white space as one space.
std::string squeeze(const std::string& text, uint32_t begin, uint32_t end) {
  std::string out;
  bool space = false;
  for (uint32_t i = begin; i < end && i < text.size(); ++i) {
    if (std::isspace(static_cast<unsigned char>(text[i]))) {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += text[i];
  }
  return out;
}

bool top_keyword(Tok k) {
  return k == Tok::kDomain || k == Tok::kProblem || k == Tok::kImport || k == Tok::kType ||
         k == Tok::kFluent || k == Tok::kOperator || k == Tok::kConflict || k == Tok::kInit ||
         k == Tok::kGoal || k == Tok::kWorld;
}

// Index of the token starting at `offset` (or the first after it).
size_t token_at(const frontend::Tokens& toks, uint32_t offset) {
  auto it = std::lower_bound(toks.begin(), toks.end(), offset,
                             [](const frontend::Token& t, uint32_t o) { return t.offset < o; });
  return static_cast<size_t>(it - toks.begin());
}

// The comment lines right above token i (no blank line between), '#' stripped.
std::string doc_above(const frontend::Tokens& toks, size_t i) {
  std::vector<std::string> lines;
  size_t j = i;
  while (j > 0 && toks[j - 1].kind == Tok::kComment && toks[j].newlines_before == 1) {
    --j;
    std::string t = toks[j].text;
    size_t k = 0;
    while (k < t.size() && t[k] == '#') ++k;
    if (k < t.size() && t[k] == ' ') ++k;
    lines.insert(lines.begin(), t.substr(k));
  }
  std::string out;
  for (const auto& l : lines) out += (out.empty() ? "" : "\n") + l;
  return out;
}

// The end of the declaration starting at token i: the last token before the
// next top-level keyword outside braces (comments excluded).
uint32_t extent_end(const frontend::Tokens& toks, size_t i) {
  int depth = 0;
  uint32_t end = i < toks.size() ? toks[i].offset + toks[i].length : 0;
  for (size_t j = i + 1; j < toks.size() && toks[j].kind != Tok::kEof; ++j) {
    const auto& t = toks[j];
    if (depth == 0 && top_keyword(t.kind) && t.newlines_before > 0) break;
    if (depth == 0 && t.kind == Tok::kIdent && (t.text == "object" || t.text == "builtin") &&
        t.newlines_before > 0)
      break;
    if (t.kind == Tok::kLBrace) ++depth;
    if (t.kind == Tok::kRBrace) depth = std::max(0, depth - 1);
    if (t.kind != Tok::kComment) end = t.offset + t.length;
    if (depth == 0 && t.kind == Tok::kRBrace && toks[i].kind == Tok::kOperator) break;
  }
  return end;
}

}  // namespace

int Index::add(Symbol s) {
  int id = static_cast<int>(symbols_.size());
  if ((s.kind != SymKind::kBuiltin || !s.path.empty()) && s.file < files_.size()) {
    FileInfo& fi = files_[s.file];
    if (s.length > 0) fi.decls.emplace(s.offset, id);
    if (s.kind == SymKind::kOperator) fi.containers.push_back(id);
  }
  if (s.kind == SymKind::kVariable) variables_[s.container].emplace(s.name, id);
  symbols_.push_back(std::move(s));
  return id;
}

Index::Index(const frontend::Compilation& c) : sources_(c.sources()) {
  files_.resize(sources_.size());
  for (const auto& b : stdlib::builtin_signatures()) {
    Symbol s;
    s.kind = SymKind::kBuiltin;
    s.name = b.name;
    s.builtin_kind = ir::builtin_kind_name(b.kind);
    s.detail = b.name + "(";
    for (size_t i = 0; i < b.params.size(); ++i)
      s.detail += (i ? ", " : "") + b.params[i].name + ": " + b.params[i].type;
    s.detail += ")";
    if (!b.result.empty()) s.detail += " -> " + b.result;
    s.doc = b.doc;
    globals_.emplace(b.name, add(std::move(s)));
  }
  for (const auto& f : c.files()) {
    if (f.pddl >= 0 || f.file >= files_.size()) continue;
    index_file(c, f);
  }
  size_t tokens = 0;
  for (const auto& fi : files_) tokens += fi.tokens.size();
  occurrences_.reserve(tokens);
  for (uint32_t i = 0; i < files_.size(); ++i) {
    if (files_[i].indexed) resolve_file(i);
  }
  std::sort(occurrences_.begin(), occurrences_.end(), [](const Occurrence& a, const Occurrence& b) {
    return a.file != b.file ? a.file < b.file : a.offset < b.offset;
  });
}

void Index::index_file(const frontend::Compilation& c, const ast::File& f) {
  const frontend::SourceFile& sf = sources_.file(f.file);
  FileInfo& fi = files_[f.file];
  fi.path = normal_path(sf.path);
  frontend::DiagEngine scratch;
  fi.tokens = frontend::lex(sources_, f.file, scratch, true);
  fi.indexed = true;
  if (f.kind == ast::File::kDomain) index_domain(c, f, fi);
  if (f.kind == ast::File::kProblem) index_problem(f, fi);
}

// A symbol of `fi` named at `loc`, its extent the name.
Symbol Index::make(const FileInfo& fi, uint32_t file, SymKind k, const std::string& name, ir::SourceLoc loc) {
  Symbol s;
  s.kind = k;
  s.name = name;
  s.path = fi.path;
  s.file = file;
  s.offset = loc.offset;
  s.length = static_cast<uint32_t>(name.size());
  s.extent_begin = loc.offset;
  s.extent_end = loc.offset + s.length;
  return s;
}

// A top-level declaration whose keyword is the token before its name.
int Index::add_top(FileInfo& fi, Symbol s) {
  const auto& toks = fi.tokens;
  size_t i = token_at(toks, s.offset);
  size_t kw = i > 0 ? i - 1 : i;
  s.extent_begin = toks[kw].offset;
  s.extent_end = extent_end(toks, kw);
  s.doc = doc_above(toks, kw);
  int id = add(std::move(s));
  fi.top.push_back(id);
  return id;
}

void Index::index_domain(const frontend::Compilation& c, const ast::File& f, FileInfo& fi) {
  const auto& toks = fi.tokens;
  const std::string& text = sources_.file(f.file).text;
  const ast::Domain& d = f.domain;
  Symbol ds = make(fi, f.file, SymKind::kDomain, d.name, d.name_loc);
  ds.detail = "domain " + d.name;
  int id = add_top(fi, std::move(ds));
  if (&f == c.domain_ast() || domain_ < 0) domain_ = id;
  for (const auto& t : d.types) {
    Symbol s = make(fi, f.file, SymKind::kType, t.name, t.loc);
    s.detail = "type " + t.name + (t.parent.empty() ? "" : " < " + t.parent);
    globals_.emplace(t.name, add_top(fi, std::move(s)));
  }
  for (const auto& fl : d.fluents) {
    Symbol s = make(fi, f.file, SymKind::kFluent, fl.name, fl.loc);
    size_t i = token_at(toks, fl.loc.offset);
    s.detail = "fluent " + squeeze(text, fl.loc.offset, extent_end(toks, i > 0 ? i - 1 : i));
    globals_.emplace(fl.name, add_top(fi, std::move(s)));
  }
  // Declared built-ins: built-ins with a place (definition, hover with the
  // declaration's doc comment), still not renamable.
  for (const auto& b : d.builtins) {
    Symbol s = make(fi, f.file, SymKind::kBuiltin, b.name, b.loc);
    s.builtin_kind = b.kind;
    size_t i = token_at(toks, b.loc.offset);
    s.detail = squeeze(text, b.loc.offset, extent_end(toks, i > 0 ? i - 1 : i));
    size_t kw = i >= 2 ? i - 2 : 0;  // `builtin`, before the kind
    s.extent_begin = toks[kw].offset;
    s.extent_end = extent_end(toks, i > 0 ? i - 1 : i);
    s.doc = doc_above(toks, kw);
    int bid = add(std::move(s));
    fi.top.push_back(bid);
    globals_[b.name] = bid;
  }
  for (const auto& cd : d.conflicts) {
    Symbol s = make(fi, f.file, SymKind::kOperator, "conflict", cd.loc);
    // Conflicts are containers of variables only, not names: kept out of the namespaces.
    s.length = 0;
    s.extent_begin = cd.loc.offset;
    s.extent_end = cd.loc.offset + cd.loc.length;
    s.detail = "conflict";
    add(std::move(s));
  }
  const ir::Module& m = c.module();
  // The lowered operators of this file, by the offset of their names.
  std::unordered_map<uint32_t, const ir::Operator*> lowered_ops;
  for (const auto& o : m.operators) {
    if (o.loc.file == f.file) lowered_ops.emplace(o.loc.offset, &o);
  }
  for (const auto& od : d.operators) {
    auto found = lowered_ops.find(od.name_loc.offset);
    index_operator(m, f.file, od, found == lowered_ops.end() ? nullptr : found->second, fi);
  }
}

// An operator, and its variables: parameters, then define/exists/forall
// variables (typed as `lowered` has them, when it was lowered).
void Index::index_operator(const ir::Module& m, uint32_t file, const ast::OperatorDecl& od,
                           const ir::Operator* lowered, FileInfo& fi) {
  const auto& toks = fi.tokens;
  Symbol s = make(fi, file, SymKind::kOperator, od.name, od.name_loc);
  size_t i = token_at(toks, od.name_loc.offset);
  size_t brace = i;
  while (brace < toks.size() && toks[brace].kind != Tok::kLBrace && toks[brace].kind != Tok::kEof) ++brace;
  s.detail = "operator " + squeeze(sources_.file(file).text, od.name_loc.offset,
                                   brace < toks.size() ? toks[brace].offset : od.name_loc.offset);
  int op = add_top(fi, std::move(s));
  operators_.emplace(od.name, op);
  auto type_of = [&](const std::string& var) -> std::string {
    if (!lowered) return "";
    for (const auto& slot : lowered->slots) {
      if (m.name(slot.name) == var) return m.type_name(slot.type);
    }
    return "";
  };
  std::set<std::string> seen;
  auto var = [&](const std::string& name, ir::SourceLoc loc, const char* how) {
    if (name.empty() || name == "_" || !seen.insert(name).second) return;
    Symbol v = make(fi, file, SymKind::kVariable, name, loc);
    std::string t = type_of(name);
    v.detail = std::string(how) + " " + name + (t.empty() ? "" : ": " + t);
    v.container = op;
    add(std::move(v));
  };
  for (const auto& p : od.params) var(p.name, p.loc, "parameter");
  for (const auto& cl : od.clauses) {
    if (cl.kind == ast::ClauseKind::kDefine) var(cl.var, cl.var_loc, "define");
    if (cl.kind == ast::ClauseKind::kExists) var(cl.var, cl.var_loc, "exists");
    if (cl.forall) var(cl.var, cl.var_loc, "forall");
  }
}

void Index::index_problem(const ast::File& f, FileInfo& fi) {
  const auto& toks = fi.tokens;
  const std::string& text = sources_.file(f.file).text;
  const ast::Problem& p = f.problem;
  Symbol ps = make(fi, f.file, SymKind::kProblem, p.name, p.name_loc);
  ps.detail = "problem " + p.name + " for " + p.domain;
  add_top(fi, std::move(ps));
  for (const auto& od : p.objects) {
    std::string type = od.type.name.empty()
                           ? squeeze(text, od.type.loc.offset, od.type.loc.offset + od.type.loc.length)
                           : od.type.name;
    for (const auto& [name, loc] : od.names) {
      Symbol s = make(fi, f.file, SymKind::kObject, name, loc);
      s.detail = "object ";
      s.detail += name;
      s.detail += ": ";
      s.detail += type;
      size_t i = token_at(toks, loc.offset);
      size_t kw = i;
      while (kw > 0 && !(toks[kw].kind == Tok::kIdent && toks[kw].text == "object")) --kw;
      s.doc = doc_above(toks, kw);
      int id = add(std::move(s));
      fi.top.push_back(id);
      globals_.emplace(name, id);
    }
  }
  for (const auto& w : p.world) {
    if (w.kind != ast::WorldItem::kRegion) continue;
    Symbol s = make(fi, f.file, SymKind::kRegion, w.name, w.name_loc);
    s.detail = "region " + squeeze(text, w.name_loc.offset, w.loc.offset + w.loc.length);
    s.extent_begin = w.loc.offset;
    s.extent_end = w.loc.offset + w.loc.length;
    s.doc = doc_above(toks, token_at(toks, w.loc.offset));
    globals_.emplace(w.name, add(std::move(s)));
  }
}

void Index::resolve_file(uint32_t file) {
  FileInfo& fi = files_[file];
  std::sort(fi.containers.begin(), fi.containers.end(), [&](int a, int b) {
    return symbols_[static_cast<size_t>(a)].extent_begin < symbols_[static_cast<size_t>(b)].extent_begin;
  });
  const auto& toks = fi.tokens;
  auto lookup = [](const std::unordered_map<std::string, int>& table, const std::string& n) {
    auto it = table.find(n);
    return it == table.end() ? -1 : it->second;
  };
  for (size_t i = 0; i < toks.size(); ++i) {
    const auto& t = toks[i];
    if (t.kind != Tok::kIdent) continue;
    Occurrence occ{file, t.offset, t.length, -1, false};
    auto d = fi.decls.find(t.offset);
    if (d != fi.decls.end()) {
      occ.symbol = d->second;
      occ.declaration = true;
      occurrences_.push_back(occ);
      continue;
    }
    const std::string& n = t.text;
    // The domain named after `for` in a problem's header.
    if (i >= 3 && toks[i - 1].kind == Tok::kFor && toks[i - 3].kind == Tok::kProblem) {
      occ.symbol = domain_ >= 0 && symbols_[static_cast<size_t>(domain_)].name == n ? domain_ : -1;
      occurrences_.push_back(occ);
      continue;
    }
    int container = container_at(file, t.offset);
    if (container >= 0 && frontend::looks_like_variable(n)) {
      auto vs = variables_.find(container);
      if (vs != variables_.end()) occ.symbol = lookup(vs->second, n);
      if (occ.symbol < 0 && lookup(globals_, n) < 0) {
        // A pattern or conflict variable: declared where it first appears.
        Symbol s;
        s.kind = SymKind::kVariable;
        s.name = n;
        s.path = fi.path;
        s.file = file;
        s.offset = t.offset;
        s.length = t.length;
        s.extent_begin = t.offset;
        s.extent_end = t.offset + t.length;
        s.detail = "pattern " + n;
        s.container = container;
        occ.symbol = add(std::move(s));
        occ.declaration = true;
      }
    }
    if (occ.symbol < 0) occ.symbol = lookup(globals_, n);
    if (occ.symbol < 0) occ.symbol = lookup(operators_, n);
    occurrences_.push_back(occ);
  }
}

int Index::container_at(uint32_t file, uint32_t offset) const {
  if (file >= files_.size()) return -1;
  const auto& cs = files_[file].containers;
  // The last container starting at or before offset, if it reaches it (they do not nest).
  auto it = std::upper_bound(cs.begin(), cs.end(), offset, [&](uint32_t o, int c) {
    return o < symbols_[static_cast<size_t>(c)].extent_begin;
  });
  if (it == cs.begin()) return -1;
  const Symbol& s = symbols_[static_cast<size_t>(*(it - 1))];
  return offset < s.extent_end ? *(it - 1) : -1;
}

std::vector<int> Index::variables_at(uint32_t file, uint32_t offset) const {
  std::vector<int> out;
  auto vs = variables_.find(container_at(file, offset));
  if (vs == variables_.end()) return out;
  for (const auto& [name, id] : vs->second) out.push_back(id);
  std::sort(out.begin(), out.end());
  return out;
}

const Occurrence* Index::occurrence_at(const std::string& path, uint32_t offset) const {
  int f = file_of(path);
  if (f < 0) return nullptr;
  auto file = static_cast<uint32_t>(f);
  auto it = std::lower_bound(occurrences_.begin(), occurrences_.end(), std::make_pair(file, offset),
                             [](const Occurrence& o, const std::pair<uint32_t, uint32_t>& k) {
                               return o.file != k.first ? o.file < k.first : o.offset + o.length < k.second;
                             });
  if (it != occurrences_.end() && it->file == file && it->offset <= offset &&
      offset <= it->offset + it->length)
    return &*it;
  return nullptr;
}

std::vector<Occurrence> Index::occurrences_of(int symbol) const {
  std::vector<Occurrence> out;
  for (const auto& o : occurrences_) {
    if (o.symbol == symbol) out.push_back(o);
  }
  return out;
}

std::string Index::key(int symbol) const {
  const Symbol& s = symbols_[static_cast<size_t>(symbol)];
  if (s.kind == SymKind::kBuiltin) return "builtin:" + s.name;
  return s.path + ":" + std::to_string(s.offset);
}

int Index::find_key(const std::string& k) const {
  if (keys_.empty()) {
    keys_.reserve(symbols_.size());
    for (size_t i = 0; i < symbols_.size(); ++i) keys_.emplace(key(static_cast<int>(i)), static_cast<int>(i));
  }
  auto it = keys_.find(k);
  return it == keys_.end() ? -1 : it->second;
}

int Index::global(const std::string& name) const {
  auto it = globals_.find(name);
  return it == globals_.end() ? -1 : it->second;
}

int Index::operator_named(const std::string& name) const {
  auto it = operators_.find(name);
  return it == operators_.end() ? -1 : it->second;
}

int Index::file_of(const std::string& path) const {
  for (size_t i = 0; i < files_.size(); ++i) {
    if (files_[i].indexed && files_[i].path == path) return static_cast<int>(i);
  }
  return -1;
}

const frontend::Tokens& Index::tokens(uint32_t file) const {
  static const frontend::Tokens none;
  return file < files_.size() ? files_[file].tokens : none;
}

const std::vector<int>& Index::top_level(uint32_t file) const {
  static const std::vector<int> none;
  return file < files_.size() ? files_[file].top : none;
}

}  // namespace hpn::lsp
