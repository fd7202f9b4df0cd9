// The `hpn._hpn` extension module: solve and lint as the command line runs
// them, the registry of Python built-ins, and Python worlds. The public API
// (keyword options, source text or paths, exceptions, the decorator) is
// python/hpn/__init__.py; docs/extending.md documents both.
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <memory>

#include "cli/solve_options.h"
#include "cli/solve_run.h"
#include "driver/extensions.h"
#include "frontend/compile.h"
#include "python/bridge.h"
#include "python/py_world.h"
#include "python/registration.h"

namespace hpn::python {
namespace {

// Python built-ins, registered by name for the whole process.
driver::Extensions& registry() {
  static auto* ext = new driver::Extensions();  // never destroyed: it holds Python objects
  return *ext;
}

// The bridge of the solve running now (solves do not nest: one GIL, one planner).
Bridge* current_bridge = nullptr;

planner::CallResult call_python(const py::object& fn, const driver::ExternalCall& c) {
  if (!current_bridge) return planner::CallResult{false, planner::kNothing, "called outside hpn.solve"};
  Bridge& b = *current_bridge;
  try {
    py::object r = fn(*b.args(c.args));
    if (c.sig.kind == ir::BuiltinKind::kPrimitive) {
      if (r.is_none() || (py::isinstance<py::bool_>(r) && r.cast<bool>()))
        return planner::CallResult{true, planner::kNothing, ""};
      if (py::isinstance<py::str>(r))
        return planner::CallResult{false, planner::kNothing, r.cast<std::string>()};
      return planner::CallResult{false, planner::kNothing, "refused"};
    }
    planner::ValueId v = planner::kNoValue;
    std::string why;
    if (!b.from_python(r, c.sig.result, &v, &why)) return planner::CallResult{false, planner::kNothing, why};
    return planner::CallResult{true, v, ""};
  } catch (py::error_already_set& e) {
    return planner::CallResult{false, planner::kNothing, describe(e)};
  }
}

void check_registration(const std::string& name, const std::string& kind, const std::string& signature) {
  std::string why = registration_error(name, kind, signature);
  if (!why.empty()) throw py::value_error("cannot register built-in '" + name + "': " + why);
}

void register_builtin(const std::string& name, const std::string& kind, const std::string& signature,
                      py::object fn) {
  // Checked before anything is kept: a refused registration leaves the
  // registry as it was.
  check_registration(name, kind, signature);
  if (!PyCallable_Check(fn.ptr()))
    throw py::type_error("the implementation of built-in '" + name + "' must be callable, not " +
                         std::string(py::str(py::type::of(fn).attr("__name__"))));
  driver::ExternalBuiltin b;
  b.name = name;
  ir::builtin_kind_of(kind, &b.kind);
  b.signature = signature;
  b.origin = "python";
  b.fn = [fn](const driver::ExternalCall& c) { return call_python(fn, c); };
  registry().add(std::move(b));
}

py::list diag_dicts(const std::vector<frontend::DiagView>& ds) {
  py::list out;
  for (const auto& d : ds) {
    out.append(py::dict(py::arg("file") = d.file, py::arg("line") = d.line, py::arg("column") = d.column,
                        py::arg("severity") = d.severity, py::arg("code") = d.code,
                        py::arg("message") = d.message));
  }
  return out;
}

// The E0810 lines `hpn: error: cannot load plugin ...` of load_plugins, as diagnostics.
py::list plugin_diagnostics(const std::string& text) {
  std::vector<frontend::DiagView> ds;
  const std::string prefix = "hpn: error: ";
  for (size_t b = 0, e; b < text.size(); b = e + 1) {
    e = text.find('\n', b);
    if (e == std::string::npos) e = text.size();
    std::string line = text.substr(b, e - b);
    if (line.rfind(prefix, 0) != 0) continue;
    frontend::DiagView v;
    v.severity = "error";
    v.code = "E0810";
    v.message = line.substr(prefix.size());
    ds.push_back(v);
  }
  return diag_dicts(ds);
}

cli::Context context() {
  cli::Context ctx;
  ctx.argv0 = "hpn";
  ctx.stdlib_dir = frontend::find_stdlib_dir("hpn");
  return ctx;
}

// The options of `hpn solve` by their long names, each with its kind, for
// hpn.solve to check the types of its keywords: "flag", "int", "real" or
// "text". The values' ranges stay the option definitions' own.
std::vector<std::pair<std::string, std::string>> solve_option_kinds() {
  cli::SolveOptions o;
  CLI::App app;
  cli::add_solve_options(app, o);
  auto starts = [](const std::string& s, std::initializer_list<const char*> prefixes) {
    return std::any_of(prefixes.begin(), prefixes.end(), [&](const char* p) { return s.rfind(p, 0) == 0; });
  };
  std::vector<std::pair<std::string, std::string>> out;
  for (const CLI::Option* opt : app.get_options()) {
    if (opt->get_lnames().empty()) continue;
    std::string type = opt->get_type_name();  // "INT in [0, 100]", "NUMBER in [0, 1]", "TEXT:{on,off}"
    std::string kind = opt->get_expected_max() == 0        ? "flag"
                       : starts(type, {"INT", "UINT"})     ? "int"
                       : starts(type, {"NUMBER", "FLOAT"}) ? "real"
                                                           : "text";
    out.emplace_back(opt->get_lnames()[0], kind);
  }
  return out;
}

// (exit code, stdout, stderr, diagnostics) of `hpn solve --json` with these words.
py::tuple solve(const std::string& domain, const std::string& problem, bool texts,
                const std::vector<std::string>& words, const std::vector<std::string>& plugins,
                py::object world) {
  cli::SolveOptions o;
  std::string why;
  if (!cli::parse_solve_args(words, &o, &why)) return py::make_tuple(cli::kExitUsage, "", why, py::list());
  o.domain = domain;
  o.problem = problem;
  o.json = true;
  o.quiet = true;
  cli::SolveHooks hooks;
  hooks.texts = texts;
  driver::Extensions plugin_ext;
  std::string err;
  if (!cli::load_plugins(plugins, &plugin_ext, &err))
    return py::make_tuple(cli::kExitInputError, "", err, plugin_diagnostics(err));
  // Python's registrations and the plugins', together.
  driver::Extensions merged;
  auto copy = [&](const driver::Extensions& from) {
    for (const auto& name : from.names()) merged.add(*from.find(name));
  };
  copy(plugin_ext);
  copy(registry());
  hooks.extensions = &merged;
  std::unique_ptr<Bridge> bridge;
  bool python_world = !world.is_none();
  // The bridge is made with the task, inside the pipeline; the world factory
  // and the built-ins share it.
  hooks.on_task = [&](const ir::Module& m, planner::Task& task) {
    bridge = std::make_unique<Bridge>(task, python_world || !m.problem.world.present);
    current_bridge = bridge.get();
  };
  if (python_world) {
    hooks.world = [&](const ir::Module& m, planner::Task&,
                      std::string* why_not) -> std::unique_ptr<planner::World> {
      try {
        if (py::hasattr(world, "setup")) world.attr("setup")(world_spec(m));
      } catch (py::error_already_set& e) {
        *why_not = "setup raised " + describe(e);
        return nullptr;
      }
      return std::make_unique<PyWorld>(world, *bridge, m);
    };
  }
  cli::SolveOutput r = cli::solve_to_strings(context(), o, hooks);
  current_bridge = nullptr;
  py::tuple out = py::make_tuple(r.code, r.out, r.err, diag_dicts(r.diagnostics));
  bridge.reset();
  return out;
}

py::tuple lint(const std::vector<std::string>& files, const std::vector<std::string>& plugins) {
  driver::Extensions merged;
  std::string err;
  if (!cli::load_plugins(plugins, &merged, &err)) throw py::value_error(err);
  for (const auto& name : registry().names()) merged.add(*registry().find(name));
  std::string text;
  int errors = 0, warnings = 0;
  auto ds = cli::lint_files(context(), files, merged, &text, &errors, &warnings);
  return py::make_tuple(diag_dicts(ds), text);
}

// For bench/python_bench.py: seconds for n calls of a registered built-in
// through hpn's dispatch (argument conversion, the call, the answer's
// conversion), past the memo, on the task of a compiled problem.
double time_calls(const std::string& domain, const std::string& problem, const std::string& name,
                  const std::vector<std::string>& entity_args, int n) {
  driver::Pipeline p(frontend::find_stdlib_dir("hpn"));
  p.set_extensions(&registry());
  std::unique_ptr<Bridge> bridge;
  p.set_on_task([&](const ir::Module&, planner::Task& task) {
    bridge = std::make_unique<Bridge>(task, true);
    current_bridge = bridge.get();
  });
  if (!p.load_text(domain, problem)) throw py::value_error(p.errors());
  const auto& sigs = p.module().builtins;
  auto it = std::find_if(sigs.begin(), sigs.end(), [&](const ir::BuiltinSig& s) { return s.name == name; });
  if (it == sigs.end()) throw py::value_error("no built-in '" + name + "'");
  ir::BuiltinId id(static_cast<uint32_t>(it - sigs.begin()));
  std::vector<planner::ValueId> args;
  for (const auto& a : entity_args) {
    auto o = std::find(p.task().object_names.begin(), p.task().object_names.end(), a);
    if (o == p.task().object_names.end()) throw py::value_error("no object '" + a + "'");
    args.push_back(p.task().object_values[static_cast<size_t>(o - p.task().object_names.begin())]);
  }
  auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) {
    planner::CallResult r = p.world().call(id, args);
    if (!r.ok) throw py::value_error(r.error);
  }
  double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  current_bridge = nullptr;
  return s;
}

}  // namespace

PYBIND11_MODULE(_hpn, m) {
  m.doc() = "hpn's planner, as the command line runs it (see the hpn package)";
  py::class_<Ref>(m, "Ref", "a region, pose or path that hpn's own world made; answer it back as it is")
      .def_readonly("id", &Ref::id)
      .def_readonly("kind", &Ref::kind)
      .def("__repr__", [](const Ref& r) { return "<hpn " + r.text + ">"; })
      .def("__eq__", [](const Ref& a, const Ref& b) { return a.id == b.id; })
      .def("__hash__", [](const Ref& r) { return r.id; });
  m.def("solve", &solve);
  m.def("lint", &lint);
  m.def("solve_options", &solve_option_kinds);
  m.def("option_error", [](const std::vector<std::string>& words) {
    cli::SolveOptions o;
    std::string why;
    return cli::parse_solve_args(words, &o, &why) ? std::string() : why;
  });
  m.def("check", &check_registration);
  m.def("register", &register_builtin);
  m.def("unregister", [](const std::string& name) { return registry().remove(name); });
  m.def("registered", [] { return registry().names(); });
  m.def("_time_calls", &time_calls);
}

}  // namespace hpn::python
