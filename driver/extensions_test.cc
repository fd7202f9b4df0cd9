// External built-ins (extensions.h): declared built-ins answered by
// registered C++ functions through ExtendedWorld in a run of HPN (calls,
// suggested candidates, costs, refusals and replanning, memoisation,
// failures in the explanation), the checks before planning (E0416, E0415),
// and the plugin loader's refusals.
#include "driver/extensions.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "driver/pipeline.h"

namespace hpn::driver {
namespace {

using planner::CallResult;
using planner::ValueId;

const char* kDomain = R"(domain hops
type Node
builtin test linked(a: Node, b: Node): bool
builtin function hop_cost(a: Node, b: Node): real
builtin suggester from_nodes(b: Node): seq<Node>
builtin primitive hop(a: Node, b: Node)
fluent At(n: Node): bool
fluent Link(a: Node, b: Node): bool = test linked
conflict At(X) = true, At(Y) = true when X != Y
operator Hop(B: Node)
  achieves At(B)
{
  exists A in from_nodes(B)
  pre 0: At(A)
  pre 0: Link(A, B)
  effect At(A) = false
  prim hop(A, B)
  cost hop_cost(A, B)
}
)";
const char* kProblem = "problem p for hops\nobject n0, n1, n2, n3: Node\ninit At(n0)\ngoal At(n3)\n";

// A line n0 - n1 - n2 - n3 plus a shortcut n0 - n3 that refuses the first hop over it.
struct Line {
  int calls = 0, hops = 0;
  bool shortcut_closed = false;
  Extensions ext;
  static int index(const ExternalCall& c, size_t i) {
    return static_cast<int>(c.task.values.get(c.args[i]).i);  // ObjectId in declaration order
  }
  bool linked(int a, int b) const {
    if (std::abs(a - b) == 1) return true;
    return std::min(a, b) == 0 && std::max(a, b) == 3 && !shortcut_closed;
  }
  Line() {
    auto add = [&](const char* name, ir::BuiltinKind kind, ExternalFn fn) {
      ExternalBuiltin b;
      b.name = name;
      b.kind = kind;
      b.origin = "test";
      b.fn = std::move(fn);
      ext.add(std::move(b));
    };
    add("linked", ir::BuiltinKind::kTest, [this](const ExternalCall& c) {
      return CallResult{true, c.task.values.boolean(linked(index(c, 0), index(c, 1))), ""};
    });
    add("hop_cost", ir::BuiltinKind::kFunction, [this](const ExternalCall& c) {
      ++calls;
      return CallResult{true, c.task.values.real(index(c, 0) == 0 && index(c, 1) == 3 ? 1.5 : 1.0), ""};
    });
    add("from_nodes", ir::BuiltinKind::kSuggester, [this](const ExternalCall& c) {
      std::vector<ValueId> out;
      for (int a = 0; a < 4; ++a) {
        if (linked(a, index(c, 0))) out.push_back(c.task.object_values[static_cast<size_t>(a)]);
      }
      return CallResult{true, c.task.values.seq(out), ""};
    });
    add("hop", ir::BuiltinKind::kPrimitive, [this](const ExternalCall& c) {
      ++hops;
      if (index(c, 0) + index(c, 1) == 3 && std::abs(index(c, 0) - index(c, 1)) == 3) {
        shortcut_closed = true;
        return CallResult{false, planner::kNothing, "the shortcut is flooded"};
      }
      return CallResult{true, planner::kNothing, ""};
    });
  }
};

std::vector<std::string> executed(const planner::RunResult& r, planner::Task& t) {
  std::vector<std::string> out;
  for (const auto& s : r.steps) {
    std::string line = t.module.name(s.prim) + "(";
    for (size_t i = 0; i < s.args.size(); ++i) line += (i ? ", " : "") + t.print(s.args[i]);
    out.push_back(line + (s.ok ? ")" : ") refused"));
  }
  return out;
}

TEST(Extensions, DeclaredBuiltinsRunAndARefusedStepIsReplanned) {
  Line line;
  Pipeline p("");
  p.set_extensions(&line.ext);
  ASSERT_TRUE(p.load_text(kDomain, kProblem)) << p.errors();
  planner::RunResult r = p.run(planner::HpnOptions{});
  EXPECT_EQ(r.status, planner::Outcome::kSolved) << r.explanation;
  EXPECT_EQ(executed(r, p.task()),
            (std::vector<std::string>{"hop(n0, n3) refused", "hop(n0, n1)", "hop(n1, n2)", "hop(n2, n3)"}));
  EXPECT_EQ(line.hops, 4);
  for (const auto& l : p.task().goal) EXPECT_TRUE(p.task().holds(l, p.world()));
}

TEST(Extensions, CallsAreMemoisedPerWorldState) {
  Line line;
  line.shortcut_closed = true;  // one plan, no replanning
  Pipeline p("");
  p.set_extensions(&line.ext);
  ASSERT_TRUE(p.load_text(kDomain, kProblem)) << p.errors();
  planner::RunResult r = p.run(planner::HpnOptions{});
  ASSERT_EQ(r.status, planner::Outcome::kSolved);
  // The first PLAN call asks each of the three hops' costs once, however
  // often the search meets them.
  EXPECT_LE(line.calls, 6);
  EXPECT_GE(line.calls, 3);
}

TEST(Extensions, FailuresOfOutsideCodeAreExplained) {
  Line line;
  ExternalBuiltin broken = *line.ext.find("hop_cost");
  broken.fn = [](const ExternalCall&) { return CallResult{false, planner::kNothing, "no tariff"}; };
  line.ext.add(broken);
  Pipeline p("");
  p.set_extensions(&line.ext);
  ASSERT_TRUE(p.load_text(kDomain, kProblem)) << p.errors();
  planner::RunResult r = p.run(planner::HpnOptions{});
  EXPECT_EQ(r.status, planner::Outcome::kNoPlan);
  EXPECT_NE(r.explanation.find("outside hpn: hop_cost: no tariff"), std::string::npos) << r.explanation;
}

TEST(Extensions, EveryDeclaredBuiltinNeedsAnImplementationOfItsKind) {
  Line line;
  ASSERT_TRUE(line.ext.remove("hop"));
  ExternalBuiltin wrong = *line.ext.find("linked");
  wrong.kind = ir::BuiltinKind::kFunction;
  line.ext.add(wrong);
  Pipeline p("");
  p.set_extensions(&line.ext);
  EXPECT_FALSE(p.load_text(kDomain, kProblem));
  std::string e = p.errors();
  EXPECT_NE(e.find("domain.hpn:6:19: error: built-in 'hop' is declared but nothing implements it"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("'linked' is declared a test, but test implements a function"), std::string::npos) << e;
}

TEST(Extensions, RegisteredSignaturesAreDeclarations) {
  Line line;
  for (const char* n : {"linked", "hop_cost", "from_nodes", "hop"}) {
    ExternalBuiltin b = *line.ext.find(n);
    line.ext.remove(n);
    b.signature = std::string(n) == "hop"          ? "(a: Node, b: Node)"
                  : std::string(n) == "from_nodes" ? "(b: Node): seq<Node>"
                  : std::string(n) == "linked"     ? "(a: Node, b: Node): bool"
                                                   : "(a: Node, b: Node): real";
    line.ext.add(b);
  }
  std::string domain = kDomain;
  // The domain without its own declarations: the registrations' serve.
  for (size_t at; (at = domain.find("builtin ")) != std::string::npos;)
    domain.erase(at, domain.find('\n', at) - at + 1);
  Pipeline p("");
  p.set_extensions(&line.ext);
  ASSERT_TRUE(p.load_text(domain, kProblem)) << p.errors();
  EXPECT_EQ(p.run(planner::HpnOptions{}).status, planner::Outcome::kSolved);
}

TEST(Extensions, PluginsThatCannotBeUsedAreRefused) {
  Extensions ext;
  std::string why;
  EXPECT_FALSE(ext.load_plugin("/nonexistent/x.so", &why));
  EXPECT_NE(why.find("No such file"), std::string::npos) << why;
  EXPECT_FALSE(ext.load_plugin(HPN_BAD_ABI_PLUGIN, &why));
  EXPECT_NE(why.find("built for plugin ABI 2, this hpn speaks ABI 1"), std::string::npos) << why;
  EXPECT_TRUE(ext.empty());
  ASSERT_TRUE(ext.load_plugin(HPN_ROADS_PLUGIN, &why)) << why;
  EXPECT_EQ(ext.names(), (std::vector<std::string>{"road", "road_km", "neighbours", "drive"}));
  EXPECT_EQ(builtin_line(*ext.find("neighbours")), "builtin suggester neighbours(b: Town): seq<Town>\n");
}

}  // namespace
}  // namespace hpn::driver
