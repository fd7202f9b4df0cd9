// `hpn lint`, `hpn ir` and `hpn fmt`: the authoring tools over the front end.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

#include "cli/commands.h"
#include "cli/solve_run.h"
#include "driver/extensions.h"
#include "driver/pipeline.h"
#include "frontend/compile.h"
#include "frontend/format.h"
#include "frontend/lint.h"
#include "ir/dump.h"

namespace hpn::cli {
namespace {

// One compilation per file: a domain alone, or a problem with its domain.
struct Unit {
  std::string domain, problem;
  bool problems_follow = false;  // a domain alone that the run also lints with problems
};

std::string canonical(const std::string& path) {
  std::error_code ec;
  std::filesystem::path p = std::filesystem::weakly_canonical(path, ec);
  return ec ? path : p.string();
}

std::vector<Unit> plan_units(const std::vector<std::string>& files) {
  std::vector<Unit> units;
  std::string last_domain;
  for (const auto& f : files) {
    if (frontend::sniff_kind(f) == frontend::FileKind::kProblem) {
      std::string dname;
      std::string d = frontend::Compilation::find_domain_for(f, last_domain, &dname);
      units.push_back({d, f});
    } else {
      if (frontend::sniff_kind(f) == frontend::FileKind::kDomain) last_domain = f;
      units.push_back({f, ""});
    }
  }
  std::set<std::string> with_problems;
  for (const auto& u : units) {
    if (!u.problem.empty() && !u.domain.empty()) with_problems.insert(canonical(u.domain));
  }
  for (auto& u : units) {
    u.problems_follow = u.problem.empty() && with_problems.count(canonical(u.domain)) > 0;
  }
  return units;
}

// Compiles a unit; a file that cannot be read is an error with no place, a
// problem without a findable domain gets its own diagnostic.
bool compile_unit(frontend::Compilation& c, const Unit& u) {
  if (!driver::inputs_readable({u.domain, u.problem}, c.diags())) return false;
  if (u.domain.empty()) {
    uint32_t idx = 0;
    std::string err;
    if (!c.sources().load(u.problem, &idx, &err)) {  // unreadable since inputs_readable() read it
      c.diags().report(frontend::DiagKind::CannotRead, ir::SourceLoc::nowhere(), {u.problem, err});
      return false;
    }
    std::string dname;
    frontend::Compilation::find_domain_for(u.problem, "", &dname);
    // At the `problem` keyword: the first line that begins with it (a
    // comment above it would otherwise carry the caret).
    const std::string& text = c.sources().file(idx).text;
    size_t at = text.rfind("problem", 0) == 0 ? 0 : text.find("\nproblem");
    at = at == std::string::npos ? 0 : (at == 0 ? 0 : at + 1);
    c.diags().report(frontend::DiagKind::NoDomain, ir::SourceLoc::make(idx, static_cast<uint32_t>(at), 7),
                     {u.problem, dname.empty() ? "domain.hpn" : dname + ".hpn or domain.hpn"});
    return false;
  }
  return c.compile(u.domain, u.problem);
}

}  // namespace

std::vector<frontend::DiagView> lint_files(const Context& ctx, const std::vector<std::string>& files,
                                           const driver::Extensions& ext, std::string* text, int* errors,
                                           int* warnings) {
  std::set<std::string> seen;
  std::vector<frontend::DiagView> all;
  for (const auto& u : plan_units(files)) {
    driver::Pipeline pipeline(ctx.stdlib_dir);
    pipeline.set_extensions(&ext);
    frontend::Compilation& c = pipeline.compilation();
    for (const auto& [origin, lines] : ext.declarations()) c.add_registered(origin, lines);
    if (compile_unit(c, u)) {
      frontend::lint_module(c.module(), c.diags(), {u.problems_follow});
      // A problem that compiles is also checked as solve would start it.
      if (!u.problem.empty() && !c.diags().has_errors()) pipeline.check_start_state();
    }
    c.diags().sort();
    // Print each diagnostic once, even when a domain is checked alone and with its problem.
    for (const auto& d : c.diags().diagnostics()) {
      frontend::DiagView v = frontend::view_of(c.sources(), d);
      std::string key = v.file + ":" + std::to_string(v.line) + ":" + std::to_string(v.column) + ":" +
                        v.code + ":" + v.message;
      if (!seen.insert(key).second) continue;
      *text += frontend::DiagEngine::render_one(c.sources(), d);
      all.push_back(v);
      if (d.severity == frontend::Severity::Error)
        ++*errors;
      else
        ++*warnings;
    }
  }
  return all;
}

int run_lint(const Context& ctx, const LintOptions& o) {
  std::string text;
  int errors = 0, warnings = 0;
  driver::Extensions ext;
  if (!load_plugins(o.plugins, &ext, &text)) {
    std::cerr << text;
    return kExitInputError;
  }
  std::vector<frontend::DiagView> all = lint_files(ctx, o.files, ext, &text, &errors, &warnings);
  if (o.json)
    std::cout << frontend::render_json(all);
  else
    std::cerr << text;
  if (errors > 0) return kExitInputError;
  if (o.werror && warnings > 0) return kExitInputError;
  return kExitOk;
}

int run_ir(const Context& ctx, const IrOptions& o) {
  int rc = kExitOk;
  bool first = true;
  for (const auto& u : plan_units(o.files)) {
    frontend::Compilation c(ctx.stdlib_dir);
    if (!compile_unit(c, u)) {
      c.diags().sort();
      std::cerr << c.diags().render_text(c.sources());
      rc = kExitInputError;
      continue;
    }
    if (!first) std::cout << "\n";
    first = false;
    std::cout << ir::dump_module(c.module());
  }
  return rc;
}

int run_fmt(const Context&, const FmtOptions& o) {
  int rc = kExitOk;
  for (const auto& f : o.files) {
    frontend::SourceManager sm;
    frontend::DiagEngine diags;
    uint32_t idx = 0;
    std::string err;
    if (!sm.load(f, &idx, &err)) {
      diags.report(frontend::DiagKind::CannotRead, ir::SourceLoc::nowhere(), {f, err});
      std::cerr << diags.render_text(sm);
      rc = kExitInputError;
      continue;
    }
    std::string out;
    if (!frontend::format_source(sm, idx, diags, &out)) {
      diags.sort();
      std::cerr << diags.render_text(sm);
      rc = kExitInputError;
      continue;
    }
    if (out == sm.file(idx).text) continue;
    if (o.check) {
      std::cout << "would reformat " << f << "\n";
      rc = kExitInputError;
      continue;
    }
    std::ofstream w(f, std::ios::binary | std::ios::trunc);
    w << out;
    if (!w) {
      diags.report(frontend::DiagKind::CannotWrite, ir::SourceLoc::nowhere(), {f, ""});
      std::cerr << diags.render_text(sm);
      rc = kExitInputError;
    }
  }
  return rc;
}

}  // namespace hpn::cli
