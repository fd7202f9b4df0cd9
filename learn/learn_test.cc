// Tests of learning operators from transitions (learner.h, records.h).
#include <gtest/gtest.h>

#include "learn/learner.h"

namespace hpn::learn {
namespace {

const char* kHeader =
    R"({"hpn_record":1,"domain":"toy","problem":"p","seed":0,"types":[["Block",null]],"objects":[["a","Block"],["b","Block"],["c","Block"]]})";

std::string line(const std::string& prim, const std::string& args, const std::string& before,
                 const std::string& after, const std::string& refused = "[]") {
  return R"({"prim":")" + prim + R"(","args":)" + args + R"(,"before":)" + before + R"(,"after":)" + after +
         R"(,"refused":)" + refused + "}\n";
}

TEST(Records, ReadsHeaderAndTransitions) {
  Records r;
  RecordError error;
  std::string text =
      std::string(kHeader) + "\n" +
      line("pickup", R"(["a"])", R"([["Clear",["a"],true],["Hand",[],null]])", R"([["Hand",[],"a"]])");
  ASSERT_TRUE(read_records("x.jsonl", text, &r, &error)) << error.message;
  ASSERT_EQ(r.transitions.size(), 1u);
  EXPECT_EQ(r.transitions[0].step.prim, "pickup");
  EXPECT_EQ(r.transitions[0].before.size(), 2u);
  EXPECT_EQ(r.transitions[0].line, 2u);
  EXPECT_EQ(r.episodes[0].objects.size(), 3u);
}

TEST(Records, MalformedLinesAreErrorsAtTheirLine) {
  Records r;
  RecordError e;
  std::string error;
  EXPECT_FALSE(read_records("x.jsonl", std::string(kHeader) + "\n{\"prim\": 3, \"args\": []}\n", &r, &e));
  error = e.text("x.jsonl");
  EXPECT_EQ(error.rfind("x.jsonl:2:1: expected a primitive's name as a string", 0), 0u) << error;
  EXPECT_FALSE(read_records("y.jsonl", "not json\n", &r, &e));
  error = e.text("y.jsonl");
  EXPECT_EQ(error.rfind("y.jsonl:1:", 0), 0u) << error;
  EXPECT_FALSE(read_records("z.jsonl", "", &r, &e));
  error = e.text("z.jsonl");
  EXPECT_EQ(error.rfind("z.jsonl:1:1: expected the header", 0), 0u) << error;
  EXPECT_FALSE(read_records(
      "w.jsonl", std::string(kHeader) + "\n" + line("p", "[]", R"([["F",["zz"],true]])", "[]"), &r, &e));
  error = e.text("w.jsonl");
  EXPECT_NE(error.find("'zz' is not an object"), std::string::npos) << error;
}

TEST(Records, GeometricStepsAndRegionLiteralsAreLeftOut) {
  Records r;
  RecordError e;
  std::string header = std::string(kHeader);
  header.insert(header.size() - 1, R"(,"regions":["shelf"])");
  std::string text = header + "\n" + line("pick", R"(["a","region#3"])", "[]", "[]") +
                     line("wash", R"(["a"])", R"([["In",["a","shelf"],true],["Dirty",["a"],true]])", "[]");
  ASSERT_TRUE(read_records("g.jsonl", text, &r, &e)) << e.message;
  EXPECT_EQ(r.skipped_transitions, 1u);
  EXPECT_EQ(r.skipped_literals, 1u);
  ASSERT_EQ(r.transitions.size(), 1u);
  EXPECT_EQ(r.transitions[0].before.size(), 1u);
}

// pickup(X) needs Clear(X) and an empty hand; the data also happens to
// show OnTable(X) each time but once, and that once is held out.
Records pickups(bool with_refusal) {
  Records r;
  std::string text = std::string(kHeader) + "\n";
  auto t = [&](const std::string& x, bool on_table) {
    std::string before = R"([["Clear",[")" + x + R"("],true],["Hand",[],null])" +
                         (on_table ? R"(,["OnTable",[")" + x + R"("],true])" : "") + "]";
    std::string after =
        R"([["Hand",[],")" + x + R"("])" + (on_table ? R"(,["OnTable",[")" + x + R"("],true])" : "") + "]";
    std::string refused = with_refusal ? R"([["pickup",["c"]]])" : "[]";
    text += line("pickup", "[\"" + x + "\"]", before, after, refused);
  };
  t("a", true);
  t("b", true);
  t("a", true);
  t("b", false);  // the 4th: held out with --holdout 4
  RecordError error;
  EXPECT_TRUE(read_records("p.jsonl", text, &r, &error)) << error.message;
  // A state where c is clear and on the table, the hand empty, but c is not
  // on the table: refused (added by hand, as a world would refuse it).
  return r;
}

TEST(Learner, PreconditionsAreWhatAlwaysHeldAndHeldOutDataDropsCoincidences) {
  LearnedDomain d;
  std::string error;
  LearnSettings s;
  s.holdout = 0;
  ASSERT_TRUE(learn_domain(pickups(false), s, &d, &error)) << error;
  ASSERT_EQ(d.operators.size(), 1u);
  EXPECT_EQ(d.operators[0].pre.size(), 2u);  // Clear(X), Hand() = nothing: OnTable failed once
  s.holdout = 4;
  LearnedDomain h;
  ASSERT_TRUE(learn_domain(pickups(false), s, &h, &error)) << error;
  ASSERT_EQ(h.operators.size(), 1u);
  EXPECT_EQ(h.operators[0].pre.size(), 2u);
  EXPECT_EQ(h.operators[0].dropped, 1u);
  EXPECT_EQ(h.held_out, 1u);
  EXPECT_EQ(h.held_out_covered, 1u);
  std::string text = write_domain(h);
  EXPECT_NE(text.find("operator PickupHand(B1: Block)\n  achieves Hand() = B1\n{\n  pre: Clear(B1)\n  pre: "
                      "Hand() = nothing\n"
                      "  effect Clear(B1) = false\n  prim pickup(B1)\n}\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("fluent Hand(): Block?"), std::string::npos) << text;
}

TEST(Learner, ClustersByLiftedEffects) {
  Records r;
  std::string text = std::string(kHeader) + "\n";
  // move(x, y): x leaves wherever it was (not an argument) for y.
  text += line("move", R"(["a","b"])", R"([["On",["a","c"],true]])", R"([["On",["a","b"],true]])");
  text += line("move", R"(["b","c"])", R"([["On",["b","a"],true]])", R"([["On",["b","c"],true]])");
  text +=
      line("move", R"(["a","b"])", R"([["On",["a","b"],true]])", R"([["On",["a","b"],true]])");  // no change
  RecordError re;
  ASSERT_TRUE(read_records("m.jsonl", text, &r, &re)) << re.message;
  std::string error;
  LearnedDomain d;
  LearnSettings s;
  s.holdout = 0;
  ASSERT_TRUE(learn_domain(r, s, &d, &error)) << error;
  ASSERT_EQ(d.operators.size(), 2u);
  const LearnedOperator& m = d.operators[0];
  EXPECT_EQ(m.support, 2u);
  ASSERT_EQ(m.types.size(), 3u);  // x, y and where x was: an aux variable
  ASSERT_EQ(m.effects.size(), 2u);
  ASSERT_EQ(m.pre.size(), 1u);
  EXPECT_EQ(m.pre[0].args, (std::vector<int>{0, 2}));
  EXPECT_TRUE(d.operators[1].effects.empty());
}

TEST(Learner, ARefusedStepKeepsThePreconditionThatRefusedIt) {
  // Held out: pickup(b) without OnTable(b); the refusal of pickup(c), where
  // c was clear, the hand empty, and c not on the table, says OnTable matters.
  Records r;
  std::string text = std::string(kHeader) + "\n";
  auto before = [](const std::string& x, bool t) {
    return R"([["Clear",[")" + x + R"("],true],["Clear",["c"],true],["Hand",[],null])" +
           (t ? R"(,["OnTable",[")" + x + R"("],true])" : "") + "]";
  };
  auto after = [](const std::string& x, bool t) {
    return R"([["Clear",["c"],true],["Hand",[],")" + x + R"("])" +
           (t ? R"(,["OnTable",[")" + x + R"("],true])" : "") + "]";
  };
  text += line("pickup", R"(["a"])", before("a", true), after("a", true), R"([["pickup",["c"]]])");
  text += line("pickup", R"(["b"])", before("b", false), after("b", false));
  RecordError re;
  ASSERT_TRUE(read_records("r.jsonl", text, &r, &re)) << re.message;
  std::string error;
  LearnedDomain d;
  LearnSettings s;
  s.holdout = 2;
  ASSERT_TRUE(learn_domain(r, s, &d, &error)) << error;
  ASSERT_EQ(d.operators.size(), 1u);
  EXPECT_EQ(d.operators[0].pre.size(), 3u);
  EXPECT_EQ(d.operators[0].kept_by_refusal, 1u);
  EXPECT_EQ(d.held_out_covered, 0u);
  EXPECT_EQ(d.refusals_admitted, 0u);
}

// move(X, Y) needs the door between them not locked: no transition shows it
// (a false literal is not recorded), but a refused step through a locked
// door does, so it is learned as a precondition `= false`.
TEST(Learner, ARefusedStepTeachesAPreconditionThatMustBeFalse) {
  Records r;
  RecordError re;
  std::string header = R"({"hpn_record":1,"domain":"doors","problem":"p","seed":0,"types":[["Room",null]],)"
                       R"("objects":[["a","Room"],["b","Room"],["c","Room"]]})";
  auto at = [](const std::string& x, bool locked) {
    return R"([["At",[")" + x + R"("],true])" + (locked ? R"(,["Locked",["b","c"],true])" : "") + "]";
  };
  std::string text = header + "\n";
  text += line("move", R"(["a","b"])", at("a", true), at("b", true));
  text += line("move", R"(["b","a"])", at("b", true), at("a", true), R"([["move",["b","c"]]])");
  text += line("move", R"(["a","c"])", at("a", false), at("c", false));
  ASSERT_TRUE(read_records("d.jsonl", text, &r, &re)) << re.message;
  LearnedDomain d;
  LearnSettings s;
  s.holdout = 0;
  std::string error;
  ASSERT_TRUE(learn_domain(r, s, &d, &error)) << error;
  ASSERT_EQ(d.operators.size(), 1u);
  const LearnedOperator& m = d.operators[0];
  EXPECT_EQ(m.negatives, 1u);
  EXPECT_EQ(d.refusals_admitted, 0u);
  std::string text_out = write_domain(d);
  EXPECT_NE(text_out.find("pre: Locked(R1, R2) = false"), std::string::npos) << text_out;
}

TEST(Records, TypesMustBeDeclaredAndAcyclic) {
  Records r;
  RecordError e;
  std::string h =
      R"({"hpn_record":1,"domain":"d","problem":"p","seed":0,"types":[["Key","Itme"]],"objects":[]})";
  EXPECT_FALSE(read_records("t.jsonl", h + "\n", &r, &e));
  EXPECT_EQ(e.message, "type 'Key' has the undeclared parent 'Itme'");
  Records r2;
  std::string cyc =
      R"({"hpn_record":1,"domain":"d","problem":"p","seed":0,"types":[["A","B"],["B","A"]],"objects":[]})";
  EXPECT_FALSE(read_records("t.jsonl", cyc + "\n", &r2, &e));
  EXPECT_NE(e.message.find("is its own ancestor"), std::string::npos) << e.message;
}

// Names that are not identifiers are written as identifiers, and the type
// above unrelated roots takes a name no recorded type has.
TEST(Learner, NamesBecomeIdentifiersAndTheRootTypeIsFresh) {
  Records r;
  RecordError re;
  std::string header =
      R"({"hpn_record":1,"domain":"grip-strips","problem":"p","seed":0,"types":[["Thing",null],["object",null]],)"
      R"("objects":[["a","Thing"],["b","object"]]})";
  std::string text = header + "\n" +
                     line("pick-up", R"(["a","b"])", R"([["at-robby",["a"],true],["near",["b"],true]])",
                          R"([["at-robby",["a"],true],["near",["a"],true]])");
  ASSERT_TRUE(read_records("n.jsonl", text, &r, &re)) << re.message;
  LearnedDomain d;
  std::string error;
  ASSERT_TRUE(learn_domain(r, LearnSettings{}, &d, &error)) << error;
  std::string out = write_domain(d);
  EXPECT_NE(out.find("domain grip_strips_learned"), std::string::npos) << out;
  EXPECT_NE(out.find("type Thing_\ntype Thing < Thing_\ntype object_ < Thing_\n"), std::string::npos) << out;
  EXPECT_NE(out.find("fluent near(x1: Thing_): bool"), std::string::npos) << out;
  EXPECT_NE(out.find("prim pick_up("), std::string::npos) << out;
  EXPECT_NE(out.find("pre: at_robby("), std::string::npos) << out;
}

}  // namespace
}  // namespace hpn::learn
