// Conversions between hpn's interned values and Python objects (bridge.h).
#include "python/bridge.h"

#include <map>

namespace hpn::python {

using planner::ValueId;
using planner::VKind;

Bridge::Bridge(planner::Task& task, bool python_geometry) : task_(task), python_geometry_(python_geometry) {
  for (size_t i = 0; i < task.object_names.size(); ++i)
    entities_.emplace(task.object_names[i], task.object_values[i]);
  for (ValueId r : task.region_values) regions_.emplace(task.values.get(r).s, r);
}

std::string describe(const py::error_already_set& e) {
  std::string type = py::str(e.type().attr("__name__"));
  std::string msg = py::str(e.value());
  return msg.empty() ? type : type + ": " + msg;
}

py::object Bridge::to_python(ValueId id) {
  const planner::Value& v = task_.values.get(id);
  switch (v.kind) {
    case VKind::kNone: return py::none();
    case VKind::kBool: return py::bool_(v.i != 0);
    case VKind::kInt: return py::int_(v.i);
    case VKind::kReal: return py::float_(v.r);
    case VKind::kString: return py::str(v.s);
    case VKind::kEntity: return py::str(task_.object_names[static_cast<size_t>(v.i)]);
    case VKind::kRegion:
    case VKind::kPose:
    case VKind::kPath: {
      if (v.kind == VKind::kRegion && v.label == 0) return py::str(v.s);
      auto it = handle_of_.find(id);
      if (it != handle_of_.end()) return objects_[it->second];
      const char* kind = v.kind == VKind::kRegion ? "region" : v.kind == VKind::kPose ? "pose" : "path";
      return py::cast(Ref{id, kind, task_.print(id)});
    }
    case VKind::kSet:
    case VKind::kSeq: {
      std::vector<ValueId> elems = v.elems;  // a copy: converting may intern
      py::list out;
      for (ValueId e : elems) out.append(to_python(e));
      if (v.kind == VKind::kSeq) return out;
      return py::tuple(out);
    }
    case VKind::kState: return py::str("start");
    case VKind::kGoal: return py::str("goal");
  }
  return py::none();
}

py::list Bridge::args(const std::vector<ValueId>& vs) {
  py::list out;
  for (ValueId v : vs) out.append(to_python(v));
  return out;
}

bool Bridge::made(const py::handle& o, VKind kind, ValueId* out, std::string* why) {
  if (py::isinstance<Ref>(o)) {
    *out = o.cast<const Ref&>().id;
    return true;
  }
  if (!python_geometry_) {
    *why =
        "hpn's own geometric world runs this problem, so a Python built-in may answer only regions, poses "
        "and paths hpn gave it (as hpn.Ref)";
    return false;
  }
  uint32_t handle = 0;
  bool hashable = true;
  try {
    (void)py::hash(o);
  } catch (py::error_already_set&) {
    hashable = false;
  }
  if (hashable && by_value_.contains(o)) {
    handle = by_value_[o].cast<uint32_t>();
  } else if (!hashable && by_identity_.count(o.ptr())) {
    handle = by_identity_[o.ptr()];
  } else {
    handle = static_cast<uint32_t>(objects_.size());
    objects_.append(o);
    if (hashable)
      by_value_[o] = handle;
    else
      by_identity_[o.ptr()] = handle;  // the object is kept alive in objects_
  }
  *out = task_.values.made(kind, handle);
  handle_of_[*out] = handle;
  return true;
}

bool Bridge::from_python(const py::handle& o, const std::string& type, ValueId* out, std::string* why) {
  auto fail = [&](const std::string& what) {
    *why = "expected " + what + ", got " + std::string(py::str(py::repr(o)));
    return false;
  };
  if (type.size() > 1 && type.back() == '?') {
    if (o.is_none()) {
      *out = planner::kNothing;
      return true;
    }
    return from_python(o, type.substr(0, type.size() - 1), out, why);
  }
  bool seq = type.rfind("seq<", 0) == 0, set = type.rfind("set<", 0) == 0;
  if (seq || set) {
    if (!py::isinstance<py::iterable>(o) || py::isinstance<py::str>(o)) return fail("a sequence for " + type);
    std::string elem = type.substr(4, type.size() - 5);
    std::vector<ValueId> elems;
    for (const auto& e : o) {
      ValueId v = planner::kNoValue;
      if (!from_python(e, elem, &v, why)) return false;
      if (seq && v == planner::kNothing) continue;  // `nothing` candidates are skipped
      elems.push_back(v);
    }
    *out = seq ? task_.values.seq(std::move(elems)) : task_.values.set(std::move(elems));
    return true;
  }
  if (py::isinstance<Ref>(o)) {
    *out = o.cast<const Ref&>().id;
    return true;
  }
  if (type == "bool") {
    if (!py::isinstance<py::bool_>(o)) return fail("a bool");
    *out = task_.values.boolean(o.cast<bool>());
  } else if (type == "int") {
    if (!py::isinstance<py::int_>(o) || py::isinstance<py::bool_>(o)) return fail("an int");
    *out = task_.values.integer(o.cast<int64_t>());
  } else if (type == "real") {
    if (!(py::isinstance<py::float_>(o) || py::isinstance<py::int_>(o)) || py::isinstance<py::bool_>(o))
      return fail("a number");
    *out = task_.values.real(o.cast<double>());
  } else if (type == "string") {
    if (!py::isinstance<py::str>(o)) return fail("a str");
    *out = task_.values.string(o.cast<std::string>());
  } else if (type == "region" || type == "pose" || type == "path") {
    if (type == "region" && py::isinstance<py::str>(o)) {
      auto it = regions_.find(o.cast<std::string>());
      if (it == regions_.end()) return fail("a region (no region of the problem is named so)");
      *out = it->second;
      return true;
    }
    if (o.is_none()) return fail("a " + type);
    return made(o,
                type == "region" ? VKind::kRegion
                : type == "pose" ? VKind::kPose
                                 : VKind::kPath,
                out, why);
  } else {
    // An entity type (or `entity`): an object of the problem, by name.
    if (!py::isinstance<py::str>(o)) return fail("the name of an object (" + type + ")");
    auto it = entities_.find(o.cast<std::string>());
    if (it == entities_.end()) return fail("an object of the problem (" + type + ")");
    *out = it->second;
  }
  return true;
}

}  // namespace hpn::python
