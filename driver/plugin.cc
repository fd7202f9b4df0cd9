// Loading C ABI plugins (hpn_plugin.h): dlopen, the ABI check, and the
// adapter between hpn's interned values and the plugin's hpn_value trees and
// answers.
#include <dlfcn.h>

#include <cstdlib>
#include <deque>
#include <filesystem>

#include "driver/extensions.h"
#include "driver/hpn_plugin.h"

// The answer a plugin builds through the host's functions.
struct hpn_answer {
  hpn::planner::Task* task;
  const std::unordered_map<std::string, hpn::planner::ValueId>* entities;
  std::vector<std::pair<bool, std::vector<hpn::planner::ValueId>>> open;  // (is a set, elements)
  hpn::planner::ValueId value = hpn::planner::kNoValue;
  bool failed = false;
  std::string why;
};

namespace hpn::driver {
namespace {

using planner::ValueId;
using planner::VKind;

void put(hpn_answer* a, ValueId v) {
  if (a->failed) return;
  if (!a->open.empty()) {
    a->open.back().second.push_back(v);
  } else if (a->value != planner::kNoValue) {
    a->failed = true;
    a->why = "the plugin answered more than one value";
  } else {
    a->value = v;
  }
}

void fail(hpn_answer* a, const char* message) {
  if (a->failed) return;
  a->failed = true;
  a->why = message ? message : "the plugin failed without a message";
}

void begin(hpn_answer* a, bool set) { a->open.push_back({set, {}}); }

void end(hpn_answer* a, bool set) {
  if (a->failed) return;
  if (a->open.empty() || a->open.back().first != set)
    return fail(a, set ? "end_set without begin_set" : "end_seq without begin_seq");
  std::vector<ValueId> elems = std::move(a->open.back().second);
  a->open.pop_back();
  put(a, set ? a->task->values.set(std::move(elems)) : a->task->values.seq(std::move(elems)));
}

const hpn_host kHost = {
    HPN_PLUGIN_ABI,
    [](hpn_answer* a, int v) { put(a, a->task->values.boolean(v != 0)); },
    [](hpn_answer* a, int64_t v) { put(a, a->task->values.integer(v)); },
    [](hpn_answer* a, double v) { put(a, a->task->values.real(v)); },
    [](hpn_answer* a, const char* v) { put(a, a->task->values.string(v ? v : "")); },
    [](hpn_answer* a) { put(a, planner::kNothing); },
    [](hpn_answer* a, const char* name) {
      auto it = a->entities->find(name ? name : "");
      if (it == a->entities->end())
        return fail(a, ("no object named '" + std::string(name ? name : "") + "'").c_str());
      put(a, it->second);
    },
    [](hpn_answer* a, uint32_t id) {
      if (id >= a->task->values.size()) return fail(a, "put_value with an id hpn never passed");
      put(a, id);
    },
    [](hpn_answer* a) { begin(a, false); },
    [](hpn_answer* a) { end(a, false); },
    [](hpn_answer* a) { begin(a, true); },
    [](hpn_answer* a) { end(a, true); },
    fail,
};

// The arguments as hpn_value trees; strings and element arrays are owned here.
struct Args {
  std::deque<std::string> strings;
  std::deque<std::vector<hpn_value>> arrays;

  hpn_value convert(const planner::Task& task, ValueId id) {
    const planner::Value& v = task.values.get(id);
    hpn_value out{HPN_NOTHING, 0, 0, nullptr, id, nullptr, 0};
    switch (v.kind) {
      case VKind::kNone: break;
      case VKind::kBool: out.kind = HPN_BOOL, out.i = v.i; break;
      case VKind::kInt: out.kind = HPN_INT, out.i = v.i; break;
      case VKind::kReal: out.kind = HPN_REAL, out.r = v.r; break;
      case VKind::kString: out.kind = HPN_STRING, out.s = strings.emplace_back(v.s).c_str(); break;
      case VKind::kEntity:
        out.kind = HPN_ENTITY;
        out.s = strings.emplace_back(task.object_names[static_cast<size_t>(v.i)]).c_str();
        break;
      case VKind::kRegion:
        out.kind = HPN_REGION;
        if (v.label == 0) out.s = strings.emplace_back(v.s).c_str();
        break;
      case VKind::kPose: out.kind = HPN_POSE; break;
      case VKind::kPath: out.kind = HPN_PATH; break;
      case VKind::kSet:
      case VKind::kSeq: {
        out.kind = v.kind == VKind::kSet ? HPN_SET : HPN_SEQ;
        std::vector<ValueId> elems = v.elems;
        auto& arr = arrays.emplace_back();
        for (ValueId e : elems) arr.push_back(convert(task, e));
        out.elems = arr.data();
        out.count = arr.size();
        break;
      }
      case VKind::kState:
      case VKind::kGoal: out.kind = HPN_STATE; break;
    }
    return out;
  }
};

// A name without a slash is looked for in $HPN_PLUGIN_PATH's folders, then
// beside the executable in ../lib/hpn/plugins, then in the current folder;
// a path is the file named (never the dynamic linker's search).
std::string plugin_file(const std::string& path) {
  if (path.find('/') != std::string::npos) return path;
  namespace fs = std::filesystem;
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("HPN_PLUGIN_PATH")) {
    std::string list = env;
    for (size_t b = 0, e; b <= list.size(); b = e + 1) {
      e = list.find(':', b);
      if (e == std::string::npos) e = list.size();
      if (e > b) dirs.emplace_back(list.substr(b, e - b));
    }
  }
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back(exe.parent_path() / ".." / "lib" / "hpn" / "plugins");
  for (const auto& d : dirs) {
    if (fs::is_regular_file(d / path, ec)) return (d / path).lexically_normal().string();
  }
  return "./" + path;
}

}  // namespace

bool Extensions::load_plugin(const std::string& path, std::string* error) {
  std::string file = plugin_file(path);
  void* h = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!h) {
    const char* e = dlerror();
    *error = e ? e : "dlopen failed";
    return false;
  }
  auto init = reinterpret_cast<hpn_plugin_init_fn>(dlsym(h, HPN_PLUGIN_INIT_SYMBOL));
  if (!init) {
    dlclose(h);
    *error = "it exports no " + std::string(HPN_PLUGIN_INIT_SYMBOL) + " function";
    return false;
  }
  const hpn_plugin* p = init();
  if (!p || p->abi != HPN_PLUGIN_ABI) {
    // The message first: p points into the library.
    *error = "it was built for plugin ABI " + std::to_string(p ? p->abi : 0) + ", this hpn speaks ABI " +
             std::to_string(HPN_PLUGIN_ABI) + "; rebuild it against this hpn's <hpn/plugin.h>";
    dlclose(h);
    return false;
  }
  // Every definition is checked before any is registered.
  for (size_t i = 0; i < p->count; ++i) {
    const hpn_builtin_def& d = p->builtins[i];
    ir::BuiltinKind k;
    if (!d.name || !d.fn || !ir::builtin_kind_of(d.kind ? d.kind : "", &k)) {
      *error =
          "built-in " + std::to_string(i + 1) + " of its table has no name, no function or an unknown kind";
      dlclose(h);
      return false;
    }
  }
  libraries_.push_back(h);
  for (size_t i = 0; i < p->count; ++i) {
    const hpn_builtin_def& d = p->builtins[i];
    ExternalBuiltin b;
    ir::builtin_kind_of(d.kind, &b.kind);
    b.name = d.name;
    b.signature = d.signature ? d.signature : "";
    b.origin = path;
    hpn_builtin_fn fn = d.fn;
    void* user = d.user;
    b.fn = [fn, user](const ExternalCall& c) {
      Args args;
      std::vector<hpn_value> argv;
      argv.reserve(c.args.size());
      for (ValueId a : c.args) argv.push_back(args.convert(c.task, a));
      hpn_answer answer{&c.task, &c.entities, {}, planner::kNoValue, false, {}};
      fn(&kHost, &answer, argv.data(), argv.size(), user);
      if (!answer.failed && !answer.open.empty()) fail(&answer, "a sequence or set was begun but not ended");
      if (answer.failed) return planner::CallResult{false, planner::kNothing, answer.why};
      bool primitive = c.sig.kind == ir::BuiltinKind::kPrimitive;
      if (!primitive && answer.value == planner::kNoValue)
        return planner::CallResult{false, planner::kNothing, "the plugin answered nothing"};
      return planner::CallResult{true, primitive ? planner::kNothing : answer.value, ""};
    };
    add(std::move(b));
  }
  return true;
}

}  // namespace hpn::driver
