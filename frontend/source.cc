// Reading and indexing source files.
#include "frontend/source.h"

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace hpn::frontend {

void SourceFile::index_lines() {
  line_starts.clear();
  line_starts.push_back(0);
  for (uint32_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') line_starts.push_back(i + 1);
  }
}

std::pair<uint32_t, uint32_t> SourceFile::line_col(uint32_t offset) const {
  auto it = std::upper_bound(line_starts.begin(), line_starts.end(), offset);
  uint32_t line = static_cast<uint32_t>(it - line_starts.begin());
  uint32_t col = offset - line_starts[line - 1] + 1;
  return {line, col};
}

std::string_view SourceFile::line_text(uint32_t line) const {
  if (line == 0 || line > line_starts.size()) return {};
  uint32_t begin = line_starts[line - 1];
  uint32_t end = line < line_starts.size() ? line_starts[line] : static_cast<uint32_t>(text.size());
  std::string_view v(text.data() + begin, end - begin);
  while (!v.empty() && (v.back() == '\n' || v.back() == '\r')) v.remove_suffix(1);
  return v;
}

uint32_t SourceManager::add(std::string path, std::string text) {
  SourceFile f;
  f.path = std::move(path);
  f.text = std::move(text);
  f.index_lines();
  files_.push_back(std::move(f));
  return static_cast<uint32_t>(files_.size() - 1);
}

bool SourceManager::load(const std::string& path, uint32_t* index, std::string* error) {
  if (overlay_) {
    std::error_code ec;
    auto it = overlay_->find(std::filesystem::absolute(path, ec).lexically_normal().string());
    if (it != overlay_->end()) {
      *index = add(path, it->second);
      return true;
    }
  }
  if (!readable(path, error)) return false;
  std::ifstream in(path, std::ios::binary);
  std::string text;
  std::error_code ec;
  auto size = std::filesystem::file_size(path, ec);
  if (!ec) text.reserve(static_cast<size_t>(size));
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) text.append(buf, static_cast<size_t>(in.gcount()));
  if (in.bad()) {
    *error = "read error";
    return false;
  }
  *index = add(path, std::move(text));
  return true;
}

bool SourceManager::readable(const std::string& path, std::string* error) const {
  if (overlay_) {
    std::error_code ec;
    if (overlay_->count(std::filesystem::absolute(path, ec).lexically_normal().string())) return true;
  }
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) {
    *error = "no such file";
    return false;
  }
  if (S_ISDIR(st.st_mode)) {
    *error = "is a directory";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = "cannot be opened for reading";
    return false;
  }
  return true;
}

}  // namespace hpn::frontend
