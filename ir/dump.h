// The stable, diffable text form of a Module (`hpn ir`). One declaration per
// line, operators with their slots and clauses indented; expressions fully
// parenthesised where precedence could matter; numbers in shortest round-trip form.
#pragma once
#include <string>

#include "ir/module.h"

namespace hpn::ir {

std::string dump_module(const Module& m);
std::string format_number(double v);
std::string quote_string(const std::string& s);  // "a \"b\"" with \" and \\ escaped
std::string expr_to_string(const Module& m, const Expr& e, const std::vector<Slot>* slots);
std::string literal_to_string(const Module& m, const Literal& l, const std::vector<Slot>* slots);

}  // namespace hpn::ir
