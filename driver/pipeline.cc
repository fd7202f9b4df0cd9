// The pipeline: compile, task, world, run (pipeline.h).
#include "driver/pipeline.h"

#include <algorithm>

#include "driver/extensions.h"
#include "planner/symbolic_world.h"
#include "stdlib/geo_world.h"

namespace hpn::driver {

Pipeline::Pipeline(std::string stdlib_dir) : compilation_(std::move(stdlib_dir)) {}
Pipeline::~Pipeline() = default;

void Pipeline::register_declarations() {
  if (!ext_) return;
  for (const auto& [origin, lines] : ext_->declarations()) compilation_.add_registered(origin, lines);
}

bool inputs_readable(const std::vector<std::string>& paths, frontend::DiagEngine& diags) {
  bool ok = true;
  for (const auto& path : paths) {
    frontend::SourceManager probe;  // judged the way the front end reads, for its reasons
    std::string why;
    if (path.empty() || probe.readable(path, &why)) continue;
    diags.report(frontend::DiagKind::CannotRead, ir::SourceLoc::nowhere(), {path, why});
    ok = false;
  }
  return ok;
}

bool Pipeline::load(const std::string& domain_path, const std::string& problem_path,
                    const stdlib::WorldOptions& wo) {
  if (!inputs_readable({domain_path, problem_path}, diags())) return false;
  register_declarations();
  if (!compilation_.compile(domain_path, problem_path)) return false;
  return problem_path.empty() || build(wo);
}

bool Pipeline::load_text(const std::string& domain_text, const std::string& problem_text,
                         const stdlib::WorldOptions& wo) {
  register_declarations();
  if (!compilation_.compile_text(domain_text, problem_text)) return false;
  return problem_text.empty() || build(wo);
}

bool Pipeline::build(const stdlib::WorldOptions& wo) {
  const ir::Module& m = module();
  task_ = std::make_unique<planner::Task>(m, compilation_.deadline());
  if (task_->incomplete()) {
    ir::Deadline which(compilation_.deadline());  // the clock, else the memory
    which.passed_now();
    diags().report_limit(which, "building the initial state");
    return false;
  }
  for (const auto& e : task_->init_errors()) diags().report(frontend::DiagKind::Internal, e.loc, {e.message});
  if (!task_->init_errors().empty()) return false;
  if (on_task_) on_task_(m, *task_);
  if (world_factory_ && !m.problem.world.present) {
    diags().report(
        frontend::DiagKind::Usage, m.problem.loc,
        {"a world from outside hpn needs a problem with a `world { }` block, which it is made from"});
    return false;
  }
  bool external = world_factory_ && m.problem.world.present;
  if (!check_implemented(external)) return false;
  if (external) {
    std::string why;
    world_ = world_factory_(m, *task_, &why);
    if (!world_) {
      diags().report(frontend::DiagKind::BadGeometry, m.problem.world.loc,
                     {"the world could not be made: " + why});
      return false;
    }
  } else if (!m.problem.world.present) {
    world_ = std::make_unique<planner::SymbolicWorld>(*task_);
  } else {
    std::vector<stdlib::WorldIssue> issues;
    std::unique_ptr<stdlib::GeometricWorld> g = stdlib::GeometricWorld::create(m, *task_, wo, &issues);
    if (!g) {
      for (const auto& i : issues) diags().report(frontend::DiagKind::BadGeometry, i.loc, {i.message});
      return false;
    }
    geometric_ = g.get();
    world_ = std::move(g);
  }
  if (ext_ && !ext_->empty()) world_ = std::make_unique<ExtendedWorld>(std::move(world_), *ext_, *task_);
  return true;
}

bool Pipeline::check_start_state(const stdlib::WorldOptions& wo) {
  for (const auto& sig : module().builtins) {
    if (sig.declared() && !(ext_ && ext_->find(sig.name))) return true;
  }
  return build(wo);
}

// Every declared built-in needs an implementation before planning starts: a
// registered one of the same kind, or a world from outside, which answers
// whatever it is asked.
bool Pipeline::check_implemented(bool external_world) {
  bool ok = true;
  for (const auto& sig : module().builtins) {
    if (!sig.declared()) continue;
    const ExternalBuiltin* e = ext_ ? ext_->find(sig.name) : nullptr;
    if (e && e->kind != sig.kind) {
      diags().report(frontend::DiagKind::BadBuiltinDecl, sig.loc,
                     {"'" + sig.name + "' is declared a " + ir::builtin_kind_name(sig.kind) + ", but " +
                      e->origin + " implements a " + ir::builtin_kind_name(e->kind)});
      ok = false;
    } else if (!e && !external_world) {
      diags().report(frontend::DiagKind::Unimplemented, sig.loc,
                     {sig.name,
                      "load a plugin that does (--plugin lib.so) or register one from Python "
                      "(docs/extending.md)"});
      ok = false;
    }
  }
  return ok;
}

planner::RunResult Pipeline::run(const planner::HpnOptions& options) {
  planner::RunResult r = planner::run_hpn(*task_, *world_, options);
  // What code outside hpn raised, once per distinct message.
  std::vector<std::string> errors = world_->errors();
  std::vector<std::pair<std::string, int>> distinct;
  for (const auto& e : errors) {
    auto it = std::find_if(distinct.begin(), distinct.end(), [&](const auto& d) { return d.first == e; });
    if (it == distinct.end())
      distinct.push_back({e, 1});
    else
      ++it->second;
  }
  for (const auto& [e, n] : distinct) {
    if (!r.explanation.empty()) r.explanation += "\n";
    r.explanation += "outside hpn: " + e + (n > 1 ? " (" + std::to_string(n) + "x)" : "");
  }
  return r;
}

std::string Pipeline::errors() {
  diags().sort();
  return diags().render_text(compilation_.sources());
}

}  // namespace hpn::driver
