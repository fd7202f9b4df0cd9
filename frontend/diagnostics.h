// Diagnostics as data: each kind is declared once in diagnostics.def with a
// stable code, a severity and a message template. The front end collects
// diagnostics, keeps going, and prints them at the end in text (with the
// source line and a caret) or as JSON.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "frontend/source.h"
#include "ir/deadline.h"
#include "ir/source_loc.h"

namespace hpn::frontend {

enum class Severity : uint8_t { Error, Warning };

enum class DiagKind : uint16_t {
#define DIAG(name, code, sev, msg) name,
#include "frontend/diagnostics.def"
#undef DIAG
  kCount
};

struct DiagInfo {
  const char* code;
  Severity severity;
  const char* message;
  const char* name;
};

const DiagInfo& diag_info(DiagKind k);
std::vector<DiagKind> all_diag_kinds();

struct Diagnostic {
  DiagKind kind;
  Severity severity;
  ir::SourceLoc loc;
  std::string message;
};

class DiagEngine {
 public:
  // Per-file cap, so binary garbage gives a screenful, not a flood.
  static constexpr int kMaxErrorsPerFile = 40;

  void report(DiagKind kind, ir::SourceLoc loc, const std::vector<std::string>& args = {});
  const std::vector<Diagnostic>& diagnostics() const { return diags_; }
  int error_count() const { return errors_; }
  int warning_count() const { return warnings_; }
  bool has_errors() const { return errors_ > 0; }
  bool has(DiagKind kind) const;  // was one of this kind reported?
  // The time or memory limit ended a phase (E0811, E0812): what it built is
  // incomplete, and the run is a `limit`.
  bool limit_reached() const { return has(DiagKind::TimeLimit) || has(DiagKind::MemoryLimit); }
  // Reports that `limit` ended `phase` ("reading F"): E0812 where the
  // memory limit did, else E0811.
  void report_limit(const ir::Deadline& limit, const std::string& phase) {
    report(limit.memory() ? DiagKind::MemoryLimit : DiagKind::TimeLimit, ir::SourceLoc::nowhere(), {phase});
  }
  // True once the file has hit the cap; parsers use it to stop early.
  bool file_saturated(uint32_t file) const;
  // Sort by file, then position, and drop exact duplicates.
  void sort();

  std::string render_text(const SourceManager& sm) const;
  std::string render_json(const SourceManager& sm) const;
  // One diagnostic: "file:line:col: severity: message", the source line and the caret.
  static std::string render_one(const SourceManager& sm, const Diagnostic& d);

 private:
  std::vector<Diagnostic> diags_;
  std::vector<int> per_file_;
  int errors_ = 0;
  int warnings_ = 0;
};

// A diagnostic resolved to file, line and column, as `--json` prints it.
struct DiagView {
  std::string file;
  uint32_t line = 0, column = 0;
  std::string severity, code, message;
};
DiagView view_of(const SourceManager& sm, const Diagnostic& d);
// The `--json` array of diagnostics (`hpn lint --json`, render_json).
std::string render_json(const std::vector<DiagView>& views);

// "did you mean" over candidate names (Damerau-free Levenshtein), or "".
std::string suggest(const std::string& name, const std::vector<std::string>& candidates);
std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace hpn::frontend
