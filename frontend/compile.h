// The front-end driver: reads files, follows imports (with cycle detection),
// parses, lowers and verifies, collecting every diagnostic in one engine.
// Used by every `hpn` command that reads .hpn files.
#pragma once
#include <chrono>
#include <deque>
#include <memory>
#include <string>

#include "frontend/ast.h"
#include "frontend/diagnostics.h"
#include "frontend/pddl.h"
#include "frontend/source.h"
#include "ir/module.h"

namespace hpn::frontend {

// Where `import "x.hpn"` looks after the importing file's folder: $HPN_STDLIB,
// else <exe>/../share/hpn/stdlib, else the source tree's stdlib/prelude.
std::string find_stdlib_dir(const std::string& argv0);

enum class FileKind { kUnknown, kDomain, kProblem };

// The kind of a file from its first token, without a full parse (kUnknown when unreadable).
FileKind sniff_kind(const std::string& path);
// The same from text (an editor's buffer).
FileKind sniff_kind_text(const std::string& text);

class Compilation {
 public:
  explicit Compilation(std::string stdlib_dir) : stdlib_dir_(std::move(stdlib_dir)) {}

  // Compiles a domain alone (problem_path empty) or a domain with a problem.
  // Returns true when there are no errors; module() is then complete.
  bool compile(const std::string& domain_path, const std::string& problem_path);

  // The same from text in memory (for tests and tools); the files are named
  // domain.hpn and problem.hpn; an empty problem text means a domain alone.
  bool compile_text(const std::string& domain_text, const std::string& problem_text);

  // For `lint`/`ir` of one problem file: finds its domain (explicit, else
  // DOMAIN.hpn beside it, else domain.hpn beside it).
  static std::string find_domain_for(const std::string& problem_path, const std::string& given,
                                     std::string* domain_name);

  // Signatures of built-ins that something outside the domain implements (a
  // plugin, Python), as `builtin` lines: `origin` names the file they appear
  // to come from in diagnostics. Call before compile(). A domain's own
  // declaration of the same name takes precedence.
  void add_registered(const std::string& origin, const std::string& builtin_lines);

  // Past `t` (hpn solve's --timeout, counted from when it began) reading
  // PDDL, its translation and the lowering stop with E0811. Call before compile().
  void set_deadline(std::chrono::steady_clock::time_point t) { deadline_ = t; }
  std::chrono::steady_clock::time_point deadline() const { return deadline_; }

  SourceManager& sources() { return sources_; }
  const SourceManager& sources() const { return sources_; }
  DiagEngine& diags() { return diags_; }
  const ir::Module& module() const { return *module_; }
  std::unique_ptr<ir::Module> take_module() { return std::move(module_); }
  // The root AST files (for fmt and tools).
  const ast::File* domain_ast() const { return domain_ast_; }
  const ast::File* problem_ast() const { return problem_ast_; }
  // Every .hpn file parsed, imports included (for the language server's index).
  const std::deque<ast::File>& files() const { return files_; }
  // The PDDL sources, when the domain (and problem) were PDDL.
  const pddl::Domain* pddl_domain() const {
    return domain_ast_ && domain_ast_->pddl >= 0 ? &pddl_files_[static_cast<size_t>(domain_ast_->pddl)].domain
                                                 : nullptr;
  }
  const pddl::Problem* pddl_problem() const {
    return problem_ast_ && problem_ast_->pddl >= 0
               ? &pddl_files_[static_cast<size_t>(problem_ast_->pddl)].problem
               : nullptr;
  }

 private:
  const ast::File* load(const std::string& path, ir::SourceLoc from);
  const ast::File* add_text(const std::string& path, const std::string& text);
  bool compile_files(const ast::File* d, const ast::File* p, const std::string& domain_path,
                     const std::string& problem_path);
  // compile_files' steps.
  bool check_files(const ast::File** d, const ast::File** p, const std::string& domain_path,
                   const std::string& problem_path);
  bool translate_pddl(const ast::File** d, const ast::File** p);
  bool lower_files(const ast::File* d, const ast::File* p);
  ir::SourceLoc header_loc(const ast::File& f) const;
  void collect_imports(const ast::File& f, std::vector<const ast::Domain*>* parts,
                       std::vector<std::string>* stack);

  std::string stdlib_dir_;
  SourceManager sources_;
  DiagEngine diags_;
  ast::File parse_any(uint32_t index);
  std::deque<ast::File> files_;
  std::deque<pddl::File> pddl_files_;
  std::deque<ast::File> translated_;       // the .hpn ASTs of PDDL files
  std::vector<std::string> loaded_paths_;  // canonical, parallel to files_
  std::vector<std::string> spliced_;       // canonical paths already spliced
  const ast::File* domain_ast_ = nullptr;
  const ast::File* problem_ast_ = nullptr;
  std::unique_ptr<ir::Module> module_ = std::make_unique<ir::Module>();
  std::vector<const ast::File*> registered_;  // from add_registered
  std::chrono::steady_clock::time_point deadline_ = std::chrono::steady_clock::time_point::max();
};

}  // namespace hpn::frontend
