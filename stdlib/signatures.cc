// The registry of built-in signatures, in the order of WORLD.md section 3,
// then the domain primitives of the examples.
#include "stdlib/signatures.h"

namespace hpn::stdlib {

using ir::BuiltinKind;

const std::vector<ir::BuiltinSig>& builtin_signatures() {
  static const std::vector<ir::BuiltinSig> sigs = {
      {"in_region", BuiltinKind::kTest, {{"o", "entity"}, {"r", "region"}}, "bool",
       "the body's footprint lies inside r, boundary included (within 1e-6 m)"},
      {"overlaps", BuiltinKind::kTest, {{"o", "entity"}, {"r", "region"}}, "bool",
       "the body's footprint meets r's interior"},
      {"clear_except", BuiltinKind::kTest, {{"r", "region"}, {"except", "set<entity>"}}, "bool",
       "no body outside except overlaps r"},
      {"location", BuiltinKind::kFunction, {{"o", "entity"}, {"s", "state"}}, "region",
       "the footprint the body occupies in s (nothing while it is held)"},
      {"swept_vol", BuiltinKind::kFunction, {{"p", "path"}}, "region",
       "the area swept by the robot and its load along p, out and back"},
      {"disjoint", BuiltinKind::kFunction, {{"a", "region"}, {"b", "region"}}, "bool",
       "a and b have no interior in common"},
      {"overlaps_region", BuiltinKind::kFunction, {{"a", "region"}, {"b", "region"}}, "bool",
       "the interiors of a and b meet"},
      {"contains", BuiltinKind::kFunction, {{"a", "region"}, {"b", "region"}}, "bool",
       "b lies inside a"},
      {"path_length", BuiltinKind::kFunction, {{"p", "path"}}, "real",
       "length of p in metres plus turning in radians"},
      {"suggest_parking", BuiltinKind::kSuggester,
       {{"o", "entity"}, {"avoid", "set<region>"}, {"s", "state"}}, "seq<region>",
       "collision-free, reachable placements of o's footprint overlapping none of avoid"},
      {"suggest_parking_in", BuiltinKind::kSuggester,
       {{"o", "entity"}, {"within", "set<region>"}, {"avoid", "set<region>"}, {"s", "state"}}, "seq<region>",
       "as suggest_parking, but inside one of within (none when within is empty)"},
      {"suggest_placements", BuiltinKind::kSuggester,
       {{"o", "entity"}, {"r", "region"}, {"s", "state"}}, "seq<region>",
       "reachable placements of o's footprint inside r, those clear of other bodies first"},
      {"suggest_placements_avoiding", BuiltinKind::kSuggester,
       {{"o", "entity"}, {"r", "region"}, {"avoid", "set<region>"}, {"s", "state"}}, "seq<region>",
       "as suggest_placements, but overlapping none of avoid (none when avoid is empty)"},
      {"suggest_paths", BuiltinKind::kSuggester,
       {{"o", "entity"}, {"to", "region"}, {"from", "pose"}, {"s", "state"}}, "seq<path>",
       "collision-free robot paths from `from` to a pose that reaches `to`, carrying o"},
      {"pick", BuiltinKind::kPrimitive, {{"o", "entity"}, {"at", "region"}, {"p", "path"}}, "",
       "move along p, grasp o at `at`, return home"},
      {"place", BuiltinKind::kPrimitive, {{"o", "entity"}, {"at", "region"}, {"p", "path"}}, "",
       "move along p holding o, put it down at `at`, return home"},
      {"wash", BuiltinKind::kPrimitive, {{"o", "entity"}}, "",
       "wash o; it must lie inside a region named washer"},
      {"vacuum", BuiltinKind::kPrimitive, {{"room", "region"}}, "",
       "vacuum the floor of room; it must be clear of bodies"},
      {"mop", BuiltinKind::kPrimitive, {{"room", "region"}}, "",
       "mop the floor of room; it must be clear of bodies"},
  };
  return sigs;
}

}  // namespace hpn::stdlib
