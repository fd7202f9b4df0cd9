// The Python world (py_world.h).
#include "python/py_world.h"

#include "ir/stdlib_signatures.h"

namespace hpn::python {

using planner::ValueId;

PyWorld::PyWorld(py::object world, Bridge& bridge, const ir::Module& m)
    : world_(std::move(world)), bridge_(bridge), m_(m) {
  has_version_ = py::hasattr(world_, "version");
  has_fingerprint_ = py::hasattr(world_, "fingerprint");
  has_test_true_ = py::hasattr(world_, "test_true");
  has_believed_ = py::hasattr(world_, "believed");
}

ValueId PyWorld::test_true(ir::BuiltinId t, const std::vector<ValueId>& args) {
  try {
    py::object r = world_.attr("test_true")(name(t), bridge_.args(args));
    if (py::isinstance<py::bool_>(r)) return r.cast<bool>() ? planner::kTrue : planner::kFalse;
    errors_.push_back(name(t) + ": the world's test_true answered " + std::string(py::str(py::repr(r))) +
                      ", not a bool");
  } catch (py::error_already_set& e) {
    errors_.push_back(name(t) + ": " + describe(e));
  }
  return planner::kNoValue;
}

double PyWorld::believed(ir::BuiltinId t, const std::vector<ValueId>& args) {
  if (!has_believed_) return 1;
  try {
    double p = world_.attr("believed")(name(t), bridge_.args(args)).cast<double>();
    if (p >= 0 && p <= 1) return p;
    errors_.push_back(name(t) + ": the world's believed answered " + std::to_string(p) +
                      ", not a probability");
  } catch (py::error_already_set& e) {
    errors_.push_back(name(t) + ": " + describe(e));
  } catch (py::cast_error&) {
    errors_.push_back(name(t) + ": the world's believed answered no number");
  }
  return 0;
}

uint64_t PyWorld::version() const {
  if (!has_version_) return steps_;
  try {
    return world_.attr("version")().cast<uint64_t>() + (steps_ << 40);
  } catch (py::error_already_set&) {
    return steps_;
  } catch (py::cast_error&) {
    return steps_;
  }
}

uint64_t PyWorld::fingerprint() const {
  if (!has_fingerprint_) return 0;
  try {
    return static_cast<uint64_t>(py::hash(world_.attr("fingerprint")()));
  } catch (py::error_already_set&) {
    return 0;
  }
}

ValueId PyWorld::test(ir::BuiltinId t, const std::vector<ValueId>& args) {
  try {
    py::object r = world_.attr("test")(name(t), bridge_.args(args));
    if (!py::isinstance<py::bool_>(r)) {
      errors_.push_back(name(t) + ": the world's test answered " + std::string(py::str(py::repr(r))) +
                        ", not a bool");
      return planner::kNoValue;
    }
    return r.cast<bool>() ? planner::kTrue : planner::kFalse;
  } catch (py::error_already_set& e) {
    errors_.push_back(name(t) + ": " + describe(e));
    return planner::kNoValue;
  }
}

planner::CallResult PyWorld::call(ir::BuiltinId fn, const std::vector<ValueId>& args) {
  const ir::BuiltinSig& sig = m_.builtins[fn.index()];
  try {
    py::object r = world_.attr("call")(sig.name, bridge_.args(args));
    ValueId v = planner::kNoValue;
    std::string why;
    if (!bridge_.from_python(r, sig.result, &v, &why)) {
      errors_.push_back(sig.name + ": " + why);
      return planner::CallResult{false, planner::kNothing, why};
    }
    return planner::CallResult{true, v, ""};
  } catch (py::error_already_set& e) {
    if (e.matches(PyExc_KeyError)) {
      planner::CallResult d;
      if (prelude_default(fn, args, &d)) return d;
    }
    std::string why = describe(e);
    errors_.push_back(sig.name + ": " + why);
    return planner::CallResult{false, planner::kNothing, why};
  }
}

// The manipulation prelude's built-ins that only serve flat plans, for a
// world that does not know them (docs/extending.md): Pick's sources are the
// body's location alone, no placement is sure to overlap a region (the
// conflicts on must_overlap prune nothing), and flat_plan reads the state.
bool PyWorld::prelude_default(ir::BuiltinId fn, const std::vector<ValueId>& args, planner::CallResult* out) {
  planner::Task& task = bridge_.task();
  using stdlib::Builtin;
  const Builtin n = stdlib::builtin_of(fn);
  if (n == Builtin::kFlatPlan && args.size() == 1) {
    *out = planner::CallResult{true, task.values.boolean(task.values.is_flat_start(args[0])), ""};
    return true;
  }
  if (n == Builtin::kLookCost && args.size() == 1) {
    *out = planner::CallResult{true, task.values.real(1), ""};
    return true;
  }
  if (n == Builtin::kSuggestLooks || n == Builtin::kSuggestLooksAway) {
    // A world that does not look knows every pose: nothing to look for.
    *out = planner::CallResult{true, task.values.seq({}), ""};
    out->not_applicable = true;
    return true;
  }
  if (n == Builtin::kMustOverlap) {
    *out = planner::CallResult{true, planner::kFalse, ""};
    return true;
  }
  if (n == Builtin::kSuggestSources && args.size() == 2) {
    planner::CallResult at = call(ir::BuiltinId(static_cast<uint32_t>(Builtin::kLocation)), args);
    if (!at.ok) return false;
    std::vector<ValueId> one;
    if (at.value != planner::kNothing) one.push_back(at.value);
    *out = planner::CallResult{true, task.values.seq(std::move(one)), ""};
    return true;
  }
  return false;
}

planner::ExecResult PyWorld::execute(const planner::StepInstance& step) {
  if (!step.has_prim) return planner::ExecResult{true, ""};
  const std::string& prim = m_.name(step.prim);
  ++steps_;  // a refusal may change the world too
  try {
    seen_.clear();
    py::object r = world_.attr("execute")(prim, bridge_.args(step.prim_args));
    if (r.is_none() || (py::isinstance<py::bool_>(r) && r.cast<bool>())) return planner::ExecResult{true, ""};
    if (py::isinstance<py::dict>(r)) {
      // {"detections": [(body, x, y), ...]}: done, and what it saw (a look).
      py::dict d = r.cast<py::dict>();
      if (d.contains("detections")) {
        for (py::handle h : d["detections"]) {
          py::tuple t = py::reinterpret_borrow<py::object>(h).cast<py::tuple>();
          seen_.push_back({py::str(t[0]).cast<std::string>(), t[1].cast<double>(), t[2].cast<double>()});
        }
      }
      return planner::ExecResult{true, ""};
    }
    if (py::isinstance<py::str>(r)) return planner::ExecResult{false, r.cast<std::string>()};
    return planner::ExecResult{false, "the world refused " + prim};
  } catch (py::error_already_set& e) {
    std::string why = describe(e);
    errors_.push_back(prim + ": " + why);
    return planner::ExecResult{false, why};
  }
}

ValueId PyWorld::home() {
  if (home_ != planner::kNoValue) return home_;
  home_ = planner::kNothing;
  if (!py::hasattr(world_, "home")) return home_;
  try {
    std::string why;
    ValueId v = planner::kNoValue;
    if (bridge_.from_python(world_.attr("home")(), "pose", &v, &why))
      home_ = v;
    else
      errors_.push_back("home: " + why);
  } catch (py::error_already_set& e) {
    errors_.push_back("home: " + describe(e));
  }
  return home_;
}

namespace {

py::list points(const ir::Polygon& p) {
  py::list out;
  for (const auto& q : p.pts) out.append(py::make_tuple(q.x, q.y));
  return out;
}

py::tuple pose(const ir::Pose& p) { return py::make_tuple(p.x, p.y, p.theta); }

}  // namespace

py::dict world_spec(const ir::Module& m) {
  const ir::WorldSpec& w = m.problem.world;
  py::dict d;
  d["workspace"] = w.has_workspace ? py::object(points(w.workspace)) : py::none();
  d["robot"] = w.has_robot ? py::object(py::dict(py::arg("shape") = points(w.robot_shape),
                                                 py::arg("pose") = pose(w.robot_pose)))
                           : py::none();
  d["home"] =
      w.has_home ? pose(w.home) : (w.has_robot ? pose(w.robot_pose) : py::tuple(py::make_tuple(0, 0, 0)));
  py::dict regions;
  for (const auto& r : w.regions) regions[py::str(m.name(r.name))] = points(r.area);
  d["regions"] = regions;
  py::list obstacles;
  for (const auto& o : w.obstacles) obstacles.append(points(o));
  d["obstacles"] = obstacles;
  py::dict bodies;
  for (const auto& b : w.bodies) {
    py::dict body(py::arg("shape") = points(b.shape), py::arg("pose") = pose(b.pose));
    // BELIEF.md: a Gaussian's deviation, or a discrete prior's poses.
    if (b.sigma > 0) body["sigma"] = b.sigma;
    if (!b.prior.empty()) {
      py::list prior;
      for (const auto& c : b.prior) prior.append(py::make_tuple(pose(c.pose), c.p));
      body["prior"] = prior;
    }
    bodies[py::str(m.name(m.problem.objects[b.object.index()].name))] = body;
  }
  d["bodies"] = bodies;
  d["belief"] = py::dict(
      py::arg("range") = w.belief.range, py::arg("noise") = w.belief.noise, py::arg("miss") = w.belief.miss,
      py::arg("grasp_tolerance") = w.belief.grasp_tolerance, py::arg("confidence") = w.belief.confidence);
  return d;
}

}  // namespace hpn::python
