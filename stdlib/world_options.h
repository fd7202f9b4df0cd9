// What a geometric world is built with (seed, slip) and what it says of an
// unusable start state, located in the problem file.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ir/module.h"
#include "planner/values.h"

namespace hpn::stdlib {

// One suggester call: its name, the body, and its candidates in the order
// handed out (a model's, where one ranked them), with their features
// (geo_features.h), for `hpn solve --experience`.
struct SuggestionCall {
  std::string suggester;
  std::string body;
  std::vector<planner::ValueId> candidates;
  std::vector<std::vector<float>> features;
};

// What ranks a suggester's candidates (`hpn solve --suggester-model`): a
// score for each candidate's features, higher first.
using CandidateScorer = std::function<std::vector<double>(const std::vector<std::vector<float>>&)>;

struct WorldOptions {
  uint64_t seed = 0;
  double slip = 0;
  CandidateScorer ranker;                        // none: the hand-written order
  std::vector<SuggestionCall>* calls = nullptr;  // where every suggester call is logged, if anywhere
};

// A problem with the world's start state, located in the problem file.
struct WorldIssue {
  ir::SourceLoc loc;
  std::string message;
};

}  // namespace hpn::stdlib
