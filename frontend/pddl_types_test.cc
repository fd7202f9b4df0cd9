// Unit tests of PDDL's types as a tree: several parents, either, renaming.
#include "frontend/pddl_types.h"

#include <gtest/gtest.h>

namespace hpn::frontend::pddl {
namespace {

Domain with_types(const std::vector<std::pair<std::string, std::string>>& decls) {
  Domain d;
  for (const auto& [name, parent] : decls) d.types.push_back(TypedName{name, parent, {}, {}});
  return d;
}

std::string messages(const DiagEngine& d) {
  std::string s;
  for (const auto& x : d.diagnostics()) s += x.message + "\n";
  return s;
}

TEST(PddlTypes, NestedParentsKeepTheNarrowest) {
  // storage: area - object, then area - surface.
  DiagEngine diags;
  TypeTable t(
      with_types({{"surface", "object"}, {"area", "object"}, {"crate", "surface"}, {"area", "surface"}}), {},
      &diags);
  EXPECT_EQ(messages(diags), "");
  EXPECT_EQ(t.tree(), (std::vector<std::pair<std::string, std::string>>{
                          {"surface", "object"}, {"area", "surface"}, {"crate", "surface"}}));
  EXPECT_TRUE(t.is_a("area", "surface"));
  EXPECT_FALSE(t.is_a("surface", "area"));
}

TEST(PddlTypes, UnrelatedParentsAndCyclesAreDiagnosed) {
  DiagEngine diags;
  TypeTable t(with_types({{"a", "object"}, {"b", "object"}, {"c", "a"}, {"c", "b"}}), {}, &diags);
  EXPECT_EQ(messages(diags),
            "a type with two unrelated parents ('c - a' and 'c - b') is not supported in PDDL input\n");
  DiagEngine cyc;
  TypeTable u(with_types({{"a", "b"}, {"b", "a"}}), {}, &cyc);
  EXPECT_NE(messages(cyc).find("a cycle of types"), std::string::npos) << messages(cyc);
  EXPECT_TRUE(u.known("a"));
}

TEST(PddlTypes, EitherIsItsAlternativesUnderTheirCommonParent) {
  TypeTable t(
      with_types({{"surface", "object"}, {"area", "surface"}, {"crate", "surface"}, {"hoist", "object"}}), {},
      nullptr);
  std::string e = either_type({"area", "crate"});
  EXPECT_EQ(alternatives(e), (std::vector<std::string>{"area", "crate"}));
  EXPECT_EQ(t.hpn_type(e), "surface");
  EXPECT_EQ(t.hpn_type(either_type({"area", "hoist"})), "object");
  EXPECT_TRUE(t.is_a("crate", e));
  EXPECT_FALSE(t.is_a("hoist", e));
}

TEST(PddlTypes, ATypeNamedLikeAValueIsRenamed) {
  // tidybot: the object `cart` of type `cart`.
  TypeTable t(with_types({{"cart", "object"}, {"cart-type", "object"}}), {"cart"}, nullptr);
  EXPECT_EQ(t.hpn_name("cart"), "cart-type2");
  EXPECT_EQ(t.hpn_name("cart-type"), "cart-type");
  // flashfill: a type `string`, which is one of hpn's value types.
  TypeTable u(with_types({{"string", "object"}}), {}, nullptr);
  EXPECT_EQ(u.hpn_name("string"), "string-type");
}

}  // namespace
}  // namespace hpn::frontend::pddl
