// Range-checked numeric options (numeric_option.h): what each check accepts,
// the whole message of what it refuses, and the usage errors of solve's
// options as `# hpn-test:` lines and hpn.solve get them (parse_solve_words).
#include "cli/numeric_option.h"

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <cmath>

#include "cli/solve_options.h"

namespace hpn::cli {
namespace {

std::string integer_error(const std::string& text, uint64_t lo = 0, uint64_t hi = kMaxInteger) {
  uint64_t v = 7;
  std::string why;
  EXPECT_FALSE(parse_integer(text, lo, hi, &v, &why)) << text;
  EXPECT_EQ(v, 7u) << text;  // untouched
  return why;
}

std::string number_error(const std::string& text, double lo = 0, double hi = 1) {
  double v = 7;
  std::string why;
  EXPECT_FALSE(parse_number(text, lo, hi, &v, &why)) << text;
  EXPECT_EQ(v, 7) << text;
  return why;
}

TEST(NumericOption, IntegersInRange) {
  uint64_t v = 0;
  std::string why;
  EXPECT_TRUE(parse_integer("0", 0, kMaxInteger, &v, &why));
  EXPECT_EQ(v, 0u);
  EXPECT_TRUE(parse_integer("010", 0, kMaxInteger, &v, &why));  // decimal, not octal
  EXPECT_EQ(v, 10u);
  EXPECT_TRUE(parse_integer("18446744073709551615", 0, kMaxInteger, &v, &why));
  EXPECT_EQ(v, kMaxInteger);
  EXPECT_TRUE(parse_integer("1099511627776", 1, uint64_t{1} << 40, &v, &why));
}

TEST(NumericOption, IntegersRefused) {
  const std::string range = " is not an integer in [0, 18446744073709551615]";
  EXPECT_EQ(integer_error("-1"), "-1" + range);
  EXPECT_EQ(integer_error("18446744073709551616"), "18446744073709551616" + range);
  EXPECT_EQ(integer_error("99999999999999999999999"), "99999999999999999999999" + range);
  for (const char* bad : {"+1", " 1", "1 ", "1.5", "1e3", "0x10", "nan", "inf", "abc", "-0"})
    EXPECT_EQ(integer_error(bad), bad + range);
  EXPECT_EQ(integer_error(""), "''" + range);
  EXPECT_EQ(integer_error("0", 1, 1024), "0 is not an integer in [1, 1024]");
  EXPECT_EQ(integer_error("1025", 1, 1024), "1025 is not an integer in [1, 1024]");
}

TEST(NumericOption, NumbersInRange) {
  double v = -1;
  std::string why;
  for (auto [text, want] : {std::pair{"0", 0.0},
                            {"1", 1.0},
                            {"0.25", 0.25},
                            {".5", 0.5},
                            {"2.5e-1", 0.25},
                            {"+0.5", 0.5},
                            {"-0", 0.0},
                            {"1e-400", 0.0}}) {
    EXPECT_TRUE(parse_number(text, 0, 1, &v, &why)) << text << ": " << why;
    EXPECT_EQ(v, want) << text;
    EXPECT_FALSE(std::signbit(v)) << text;
  }
}

TEST(NumericOption, NumbersRefused) {
  for (const char* bad : {"nan", "NaN", "-nan", "inf", "-inf", "infinity", "2", "-0.1", "1.0000001", "1e400",
                          "0x1p-1", " 0.5", "0.5 ", "1e", ".", "x"})
    EXPECT_EQ(number_error(bad), std::string(bad) + " is not a number in [0, 1]");
  EXPECT_EQ(number_error("2e9", 0, 1e9), "2e9 is not a number in [0, 1000000000]");
  EXPECT_EQ(number_error("-1", 0.5, 1e6), "-1 is not a number in [0.5, 1000000]");
}

// Every numeric option of solve, as an hpn-test line: its name, then why.
TEST(NumericOption, SolveOptionsRefuseOutOfRange) {
  struct Case {
    const char* words;
    const char* error;
  };
  const Case cases[] = {
      {"--seed -1", "--seed: -1 is not an integer in [0, 18446744073709551615]"},
      {"--seed 99999999999999999999999",
       "--seed: 99999999999999999999999 is not an integer in [0, 18446744073709551615]"},
      {"--max-expansions -5", "--max-expansions: -5 is not an integer in [0, 18446744073709551615]"},
      {"--max-replans -1", "--max-replans: -1 is not an integer in [0, 18446744073709551615]"},
      {"--fail-rate nan", "--fail-rate: nan is not a number in [0, 1]"},
      {"--fail-rate 2", "--fail-rate: 2 is not a number in [0, 1]"},
      {"--slip inf", "--slip: inf is not a number in [0, 1000000]"},
      {"--timeout -1", "--timeout: -1 is not a number in [0, 1000000000]"},
      {"--weight nan", "--weight: nan is not a number in [0, 1000000]"},
      {"--memory-limit 0", "--memory-limit: 0 is not an integer in [1, 1099511627776]"},
  };
  for (const auto& c : cases) {
    SolveOptions o;
    std::string error;
    EXPECT_FALSE(parse_solve_words(c.words, &o, &error)) << c.words;
    EXPECT_EQ(error, c.error);
    EXPECT_EQ(o.seed, 0u);
    EXPECT_EQ(o.max_replans, planner::kDefaultMaxReplans);
  }
}

TEST(NumericOption, SolveOptionsStoreValues) {
  SolveOptions o;
  std::string error;
  ASSERT_TRUE(parse_solve_words(
      "--seed 18446744073709551615 --fail-rate 0.25 --slip 0.05 --max-expansions 0 --timeout 1.5 "
      "--max-replans 3 --weight 2 --memory-limit 64",
      &o, &error))
      << error;
  EXPECT_EQ(o.seed, kMaxInteger);
  EXPECT_EQ(o.fail_rate, 0.25);
  EXPECT_EQ(o.slip, 0.05);
  EXPECT_EQ(o.max_expansions, 0u);
  EXPECT_EQ(o.timeout, 1.5);
  EXPECT_EQ(o.max_replans, 3u);
  EXPECT_EQ(o.weight, 2);
  EXPECT_EQ(o.memory_limit_mb, 64u);
}

}  // namespace
}  // namespace hpn::cli
