// Range-checked numeric options (numeric_option.h). CLI11's own conversion
// is not used for them: it reads integers with strtoull in base 0 (so "-1"
// wraps to 2^64 - 1, "010" is octal and an overflow saturates) and its Range
// check lets NaN through. Each option here is a string to CLI11; the check
// runs as its validator (CLI11 prefixes the option's name to the message),
// and the same parse stores the value.
#include "cli/numeric_option.h"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace hpn::cli {
namespace {

// A bound as a person writes it: 0, 1, 0.5, 1000000 (no trailing zeros).
std::string show(double v) {
  std::ostringstream out;
  out.precision(15);
  out << v;
  return out.str();
}

std::string range(const std::string& lo, const std::string& hi) { return "[" + lo + ", " + hi + "]"; }

}  // namespace

bool parse_integer(const std::string& text, uint64_t lo, uint64_t hi, uint64_t* value, std::string* why) {
  uint64_t v = 0;
  bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (!digits || ec != std::errc() || end != text.data() + text.size() || v < lo || v > hi) {
    *why = (text.empty() ? "''" : text) + " is not an integer in " +
           range(std::to_string(lo), std::to_string(hi));
    return false;
  }
  *value = v;
  return true;
}

bool parse_number(const std::string& text, double lo, double hi, double* value, std::string* why) {
  // strtod alone would also take leading blanks, hexadecimal, "nan" and "inf".
  bool plain = !text.empty() && text.find_first_not_of("0123456789.eE+-") == std::string::npos;
  char* end = nullptr;
  double v = plain ? std::strtod(text.c_str(), &end) : 0;
  if (!plain || end != text.c_str() + text.size() || !std::isfinite(v) || v < lo || v > hi) {
    *why = (text.empty() ? "''" : text) + " is not a number in " + range(show(lo), show(hi));
    return false;
  }
  *value = v == 0 ? 0.0 : v;  // -0 is 0
  return true;
}

CLI::Option* add_integer_option(CLI::App& app, const std::string& name, uint64_t& value, uint64_t lo,
                                uint64_t hi, const std::string& description) {
  auto check = [lo, hi](const std::string& text) {
    uint64_t v;
    std::string why;
    return parse_integer(text, lo, hi, &v, &why) ? std::string() : why;
  };
  auto store = [&value, lo, hi](const std::string& text) {
    std::string why;
    parse_integer(text, lo, hi, &value, &why);
  };
  return app.add_option_function<std::string>(name, store, description)
      ->check(check)
      ->type_name("INT in " + range(std::to_string(lo), std::to_string(hi)));
}

CLI::Option* add_number_option(CLI::App& app, const std::string& name, double& value, double lo, double hi,
                               const std::string& description) {
  auto check = [lo, hi](const std::string& text) {
    double v;
    std::string why;
    return parse_number(text, lo, hi, &v, &why) ? std::string() : why;
  };
  auto store = [&value, lo, hi](const std::string& text) {
    std::string why;
    parse_number(text, lo, hi, &value, &why);
  };
  return app.add_option_function<std::string>(name, store, description)
      ->check(check)
      ->type_name("NUMBER in " + range(show(lo), show(hi)));
}

}  // namespace hpn::cli
