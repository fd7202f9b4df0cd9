// The process's memory, as the operating system counts it: what is resident
// now (read every so often by the search, against --memory-limit) and the
// peak over the run (reported in the statistics). In ir/ because the front
// end reads it too (ir/deadline.h).
#pragma once
#include <cstdint>

namespace hpn::ir {

// Resident set size in bytes now; 0 where it cannot be read.
uint64_t resident_bytes();
// The largest resident set size of the process so far, in bytes.
uint64_t peak_resident_bytes();
// Physical memory of the machine in bytes; 0 where it cannot be read.
uint64_t physical_memory_bytes();

}  // namespace hpn::ir
