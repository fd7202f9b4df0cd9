// Features of a suggester's candidates, for ranking them by what has worked
// before (docs/learning.md, "Suggesters that learn"): cheap geometry of each
// candidate in the scene of the call. A candidate list and the features of
// each candidate, in the suggester's own order.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ir/stdlib_signatures.h"
#include "planner/values.h"
#include "stdlib/geo_scene.h"
#include "stdlib/world_options.h"

namespace hpn::stdlib {

// The feature names, in the order candidate_features gives them.
const std::vector<std::string>& feature_names();

// The features of candidate `rank` of `n` (a footprint or region handle, or
// a path handle when `path`) that suggester `which` gave for body o.
std::vector<float> candidate_features(const Scene& s, Builtin which, int o, uint32_t handle, bool path,
                                      size_t rank, size_t n);

// Orders `handles` (suggester `which`'s answer for body o) by `ranker`'s
// scores, stable, where one is given, and logs the call into `calls` where
// that is given.
void rank_candidates(Scene& s, Builtin which, int o, std::vector<uint32_t>* handles, bool paths,
                     const CandidateScorer& ranker, std::vector<SuggestionCall>* calls);

}  // namespace hpn::stdlib
