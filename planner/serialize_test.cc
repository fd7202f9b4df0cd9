// Tests of the serialization pass (serialize.h) on symbolic tasks: an
// abstract plan that washes everything before storing anything is run one
// object at a time, and a step whose every precondition holds now goes
// first, and so does a step on an object that stands in the way of the
// plan's first step; without the pass, the planner's own order is kept.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "planner/hpn.h"
#include "planner/symbolic_world.h"
#include "planner/testing.h"

namespace hpn::planner {
namespace {

// Store's precondition on the washer is at level 1, so at level 0 the
// order of washing and storing is free.
const std::string kWasher = R"(domain w
type Object
fluent InWasher(o: Object): bool
fluent Clean(o: Object): bool
fluent Stored(o: Object): bool
operator Load(O: Object) achieves InWasher(O) = true { prim load(O) }
operator Wash(O: Object) achieves Clean(O) { pre 0: InWasher(O) prim wash(O) }
operator Store(O: Object) achieves Stored(O) {
  pre 0: Clean(O)
  pre 1: InWasher(O)
  effect InWasher(O) = false
  prim store(O)
}
)";

// Cleaning a room needs it tidy (level 1); r2 is tidy already.
const std::string kRooms = R"(domain r
type Room
fluent Tidy(r: Room): bool
fluent Vacuumed(r: Room): bool
fluent Mopped(r: Room): bool
operator MakeTidy(R: Room) achieves Tidy(R) { prim tidy(R) }
operator Vacuum(R: Room) achieves Vacuumed(R) { pre 1: Tidy(R) prim vacuum(R) }
operator Mop(R: Room) achieves Mopped(R) { pre 0: Vacuumed(R) pre 1: Tidy(R) prim mop(R) }
)";

// Doing an object needs its way free of every other object (level 1); an
// object done is out of every way. Moving one aside costs a step.
const std::string kWays = R"(domain u
type Object
fluent Done(o: Object): bool
fluent WayFree(o: Object, by: Object): bool
operator Do(O: Object) achieves Done(O) {
  pre 1: forall X in objects(Object) - {O}. WayFree(O, X)
  effect forall Y: Object. WayFree(Y, O) = true
  prim do(O)
}
operator Aside(O: Object, X: Object) achieves WayFree(O, X) {
  effect forall Y: Object. WayFree(Y, X) = true
  prim aside(X)
}
)";

// Cleaning a room needs it empty (level 1), which a definitional step
// makes so once every box is out of it; boxes go out to the hall one by one.
const std::string kBoxes = R"(domain b
type Room
type Box
fluent On(b: Box, r: Room): bool
fluent Empty(r: Room): bool
fluent Vacuumed(r: Room): bool
fluent Mopped(r: Room): bool
operator Out(B: Box, R: Room) achieves On(B, R) = false { prim out(B, R) }
operator Clear(R: Room) achieves Empty(R) {
  pre 0: forall B in objects(Box). On(B, R) = false
  prim none
}
operator Vacuum(R: Room) achieves Vacuumed(R) { pre 1: Empty(R) prim vacuum(R) }
operator Mop(R: Room) achieves Mopped(R) { pre 0: Vacuumed(R) pre 1: Empty(R) prim mop(R) }
)";

std::vector<std::string> run(const std::string& domain, const std::string& problem, bool serialize) {
  Fixture f(domain, problem);
  HpnOptions o;
  o.peephole = false;
  o.serialize = serialize;
  RunResult r = run_hpn(*f.task, f.world, o);
  EXPECT_EQ(r.status, Outcome::kSolved);
  return f.prims(r);
}

TEST(Serialize, FinishesOneObjectBeforeStartingTheNext) {
  const std::string prob =
      "problem p for w\nobject a, b: Object\ngoal Stored(a) and Stored(b) and Clean(a) and Clean(b)\n";
  const std::vector<std::string> interleaved = {"load(b)", "wash(b)",  "load(a)",
                                                "wash(a)", "store(b)", "store(a)"};
  EXPECT_EQ(run(kWasher, prob, false), interleaved);
  const std::vector<std::string> grouped = {"load(b)", "wash(b)", "store(b)",
                                            "load(a)", "wash(a)", "store(a)"};
  EXPECT_EQ(run(kWasher, prob, true), grouped);
}

TEST(Serialize, StartsWithAStepThatCanBeDoneNow) {
  const std::string prob =
      "problem p for r\nobject r1, r2: Room\ninit Tidy(r1) = true\n"
      "goal Mopped(r1) and Mopped(r2) and Vacuumed(r1) and Vacuumed(r2)\n";
  // The planner's own order tidies r2 first and interleaves the rooms.
  const std::vector<std::string> own = {"tidy(r2)", "vacuum(r2)", "vacuum(r1)", "mop(r2)", "mop(r1)"};
  EXPECT_EQ(run(kRooms, prob, false), own);
  // r1 can be cleaned now, and its mop follows its vacuum.
  const std::vector<std::string> serial = {"vacuum(r1)", "mop(r1)", "tidy(r2)", "vacuum(r2)", "mop(r2)"};
  EXPECT_EQ(run(kRooms, prob, true), serial);
}

TEST(Serialize, DoesFirstWhatStandsInTheWayOfTheFirstStep) {
  const std::string base =
      "problem p for u\nobject a, b, c: Object\n"
      "init WayFree(a, b) = true and WayFree(a, c) = true and WayFree(c, b) = true\n";
  // a stands in b's way and in c's; nothing is in a's.
  const std::string prob = base + "goal Done(b) and Done(a) and Done(c)\n";
  const std::vector<std::string> own = run(kWays, prob, false);
  ASSERT_EQ(own.size(), 4u);  // a moved aside, then the three done
  EXPECT_EQ(own[0], "aside(a)");
  // Done first, a is never moved aside.
  const std::vector<std::string> serial = {"do(a)", "do(c)", "do(b)"};
  EXPECT_EQ(run(kWays, prob, true), serial);
}

// No room can be cleaned now; r2 has fewer boxes in the way, so it goes
// first whatever order the goal lists the rooms in.
TEST(Serialize, StartsWithTheStepWithTheFewestThingsInItsWay) {
  const std::string base =
      "problem p for b\nobject r1, r2: Room\nobject x, y, z: Box\n"
      "init On(x, r1) = true and On(y, r1) = true and On(z, r2) = true\n";
  bool own_starts_with_r1 = false;
  for (const char* goal : {"goal Mopped(r1) and Mopped(r2) and Vacuumed(r1) and Vacuumed(r2)\n",
                           "goal Mopped(r2) and Mopped(r1) and Vacuumed(r2) and Vacuumed(r1)\n"}) {
    std::vector<std::string> own = run(kBoxes, base + goal, false);
    for (const std::string& p : own) {
      if (p.rfind("vacuum(", 0) == 0) {
        own_starts_with_r1 = own_starts_with_r1 || p == "vacuum(r1)";
        break;
      }
    }
    const std::vector<std::string> serial = {"out(z, r2)", "vacuum(r2)", "mop(r2)", "out(y, r1)",
                                             "out(x, r1)", "vacuum(r1)", "mop(r1)"};
    EXPECT_EQ(run(kBoxes, base + goal, true), serial) << goal;
  }
  EXPECT_TRUE(own_starts_with_r1);  // the pass is what orders the rooms
}

// A world with an order of moving bodies (as a geometric one has: a box in
// the doorway before the box behind it): `first` before every other object.
class OrderedWorld : public SymbolicWorld {
 public:
  OrderedWorld(Task& task, std::string first) : SymbolicWorld(task), first_(std::move(first)) {}
  int move_order(ValueId v) const override {
    const Value& x = task_.values.get(v);
    if (x.kind != VKind::kEntity) return -1;
    return task_.module.name(task_.module.problem.objects[x.i].name) == first_ ? 0 : 1;
  }

 private:
  std::string first_;
};

// Loading an object needs the robot beside it first (level 1): no step
// can be done at once, so the world's order decides what comes first.
const std::string kFetch = [] {
  std::string d = kWasher;
  const std::string load = "operator Load(O: Object) achieves InWasher(O) = true { prim load(O) }";
  d.replace(d.find(load), load.size(),
            "fluent Beside(o: Object): bool\n"
            "operator Approach(O: Object) achieves Beside(O) { prim approach(O) }\n"
            "operator Load(O: Object) achieves InWasher(O) = true { pre 1: Beside(O) prim load(O) }");
  return d;
}();

TEST(Serialize, FollowsTheWorldsOrderOfMovingBodies) {
  for (const char* first : {"a", "b"}) {
    for (const char* goal : {"goal Stored(a) and Stored(b) and Clean(a) and Clean(b)\n",
                             "goal Stored(b) and Stored(a) and Clean(b) and Clean(a)\n"}) {
      Fixture f(kFetch, std::string("problem p for w\nobject a, b: Object\n") + goal);
      OrderedWorld world(*f.task, first);
      HpnOptions o;
      o.peephole = false;
      o.serialize = true;
      RunResult r = run_hpn(*f.task, world, o);
      ASSERT_EQ(r.status, Outcome::kSolved);
      std::string other = std::string(first) == "a" ? "b" : "a";
      std::vector<std::string> prims = f.prims(r);
      ASSERT_EQ(prims.size(), 8u);
      EXPECT_EQ(prims[0], "approach(" + std::string(first) + ")") << first << " first, " << goal;
      EXPECT_EQ(prims[4], "approach(" + other + ")") << first << " first, " << goal;
    }
  }
}

TEST(Serialize, FollowsWhatStandsInTheWayOfWhatStandsInTheWay) {
  // b stands in c's way and a in b's: a, then b, then c, none moved aside.
  const std::string prob =
      "problem p for u\nobject a, b, c: Object\n"
      "init WayFree(a, b) = true and WayFree(a, c) = true and WayFree(b, c) = true and WayFree(c, a) = true\n"
      "goal Done(a) and Done(b) and Done(c)\n";
  // The planner's own order: c first, with b and then a moved aside.
  EXPECT_EQ(run(kWays, prob, false)[0], "aside(b)");
  const std::vector<std::string> serial = {"do(a)", "do(b)", "do(c)"};
  EXPECT_EQ(run(kWays, prob, true), serial);
}

}  // namespace
}  // namespace hpn::planner
