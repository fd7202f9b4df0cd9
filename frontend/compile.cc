// Reading, importing, parsing and lowering files.
#include "frontend/compile.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "frontend/lexer.h"
#include "frontend/lower.h"
#include "frontend/parser.h"
#include "ir/symbols.h"
#include "ir/verify.h"

#ifndef HPN_SOURCE_STDLIB
#define HPN_SOURCE_STDLIB ""
#endif

namespace hpn::frontend {
namespace fs = std::filesystem;

namespace {
constexpr size_t kMaxImportDepth = 64;

std::string canonical(const std::string& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(p, ec);
  return ec ? p : c.string();
}

bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}
}  // namespace

std::string find_stdlib_dir(const std::string& argv0) {
  if (const char* env = std::getenv("HPN_STDLIB"); env && *env) return env;
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) exe = fs::path(argv0);
  fs::path installed = exe.parent_path() / ".." / "share" / "hpn" / "stdlib";
  if (fs::is_directory(installed, ec)) return installed.lexically_normal().string();
  return HPN_SOURCE_STDLIB;
}

FileKind sniff_kind_text(const std::string& text) {
  std::string head = text.substr(0, 4096);
  if (pddl::looks_like_pddl(head)) {
    std::string low;
    for (char c : head) low += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    size_t d = low.find("(domain"), p = low.find("(problem");
    if (p != std::string::npos && (d == std::string::npos || p < d)) return FileKind::kProblem;
    if (d != std::string::npos) return FileKind::kDomain;
    return FileKind::kUnknown;
  }
  std::istringstream in(text);
  std::string word, line;
  // Skip blank lines and comments; the first word decides.
  while (std::getline(in, line)) {
    size_t i = line.find_first_not_of(" \t\r");
    if (i == std::string::npos || line[i] == '#') continue;
    size_t j = line.find_first_of(" \t\r#", i);
    word = line.substr(i, j == std::string::npos ? std::string::npos : j - i);
    break;
  }
  if (word == "domain") return FileKind::kDomain;
  if (word == "problem") return FileKind::kProblem;
  return FileKind::kUnknown;
}

FileKind sniff_kind(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return FileKind::kUnknown;
  std::string head(1 << 16, '\0');  // its start decides: a large file is not read whole
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  return sniff_kind_text(head);
}

std::string Compilation::find_domain_for(const std::string& problem_path, const std::string& given,
                                         std::string* domain_name) {
  if (!given.empty()) return given;
  // Read the domain name from `problem NAME for DOMAIN` (comments skipped).
  std::ifstream in(problem_path, std::ios::binary);
  std::vector<std::string> words;
  std::string line;
  while (words.size() < 4 && std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    size_t i = 0;
    while (words.size() < 4) {
      i = line.find_first_not_of(" \t\r", i);
      if (i == std::string::npos) break;
      size_t j = line.find_first_of(" \t\r", i);
      words.push_back(line.substr(i, j == std::string::npos ? std::string::npos : j - i));
      if (j == std::string::npos) break;
      i = j;
    }
  }
  std::string name;
  if (words.size() == 4 && words[0] == "problem" && words[2] == "for") name = words[3];
  fs::path dir = fs::path(problem_path).parent_path();
  {
    std::ifstream raw(problem_path, std::ios::binary);
    std::string head(4096, '\0');
    raw.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<size_t>(raw.gcount()));
    if (pddl::looks_like_pddl(head)) {
      std::string low;
      for (char c : head) low += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      size_t at = low.find("(:domain");
      std::string dname;
      if (at != std::string::npos) {
        size_t b = low.find_first_not_of(" \t\r\n", at + 8);
        size_t e = low.find_first_of(" \t\r\n)", b);
        if (b != std::string::npos && e != std::string::npos) dname = low.substr(b, e - b);
      }
      if (domain_name) *domain_name = dname;
      if (!dname.empty() && is_file(dir / (dname + ".pddl"))) return (dir / (dname + ".pddl")).string();
      if (is_file(dir / "domain.pddl")) return (dir / "domain.pddl").string();
      return "";
    }
  }
  if (domain_name) *domain_name = name;
  if (!name.empty() && name.find('/') == std::string::npos && is_file(dir / (name + ".hpn"))) {
    return (dir / (name + ".hpn")).string();
  }
  if (is_file(dir / "domain.hpn")) return (dir / "domain.hpn").string();
  return "";
}

const ast::File* Compilation::load(const std::string& path, ir::SourceLoc from) {
  std::string canon = canonical(path);
  for (size_t i = 0; i < loaded_paths_.size(); ++i) {
    if (loaded_paths_[i] == canon) return &files_[i];
  }
  uint32_t index = 0;
  std::string error;
  if (!sources_.load(path, &index, &error)) {
    uint32_t f = from.valid ? from.file : sources_.add(path, "");
    diags_.report(DiagKind::CannotRead, from.valid ? from : ir::SourceLoc::make(f, 0, 0), {path, error});
    return nullptr;
  }
  files_.push_back(parse_any(index));
  loaded_paths_.push_back(canon);
  return &files_.back();
}

ast::File Compilation::parse_any(uint32_t index) {
  if (diags_.limit_reached()) {  // out of time reading an earlier file
    ast::File none;
    none.file = index;
    return none;
  }
  // A .pddl file is read as PDDL even where it does not start with '(': an
  // empty or comment-only one is then "empty", not a .hpn grammar error.
  const std::string& path = sources_.file(index).path;
  bool named_pddl = path.size() >= 5 && ir::ascii_lower(path.substr(path.size() - 5)) == ".pddl";
  if (!named_pddl && !pddl::looks_like_pddl(sources_.file(index).text))
    return parse_file(sources_, index, diags_, deadline_);
  pddl_files_.push_back(pddl::parse(sources_, index, diags_, deadline_));
  ast::File f;
  f.file = index;
  f.pddl = static_cast<int>(pddl_files_.size() - 1);
  f.kind = pddl_files_.back().kind == pddl::File::kDomain    ? ast::File::kDomain
           : pddl_files_.back().kind == pddl::File::kProblem ? ast::File::kProblem
                                                             : ast::File::kUnknown;
  return f;
}

void Compilation::collect_imports(const ast::File& f, std::vector<const ast::Domain*>* parts,
                                  std::vector<std::string>* stack) {
  std::string self = canonical(sources_.file(f.file).path);
  if (std::find(spliced_.begin(), spliced_.end(), self) != spliced_.end()) return;
  stack->push_back(self);
  fs::path dir = fs::path(sources_.file(f.file).path).parent_path();
  for (const auto& imp : f.domain.imports) {
    fs::path local = dir / imp.path;
    fs::path lib = fs::path(stdlib_dir_) / imp.path;
    std::string chosen;
    if (is_file(local))
      chosen = local.string();
    else if (!stdlib_dir_.empty() && is_file(lib))
      chosen = lib.string();
    if (chosen.empty()) {
      diags_.report(DiagKind::ImportNotFound, imp.loc,
                    {imp.path, stdlib_dir_.empty() ? " (no stdlib folder is set)" : ""});
      continue;
    }
    std::string canon = canonical(chosen);
    auto cyc = std::find(stack->begin(), stack->end(), canon);
    if (cyc != stack->end()) {
      std::string chain;
      for (auto it = cyc; it != stack->end(); ++it) chain += fs::path(*it).filename().string() + " -> ";
      chain += fs::path(canon).filename().string();
      diags_.report(DiagKind::ImportCycle, imp.loc, {chain});
      continue;
    }
    if (stack->size() >= kMaxImportDepth) {
      diags_.report(DiagKind::ImportCycle, imp.loc, {"imports nest deeper than 64 files"});
      continue;
    }
    const ast::File* g = load(chosen, imp.loc);
    if (!g) continue;
    if (g->kind != ast::File::kDomain) {
      if (g->kind == ast::File::kProblem) {
        diags_.report(DiagKind::WrongFileKind, imp.path_loc, {"domain", imp.path, "problem"});
      }
      continue;
    }
    collect_imports(*g, parts, stack);
  }
  stack->pop_back();
  spliced_.push_back(self);
  parts->push_back(&f.domain);
}

const ast::File* Compilation::add_text(const std::string& path, const std::string& text) {
  uint32_t index = sources_.add(path, text);
  files_.push_back(parse_any(index));
  loaded_paths_.push_back(path);
  return &files_.back();
}

void Compilation::add_registered(const std::string& origin, const std::string& builtin_lines) {
  registered_.push_back(add_text(origin, "domain registered\n" + builtin_lines));
}

bool Compilation::compile_text(const std::string& domain_text, const std::string& problem_text) {
  const ast::File* d = add_text("domain.hpn", domain_text);
  const ast::File* p = problem_text.empty() ? nullptr : add_text("problem.hpn", problem_text);
  return compile_files(d, p, "domain.hpn", problem_text.empty() ? "" : "problem.hpn");
}

bool Compilation::compile(const std::string& domain_path, const std::string& problem_path) {
  const ast::File* d = load(domain_path, {});
  const ast::File* p = problem_path.empty() ? nullptr : load(problem_path, {});
  return compile_files(d, p, domain_path, problem_path);
}

// Where a file says what it is: the `domain` or `problem` word of an .hpn
// file, the `(domain NAME)` or `(problem NAME)` of a PDDL one.
ir::SourceLoc Compilation::header_loc(const ast::File& f) const {
  ir::SourceLoc l;
  if (f.pddl >= 0) {
    const pddl::File& pf = pddl_files_[static_cast<size_t>(f.pddl)];
    l = pf.kind == pddl::File::kProblem ? pf.problem.name_loc : pf.domain.name_loc;
  } else {
    l = f.kind == ast::File::kProblem ? f.problem.loc : f.domain.loc;
  }
  return l.valid ? l : ir::SourceLoc::make(f.file, 0, 1);
}

bool Compilation::compile_files(const ast::File* d, const ast::File* p, const std::string& domain_path,
                                const std::string& problem_path) {
  if (diags_.limit_reached()) return false;  // a file was not read to its end
  if (!check_files(&d, &p, domain_path, problem_path)) return false;
  if (d->pddl >= 0 && !translate_pddl(&d, &p)) return false;
  return lower_files(d, p);
}

// The files are a domain and a problem (or a domain alone) of one language,
// the problem for this domain (else it is dropped, and the domain checked
// alone); false when there is nothing to compile.
bool Compilation::check_files(const ast::File** dp, const ast::File** pp, const std::string& domain_path,
                              const std::string& problem_path) {
  const ast::File*& d = *dp;
  const ast::File*& p = *pp;
  if (d && d->kind == ast::File::kProblem) {
    diags_.report(DiagKind::WrongFileKind, header_loc(*d), {"domain", domain_path, "problem"});
    d = nullptr;
  }
  if (p && p->kind == ast::File::kDomain) {
    diags_.report(DiagKind::WrongFileKind, header_loc(*p), {"problem", problem_path, "domain"});
    p = nullptr;
  }
  domain_ast_ = d;
  problem_ast_ = p;
  if (!d || d->kind != ast::File::kDomain) return false;
  if (!problem_path.empty() && (!p || p->kind != ast::File::kProblem)) return false;
  if (p && (d->pddl >= 0) != (p->pddl >= 0)) {
    diags_.report(
        DiagKind::WrongFileKind, header_loc(*p),
        {d->pddl >= 0 ? "PDDL problem" : ".hpn problem", problem_path, d->pddl >= 0 ? ".hpn" : "PDDL"});
    return false;
  }
  // A problem for another domain is reported once: checked against this
  // domain, every name it uses from its own would be a false error. The
  // domain is then checked alone.
  if (p) {
    bool is_pddl = p->pddl >= 0;
    const auto* pddl_problem = is_pddl ? &pddl_files_[static_cast<size_t>(p->pddl)].problem : nullptr;
    const std::string& for_domain = is_pddl ? pddl_problem->domain : p->problem.domain;
    const std::string& domain_name =
        is_pddl ? pddl_files_[static_cast<size_t>(d->pddl)].domain.name : d->domain.name;
    // No domain name at all is a syntax error already reported (`problem p d`).
    if (for_domain != domain_name) {
      if (!for_domain.empty() || !diags_.has_errors())
        diags_.report(DiagKind::DomainMismatch, is_pddl ? pddl_problem->domain_loc : p->problem.domain_loc,
                      {is_pddl ? pddl_problem->name : p->problem.name, for_domain, domain_name});
      p = nullptr;
    }
  }
  return true;
}

// PDDL into fresh .hpn ASTs (the files as read stay as they are), which
// *d and *p then are; from here on they are compiled like any domain. False
// when the time limit cut the translation short.
bool Compilation::translate_pddl(const ast::File** d, const ast::File** p) {
  auto fresh = [&](const ast::File& from) -> ast::File& {
    ast::File& f = translated_.emplace_back();
    f.kind = from.kind;
    f.file = from.file;
    f.pddl = from.pddl;
    return f;
  };
  ast::File& td = fresh(**d);
  ast::File* tp = *p ? &fresh(**p) : nullptr;
  const pddl::Problem* pp = *p ? &pddl_files_[static_cast<size_t>((*p)->pddl)].problem : nullptr;
  pddl::translate(pddl_files_[static_cast<size_t>((*d)->pddl)].domain, pp, &td.domain,
                  tp ? &tp->problem : nullptr, diags_, deadline_);
  *d = domain_ast_ = &td;
  if (*p) *p = problem_ast_ = tp;
  return !diags_.limit_reached();  // else what was translated is incomplete
}

// The lowering to the module, and the verifier on a module without errors.
bool Compilation::lower_files(const ast::File* d, const ast::File* p) {
  LowerInput in;
  std::vector<std::string> stack;
  collect_imports(*d, &in.domain_parts, &stack);
  in.main_domain = &d->domain;
  in.problem = p ? &p->problem : nullptr;
  in.sources = &sources_;
  in.builtins = d->pddl < 0;
  in.deadline = deadline_;
  for (const auto* r : registered_) {
    if (r->kind == ast::File::kDomain) in.registered.push_back(&r->domain);
  }
  // Lower even after syntax errors: the parts that parsed still get checked.
  // Not after the time limit cut reading short: the files are incomplete,
  // and what they lack (a type, a fluent) would be reported as unknown.
  if (diags_.limit_reached()) return false;
  lower(in, diags_, module_.get());
  // The translation writes one operator per effect of each action, the other
  // effects as its side effects: every side effect is some sibling's target.
  module_->effects_mirrored = d->pddl >= 0;
  module_->adds_win = d->pddl >= 0;
  for (const auto& o : module_->operators) {
    module_->wide = module_->wide || o.wide;
    for (const auto& c : o.clauses)
      module_->conditional = module_->conditional || c.when_target || !c.when.empty();
  }
  if (!diags_.has_errors()) {
    for (const auto& e : ir::verify_module(*module_)) {
      diags_.report(DiagKind::Internal, module_->domain_loc, {e});
    }
  }
  return !diags_.has_errors();
}

}  // namespace hpn::frontend
