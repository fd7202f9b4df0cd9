// `hpn solve`: the pipeline (driver/pipeline.h) from the files to a run,
// then the run printed and written as the options ask.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "cli/belief_json.h"
#include "cli/output.h"
#include "cli/solve_options.h"
#include "cli/solve_run.h"
#include "cli/viewer_page.h"
#include "cli/viewer_record.h"
#include "driver/extensions.h"
#include "driver/pipeline.h"
#include "learn/ranker.h"
#include "stdlib/draw.h"
#include "stdlib/geo_world.h"

namespace hpn::cli {
namespace {

// Progress for long searches, on stderr only when it is a terminal (docs/cli.md),
// at most five times a second; `*shown` says whether a line must be erased.
std::function<void(uint64_t)> progress_line(bool* shown) {
  auto began = planner::Clock::now();
  auto last = began;
  return [shown, began, last](uint64_t expansions) mutable {
    auto now = planner::Clock::now();
    if (now - last < std::chrono::milliseconds(200)) return;
    last = now;
    std::fprintf(stderr, "\rhpn: planning, %llu expansions in this search, %.1f s\033[K",
                 static_cast<unsigned long long>(expansions),
                 std::chrono::duration<double>(now - began).count());
    std::fflush(stderr);
    *shown = true;
  };
}

bool write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  return static_cast<bool>(out);
}

int exit_code(planner::Outcome o) {
  switch (o) {
    case planner::Outcome::kSolved: return kExitOk;
    case planner::Outcome::kNoPlan: return kExitNoPlan;
    case planner::Outcome::kFailed: return kExitFailed;
    case planner::Outcome::kLimit: return kExitLimit;
  }
  return kExitFailed;
}

}  // namespace

bool load_plugins(const std::vector<std::string>& plugins, driver::Extensions* ext, std::string* err) {
  frontend::DiagEngine diags;
  for (const auto& path : plugins) {
    std::string why;
    if (!ext->load_plugin(path, &why))
      diags.report(frontend::DiagKind::PluginLoad, ir::SourceLoc::nowhere(), {path, why});
  }
  if (!diags.has_errors()) return true;
  *err = diags.render_text(frontend::SourceManager{});
  return false;
}

// What a run leaves for the system to reclaim (SolveHooks::keep_at_exit),
// held by a global so leak checkers see it reachable.
driver::Pipeline* kept_at_exit = nullptr;

namespace {

// The output of a run that --timeout ended while its input was read: a
// `limit` line (or JSON) with no statistics, as a search's limit has.
std::string front_end_limit(const SolveOptions& o) {
  planner::RunStats none;
  none.peak_memory_mb = -1;
  if (!o.json) return summary_line(planner::Outcome::kLimit, none);
  return nlohmann::ordered_json{{"status", planner::outcome_name(planner::Outcome::kLimit)},
                                {"plan", nlohmann::ordered_json::array()},
                                {"stats", stats_json(none)}}
             .dump(2) +
         "\n";
}

// What watches a run's executed steps: the viewer's snapshots (--html) and
// a partially observed world's beliefs (--json).
struct StepRecorders {
  std::unique_ptr<RunRecorder> viewer;
  std::unique_ptr<BeliefRecorder> beliefs;
};

void attach_recorders(const SolveOptions& o, driver::Pipeline& p, StepRecorders* rec,
                      planner::HpnOptions* ho) {
  if (!o.html.empty()) {
    rec->viewer = std::make_unique<RunRecorder>(p.task(), p.geometric());
    ho->on_step = [rec](const planner::ExecutedStep& s) { rec->viewer->on_step(s); };
  }
  if (o.json && p.geometric() && p.geometric()->belief_state().belief()) {
    rec->beliefs = std::make_unique<BeliefRecorder>(*p.geometric());
    ho->on_step = [rec](const planner::ExecutedStep& s) {
      if (rec->viewer) rec->viewer->on_step(s);
      rec->beliefs->on_step(s);
    };
  }
}

// The run on stdout (text or JSON) and, in text, its explanation on stderr.
void render_run(const SolveOptions& o, driver::Pipeline& p, const planner::RunResult& run,
                const StepRecorders& rec, SolveOutput* r) {
  if (o.json) {
    nlohmann::ordered_json j = json_output(run, p.task(), o.tree);
    if (p.geometric()) {
      add_bodies(*p.geometric(), &j);
      add_geometry(*p.geometric(), run, p.task(), &j);
    }
    if (rec.beliefs) j["belief"] = rec.beliefs->document(run);
    r->out = j.dump(2) + "\n";
  } else {
    r->out = text_output(run, p.task(), o.tree);
    if (run.status != planner::Outcome::kSolved) r->err = run.explanation + "\n";
  }
}

// The world's options: the seed and slip, and where --experience and
// --suggester-model ask for it, the log of suggester calls and the ranker
// (false, with the message, for a model that cannot be loaded).
bool world_options(const SolveOptions& o, stdlib::WorldOptions* wo,
                   std::vector<stdlib::SuggestionCall>* calls, learn::Ranker* ranker, std::string* err) {
  wo->seed = o.seed;
  wo->slip = o.slip;
  if (!o.experience.empty()) wo->calls = calls;
  if (o.suggester_model.empty()) return true;
  std::string why;
  if (!ranker->load(o.suggester_model, &why)) {
    *err = "hpn: error: " + why + "\n";
    return false;
  }
  wo->ranker = [ranker](const std::vector<std::vector<float>>& rows) { return ranker->score(rows); };
  return true;
}

// One JSON line per suggester call of the run: its candidates in the order
// handed out, each with its features and whether an executed step of the
// run took it (docs/learning.md).
bool append_experience(const SolveOptions& o, driver::Pipeline& p, const planner::RunResult& run,
                       const std::vector<stdlib::SuggestionCall>& calls) {
  std::set<planner::ValueId> used;
  for (const auto& s : run.steps) {
    if (s.ok) used.insert(s.args.begin(), s.args.end());
  }
  std::ofstream out(o.experience, std::ios::app);
  const std::string problem = p.module().name(p.module().problem.name);
  const bool solved = run.status == planner::Outcome::kSolved;
  for (const auto& c : calls) {
    nlohmann::ordered_json cands = nlohmann::ordered_json::array();
    for (size_t i = 0; i < c.candidates.size(); ++i)
      cands.push_back({{"features", c.features[i]}, {"used", used.count(c.candidates[i]) > 0}});
    nlohmann::ordered_json line{{"problem", problem},       {"seed", o.seed}, {"solved", solved},
                                {"suggester", c.suggester}, {"body", c.body}, {"candidates", cands}};
    out << line.dump() << "\n";
  }
  return static_cast<bool>(out);
}

// The files the options ask for (--tree-dot, --plan-out, --html, --svg); one
// that cannot be written is an error in p's diagnostics.
void write_requested_files(const SolveOptions& o, driver::Pipeline& p, const planner::RunResult& run,
                           const StepRecorders& rec, const std::vector<stdlib::SuggestionCall>& calls) {
  auto& diags = p.diags();
  auto cannot_write = [&](const std::string& path) {
    diags.report(frontend::DiagKind::CannotWrite, ir::SourceLoc::nowhere(), {path, ""});
  };
  if (!o.tree_dot.empty() && !write_file(o.tree_dot, tree_dot(run.tree, p.task()))) cannot_write(o.tree_dot);
  if (!o.plan_out.empty() && !write_file(o.plan_out, ipc_plan(run, p.task()))) cannot_write(o.plan_out);
  if (rec.viewer && !write_file(o.html, viewer_page(viewer_document(&run, p.task(), *rec.viewer))))
    cannot_write(o.html);
  if (!o.svg.empty() && stdlib::draw_svg(p.module(), p.geometric(), &run, o.svg) != stdlib::DrawResult::kOk)
    cannot_write(o.svg);
  if (!o.experience.empty() && !append_experience(o, p, run, calls)) cannot_write(o.experience);
}

}  // namespace

SolveOutput solve_to_strings(const Context& ctx, const SolveOptions& o, const SolveHooks& hooks) {
  const auto began = hooks.started.value_or(planner::Clock::now());  // --timeout counts from here
  SolveOutput r;
  driver::Extensions own;
  const driver::Extensions* ext = hooks.extensions;
  if (!ext && !o.plugins.empty()) {
    if (!load_plugins(o.plugins, &own, &r.err)) {
      r.code = kExitInputError;
      return r;
    }
    ext = &own;
  }
  auto owned = std::make_unique<driver::Pipeline>(ctx.stdlib_dir);
  driver::Pipeline& p = *owned;
  struct Keep {
    std::unique_ptr<driver::Pipeline>& owned;
    bool keep;
    ~Keep() {
      if (keep) kept_at_exit = owned.release();
    }
  } keep{owned, hooks.keep_at_exit};
  p.set_extensions(ext);
  p.compilation().set_deadline(began + std::chrono::duration_cast<planner::Clock::duration>(
                                           std::chrono::duration<double>(std::min(o.timeout, 1e7))));
  ir::Deadline::set_memory_limit_mb(memory_limit_mb(o));  // reading, translating, the start state
  if (hooks.world) p.set_world_factory(hooks.world);
  if (hooks.on_task) p.set_on_task(hooks.on_task);
  stdlib::WorldOptions wo;
  std::vector<stdlib::SuggestionCall> calls;
  learn::Ranker ranker;
  if (!world_options(o, &wo, &calls, &ranker, &r.err)) {
    r.code = kExitInputError;
    return r;
  }
  auto fill_diagnostics = [&] {
    for (const auto& d : p.diags().diagnostics())
      r.diagnostics.push_back(frontend::view_of(p.compilation().sources(), d));
  };
  if (!(hooks.texts ? p.load_text(o.domain, o.problem, wo) : p.load(o.domain, o.problem, wo))) {
    r.err = p.errors();
    fill_diagnostics();
    r.code = kExitInputError;
    if (p.diags().limit_reached()) {
      r.code = kExitLimit;  // --timeout ended the run while the input was read: a limit, as in a search
      r.out = front_end_limit(o);
    }
    return r;
  }
  // A drawing it cannot make is refused before the run, not after it.
  if (!o.svg.empty() && !p.geometric()) {
    p.diags().report(
        frontend::DiagKind::CannotWrite, ir::SourceLoc::nowhere(),
        {o.svg, p.has_world_block() ? ": --svg draws hpn's own worlds, not one from outside hpn"
                                    : ": --svg draws a world, and the problem has no `world { }` block"});
    r.err = p.errors();
    fill_diagnostics();
    r.code = kExitInputError;
    return r;
  }
  planner::HpnOptions ho = hpn_options(o, p.module());
  ho.started = began;
  bool shown = false;
  if (!o.quiet && isatty(STDERR_FILENO)) ho.progress = progress_line(&shown);
  StepRecorders rec;
  attach_recorders(o, p, &rec, &ho);
  planner::RunResult run = p.run(ho);
  if (shown) {
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
  }
  if (!o.peak_memory) run.stats.peak_memory_mb = -1;  // it varies from run to run: only when asked
  render_run(o, p, run, rec, &r);
  write_requested_files(o, p, run, rec, calls);
  r.err += p.errors();
  fill_diagnostics();
  // The run's outcome, unless a file it was asked to write is missing.
  r.code = p.diags().has_errors() ? kExitInputError : exit_code(run.status);
  return r;
}

int run_solve(const Context& ctx, const SolveOptions& o) {
  SolveHooks hooks;
  hooks.keep_at_exit = true;
  hooks.started = ctx.started;  // the whole process's time, as docs/cli.md says
  SolveOutput r = solve_to_strings(ctx, o, hooks);
  std::cout << r.out;
  std::cerr << r.err;
  return r.code;
}

}  // namespace hpn::cli
