// `hpn test`: golden-output tests for domain authors. Every problem P.hpn under
// the given paths is a test: solved with the options of its `# hpn-test:` line,
// and each `# hpn-test NAME:` line is one more case. A case's whole answer
// (stdout, the exit code and stderr, seconds= ignored) is compared with
// P.expected or P.NAME.expected. A problem whose plain case has no golden says
// so with `# hpn-test: none REASON`; an expected file no case compares with
// fails. Each case runs in a child process, in the problem's folder, as
// `hpn solve` would: motion planning is seeded once per process, so a case
// must not see the cases before it, and the paths its diagnostics name do not
// depend on where `hpn test` runs.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>

#include "cli/solve_options.h"
#include "cli/solve_run.h"
#include "frontend/compile.h"

namespace hpn::cli {
namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// "seconds=0.031" becomes "seconds=*", and so does JSON's "seconds": 0.031:
// timings never make a test fail.
std::string strip_seconds(const std::string& s) {
  std::string out;
  size_t i = 0;
  auto number_char = [](char c) {
    return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' || c == '-' ||
           c == '+';
  };
  for (;;) {
    size_t text = s.find("seconds=", i), json = s.find("\"seconds\": ", i);
    size_t at = std::min(text, json);
    if (at == std::string::npos) break;
    size_t key = at == text ? 8 : 11;
    out.append(s, i, at - i + key);
    out += "*";
    i = at + key;
    while (i < s.size() && number_char(s[i])) ++i;
  }
  return out + s.substr(i);
}

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t\r");
  return a == std::string::npos ? std::string() : s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

// A case's whole answer as its expected file holds it: stdout as printed;
// then, when the run exits non-zero or writes to stderr, a line `exit: N`, a
// line `--- stderr` and stderr. A solved run's file is its stdout alone.
std::string golden_text(const SolveOutput& r) {
  std::string s = r.out;
  if (r.code == kExitOk && r.err.empty()) return s;
  if (!s.empty() && s.back() != '\n') s += "\n\\ no newline at end of stdout\n";
  s += "exit: " + std::to_string(r.code) + "\n--- stderr\n" + r.err;
  if (!r.err.empty() && r.err.back() != '\n') s += "\n\\ no newline at end of stderr\n";
  return s;
}

// The variant and options of a `# hpn-test: OPTIONS` line (variant "") or a
// `# hpn-test NAME: OPTIONS` line (variant NAME, compared with P.NAME.expected);
// false when the line is neither.
bool test_options_line(const std::string& line, std::string* variant, std::string* options) {
  size_t hash = line.find('#');
  if (hash == std::string::npos) return false;
  size_t i = line.find_first_not_of(" \t", hash + 1);
  if (i == std::string::npos || line.compare(i, 8, "hpn-test") != 0) return false;
  size_t colon = line.find(':', i + 8);
  if (colon == std::string::npos) return false;
  std::string name = line.substr(i + 8, colon - i - 8);
  size_t a = name.find_first_not_of(" \t");
  if (a == std::string::npos) {
    name.clear();
  } else {
    if (a == 0) return false;  // "hpn-testX:" is no test line
    name = name.substr(a, name.find_last_not_of(" \t") - a + 1);
    for (char c : name) {
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') return false;
    }
  }
  *variant = name;
  *options = line.substr(colon + 1);
  return true;
}

// The reason of a `none REASON` option text ("" with no reason); nullopt
// when the text does not start with the word `none`.
std::optional<std::string> unchecked_reason(const std::string& options) {
  std::string t = trim(options);
  if (t.compare(0, 4, "none") != 0 || (t.size() > 4 && t[4] != ' ' && t[4] != '\t')) return std::nullopt;
  return trim(t.substr(4));
}

// One case: the problem, its expected file, the options of its hpn-test line.
struct Case {
  fs::path problem, expected;
  std::string name;  // "" for the plain case
  std::string options;
  uint32_t line = 0;  // of its hpn-test line, from 1 (0: none)
};

// What a problem file declares.
struct ProblemTests {
  std::vector<Case> cases;
  bool unchecked = false;  // `# hpn-test: none REASON`: the plain case has no golden
  std::string reason;      // that line's reason ("" when it gave none: an error)
  uint32_t none_line = 0;
};

fs::path expected_path(const fs::path& problem, const std::string& name) {
  fs::path e = problem;
  e.replace_extension(name.empty() ? ".expected" : "." + name + ".expected");
  return e;
}

// The cases of a problem's lines: the plain one first (unless a line says
// `# hpn-test: none`), then one per `# hpn-test NAME:` line.
ProblemTests declared_tests(const fs::path& problem, const std::vector<std::string>& lines) {
  ProblemTests t;
  Case plain{problem, expected_path(problem, ""), "", "", 0};
  for (size_t n = 0; n < lines.size(); ++n) {
    std::string name, options;
    if (!test_options_line(lines[n], &name, &options)) continue;
    auto line = static_cast<uint32_t>(n + 1);
    if (auto why = unchecked_reason(options); why && name.empty()) {
      t.unchecked = true;
      t.reason = *why;
      t.none_line = line;
    } else if (name.empty()) {
      plain.options = options;
      plain.line = line;
    } else {
      t.cases.push_back({problem, expected_path(problem, name), name, options, line});
    }
  }
  if (!t.unchecked) t.cases.insert(t.cases.begin(), plain);
  return t;
}

// What a case's child process answered, or why it gave no answer.
struct Answer {
  SolveOutput out;
  std::string failure;  // non-empty: no answer (the child could not start or died)
};

// solve_to_strings in a forked child, in folder `dir`; its answer comes back
// through a pipe.
Answer solve_isolated(const Context& ctx, const SolveOptions& so, const fs::path& dir) {
  Answer a;
  int fds[2];
  if (pipe(fds) != 0) {
    a.failure = std::string("cannot make a pipe to the case's child process: ") + std::strerror(errno);
    return a;
  }
  std::cout.flush();
  pid_t pid = fork();
  if (pid < 0) {
    a.failure = std::string("cannot start the case's child process: ") + std::strerror(errno);
    close(fds[0]);
    close(fds[1]);
    return a;
  }
  if (pid == 0) {
    close(fds[0]);
    SolveOutput r;
    if (chdir(dir.c_str()) != 0) {
      r.code = kExitInputError;
      r.err = "hpn: error: cannot enter '" + dir.string() + "': " + std::strerror(errno) + "\n";
    } else {
      r = solve_to_strings(ctx, so);
    }
    std::string msg = std::to_string(r.code) + "\n" + std::to_string(r.out.size()) + "\n" + r.out + r.err;
    for (size_t at = 0; at < msg.size();) {
      ssize_t n = write(fds[1], msg.data() + at, msg.size() - at);
      if (n <= 0) break;
      at += static_cast<size_t>(n);
    }
    _exit(0);
  }
  close(fds[1]);
  std::string msg;
  char buf[65536];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) msg.append(buf, static_cast<size_t>(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  size_t p = msg.find('\n'), q = p == std::string::npos ? p : msg.find('\n', p + 1);
  if (q == std::string::npos || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    a.failure = "the case's child process died" +
                (WIFSIGNALED(status) ? " on signal " + std::to_string(WTERMSIG(status)) : std::string());
    return a;
  }
  a.out.code = std::stoi(msg.substr(0, p));
  size_t out_size = std::stoull(msg.substr(p + 1, q - p - 1));
  a.out.out = msg.substr(q + 1, out_size);
  a.out.err = msg.substr(q + 1 + out_size);
  return a;
}

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

// A unified diff of two short texts (LCS on lines, all changes in one hunk per
// region), from the text labelled `from` to the one labelled `to`.
std::string unified_diff(const std::string& a, const std::string& b, const std::string& from,
                         const std::string& to) {
  auto x = lines_of(a), y = lines_of(b);
  size_t n = x.size(), m = y.size();
  std::vector<std::vector<uint32_t>> L(n + 1, std::vector<uint32_t>(m + 1, 0));
  for (size_t i = n; i-- > 0;) {
    for (size_t j = m; j-- > 0;) {
      L[i][j] = x[i] == y[j] ? L[i + 1][j + 1] + 1 : std::max(L[i + 1][j], L[i][j + 1]);
    }
  }
  std::string out =
      "--- " + from + "\n+++ " + to + "\n@@ -1," + std::to_string(n) + " +1," + std::to_string(m) + " @@\n";
  size_t i = 0, j = 0;
  while (i < n || j < m) {
    if (i < n && j < m && x[i] == y[j]) {
      out += " " + x[i] + "\n";
      ++i, ++j;
    } else if (i < n && (j == m || L[i + 1][j] >= L[i][j + 1])) {
      out += "-" + x[i++] + "\n";
    } else {
      out += "+" + y[j++] + "\n";
    }
  }
  return out;
}

// What a case printed, named after its expected file: P.expected's is
// "P (actual)", P.tree.expected's "P.tree (actual)".
std::string actual_label(const fs::path& expected) {
  return (expected.parent_path() / expected.stem()).string() + " (actual)";
}

// The .hpn files under p (or p itself), and the .expected files under a folder p.
void collect(const fs::path& p, std::vector<fs::path>* problems, std::vector<fs::path>* expected) {
  std::error_code ec;
  if (fs::is_directory(p, ec)) {
    for (auto it = fs::recursive_directory_iterator(p, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec)) {
      if (!it->is_regular_file()) continue;
      if (it->path().extension() == ".hpn") problems->push_back(it->path().lexically_normal());
      if (it->path().extension() == ".expected") expected->push_back(it->path().lexically_normal());
    }
  } else if (fs::is_regular_file(p, ec)) {
    problems->push_back(p.lexically_normal());
  }
}

void sort_unique(std::vector<fs::path>* v) {
  std::sort(v->begin(), v->end());
  v->erase(std::unique(v->begin(), v->end()), v->end());
}

// A bad hpn-test line, located at the line as the compiler would say it.
std::string line_error(const fs::path& problem, const std::string& text, uint32_t line_no,
                       const std::string& what) {
  frontend::SourceManager sm;
  uint32_t file = sm.add(problem.string(), text);
  const frontend::SourceFile& sf = sm.file(file);
  uint32_t start = line_no > 0 ? sf.line_starts[line_no - 1] : 0;
  uint32_t length = line_no > 0 ? static_cast<uint32_t>(sf.line_text(line_no).size()) : 1;
  frontend::DiagEngine diags;
  diags.report(frontend::DiagKind::TestOptions, ir::SourceLoc::make(file, start, length), {what});
  return diags.render_text(sm);
}

// Why no case compares with expected file `e`: P.expected needs a problem
// P.hpn, P.NAME.expected also a `# hpn-test NAME:` line in it.
std::string orphan_reason(const fs::path& e) {
  std::string stem = e.stem().string();
  std::string why = "no case compares with it: no problem " + (e.parent_path() / stem).string() + ".hpn";
  size_t dot = stem.rfind('.');
  if (dot == std::string::npos || dot == 0) return why;
  return why + ", and no `# hpn-test " + stem.substr(dot + 1) + ":` line in a problem " +
         (e.parent_path() / stem.substr(0, dot)).string() + ".hpn";
}

// The counts of a run and what it prints.
struct Tally {
  int passed = 0, failed = 0, unchecked = 0;
  void fail(const std::string& label, const std::string& why) {
    ++failed;
    std::cout << "FAIL " << label << why << (why.empty() || why.back() != '\n' ? "\n" : "");
  }
};

// Runs one case: compares its answer with its expected file, or (update)
// writes the file when more than its timings changed.
void run_case(const Context& ctx, const Case& c, const std::string& text, bool update, Tally* t) {
  std::string label = c.problem.string() + (c.name.empty() ? "" : " [" + c.name + "]");
  SolveOptions so;
  so.problem = c.problem.string();
  so.domain = frontend::Compilation::find_domain_for(so.problem, "", nullptr);
  std::string error;
  parse_solve_words(c.options, &so, &error);
  if (!error.empty()) return t->fail(label, ":\n" + line_error(c.problem, text, c.line, error));
  if (so.domain.empty()) return t->fail(label, ": cannot find its domain");
  // In the problem's folder: the problem by its name, the domain relative to it.
  fs::path dir = fs::absolute(c.problem).parent_path();
  so.problem = c.problem.filename().string();
  so.domain = fs::absolute(so.domain).lexically_normal().lexically_relative(dir).string();
  so.quiet = true;  // progress is no part of the answer
  Context child = ctx;
  child.stdlib_dir = fs::absolute(ctx.stdlib_dir).lexically_normal().string();
  Answer a = solve_isolated(child, so, dir);
  if (!a.failure.empty()) return t->fail(label, ": " + a.failure);
  std::string actual = golden_text(a.out);
  std::error_code ec;
  bool exists = fs::exists(c.expected, ec);
  std::string want = exists ? read_file(c.expected) : std::string();
  bool same = exists && strip_seconds(want) == strip_seconds(actual);
  if (update) {
    // Only real changes are written: a new timing alone leaves the file as it is.
    if (!same) {
      std::ofstream(c.expected, std::ios::binary | std::ios::trunc) << actual;
      std::cout << "updated " << c.expected.string() << "\n";
    }
    ++t->passed;
  } else if (same) {
    ++t->passed;
  } else {
    std::string missing = ": no " + c.expected.string() + " (run with --update" +
                          (c.name.empty() ? ", or say why not: `# hpn-test: none REASON`)" : ")");
    t->fail(label, (exists ? "" : missing) + "\n" +
                       unified_diff(strip_seconds(want), strip_seconds(actual), c.expected.string(),
                                    actual_label(c.expected)));
  }
}

}  // namespace

int run_test(const Context& ctx, const TestOptions& o) {
  std::vector<fs::path> files, expected_files;
  std::vector<std::string> roots = o.paths.empty() ? std::vector<std::string>{"."} : o.paths;
  for (const auto& r : roots) {
    std::error_code ec;
    if (!fs::exists(r, ec)) {
      frontend::DiagEngine diags;
      diags.report(frontend::DiagKind::NoSuchPath, ir::SourceLoc::nowhere(), {r});
      std::cerr << diags.render_text(frontend::SourceManager{});
      return kExitUsage;
    }
    collect(r, &files, &expected_files);
  }
  sort_unique(&files);
  sort_unique(&expected_files);
  Tally t;
  std::set<fs::path> claimed;  // the expected files some problem accounts for
  for (const auto& f : files) {
    if (frontend::sniff_kind(f.string()) != frontend::FileKind::kProblem) continue;
    std::string text = read_file(f);
    ProblemTests tests = declared_tests(f, lines_of(text));
    if (tests.unchecked) {
      fs::path plain = expected_path(f, "");
      claimed.insert(plain);
      std::error_code ec;
      if (tests.reason.empty()) {
        t.fail(f.string(), ":\n" + line_error(f, text, tests.none_line,
                                              "'none' needs a reason: # hpn-test: none REASON"));
      } else if (fs::exists(plain, ec)) {
        t.fail(f.string(), ": " + plain.string() + " exists, but the problem says `# hpn-test: none`");
      } else {
        ++t.unchecked;
        std::cout << "unchecked " << f.string() << ": " << tests.reason << "\n";
      }
    }
    for (const Case& c : tests.cases) {
      claimed.insert(c.expected);
      run_case(ctx, c, text, o.update, &t);
    }
  }
  for (const auto& e : expected_files) {
    if (claimed.count(e) == 0) t.fail(e.string(), ": " + orphan_reason(e));
  }
  std::cout << t.passed << " passed, " << t.failed << " failed";
  if (t.unchecked > 0) std::cout << ", " << t.unchecked << " unchecked";
  std::cout << "\n";
  return t.failed == 0 ? kExitOk : kExitInputError;
}

}  // namespace hpn::cli
