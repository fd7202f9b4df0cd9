// Tests of the candidate ranking model (ranker.h) over XGBoost.
#include "learn/ranker.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace hpn::learn {
namespace {

// Groups of four candidates; the used one has the largest second feature,
// wherever it stands (its first feature, the rank, says nothing).
std::vector<RankGroup> groups(int n) {
  std::vector<RankGroup> out;
  for (int g = 0; g < n; ++g) {
    RankGroup r;
    int used = (g * 7) % 4;
    for (int i = 0; i < 4; ++i) {
      float good = i == used ? 2.0f + static_cast<float>(g % 3) : static_cast<float>((i + g) % 2);
      r.rows.push_back({static_cast<float>(i), good, static_cast<float>(g % 5)});
      r.labels.push_back(i == used ? 1.0f : 0.0f);
    }
    out.push_back(r);
  }
  return out;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Ranker, LearnsWhichCandidateWorksAndRanksItFirst) {
  std::string path = ::testing::TempDir() + "ranker_test_model.json", error;
  ASSERT_TRUE(train_ranker(groups(40), TrainSettings{}, path, &error)) << error;
  Ranker r;
  ASSERT_TRUE(r.load(path, &error)) << error;
  std::vector<double> s = r.score({{0, 0, 1}, {1, 1, 1}, {2, 3, 1}, {3, 0, 1}});
  ASSERT_EQ(s.size(), 4u);
  EXPECT_GT(s[2], s[0]);
  EXPECT_GT(s[2], s[1]);
  EXPECT_GT(s[2], s[3]);
  std::remove(path.c_str());
}

TEST(Ranker, TrainingIsDeterministicPerSeed) {
  std::string a = ::testing::TempDir() + "ranker_a.json", b = ::testing::TempDir() + "ranker_b.json", error;
  ASSERT_TRUE(train_ranker(groups(30), TrainSettings{}, a, &error)) << error;
  ASSERT_TRUE(train_ranker(groups(30), TrainSettings{}, b, &error)) << error;
  EXPECT_EQ(slurp(a), slurp(b));
  std::remove(a.c_str());
  std::remove(b.c_str());
}

TEST(Ranker, RefusesWhatIsNotAModelAndNoData) {
  std::string path = ::testing::TempDir() + "not_a_model.json", error;
  std::ofstream(path) << "{ not a model";
  Ranker r;
  EXPECT_FALSE(r.load(path, &error));
  EXPECT_NE(error.find("is not a model hpn train wrote"), std::string::npos) << error;
  EXPECT_FALSE(r.load(path + ".missing", &error));
  EXPECT_NE(error.find("cannot read"), std::string::npos) << error;
  EXPECT_EQ(r.score({{1, 2, 3}}), std::vector<double>{0});  // no model: no preference
  EXPECT_FALSE(train_ranker({}, TrainSettings{}, path, &error));
  EXPECT_NE(error.find("no suggester call"), std::string::npos) << error;
  std::remove(path.c_str());
}

}  // namespace
}  // namespace hpn::learn
