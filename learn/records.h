// The transitions `hpn record` writes (docs/learning.md), read back for
// `hpn learn`: each file's header (its types and objects) and its lines.
// Nothing here knows the domain they came from; a malformed file is an
// error at its line and column.
#pragma once
#include <cctype>
#include <map>
#include <string>
#include <vector>

namespace hpn::learn {

// A stored literal as recorded: `value` is "true" for a true bool, "nothing",
// or an object's name (a bool that is false is not recorded).
struct Literal {
  std::string fluent;
  std::vector<std::string> args;
  std::string value;
  bool boolean = false;
  bool operator<(const Literal& o) const {
    if (fluent != o.fluent) return fluent < o.fluent;
    if (args != o.args) return args < o.args;
    return value < o.value;
  }
  bool operator==(const Literal& o) const { return fluent == o.fluent && args == o.args && value == o.value; }
};

struct Step {
  std::string prim;
  std::vector<std::string> args;
};

struct Transition {
  Step step;
  std::vector<Literal> before, after;  // sorted
  std::vector<Step> refused;           // in `before`
  size_t episode = 0;                  // index in Records::episodes
  size_t line = 0;                     // in its file, from 1
};

// One recorded walk: one file.
struct Episode {
  std::string file, domain, problem;
  std::map<std::string, std::string> object_type;
  std::vector<std::string> objects;  // in declaration order
  std::vector<std::string> regions;  // the world's named regions, if any
};

struct Records {
  std::map<std::string, std::string> type_parent;  // "" for a root
  std::vector<std::string> types;                  // in first-seen order
  std::vector<Episode> episodes;
  std::vector<Transition> transitions;  // file by file, in order
  // Left out: transitions whose primitive took a named region or a value
  // no name denotes (a pose, region or path a suggester chose in a
  // geometric world), and literals over the world's named regions.
  size_t skipped_transitions = 0, skipped_literals = 0;
};

// Is `s` an identifier, [A-Za-z_][A-Za-z0-9_]* (as a name the planner printed
// is, and a value it printed without a name, `region#25`, is not)?
inline bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

// Where a file is malformed: 1-based line and column (in bytes), and why.
struct RecordError {
  size_t line = 1, col = 1;
  std::string message;
  std::string text(const std::string& file) const {
    return file + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " + message;
  }
};

// Adds the file's walk to `out`; false with `*error`.
bool read_records(const std::string& file, const std::string& text, Records* out, RecordError* error);

}  // namespace hpn::learn
