// Unit tests of solve's option handling (solve_options.h): what each word
// stores, the planner options for each kind of problem (PDDL, .hpn without
// and with a world) when nothing is said, every on/off switch both ways
// against those defaults, the fallback searches and what turns them off,
// and the whole message of each usage error. Numeric ranges are
// numeric_option_test.cc's.
#include "cli/solve_options.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ir/memory.h"
#include "planner/names.h"

namespace hpn::cli {
namespace {

using planner::Direction;
using planner::HeuristicKind;
using planner::HpnOptions;
using planner::SearchKind;

enum class Kind { kPddl, kSymbolic, kWorld };

HpnOptions options_for(const std::string& words, Kind kind) {
  SolveOptions o;
  std::string error;
  EXPECT_TRUE(parse_solve_words(words, &o, &error)) << words << ": " << error;
  return hpn_options(o, kind == Kind::kPddl, kind == Kind::kWorld);
}

std::string parse_error(const std::string& words) {
  SolveOptions o;
  std::string error;
  EXPECT_FALSE(parse_solve_words(words, &o, &error)) << words;
  return error;
}

// The search of a PLAN call as one line: "gbfs hff w=1", with the fallbacks when set.
std::string search_of(const HpnOptions& h) {
  auto one = [](SearchKind s, HeuristicKind k, double w) {
    std::string weight = std::to_string(w);
    weight.erase(weight.find_last_not_of('0') + 1);
    if (weight.back() == '.') weight.pop_back();
    return std::string(planner::search_name(s)) + " " + planner::heuristic_name(k) + " w=" + weight;
  };
  std::string s = one(h.search, h.heuristic, h.weight);
  if (h.fallback.after)
    s += ", after " + std::to_string(h.fallback.after) + ": " +
         one(h.fallback.search, h.fallback.heuristic, h.fallback.weight);
  if (h.flat_fallback.after)
    s += ", flat after " + std::to_string(h.flat_fallback.after) + ": " +
         one(h.flat_fallback.search, h.flat_fallback.heuristic, h.flat_fallback.weight);
  return s;
}

// The switches as one line, in the order of docs/cli.md's table.
std::string switches_of(const HpnOptions& h) {
  auto on = [](bool b) { return b ? "on" : "off"; };
  return std::string(h.direction == Direction::kProgression ? "progression" : "regression") +
         " preferred=" + on(h.preferred) + " lazy=" + on(h.lazy_evaluation) +
         " landmarks=" + on(h.landmarks) + " improve=" + on(h.improve_work != 0) +
         " peephole=" + on(h.peephole) + " serialize=" + on(h.serialize) +
         " partial=" + on(h.partial_expansion) + " dead-ends=" + on(h.dead_ends) +
         " mutexes=" + on(h.mutexes) + " eliminate=" + on(h.eliminate);
}

TEST(SolveOptions, DefaultsForPddl) {
  HpnOptions h = options_for("", Kind::kPddl);
  EXPECT_EQ(search_of(h), "gbfs hff w=1");
  EXPECT_EQ(switches_of(h),
            "progression preferred=on lazy=on landmarks=on improve=on peephole=on serialize=off partial=off "
            "dead-ends=on "
            "mutexes=on eliminate=on");
  EXPECT_EQ(h.improve_work, 30000000u);
}

TEST(SolveOptions, DefaultsForPddlBackward) {
  HpnOptions h = options_for("--direction regression", Kind::kPddl);
  EXPECT_EQ(search_of(h), "wastar hff w=1.5");
  EXPECT_EQ(switches_of(h),
            "regression preferred=off lazy=on landmarks=off improve=on peephole=on serialize=off partial=off "
            "dead-ends=on "
            "mutexes=on eliminate=on");
}

TEST(SolveOptions, DefaultsForHpnWithoutAWorld) {
  HpnOptions h = options_for("", Kind::kSymbolic);
  EXPECT_EQ(search_of(h), "astar goal-count w=1, after 200: wastar hadd w=3");
  EXPECT_EQ(switches_of(h),
            "regression preferred=off lazy=off landmarks=off improve=off peephole=on serialize=off "
            "partial=on dead-ends=on "
            "mutexes=on eliminate=on");
}

TEST(SolveOptions, DefaultsForHpnInAWorld) {
  HpnOptions h = options_for("", Kind::kWorld);
  EXPECT_EQ(search_of(h),
            "astar goal-count w=1, after 200: wastar hadd w=3, flat after 5000: wastar hff w=3");
  EXPECT_EQ(switches_of(h),
            "regression preferred=off lazy=off landmarks=off improve=off peephole=off serialize=on "
            "partial=on dead-ends=on "
            "mutexes=on eliminate=on");
}

TEST(SolveOptions, DefaultsCarriedOver) {
  HpnOptions h = options_for("", Kind::kSymbolic);
  EXPECT_EQ(h.max_expansions, planner::kDefaultMaxExpansions);
  EXPECT_EQ(h.timeout_seconds, planner::kDefaultTimeoutSeconds);
  EXPECT_EQ(h.max_replans, planner::kDefaultMaxReplans);
  EXPECT_FALSE(h.flat);
  EXPECT_EQ(h.fail_rate, 0);
  EXPECT_EQ(h.seed, 0u);
  EXPECT_EQ(h.memory_limit_mb, (ir::physical_memory_bytes() >> 20) / 2);
}

TEST(SolveOptions, PddlHasNoExpansionCapUnlessGiven) {
  EXPECT_EQ(options_for("", Kind::kPddl).max_expansions, UINT64_MAX);
  EXPECT_EQ(options_for("--max-expansions 12", Kind::kPddl).max_expansions, 12u);
  EXPECT_EQ(options_for("--max-expansions 200000", Kind::kPddl).max_expansions, 200000u);
  EXPECT_EQ(options_for("", Kind::kWorld).max_expansions, planner::kDefaultMaxExpansions);
}

TEST(SolveOptions, ValuesCarriedOver) {
  HpnOptions h = options_for(
      "--max-expansions 12 --timeout 2.5 --max-replans 4 --flat --fail-rate 0.5 --seed 9 --memory-limit 300",
      Kind::kWorld);
  EXPECT_EQ(h.max_expansions, 12u);
  EXPECT_EQ(h.timeout_seconds, 2.5);
  EXPECT_EQ(h.max_replans, 4u);
  EXPECT_TRUE(h.flat);
  EXPECT_EQ(h.fail_rate, 0.5);
  EXPECT_EQ(h.seed, 9u);
  EXPECT_EQ(h.memory_limit_mb, 300u);
}

TEST(SolveOptions, SearchAndHeuristicChosen) {
  // Any of the three given: no fallback, in a world or not.
  EXPECT_EQ(search_of(options_for("--search astar", Kind::kWorld)), "astar goal-count w=1");
  EXPECT_EQ(search_of(options_for("--heuristic goal-count", Kind::kWorld)), "astar goal-count w=1");
  EXPECT_EQ(search_of(options_for("--weight 1", Kind::kSymbolic)), "astar goal-count w=1");
  EXPECT_EQ(search_of(options_for("--heuristic hmax", Kind::kSymbolic)), "astar hmax w=1");
  // Weighted A* weighs 3 unless told, also for PDDL when asked for by name.
  EXPECT_EQ(search_of(options_for("--search wastar", Kind::kSymbolic)), "wastar goal-count w=3");
  EXPECT_EQ(search_of(options_for("--search wastar", Kind::kPddl)), "wastar hff w=3");
  EXPECT_EQ(search_of(options_for("--search wastar --weight 2", Kind::kPddl)), "wastar hff w=2");
  EXPECT_EQ(search_of(options_for("--search gbfs --heuristic hadd", Kind::kSymbolic)), "gbfs hadd w=1");
  EXPECT_EQ(search_of(options_for("--search astar", Kind::kPddl)), "astar hff w=1");
  EXPECT_EQ(search_of(options_for("--heuristic hadd", Kind::kPddl)), "gbfs hadd w=1");
  EXPECT_EQ(search_of(options_for("--weight 0", Kind::kPddl)), "gbfs hff w=0");
}

TEST(SolveOptions, AstarTurnsOffLazyAndImprove) {
  EXPECT_EQ(switches_of(options_for("--search astar", Kind::kPddl)),
            "progression preferred=off lazy=off landmarks=off improve=off peephole=on serialize=off "
            "partial=off dead-ends=on "
            "mutexes=on eliminate=on");
  EXPECT_EQ(switches_of(options_for("--search gbfs", Kind::kSymbolic)),
            "regression preferred=off lazy=on landmarks=off improve=on peephole=on serialize=off partial=on "
            "dead-ends=on "
            "mutexes=on eliminate=on");
}

TEST(SolveOptions, EverySwitchBothWays) {
  struct Case {
    const char* words;
    Kind kind;
    const char* switches;
  };
  const Case cases[] = {
      {"--direction progression", Kind::kSymbolic,
       "progression preferred=off lazy=off landmarks=off improve=off peephole=on serialize=off partial=on "
       "dead-ends=on "
       "mutexes=on eliminate=on"},
      {"--preferred off", Kind::kPddl,
       "progression preferred=off lazy=on landmarks=on improve=on peephole=on serialize=off partial=off "
       "dead-ends=on "
       "mutexes=on "
       "eliminate=on"},
      {"--preferred on", Kind::kSymbolic,
       "regression preferred=on lazy=off landmarks=off improve=off peephole=on serialize=off partial=on "
       "dead-ends=on "
       "mutexes=on "
       "eliminate=on"},
      {"--lazy off --improve off", Kind::kPddl,
       "progression preferred=on lazy=off landmarks=on improve=off peephole=on serialize=off partial=off "
       "dead-ends=on "
       "mutexes=on eliminate=on"},
      {"--lazy on --improve on", Kind::kSymbolic,
       "regression preferred=off lazy=on landmarks=off improve=on peephole=on serialize=off partial=on "
       "dead-ends=on "
       "mutexes=on "
       "eliminate=on"},
      {"--peephole off --serialize on", Kind::kSymbolic,
       "regression preferred=off lazy=off landmarks=off improve=off peephole=off serialize=on partial=on "
       "dead-ends=on "
       "mutexes=on eliminate=on"},
      {"--peephole on --serialize off", Kind::kWorld,
       "regression preferred=off lazy=off landmarks=off improve=off peephole=on serialize=off partial=on "
       "dead-ends=on "
       "mutexes=on eliminate=on"},
      {"--partial off", Kind::kSymbolic,
       "regression preferred=off lazy=off landmarks=off improve=off peephole=on serialize=off partial=off "
       "dead-ends=on "
       "mutexes=on eliminate=on"},
      {"--partial on", Kind::kPddl,
       "progression preferred=on lazy=on landmarks=on improve=on peephole=on serialize=off partial=on "
       "dead-ends=on "
       "mutexes=on "
       "eliminate=on"},
      {"--dead-ends off --mutexes off --eliminate off", Kind::kPddl,
       "progression preferred=on lazy=on landmarks=on improve=on peephole=on serialize=off partial=off "
       "dead-ends=off "
       "mutexes=off eliminate=off"},
      {"--landmarks off", Kind::kPddl,
       "progression preferred=on lazy=on landmarks=off improve=on peephole=on serialize=off partial=off "
       "dead-ends=on mutexes=on eliminate=on"},
      {"--landmarks on", Kind::kSymbolic,
       "regression preferred=off lazy=off landmarks=on improve=off peephole=on serialize=off partial=on "
       "dead-ends=on mutexes=on eliminate=on"},
      {"--dead-ends on --mutexes on --eliminate on", Kind::kWorld,
       "regression preferred=off lazy=off landmarks=off improve=off peephole=off serialize=on partial=on "
       "dead-ends=on "
       "mutexes=on eliminate=on"},
  };
  for (const auto& c : cases) EXPECT_EQ(switches_of(options_for(c.words, c.kind)), c.switches) << c.words;
  // A switch leaves the search alone; the direction alone changes PDDL's.
  EXPECT_EQ(search_of(options_for("--peephole off --partial off", Kind::kWorld)),
            "astar goal-count w=1, after 200: wastar hadd w=3, flat after 5000: wastar hff w=3");
  EXPECT_EQ(search_of(options_for("--direction progression", Kind::kPddl)), "gbfs hff w=1");
  EXPECT_EQ(search_of(options_for("--direction progression", Kind::kSymbolic)),
            "astar goal-count w=1, after 200: wastar hadd w=3");
}

TEST(SolveOptions, KindFromTheModule) {
  ir::Module m;
  EXPECT_EQ(search_of(hpn_options(SolveOptions{}, m)), "astar goal-count w=1, after 200: wastar hadd w=3");
  m.effects_mirrored = true;  // a PDDL translation
  EXPECT_EQ(search_of(hpn_options(SolveOptions{}, m)), "gbfs hff w=1");
  // With a world it is a geometric problem, not a grounded one.
  m.problem.world.present = true;
  HpnOptions h = hpn_options(SolveOptions{}, m);
  EXPECT_EQ(search_of(h),
            "astar goal-count w=1, after 200: wastar hadd w=3, flat after 5000: wastar hff w=3");
  EXPECT_FALSE(h.peephole);
  m.effects_mirrored = false;
  EXPECT_EQ(switches_of(hpn_options(SolveOptions{}, m)), switches_of(options_for("", Kind::kWorld)));
}

TEST(SolveOptions, WordsStored) {
  SolveOptions o;
  std::string error;
  ASSERT_TRUE(parse_solve_words(
      "--json --tree --flat --quiet --peak-memory --tree-dot t.dot --svg s.svg --html h.html --plan-out "
      "p.txt "
      "--plugin a.so --plugin b.so --search gbfs --heuristic hadd --direction progression --preferred on "
      "--peephole off --serialize on --partial off --dead-ends off --mutexes off --eliminate off --lazy on "
      "--improve off --landmarks on",
      &o, &error))
      << error;
  EXPECT_TRUE(o.json && o.tree && o.flat && o.quiet && o.peak_memory);
  EXPECT_EQ(o.tree_dot, "t.dot");
  EXPECT_EQ(o.svg, "s.svg");
  EXPECT_EQ(o.html, "h.html");
  EXPECT_EQ(o.plan_out, "p.txt");
  EXPECT_EQ(o.plugins, (std::vector<std::string>{"a.so", "b.so"}));
  EXPECT_EQ(o.search, SearchKind::kGbfs);
  EXPECT_EQ(o.heuristic, HeuristicKind::kHadd);
  EXPECT_EQ(o.direction, planner::Direction::kProgression);
  EXPECT_EQ(o.preferred, true);
  EXPECT_EQ(o.peephole, false);
  EXPECT_EQ(o.serialize, true);
  EXPECT_EQ(o.partial, false);
  EXPECT_EQ(o.dead_ends, false);
  EXPECT_EQ(o.mutexes, false);
  EXPECT_EQ(o.eliminate, false);
  EXPECT_EQ(o.lazy, true);
  EXPECT_EQ(o.improve, false);
  EXPECT_EQ(o.landmarks, true);
}

TEST(SolveOptions, NothingSaidNothingStored) {
  SolveOptions o;
  std::string error;
  ASSERT_TRUE(parse_solve_words("  ", &o, &error)) << error;
  EXPECT_FALSE(o.json || o.tree || o.flat || o.quiet || o.peak_memory);
  EXPECT_FALSE(o.search || o.heuristic || o.direction);
  for (const std::optional<bool>* b : {&o.preferred, &o.peephole, &o.serialize, &o.partial, &o.dead_ends,
                                       &o.mutexes, &o.eliminate, &o.lazy, &o.improve, &o.landmarks})
    EXPECT_FALSE(b->has_value());
  for (const std::string* s : {&o.svg, &o.html, &o.tree_dot, &o.plan_out}) EXPECT_EQ(*s, "");
  EXPECT_EQ(o.weight, -1);
  EXPECT_TRUE(o.plugins.empty());
}

TEST(SolveOptions, ArgsKeepTheirSpaces) {
  SolveOptions o;
  std::string error;
  ASSERT_TRUE(parse_solve_args({"--svg", "my plan.svg", "--seed", "3"}, &o, &error)) << error;
  EXPECT_EQ(o.svg, "my plan.svg");
  EXPECT_EQ(o.seed, 3u);
  // Split at spaces, the same words are one too many.
  EXPECT_EQ(parse_error("--svg my plan.svg"), "The following argument was not expected: plan.svg");
}

TEST(SolveOptions, UsageErrors) {
  EXPECT_EQ(parse_error("--search dfs"), "--search: dfs not in {astar,wastar,gbfs}");
  std::string names;
  for (const auto& n : planner::names_of(planner::kHeuristicNames)) names += (names.empty() ? "" : ",") + n;
  EXPECT_EQ(parse_error("--heuristic lmcut"), "--heuristic: lmcut not in {" + names + "}");
  EXPECT_EQ(parse_error("--direction sideways"), "--direction: sideways not in {regression,progression}");
  for (const char* name : {"--preferred", "--peephole", "--serialize", "--partial", "--dead-ends",
                           "--mutexes", "--eliminate", "--lazy", "--improve", "--landmarks"}) {
    EXPECT_EQ(parse_error(std::string(name) + " yes"), std::string(name) + ": yes not in {on,off}");
  }
  EXPECT_EQ(parse_error("--peephole ON"), "--peephole: ON not in {on,off}");  // the words are lower case
  EXPECT_EQ(parse_error("--no-such-option"), "The following argument was not expected: --no-such-option");
  EXPECT_EQ(parse_error("--search"), "--search: 1 required TEXT:{astar,wastar,gbfs} missing");
  EXPECT_EQ(parse_error("--json=maybe"), "Could not convert: --json = maybe");
  EXPECT_EQ(parse_error("stray"), "The following argument was not expected: stray");
  // Last first, as CLI11 lists them for `hpn solve D P one --quiet two` too.
  EXPECT_EQ(parse_error("one --quiet two"), "The following arguments were not expected: two one");
}

TEST(SolveOptions, AUsageErrorLeavesOtherOptionsAlone) {
  SolveOptions o;
  std::string error;
  EXPECT_FALSE(parse_solve_words("--search dfs", &o, &error));
  EXPECT_FALSE(o.search.has_value());
  EXPECT_EQ(o.max_expansions, planner::kDefaultMaxExpansions);
}

}  // namespace
}  // namespace hpn::cli
