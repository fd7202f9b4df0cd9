// A time limit (hpn solve's --timeout) for loops over many small items:
// reading a file, translating or lowering a problem's init, building the
// start state. passed() reads the clock every 256th call, so a check costs
// next to nothing beside an item; once past, it stays past.
#pragma once
#include <chrono>
#include <cstdint>

namespace hpn::ir {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  explicit Deadline(Clock::time_point at = Clock::time_point::max()) : at_(at) {}
  bool passed() {
    if (!passed_ && at_ != Clock::time_point::max() && (++calls_ & 255) == 0) passed_ = Clock::now() > at_;
    return passed_;
  }
  // Reads the clock now (between phases).
  bool passed_now() {
    passed_ = passed_ || (at_ != Clock::time_point::max() && Clock::now() > at_);
    return passed_;
  }
  Clock::time_point at() const { return at_; }

 private:
  Clock::time_point at_;
  uint32_t calls_ = 0;
  bool passed_ = false;
};

}  // namespace hpn::ir
