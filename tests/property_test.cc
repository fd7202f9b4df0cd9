// Property tests: random blocks-world problems with 3 to 8 blocks, solved flat
// and hierarchically; every executed plan is replayed by an independent
// checker (a blocks simulator written here, sharing no code with the
// planner), which must accept each step and find the goal true at the end.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "planner/hpn.h"
#include "planner/run_text.h"
#include "tests/testing.h"

namespace {

using hpn::testing::read;

constexpr int kTable = -1;

// A configuration: on[b] is the block under b, or kTable.
using Config = std::vector<int>;

Config random_config(int n, std::mt19937& rng) {
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  Config on(n, kTable);
  for (int i = 1; i < n; ++i) {
    if (rng() % 2) on[order[i]] = order[i - 1];  // continue the current stack
  }
  return on;
}

std::string name(int b) { return "b" + std::to_string(b); }

std::string literals(const Config& on, bool with_clear) {
  std::string s;
  int n = static_cast<int>(on.size());
  for (int b = 0; b < n; ++b) {
    s += (s.empty() ? "" : ", ") +
         (on[b] == kTable ? "OnTable(" + name(b) + ")" : "On(" + name(b) + ", " + name(on[b]) + ")");
  }
  if (with_clear) {
    for (int b = 0; b < n; ++b) {
      bool covered = false;
      for (int c = 0; c < n; ++c) covered = covered || on[c] == b;
      if (!covered) s += ", Clear(" + name(b) + ")";
    }
  }
  return s;
}

// The independent checker.
struct Simulator {
  Config on;
  int holding = -2;  // -2: empty hand
  std::string error;

  bool clear(int b) const {
    for (size_t c = 0; c < on.size(); ++c) {
      if (on[c] == b && holding != static_cast<int>(c)) return false;
    }
    return holding != b;
  }
  int block(const std::string& s) const { return std::stoi(s.substr(1)); }

  // One executed primitive, as its name and argument names: the replay reads
  // the run's output, not the planner's data.
  struct Step {
    std::string prim;
    std::vector<std::string> args;
    bool ok;
  };

  bool step(const Step& s) {
    if (!s.ok) return true;  // a refused step changes nothing
    const auto& a = s.args;
    if (s.prim == "pickup" && a.size() == 1) {
      int b = block(a[0]);
      if (holding != -2 || on[b] != kTable || !clear(b)) return fail("pickup(" + a[0] + ") is illegal");
      holding = b;
      on[b] = -3;
    } else if (s.prim == "unstack" && a.size() == 2) {
      int b = block(a[0]), c = block(a[1]);
      if (holding != -2 || on[b] != c || !clear(b))
        return fail("unstack(" + a[0] + ", " + a[1] + ") is illegal");
      holding = b;
      on[b] = -3;
    } else if (s.prim == "putdown" && a.size() == 1) {
      int b = block(a[0]);
      if (holding != b) return fail("putdown(" + a[0] + ") without holding it");
      holding = -2;
      on[b] = kTable;
    } else if (s.prim == "stack" && a.size() == 2) {
      int b = block(a[0]), c = block(a[1]);
      if (holding != b || b == c || !clear(c) || on[c] == -3)
        return fail("stack(" + a[0] + ", " + a[1] + ") is illegal");
      holding = -2;
      on[b] = c;
    } else {
      return fail("unknown step " + s.prim);
    }
    return true;
  }
  bool fail(std::string why) {
    error = std::move(why);
    return false;
  }
};

struct Case {
  int n;
  Config start, goal;
};

struct Run {
  hpn::planner::RunResult result;
  std::vector<Simulator::Step> steps;
};

Run solve(const std::string& domain, const std::string& dname, const Case& c, bool flat, double fail_rate,
          uint64_t seed) {
  std::string objs;
  for (int b = 0; b < c.n; ++b) objs += (b ? ", " : "") + name(b);
  std::string problem = "problem random for " + dname + "\nobject " + objs +
                        ": Block\ninit Holding() = nothing, " + literals(c.start, true) + "\ngoal " +
                        literals(c.goal, false) + "\n";
  hpn::testing::Loaded loaded(domain, problem);
  if (!loaded.ok) return {};
  hpn::planner::HpnOptions o;
  o.flat = flat;
  o.fail_rate = fail_rate;
  o.seed = seed;
  o.max_replans = 1000;
  Run run{loaded.p.run(o), {}};
  for (const auto& s : run.result.steps) {
    run.steps.push_back(
        {hpn::planner::prim_name(loaded.p.task(), s), hpn::planner::step_args(loaded.p.task(), s), s.ok});
  }
  return run;
}

void check(const Run& run, const Case& c, const std::string& what) {
  const hpn::planner::RunResult& r = run.result;
  ASSERT_EQ(r.status, hpn::planner::Outcome::kSolved) << what << ": " << r.explanation;
  Simulator sim;
  sim.on = c.start;
  for (const auto& s : run.steps) ASSERT_TRUE(sim.step(s)) << what << ": " << sim.error;
  EXPECT_EQ(sim.holding, -2) << what;
  EXPECT_EQ(sim.on, c.goal) << what << ": the goal does not hold after the replay";
}

class RandomBlocks : public ::testing::TestWithParam<int> {};

TEST_P(RandomBlocks, PlansReplayLegally) {
  const std::string flat = read(HPN_SOURCE_DIR "/examples/blocks/domain.hpn");
  const std::string hier = read(HPN_SOURCE_DIR "/examples/blocks/blocks_hier.hpn");
  int n = GetParam();
  std::mt19937 rng(1000 + n);
  for (int trial = 0; trial < 4; ++trial) {
    Case c{n, random_config(n, rng), random_config(n, rng)};
    std::string what = std::to_string(n) + " blocks, trial " + std::to_string(trial);
    check(solve(flat, "blocks", c, true, 0, 0), c, what + " (flat)");
    check(solve(hier, "blocks_hier", c, false, 0, 0), c, what + " (hierarchical)");
    check(solve(hier, "blocks_hier", c, false, 0.2, trial), c, what + " (hierarchical, 20% faults)");
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, RandomBlocks, ::testing::Range(3, 9));

}  // namespace
