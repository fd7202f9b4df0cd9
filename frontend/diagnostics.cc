// Collecting, sorting and printing diagnostics.
#include "frontend/diagnostics.h"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace hpn::frontend {
namespace {

const DiagInfo kInfos[] = {
#define DIAG(name, code, sev, msg) {code, Severity::sev, msg, #name},
#include "frontend/diagnostics.def"
#undef DIAG
};

std::string format_message(const char* tmpl, const std::vector<std::string>& args) {
  std::string out;
  for (const char* p = tmpl; *p; ++p) {
    if (*p == '{' && p[1] >= '0' && p[1] <= '9' && p[2] == '}') {
      size_t i = static_cast<size_t>(p[1] - '0');
      if (i < args.size()) out += args[i];
      p += 2;
    } else {
      out += *p;
    }
  }
  return out;
}

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

const DiagInfo& diag_info(DiagKind k) { return kInfos[static_cast<size_t>(k)]; }

std::vector<DiagKind> all_diag_kinds() {
  std::vector<DiagKind> out;
  for (size_t i = 0; i < static_cast<size_t>(DiagKind::kCount); ++i) {
    out.push_back(static_cast<DiagKind>(i));
  }
  return out;
}

std::string suggest(const std::string& name, const std::vector<std::string>& candidates) {
  // Very short names (X, L) suggest nothing useful.
  if (name.size() < 3 || name.size() > 200) return "";
  size_t best = std::max<size_t>(1, name.size() / 3) + 1;
  std::string found;
  for (const auto& c : candidates) {
    if (c == name || c.size() > 200) continue;
    size_t d = edit_distance(name, c);
    if (d < best) {
      best = d;
      found = c;
    }
  }
  return found;
}

std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates) {
  std::string s = suggest(name, candidates);
  return s.empty() ? "" : "; did you mean '" + s + "'?";
}

bool DiagEngine::has(DiagKind kind) const {
  return std::any_of(diags_.begin(), diags_.end(), [&](const Diagnostic& d) { return d.kind == kind; });
}

void DiagEngine::report(DiagKind kind, ir::SourceLoc loc, const std::vector<std::string>& args) {
  const DiagInfo& info = diag_info(kind);
  if (loc.is_nowhere()) {
    diags_.push_back({kind, info.severity, loc, format_message(info.message, args)});
    ++(info.severity == Severity::Error ? errors_ : warnings_);
    return;
  }
  if (loc.file >= per_file_.size()) per_file_.resize(loc.file + 1, 0);
  if (info.severity == Severity::Error) {
    if (per_file_[loc.file] > kMaxErrorsPerFile) return;
    if (per_file_[loc.file] == kMaxErrorsPerFile) {
      ++per_file_[loc.file];
      diags_.push_back(
          {DiagKind::TooManyErrors, Severity::Error, loc, diag_info(DiagKind::TooManyErrors).message});
      ++errors_;
      return;
    }
    ++per_file_[loc.file];
    ++errors_;
  } else {
    ++warnings_;
  }
  diags_.push_back({kind, info.severity, loc, format_message(info.message, args)});
}

bool DiagEngine::file_saturated(uint32_t file) const {
  return file < per_file_.size() && per_file_[file] > kMaxErrorsPerFile;
}

void DiagEngine::sort() {
  std::stable_sort(diags_.begin(), diags_.end(), [](const Diagnostic& a, const Diagnostic& b) {
    if (a.loc.file != b.loc.file) return a.loc.file < b.loc.file;
    return a.loc.offset < b.loc.offset;
  });
  diags_.erase(std::unique(diags_.begin(), diags_.end(),
                           [](const Diagnostic& a, const Diagnostic& b) {
                             return a.kind == b.kind && a.loc.file == b.loc.file &&
                                    a.loc.offset == b.loc.offset && a.message == b.message;
                           }),
               diags_.end());
}

DiagView view_of(const SourceManager& sm, const Diagnostic& d) {
  if (d.loc.is_nowhere()) {
    return DiagView{
        "", 0, 0, d.severity == Severity::Error ? "error" : "warning", diag_info(d.kind).code, d.message};
  }
  const SourceFile& f = sm.file(d.loc.file);
  auto [line, col] = f.line_col(std::min<uint32_t>(d.loc.offset, f.text.size()));
  return DiagView{
      f.path,   line, col, d.severity == Severity::Error ? "error" : "warning", diag_info(d.kind).code,
      d.message};
}

std::string DiagEngine::render_text(const SourceManager& sm) const {
  std::string out;
  for (const auto& d : diags_) out += render_one(sm, d);
  return out;
}

std::string DiagEngine::render_one(const SourceManager& sm, const Diagnostic& d) {
  std::string out;
  if (d.loc.is_nowhere()) {
    return "hpn: " + std::string(d.severity == Severity::Error ? "error: " : "warning: ") + d.message + "\n";
  }
  {
    const SourceFile& f = sm.file(d.loc.file);
    auto [line, col] = f.line_col(std::min<uint32_t>(d.loc.offset, f.text.size()));
    out += f.path + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " +
           (d.severity == Severity::Error ? "error: " : "warning: ") + d.message + "\n";
    std::string_view text = f.line_text(line);
    // Show a window around the column for very long lines.
    size_t begin = 0, c = col - 1;
    std::string prefix;
    if (text.size() > 120) {
      begin = c > 60 ? c - 60 : 0;
      if (begin > 0) prefix = "...";
      text = text.substr(begin, 120);
    }
    std::string num = std::to_string(line);
    std::string pad(num.size() < 5 ? 5 - num.size() : 0, ' ');
    // Control characters and bytes outside ASCII are shown as '?' so the caret stays aligned.
    std::string shown = prefix;
    for (char ch : text) {
      auto u = static_cast<unsigned char>(ch);
      shown += ch == '\t' ? '\t' : (u < 0x20 || u >= 0x7f) ? '?' : ch;
    }
    out += pad + num + " | " + shown + "\n";
    std::string caret(prefix.size(), ' ');
    for (size_t i = begin; i < c && i - begin < text.size(); ++i) {
      caret += text[i - begin] == '\t' ? '\t' : ' ';
    }
    size_t len = std::max<uint32_t>(1, d.loc.length);
    size_t room = text.size() > c - begin ? text.size() - (c - begin) : 1;
    len = std::min(len, std::max<size_t>(1, room));
    caret += '^';
    caret += std::string(len - 1, '~');
    out += std::string(pad.size() + num.size(), ' ') + " | " + caret + "\n";
  }
  return out;
}

std::string render_json(const std::vector<DiagView>& views) {
  nlohmann::ordered_json arr = nlohmann::ordered_json::array();
  for (const auto& v : views) {
    arr.push_back({{"file", v.file},
                   {"line", v.line},
                   {"column", v.column},
                   {"severity", v.severity},
                   {"code", v.code},
                   {"message", v.message}});
  }
  return arr.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string DiagEngine::render_json(const SourceManager& sm) const {
  std::vector<DiagView> views;
  for (const auto& d : diags_) views.push_back(view_of(sm, d));
  return frontend::render_json(views);
}

}  // namespace hpn::frontend
