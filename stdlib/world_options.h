// What a geometric world is built with (seed, slip) and what it says of an
// unusable start state, located in the problem file.
#pragma once
#include <cstdint>
#include <string>

#include "ir/module.h"

namespace hpn::stdlib {

struct WorldOptions {
  uint64_t seed = 0;
  double slip = 0;
};

// A problem with the world's start state, located in the problem file.
struct WorldIssue {
  ir::SourceLoc loc;
  std::string message;
};

}  // namespace hpn::stdlib
