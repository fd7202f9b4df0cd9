// The language server's picture of one compilation (a domain with its
// imports, and a problem): every declared name — domain, problem, types,
// fluents, operators, built-ins, objects, regions, each operator's and
// conflict's variables — with its place, signature and doc comment, and every
// occurrence of a name in the .hpn files resolved to what it names. Names are
// resolved as lowering resolves them: a variable in its operator, else the one
// global namespace; operators by name. Built from the parser's ASTs and the
// lexer's tokens, so it works on files with errors too.
#pragma once
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "frontend/compile.h"
#include "frontend/lexer.h"

namespace hpn::lsp {

enum class SymKind : uint8_t {
  kDomain,
  kProblem,
  kType,
  kFluent,
  kOperator,
  kBuiltin,
  kObject,
  kRegion,
  kVariable
};
const char* sym_kind_name(SymKind k);  // "fluent", "operator", ...

struct Symbol {
  SymKind kind = SymKind::kType;
  std::string name;
  std::string path;  // normal path of the declaring file; empty for built-ins
  uint32_t file = 0;
  uint32_t offset = 0, length = 0;            // the declaring name
  uint32_t extent_begin = 0, extent_end = 0;  // the whole declaration
  std::string detail;                         // its signature, as hover shows it
  std::string doc;                            // the comment lines right above it
  int container = -1;                         // a variable's operator or conflict (index into symbols)
  std::string builtin_kind;                   // test, function, suggester, primitive
};

struct Occurrence {
  uint32_t file = 0;
  uint32_t offset = 0, length = 0;
  int symbol = -1;  // -1: a name that resolves to nothing
  bool declaration = false;
};

// A top-level declaration's extent, for outlines and folding.
struct Extent {
  uint32_t file = 0, begin = 0, end = 0;
};

class Index {
 public:
  // Indexes every .hpn file the compilation parsed.
  explicit Index(const frontend::Compilation& c);

  const std::vector<Symbol>& symbols() const { return symbols_; }
  const std::vector<Occurrence>& occurrences() const { return occurrences_; }
  // The occurrence covering `offset` of the file at `path` (or ending there), or null.
  const Occurrence* occurrence_at(const std::string& path, uint32_t offset) const;
  std::vector<Occurrence> occurrences_of(int symbol) const;
  // A symbol's identity across compilations: "path:offset", or "builtin:name".
  std::string key(int symbol) const;
  int find_key(const std::string& key) const;  // -1 when absent
  // The declaration a name resolves to (the first, as lowering keeps it):
  // in the global namespace, or among the operators; -1 when none.
  int global(const std::string& name) const;
  int operator_named(const std::string& name) const;
  // Index of the file at `path` in the compilation's SourceManager, or -1.
  int file_of(const std::string& path) const;
  const frontend::Tokens& tokens(uint32_t file) const;
  // Variables visible at `offset` in the file: those of the operator or conflict around it.
  std::vector<int> variables_at(uint32_t file, uint32_t offset) const;
  // Symbol (operator or conflict) whose extent contains offset, or -1.
  int container_at(uint32_t file, uint32_t offset) const;
  const std::vector<int>& top_level(uint32_t file) const;  // symbols declared at the top, in order

 private:
  struct FileInfo {
    std::string path;
    frontend::Tokens tokens;                  // with comments
    std::vector<int> top;                     // top-level symbols
    std::vector<int> containers;              // operators and conflicts, by extent
    std::unordered_map<uint32_t, int> decls;  // name offset -> symbol
    bool indexed = false;
  };
  int add(Symbol s);
  void index_file(const frontend::Compilation& c, const frontend::ast::File& f);
  void index_domain(const frontend::Compilation& c, const frontend::ast::File& f, FileInfo& fi);
  void index_operator(const ir::Module& m, uint32_t file, const frontend::ast::OperatorDecl& od,
                      const ir::Operator* lowered, FileInfo& fi);
  void index_problem(const frontend::ast::File& f, FileInfo& fi);
  static Symbol make(const FileInfo& fi, uint32_t file, SymKind k, const std::string& name,
                     ir::SourceLoc loc);
  int add_top(FileInfo& fi, Symbol s);
  void resolve_file(uint32_t file);

  const frontend::SourceManager& sources_;
  std::vector<Symbol> symbols_;
  std::vector<Occurrence> occurrences_;  // sorted by file, then offset
  std::vector<FileInfo> files_;
  // name -> symbol, the first declaration winning as in lowering
  std::unordered_map<std::string, int> globals_;  // types, fluents, objects, regions, built-ins
  std::unordered_map<std::string, int> operators_;
  std::unordered_map<int, std::unordered_map<std::string, int>> variables_;  // container -> name -> symbol
  mutable std::unordered_map<std::string, int> keys_;                        // built on the first find_key
  int domain_ = -1;
};

}  // namespace hpn::lsp
