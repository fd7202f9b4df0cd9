// Values between hpn and Python, for one solve: entities and named regions
// become their names, numbers and bools Python's, sets tuples, sequences
// lists, `start` the string "start"; a region, pose or path that Python
// made travels back as the very object it returned (kept in this bridge's
// table, deduplicated by equality when the object is hashable), one hpn
// made as an hpn.Ref that Python may answer back. Results are converted by
// the built-in's declared result type. docs/extending.md lists the rules.
#pragma once
#include <pybind11/pybind11.h>

#include <string>
#include <unordered_map>
#include <vector>

#include "ir/module.h"
#include "planner/task.h"

namespace hpn::python {

namespace py = pybind11;

// A value hpn made (a region, pose or path of its own geometric world), as Python sees it.
struct Ref {
  uint32_t id;
  std::string kind;
  std::string text;  // how hpn prints it: region#3
};

class Bridge {
 public:
  // `python_geometry`: Python owns the geometry (a Python world, or no world
  // at all), so Python objects may stand for regions, poses and paths.
  Bridge(planner::Task& task, bool python_geometry);

  py::object to_python(planner::ValueId v);
  py::list args(const std::vector<planner::ValueId>& vs);
  // By the declared type, in .hpn syntax; false with *why when it does not fit.
  bool from_python(const py::handle& o, const std::string& type, planner::ValueId* out, std::string* why);
  planner::Task& task() { return task_; }

 private:
  bool made(const py::handle& o, planner::VKind kind, planner::ValueId* out, std::string* why);

  planner::Task& task_;
  bool python_geometry_;
  std::unordered_map<std::string, planner::ValueId> entities_, regions_;
  py::list objects_;                                       // handle -> the Python object
  py::dict by_value_;                                      // hashable object -> handle
  std::unordered_map<const void*, uint32_t> by_identity_;  // unhashable object -> handle
  std::unordered_map<planner::ValueId, uint32_t> handle_of_;
};

// "ValueError: message", from the exception being handled.
std::string describe(const py::error_already_set& e);

}  // namespace hpn::python
