// The belief's arithmetic (geo_belief.cc) against numbers worked by hand, and
// the partially observed world (geo_look.cc): the truth drawn per seed, the
// believed tests, looks, and picks that miss.
#include <gtest/gtest.h>

#include <cmath>

#include "stdlib/geo_belief.h"
#include "stdlib/testing.h"

namespace hpn::stdlib {
namespace {

using geometry::Vec2;

ir::BeliefSpec spec(double noise = 0.01, double miss = 0.1, double tol = 0.02, double conf = 0.95) {
  ir::BeliefSpec s;
  s.noise = noise;
  s.miss = miss;
  s.grasp_tolerance = tol;
  s.confidence = conf;
  return s;
}

BodyBelief discrete(const std::vector<std::pair<Vec2, double>>& modes) {
  BodyBelief b;
  for (const auto& [p, w] : modes) b.modes.push_back(BeliefMode{p, 0, w});
  return b;
}

TEST(Belief, KalmanUpdateOfAGaussian) {
  Belief belief(spec(0.01), 0);
  BodyBelief b = BodyBelief::at(Vec2(1, 1), 0.03);
  belief.detected(&b, Vec2(1.04, 1));
  ASSERT_EQ(b.modes.size(), 1u);
  // gain 0.0009 / 0.001 = 0.9; variance 0.0009 * 0.0001 / 0.001.
  EXPECT_NEAR(b.modes[0].mean.x(), 1.036, 1e-12);
  EXPECT_NEAR(b.modes[0].mean.y(), 1.0, 1e-12);
  EXPECT_NEAR(b.modes[0].sigma, std::sqrt(0.00009), 1e-12);
}

TEST(Belief, ADetectionPicksTheDiscretePoseItCameFrom) {
  Belief belief(spec(0.01), 0);
  BodyBelief b = discrete({{Vec2(0, 0), 0.7}, {Vec2(2, 0), 0.2}, {Vec2(0, 2), 0.1}});
  belief.detected(&b, Vec2(2.005, -0.003));
  ASSERT_EQ(b.modes.size(), 1u);
  EXPECT_EQ(b.modes[0].mean, Vec2(2, 0));
  EXPECT_EQ(b.modes[0].sigma, 0);
  EXPECT_FALSE(b.uncertain());
}

TEST(Belief, AMissKeepsTheMissProbabilityOfWhatWasSeen) {
  Belief belief(spec(0.01, 0.1), 0);
  BodyBelief b = discrete({{Vec2(0, 0), 0.5}, {Vec2(2, 0), 0.3}, {Vec2(0, 2), 0.2}});
  belief.missed(&b, {0});
  double z = 0.05 + 0.3 + 0.2;
  ASSERT_EQ(b.modes.size(), 3u);
  EXPECT_NEAR(b.modes[0].w, 0.05 / z, 1e-12);
  EXPECT_NEAR(b.modes[1].w, 0.3 / z, 1e-12);
  EXPECT_EQ(b.most_likely(), 1u);
  // With a perfect sensor the place looked at is ruled out.
  Belief perfect(spec(0.01, 0), 0);
  BodyBelief c = discrete({{Vec2(0, 0), 0.5}, {Vec2(2, 0), 0.5}});
  perfect.missed(&c, {0});
  ASSERT_EQ(c.modes.size(), 1u);
  EXPECT_EQ(c.modes[0].mean, Vec2(2, 0));
}

TEST(Belief, AMissWidensAGaussianAndKeepsIt) {
  Belief belief(spec(0.01, 0), 0);
  BodyBelief b = BodyBelief::at(Vec2(1, 1), 0.03);
  belief.missed(&b, {0});
  ASSERT_EQ(b.modes.size(), 1u);
  EXPECT_NEAR(b.modes[0].sigma, 0.06, 1e-12);
  EXPECT_NEAR(b.modes[0].w, 1, 1e-12);
}

TEST(Belief, GraspProbability) {
  Belief belief(spec(0.01, 0, 0.02), 0);
  BodyBelief b = BodyBelief::at(Vec2(1, 1), 0.01);
  EXPECT_NEAR(belief.grasp_probability(b, Vec2(1, 1)), 1 - std::exp(-2.0), 1e-12);
  EXPECT_EQ(belief.grasp_probability(b, Vec2(1.03, 1)), 0);  // the mode is beyond the tolerance
  EXPECT_EQ(belief.grasp_aim(b, Vec2(1.015, 1)), Vec2(1, 1));
  BodyBelief d = discrete({{Vec2(0, 0), 0.6}, {Vec2(2, 0), 0.4}});
  EXPECT_NEAR(belief.grasp_probability(d, Vec2(0, 0)), 0.6, 1e-12);
  EXPECT_NEAR(belief.radius(1), std::sqrt(-2 * std::log(0.05)), 1e-12);
}

TEST(Belief, AFailedGraspRulesOutWhereItClosed) {
  Belief belief(spec(0.01, 0, 0.02), 0);
  BodyBelief d = discrete({{Vec2(0, 0), 0.6}, {Vec2(2, 0), 0.4}});
  belief.grasp_failed(&d, Vec2(0, 0));
  ASSERT_EQ(d.modes.size(), 1u);
  EXPECT_EQ(d.modes[0].mean, Vec2(2, 0));
  BodyBelief g = BodyBelief::at(Vec2(1, 1), 0.005);
  belief.grasp_failed(&g, Vec2(1, 1));
  EXPECT_NEAR(g.modes[0].sigma, 0.04, 1e-12);
}

TEST(Belief, DrawsAreTheSameForASeed) {
  Belief a(spec(), 7), b(spec(), 7), c(spec(), 8);
  double x = a.normal(), y = b.normal(), z = c.normal();
  EXPECT_EQ(x, y);
  EXPECT_NE(x, z);
}

const char* kRoom = R"(workspace rect(0, 0, 6, 4)
robot box(0.4, 0.4) at (0.5, 0.5)
region table = rect(4, 2.5, 6, 4)
body a box(0.2, 0.2) at {(2, 3): 0.7, (4.5, 1): 0.3}
body b box(0.2, 0.2) at (3, 1) sigma 0.05
sensor range 3 noise 0.01 miss 0)";

TEST(BeliefWorld, TheTruthIsDrawnFromThePriorAndTheViewIsTheMostLikely) {
  TestWorld t(kRoom, "a, b");
  ASSERT_NE(t.w, nullptr);
  ASSERT_NE(t.w->belief_state().belief(), nullptr);
  const auto& bodies = t.w->scene().bodies;
  EXPECT_EQ(bodies[0].pose.x, 2);  // the most likely mode
  EXPECT_EQ(bodies[0].pose.y, 3);
  const auto& truth = t.w->belief_state().truth()[0];
  EXPECT_TRUE((truth.x == 2 && truth.y == 3) || (truth.x == 4.5 && truth.y == 1));
  EXPECT_LT(std::hypot(t.w->belief_state().truth()[1].x - 3, t.w->belief_state().truth()[1].y - 1), 0.5);
  // Believed at its most likely pose with 0.7: not with the confidence.
  ValueId at = t.call("location", {t.obj("a"), t.start()});
  EXPECT_FALSE(t.test("in_region", {t.obj("a"), at}));
  ValueId at_b = t.call("location", {t.obj("b"), t.start()});
  EXPECT_FALSE(t.test("in_region", {t.obj("b"), at_b}));
}

TEST(BeliefWorld, ALookFindsTheBodyOrMovesTheBeliefOn) {
  TestWorld t(kRoom, "a, b");
  ASSERT_NE(t.w, nullptr);
  ValueId at = t.call("location", {t.obj("a"), t.start()});
  auto looks = t.seq(t.call("suggest_looks", {t.obj("a"), at, t.start()}));
  ASSERT_EQ(looks.size(), 1u);
  auto paths = t.seq(t.call("suggest_paths", {t.obj("a"), looks[0], t.w->home(), t.start()}));
  ASSERT_FALSE(paths.empty());
  auto r = t.w->execute(t.primitive("look", {looks[0], paths[0]}));
  ASSERT_TRUE(r.ok) << r.reason;
  const auto& belief = t.w->belief_state().beliefs()[0];
  bool there = t.w->belief_state().truth()[0].x == 2;
  // miss 0: seen where it is, ruled out where it is not.
  EXPECT_FALSE(belief.uncertain());
  EXPECT_EQ(belief.modes[0].mean.x(), there ? 2 : 4.5);
  EXPECT_EQ(t.w->belief_state().detections().size(), there ? 1u : 0u);
}

TEST(BeliefWorld, KnownBodiesOfferNoLook) {
  TestWorld t("workspace rect(0, 0, 6, 4)\nrobot box(0.4, 0.4) at (0.5, 0.5)\nbody a box(0.2, 0.2) at (2, 2)",
              "a");
  ASSERT_NE(t.w, nullptr);
  EXPECT_EQ(t.w->belief_state().belief(), nullptr);
  ValueId at = t.call("location", {t.obj("a"), t.start()});
  auto r = t.w->call(t.builtin("suggest_looks"), {t.obj("a"), at, t.start()});
  EXPECT_TRUE(r.ok);
  EXPECT_TRUE(r.not_applicable);
  EXPECT_TRUE(t.task->values.get(r.value).elems.empty());
}

TEST(BeliefWorld, APickAimedTooFarFromTheTruthFailsAndTellsTheBelief) {
  // A Gaussian of 5 cm: seeds draw the truth within the 2 cm tolerance, a
  // little beyond (the grasp closes on nothing, the belief widens) and far
  // beyond twice it (the robot meets the body on the way: a contact, which
  // the belief takes as a detection).
  bool missed = false, touched = false;
  for (uint64_t seed = 0; seed < 60 && !(missed && touched); ++seed) {
    std::string problem = std::string("problem p for t\nobject a: Object\nworld {\n") +
                          "workspace rect(0, 0, 6, 4)\nrobot box(0.4, 0.4) at (0.5, 0.5)\n"
                          "body a box(0.2, 0.2) at (3, 2) sigma 0.05\n}\ninit Holding() = nothing\n";
    WorldOptions wo;
    wo.seed = seed;
    testing::Loaded l(kTestDomain, problem, wo, false);
    GeometricWorld* w = l.p.geometric();
    ASSERT_NE(w, nullptr);
    double off = std::hypot(w->belief_state().truth()[0].x - 3, w->belief_state().truth()[0].y - 2);
    if (off <= 0.02 || (off <= 0.04 && missed) || (off > 0.04 && touched)) continue;
    planner::Task& task = *l.task();
    ValueId a = l.obj("a");
    ValueId at = w->call(l.builtin("location"), {a, task.values.state(false)}).value;
    ValueId path =
        task.values
            .get(w->call(l.builtin("suggest_paths"), {a, at, w->home(), task.values.state(false)}).value)
            .elems.at(0);
    planner::StepInstance s;
    s.has_prim = true;
    s.prim_builtin = l.builtin("pick");
    s.prim_args = {a, at, path};
    auto r = w->execute(s);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(w->scene().held, -1);
    if (off <= 0.04) {
      missed = true;
      EXPECT_NE(r.reason.find("grasp missed"), std::string::npos) << r.reason;
      EXPECT_NEAR(w->belief_state().beliefs()[0].modes[0].sigma, 0.1, 1e-12);
    } else if (r.reason.find("hits body 'a'") != std::string::npos) {
      touched = true;
      EXPECT_LT(w->belief_state().beliefs()[0].modes[0].sigma, 0.011);  // detected, with the sensor's noise
      EXPECT_LT(std::hypot(w->scene().bodies[0].pose.x - w->belief_state().truth()[0].x,
                           w->scene().bodies[0].pose.y - w->belief_state().truth()[0].y),
                0.04);
    }
  }
  EXPECT_TRUE(missed) << "no seed drew the truth just beyond the tolerance";
  EXPECT_TRUE(touched) << "no seed drew the truth where the robot meets it";
}

}  // namespace
}  // namespace hpn::stdlib
