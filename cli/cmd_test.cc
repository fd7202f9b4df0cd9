// `hpn test`: golden-output tests for domain authors. Finds problem files
// P.hpn with P.expected beside them, solves each with the options of its
// `# hpn-test:` line, and compares the text output (ignoring seconds=). Each
// case runs in a child process, as `hpn solve` would: motion planning is
// seeded once per process, so a case must not see the cases before it.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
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

// "seconds=0.031" becomes "seconds=*": timings never make a test fail.
std::string strip_seconds(const std::string& s) {
  std::string out;
  size_t i = 0;
  for (size_t at; (at = s.find("seconds=", i)) != std::string::npos;) {
    out.append(s, i, at - i);
    out += "seconds=*";
    i = at + 8;
    while (i < s.size() && (std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '.')) ++i;
  }
  return out + s.substr(i);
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

// solve_to_strings in a forked child; its output comes back through a pipe.
SolveOutput solve_isolated(const Context& ctx, const SolveOptions& so) {
  int fds[2];
  if (pipe(fds) != 0) return solve_to_strings(ctx, so);
  std::cout.flush();
  pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    return solve_to_strings(ctx, so);
  }
  if (pid == 0) {
    close(fds[0]);
    SolveOutput r = solve_to_strings(ctx, so);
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
  SolveOutput r;
  size_t a = msg.find('\n'), b = a == std::string::npos ? a : msg.find('\n', a + 1);
  if (b == std::string::npos) {
    r.code = 70;
    r.err = "the test's child process died" +
            (WIFSIGNALED(status) ? " on signal " + std::to_string(WTERMSIG(status)) : std::string());
    return r;
  }
  r.code = std::stoi(msg.substr(0, a));
  size_t out_size = std::stoull(msg.substr(a + 1, b - a - 1));
  r.out = msg.substr(b + 1, out_size);
  r.err = msg.substr(b + 1 + out_size);
  return r;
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
    } else if (j < m && (i == n || L[i][j + 1] >= L[i + 1][j])) {
      out += "+" + y[j++] + "\n";
    } else {
      out += "-" + x[i++] + "\n";
    }
  }
  return out;
}

// What a case printed, named after its expected file: P.expected's is
// "P (actual)", P.tree.expected's "P.tree (actual)".
std::string actual_label(const fs::path& expected) {
  return (expected.parent_path() / expected.stem()).string() + " (actual)";
}

void collect(const fs::path& p, std::vector<fs::path>* out) {
  std::error_code ec;
  if (fs::is_directory(p, ec)) {
    for (auto it = fs::recursive_directory_iterator(p, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec)) {
      if (it->is_regular_file() && it->path().extension() == ".hpn") out->push_back(it->path());
    }
  } else if (fs::is_regular_file(p, ec)) {
    out->push_back(p);
  }
}

}  // namespace

int run_test(const Context& ctx, const TestOptions& o) {
  std::vector<fs::path> files;
  std::vector<std::string> roots = o.paths.empty() ? std::vector<std::string>{"."} : o.paths;
  for (const auto& r : roots) {
    std::error_code ec;
    if (!fs::exists(r, ec)) {
      frontend::DiagEngine diags;
      diags.report(frontend::DiagKind::NoSuchPath, ir::SourceLoc::nowhere(), {r});
      std::cerr << diags.render_text(frontend::SourceManager{});
      return kExitUsage;
    }
    collect(r, &files);
  }
  std::sort(files.begin(), files.end());
  files.erase(std::unique(files.begin(), files.end()), files.end());
  int passed = 0, failed = 0;
  for (const auto& f : files) {
    if (frontend::sniff_kind(f.string()) != frontend::FileKind::kProblem) continue;
    std::string text = read_file(f);
    // Variants: the plain one when P.expected exists (--update rewrites, never
    // creates it); each named one its `# hpn-test NAME:` line declares.
    struct Variant {
      std::string name, options;
      uint32_t line = 0;  // of its hpn-test line, from 1 (0: none)
    };
    std::vector<Variant> variants;
    std::error_code ec;
    fs::path plain = f;
    plain.replace_extension(".expected");
    bool has_plain = fs::exists(plain, ec);
    Variant plain_variant;
    std::vector<std::string> lines = lines_of(text);
    for (size_t n = 0; n < lines.size(); ++n) {
      std::string name, options;
      if (!test_options_line(lines[n], &name, &options)) continue;
      Variant v{name, options, static_cast<uint32_t>(n + 1)};
      if (name.empty())
        plain_variant = v;
      else
        variants.push_back(v);
    }
    if (has_plain) variants.insert(variants.begin(), plain_variant);
    frontend::SourceManager sm;
    uint32_t file = sm.add(f.string(), text);
    for (const auto& [name, options, line_no] : variants) {
      fs::path expected = f;
      expected.replace_extension(name.empty() ? ".expected" : "." + name + ".expected");
      std::string label = f.string() + (name.empty() ? "" : " [" + name + "]");
      SolveOptions so;
      so.problem = f.string();
      so.domain = frontend::Compilation::find_domain_for(so.problem, "", nullptr);
      std::string error;
      parse_solve_words(options, &so, &error);
      if (!error.empty()) {
        // Located at its hpn-test line, as the compiler would say it.
        frontend::DiagEngine diags;
        const frontend::SourceFile& sf = sm.file(file);
        uint32_t start = line_no > 0 ? sf.line_starts[line_no - 1] : 0;
        uint32_t length = line_no > 0 ? static_cast<uint32_t>(sf.line_text(line_no).size()) : 1;
        diags.report(frontend::DiagKind::TestOptions, ir::SourceLoc::make(file, start, length), {error});
        std::cout << "FAIL " << label << ":\n" << diags.render_text(sm);
        ++failed;
        continue;
      }
      if (so.domain.empty()) {
        std::cout << "FAIL " << label << ": cannot find its domain\n";
        ++failed;
        continue;
      }
      SolveOutput r = solve_isolated(ctx, so);
      std::string actual = r.out;
      bool exists = fs::exists(expected, ec);
      std::string want = exists ? read_file(expected) : std::string();
      if (o.update) {
        // Only real changes are written: a new timing alone leaves the file as it is.
        if (!exists || strip_seconds(want) != strip_seconds(actual)) {
          std::ofstream(expected, std::ios::binary | std::ios::trunc) << actual;
          std::cout << "updated " << expected.string() << "\n";
        }
        ++passed;
        continue;
      }
      if (exists && strip_seconds(want) == strip_seconds(actual)) {
        ++passed;
      } else {
        ++failed;
        std::cout << "FAIL " << label << (exists ? "" : ": no " + expected.string() + " (run with --update)")
                  << "\n"
                  << unified_diff(strip_seconds(want), strip_seconds(actual), expected.string(),
                                  actual_label(expected));
        if (!r.err.empty()) std::cout << "stderr:\n" << r.err;
      }
    }
  }
  std::cout << passed << " passed, " << failed << " failed\n";
  return failed == 0 ? kExitOk : kExitInputError;
}

}  // namespace hpn::cli
