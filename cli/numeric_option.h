// Numeric options, range-checked where they are read. Every number an `hpn`
// command takes (solve's --seed, --fail-rate, --max-expansions, ...; render's
// --seed) is added through one of these two functions, so that `hpn solve`,
// `# hpn-test:` lines and Python's hpn.solve (all parsed by
// add_solve_options) accept exactly the same values: decimal numbers in a
// closed range. A sign on an integer, NaN, an infinity, a number too large
// for its type or a word that is no number is a usage error naming the
// option and its range ("--seed: -1 is not an integer in [0, ...]", E0808).
#pragma once
#include <cstdint>
#include <string>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace hpn::cli {

// The largest integer an option can hold.
constexpr uint64_t kMaxInteger = UINT64_MAX;

// An option holding an integer in [lo, hi], written in decimal digits.
CLI::Option* add_integer_option(CLI::App& app, const std::string& name, uint64_t& value, uint64_t lo,
                                uint64_t hi, const std::string& description);
// An option holding a finite real number in [lo, hi].
CLI::Option* add_number_option(CLI::App& app, const std::string& name, double& value, double lo, double hi,
                               const std::string& description);

// The checks alone: true with the value when `text` is accepted, else false
// with why not (without the option's name).
bool parse_integer(const std::string& text, uint64_t lo, uint64_t hi, uint64_t* value, std::string* why);
bool parse_number(const std::string& text, double lo, double hi, double* value, std::string* why);

}  // namespace hpn::cli
