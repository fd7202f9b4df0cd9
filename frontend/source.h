// Source buffers: the text of every file the front end reads, with line
// starts computed once so that a byte offset turns into line:column only when
// a diagnostic is printed.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace hpn::frontend {

struct SourceFile {
  std::string path;
  std::string text;
  std::vector<uint32_t> line_starts;  // byte offset of each line's first character

  void index_lines();
  // 1-based line and column (in bytes) of `offset`.
  std::pair<uint32_t, uint32_t> line_col(uint32_t offset) const;
  std::string_view line_text(uint32_t line) const;  // without the newline
};

class SourceManager {
 public:
  // Adds a file from memory; returns its index.
  uint32_t add(std::string path, std::string text);
  // Reads a file from disk, or from the overlay when it holds the path.
  // Returns false (and leaves `error` set) when it cannot be read.
  bool load(const std::string& path, uint32_t* index, std::string* error);
  // Could load() read it (it exists, is no folder, opens)? Reads nothing.
  bool readable(const std::string& path, std::string* error) const;
  // Texts that stand for files (an editor's unsaved buffers), by absolute,
  // lexically normal path; load() reads them instead of the disk.
  using Overlay = std::map<std::string, std::string>;
  void set_overlay(std::shared_ptr<const Overlay> overlay) { overlay_ = std::move(overlay); }
  const SourceFile& file(uint32_t i) const { return files_[i]; }
  size_t size() const { return files_.size(); }

 private:
  std::vector<SourceFile> files_;
  std::shared_ptr<const Overlay> overlay_;
};

}  // namespace hpn::frontend
