// A time limit (hpn solve's --timeout), and the process's memory limit
// (--memory-limit), for loops over many small items: reading a file,
// translating or lowering a problem's init, building the start state.
// passed() reads the clock every 256th call and the resident memory every
// 65,536th, so a check costs next to nothing beside an item; once past, it
// stays past, and memory() says which limit it was.
#pragma once
#include <chrono>
#include <cstdint>

#include "ir/memory.h"

namespace hpn::ir {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  explicit Deadline(Clock::time_point at = Clock::time_point::max()) : at_(at), memory_mb_(memory_limit()) {}
  bool passed() {
    if (passed_) return true;
    ++calls_;
    if (at_ != Clock::time_point::max() && (calls_ & 255) == 0) passed_ = Clock::now() > at_;
    if (!passed_ && memory_mb_ && (calls_ & 65535) == 0) passed_ = memory_ = over_memory();
    return passed_;
  }
  // Reads the clock and the memory now (between phases).
  bool passed_now() {
    if (passed_) return true;
    passed_ = at_ != Clock::time_point::max() && Clock::now() > at_;
    if (!passed_ && memory_mb_) passed_ = memory_ = over_memory();
    return passed_;
  }
  Clock::time_point at() const { return at_; }
  // Passed by the memory limit, not the clock.
  bool memory() const { return memory_; }

  // The process's memory limit in MB for every Deadline made after (0: none):
  // `hpn solve` sets its --memory-limit before it reads the input.
  static void set_memory_limit_mb(uint64_t mb) { memory_limit() = mb; }

 private:
  static uint64_t& memory_limit() {
    static uint64_t mb = 0;
    return mb;
  }
  bool over_memory() const { return (resident_bytes() >> 20) > memory_mb_; }

  Clock::time_point at_;
  uint64_t memory_mb_;
  uint32_t calls_ = 0;
  bool passed_ = false;
  bool memory_ = false;
};

}  // namespace hpn::ir
