// A source location that survives lowering: every IR node keeps the place in
// the input it came from, so diagnostics after lowering still point at text.
#pragma once
#include <cstdint>

namespace hpn::ir {

struct SourceLoc {
  uint32_t file = 0;    // index into the SourceManager's files
  uint32_t offset = 0;  // byte offset of the first character
  uint32_t length = 0;  // bytes covered (at least 1 when printed)
  bool valid = false;

  static constexpr uint32_t kNoFile = UINT32_MAX;

  static SourceLoc make(uint32_t file, uint32_t offset, uint32_t length) {
    return SourceLoc{file, offset, length, true};
  }
  // No place in any input: a command's own error (a file it cannot write, a
  // path that does not exist), printed as "hpn: error: ...".
  static SourceLoc nowhere() { return SourceLoc{kNoFile, 0, 0, false}; }
  bool is_nowhere() const { return file == kNoFile; }
};

}  // namespace hpn::ir
