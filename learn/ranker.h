// Ranking a suggester's candidates by what worked before (docs/learning.md,
// "Suggesters that learn"): a gradient-boosted ranking model of XGBoost
// (Debian's libxgboost-dev, its C API; objective rank:pairwise), trained on
// groups of candidates (one group a suggester call, label 1 for what the
// final executed plan used) and scoring feature rows. Deterministic: one
// thread and a fixed seed.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace hpn::learn {

struct RankGroup {
  std::vector<std::vector<float>> rows;  // one per candidate, equal lengths
  std::vector<float> labels;             // 1 used, 0 not
};

struct TrainSettings {
  uint64_t seed = 0;
  int rounds = 60;
  int max_depth = 4;
};

// Trains on `groups` and writes the model (XGBoost's JSON) to `path`.
bool train_ranker(const std::vector<RankGroup>& groups, const TrainSettings& s, const std::string& path,
                  std::string* error);

class Ranker {
 public:
  Ranker() = default;
  ~Ranker();
  Ranker(const Ranker&) = delete;
  Ranker& operator=(const Ranker&) = delete;

  bool load(const std::string& path, std::string* error);
  // A score per row, higher first; all zero when no model is loaded.
  std::vector<double> score(const std::vector<std::vector<float>>& rows) const;

 private:
  void* booster_ = nullptr;  // BoosterHandle
};

}  // namespace hpn::learn
