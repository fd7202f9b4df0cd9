// The `hpn` executable: parses the command line with CLI11 and dispatches to
// the subcommands of docs/cli.md. Usage errors exit 2.
#include <CLI/CLI.hpp>
#include <functional>
#include <iostream>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "cli/commands.h"
#include "cli/numeric_option.h"
#include "cli/solve_options.h"
#include "frontend/compile.h"
#include "frontend/diagnostics.h"

#ifndef HPN_VERSION
#define HPN_VERSION "0.0.0"
#endif

namespace {

const char* kOverview =
    "hpn: a compiler and planner for hierarchical task and motion planning\n"
    "(Hierarchical Planning in the Now, Kaelbling and Lozano-Perez, ICRA 2011).\n";

}  // namespace

namespace {

int usage_error(const std::string& what) {
  hpn::frontend::DiagEngine diags;
  diags.report(hpn::frontend::DiagKind::Usage, hpn::ir::SourceLoc::nowhere(), {what});
  std::cerr << diags.render_text(hpn::frontend::SourceManager{}) << "run 'hpn help' for usage\n";
  return hpn::cli::kExitUsage;
}

using namespace hpn::cli;

// Every command's options, filled by the parse.
struct Options {
  SolveOptions solve;
  LintOptions lint;
  IrOptions ir;
  FmtOptions fmt;
  RenderOptions render;
  ValidateOptions validate;
  ExportOptions exp;
  TestOptions test;
  RecordOptions record;
  LearnOptions learn;
  TrainOptions train;
  bool lsp_stdio = false;
  std::string help_topic;
};

// A command on the line and what runs it.
struct Command {
  CLI::App* sub;
  std::function<int(const Context&)> run;
};

CLI::App* add_solve(CLI::App& app, SolveOptions& so) {
  auto* solve =
      app.add_subcommand("solve", "compile a domain and a problem, run HPN, print the executed primitives");
  solve->add_option("domain", so.domain, "the domain file")->required();
  solve->add_option("problem", so.problem, "the problem file")->required();
  add_solve_options(*solve, so);
  return solve;
}

CLI::App* add_lint(CLI::App& app, LintOptions& lo) {
  auto* lint = app.add_subcommand("lint", "parse, resolve and type-check files, plus authoring checks");
  lint->add_option("files", lo.files, "domain and problem files")->required();
  lint->add_flag("--json", lo.json, "print the diagnostics as a JSON array on stdout");
  lint->add_flag("--werror", lo.werror, "treat warnings as errors");
  lint->add_option("--plugin", lo.plugins, "load built-ins' signatures from this shared library (repeatable)")
      ->allow_extra_args(false);
  return lint;
}

CLI::App* add_render(CLI::App& app, RenderOptions& ro) {
  auto* render = app.add_subcommand("render", "draw the world as SVG or as an HTML page");
  render->add_option("domain", ro.domain, "the domain file")->required();
  render->add_option("problem", ro.problem, "the problem file")->required();
  render->add_option("-o,--output", ro.out, "the SVG file to write");
  render->add_option("--html", ro.html, "the HTML page to write (docs/viewer.md)");
  render->add_flag("--plan", ro.plan, "solve first and draw the executed paths and the final state");
  add_integer_option(*render, "--seed", ro.seed, 0, kMaxInteger, "seed for --plan (default 0)");
  return render;
}

CLI::App* add_validate(CLI::App& app, ValidateOptions& vo) {
  auto* validate = app.add_subcommand(
      "validate", "check a plan in the IPC format against a PDDL or symbolic .hpn problem");
  validate->add_option("domain", vo.domain, "the domain file")->required();
  validate->add_option("problem", vo.problem, "the problem file")->required();
  validate->add_option("plan", vo.plan, "the plan: one (action arg ...) per line, ; comments")->required();
  return validate;
}

CLI::App* add_export(CLI::App& app, ExportOptions& eo) {
  auto* exp =
      app.add_subcommand("export-pddl", "write the symbolic part of an .hpn domain and problem as PDDL");
  exp->add_option("domain", eo.domain, "the domain file")->required();
  exp->add_option("problem", eo.problem, "the problem file")->required();
  exp->add_option("-o,--output", eo.dir, "the folder to write domain.pddl and PROBLEM.pddl into (default .)");
  return exp;
}

CLI::App* add_record(CLI::App& app, RecordOptions& ro) {
  auto* record = app.add_subcommand(
      "record", "walk a problem's world with random primitives and write its transitions as JSON lines");
  record->add_option("domain", ro.domain, "the domain file")->required();
  record->add_option("problem", ro.problem, "the problem file")->required();
  add_integer_option(*record, "--steps", ro.steps, 0, kMaxInteger, "transitions to record (default 200)");
  add_integer_option(*record, "--seed", ro.seed, 0, kMaxInteger, "seed of the walk (default 0)");
  add_integer_option(*record, "--refusals", ro.refusals, 0, 1000,
                     "refused steps to record per transition, at most (default 4)");
  record->add_option("-o,--output", ro.out, "the JSON-lines file to write (default: stdout)");
  return record;
}

CLI::App* add_learn(CLI::App& app, LearnOptions& lo) {
  auto* learn = app.add_subcommand("learn", "learn a .hpn domain from transitions written by hpn record");
  learn->add_option("files", lo.files, "the JSON-lines files")->required();
  learn->add_option("-o,--output", lo.out, "the domain file to write (default: stdout)");
  learn->add_option("--name", lo.name,
                    "the learned domain's name (default: the recorded one's, plus _learned)");
  add_integer_option(*learn, "--holdout", lo.holdout, 0, kMaxInteger,
                     "hold out every Nth transition to prune preconditions with (default 5; 0: none)");
  learn->add_flag("--levels", lo.levels,
                  "propose abstraction levels: a precondition that usually held a few steps earlier goes to "
                  "level 1 (docs/learning.md)");
  return learn;
}

CLI::App* add_train(CLI::App& app, TrainOptions& to) {
  auto* train = app.add_subcommand(
      "train", "fit a model that ranks suggesters' candidates from what hpn solve --experience wrote");
  train->add_option("files", to.files, "the experience files")->required();
  train->add_option("-o,--output", to.out, "the model file to write (XGBoost's JSON)")->required();
  add_integer_option(*train, "--seed", to.seed, 0, kMaxInteger, "seed of the training (default 0)");
  add_integer_option(*train, "--rounds", to.rounds, 1, 10000, "boosting rounds (default 60)");
  return train;
}

// Every command but `help`, in the order `hpn --help` lists them.
std::vector<Command> add_commands(CLI::App& app, Options& o) {
  std::vector<Command> c;
  c.push_back({add_solve(app, o.solve), [&o](const Context& ctx) { return run_solve(ctx, o.solve); }});
  c.push_back({add_lint(app, o.lint), [&o](const Context& ctx) { return run_lint(ctx, o.lint); }});
  auto* irc = app.add_subcommand("ir", "print the compiled IR in a stable text form");
  irc->add_option("files", o.ir.files, "domain and problem files")->required();
  c.push_back({irc, [&o](const Context& ctx) { return run_ir(ctx, o.ir); }});
  auto* fmt = app.add_subcommand("fmt", "rewrite files in canonical layout");
  fmt->add_option("files", o.fmt.files, "files to format")->required();
  fmt->add_flag("--check", o.fmt.check, "change nothing; exit 1 if any file would change");
  c.push_back({fmt, [&o](const Context& ctx) { return run_fmt(ctx, o.fmt); }});
  c.push_back({add_render(app, o.render), [&o](const Context& ctx) { return run_render(ctx, o.render); }});
  auto* lsp = app.add_subcommand("lsp", "run the language server on stdin and stdout (docs/editors.md)");
  lsp->add_flag("--stdio", o.lsp_stdio,
                "talk over stdin and stdout (the only way; accepted for editors that pass it)");
  c.push_back({lsp, [](const Context& ctx) { return run_lsp(ctx); }});
  c.push_back(
      {add_validate(app, o.validate), [&o](const Context& ctx) { return run_validate(ctx, o.validate); }});
  c.push_back({add_export(app, o.exp), [&o](const Context& ctx) { return run_export(ctx, o.exp); }});
  c.push_back({add_record(app, o.record), [&o](const Context& ctx) { return run_record(ctx, o.record); }});
  c.push_back({add_learn(app, o.learn), [&o](const Context& ctx) { return run_learn(ctx, o.learn); }});
  c.push_back({add_train(app, o.train), [&o](const Context& ctx) { return run_train(ctx, o.train); }});
  auto* test = app.add_subcommand("test", "run golden-output tests (P.hpn beside P.expected)");
  test->add_option("paths", o.test.paths, "files and folders to search (default .)");
  test->add_flag("--update", o.test.update, "rewrite the expected files instead of comparing");
  c.push_back({test, [&o](const Context& ctx) { return run_test(ctx, o.test); }});
  return c;
}

// `hpn help [COMMAND]`, as `hpn --help` and `hpn COMMAND --help` print them.
// (app.help() would print the help of the subcommand parsed, `help` itself.)
int print_help(CLI::App& app, const std::string& topic) {
  if (topic.empty()) {
    std::cout << app.get_formatter()->make_help(&app, "hpn", CLI::AppFormatMode::Normal);
    return kExitOk;
  }
  for (auto* sub : app.get_subcommands({})) {
    if (sub->get_name() == topic) {
      std::cout << sub->help("hpn");
      return kExitOk;
    }
  }
  return usage_error("unknown command '" + topic + "'");
}

int run(int argc, char** argv) {
  Context ctx;
  ctx.argv0 = argc > 0 ? argv[0] : "hpn";
  ctx.stdlib_dir = hpn::frontend::find_stdlib_dir(ctx.argv0);

  CLI::App app{kOverview, "hpn"};
  app.set_version_flag("--version", std::string("hpn ") + HPN_VERSION);
  app.require_subcommand(0, 1);
  Options o;
  std::vector<Command> commands = add_commands(app, o);
  auto* help = app.add_subcommand("help", "show help for hpn or for one command");
  help->add_option("command", o.help_topic, "the command");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return usage_error(e.what());
  }
  if (app.got_subcommand(help)) return print_help(app, o.help_topic);
  for (const Command& c : commands) {
    if (app.got_subcommand(c.sub)) return c.run(ctx);
  }
  std::cout << app.help();
  return kExitUsage;
}

}  // namespace

// Anything thrown past the commands (out of memory, a library's exception)
// is reported as an internal error, never an abort.
int main(int argc, char** argv) {
#if defined(__GLIBC__)
  // No fastbins: what a large grounding frees is merged as it is freed, not
  // all at once by a later allocation (0.3 s for a 1 GB grounding, past
  // --timeout); searches measured as fast either way (docs/results.md).
  mallopt(M_MXFAST, 0);
#endif
  try {
    return run(argc, argv);
  } catch (const std::bad_alloc&) {
    std::cerr << "hpn: error: out of memory\n";
  } catch (const std::exception& e) {
    std::cerr << "hpn: internal error: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "hpn: internal error: unknown exception\n";
  }
  return hpn::cli::kExitInputError;
}
