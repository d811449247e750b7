// The stairs (5 risers of 0.08 m, goal 0.5 m beyond the last) and the paper's 0.15 m obstacle
// (Fig. 8), seeds 1..n of the seeded start: with the forward models' elevation reflex, the stance
// lift and the swing reach after an elevated swing, and the leveling (climbing.h, own additions;
// the leveling acts in the control condition too), the SARN controller gets on top in most
// trials, the control condition (no forward-model reflexes) in none.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <string>

#include "support/adaptive_trial.h"

namespace sarnwalk::experiment {
namespace {

TEST(Climb, OnlyTheForwardModelsClimbTheStairs) {
  const testing::Successes n = testing::CompareOverSeeds({.course = "stairs", .duration = 400}, 5);
  // measured in `experiment generalization` (the same trials: stairs-riser at the default 0.08 m,
  // seeds 1-5): 4 of 5 with the stairs course's searching gain (seed 1 walks sideways along the
  // first tread and off its side); 5 of 5 with the gain of 1 before it
  EXPECT_GE(n.sarn, 3);
  EXPECT_EQ(n.none, 0);  // measured: 0 of 5, stuck at the first riser
  // measured: none; on MuJoCo 4.0.1 before the heading hold and the leveling 1 of 5 (seed 4 turned
  // about 90 degrees on a tread and toppled off its side)
  EXPECT_LE(n.sarn_falls, 1);
}

TEST(Climb, OnlyTheForwardModelsClimbA15cmObstacle) {
  const testing::Successes n = testing::CompareOverSeeds({.course = "obstacle"}, 4);
  EXPECT_GE(n.sarn, 3);  // measured: 3 of 4 (seed 1 times out)
  EXPECT_EQ(n.none, 0);  // measured: 0 of 4, stuck at the face
  EXPECT_EQ(n.sarn_falls, 0);
}

// SARN on stairs with `tread`, seeds 1 and 2, 400 s, stopping at the goal: the stairs course's
// defaults, and the same with `off` applied. The mechanism `off` removes takes the treads: every
// trial succeeds with it and times out without it, and none falls.
void ExpectOnlyWithIt(const std::string& tread, const std::function<void(TrialParams&)>& off) {
  for (int seed = 1; seed <= 2; ++seed) {
    TrialParams p = TrialDefaultsFor("stairs");
    p.course_params = {"tread=" + tread};
    p.controller = "adaptive";
    p.forward_model = "sarn";
    p.seed = static_cast<std::uint64_t>(seed);
    p.duration = 400.0;
    p.stop_at_goal = true;
    p.models = LoadOrTrainModels("sarn", "", testing::RobotXml());
    const TrialResult with = RunTrial(p, testing::RobotXml());
    off(p);
    const TrialResult without = RunTrial(p, testing::RobotXml());
    std::printf("tread %s seed %d: with %d (%.1f s), without %d (%.2f m)\n", tread.c_str(), seed,
                with.success, with.traverse_time_s, without.success, without.distance_m);
    EXPECT_TRUE(with.success) << "seed " << seed << ": " << with.reason;
    EXPECT_FALSE(without.success) << "seed " << seed;
    EXPECT_FALSE(without.fell) << "seed " << seed << ": " << without.reason;
  }
}

// stairs with 0.30 m treads, shorter than the trunk: with the stairs course's leveling (the rear
// legs push by the nose-up pitch, climbing.h) SARN gets on top; without it the rear body rests on
// the first riser's edge until the time-out. Measured in `experiment generalization`, seeds 1-10:
// 10 of 10 with it, 0 of 10 (all time-outs) without it (with the searching gain of 1 of before;
// the stairs course's gain of 3 keeps 10 of 10 with it).
TEST(Climb, TheLevelingTakesStairsWithTreadsShorterThanTheTrunk) {
  ASSERT_GT(TrialDefaultsFor("stairs").reflex.climb_legs.level_gain, 0.0);  // the course's default
  ExpectOnlyWithIt("0.3", [](TrialParams& p) { p.reflex.climb_legs.level_gain = 0.0; });
}

// stairs with 0.20 m treads: the trunk's joint rests on the second nosing and the front feet hang
// above their tread. With the stairs course's belly lift (control/belly_lift.h: every leg pushes
// down while the belly is down and the hind feet stand) SARN gets on top; without it every trial
// times out there. Measured in `experiment generalization`, seeds 1-10: 9 of 10 with it (seed 8
// times out at 1.16 m), 0 of 10 without it (all time-outs).
TEST(Climb, TheBellyLiftTakesStairsWithTwentyCentimetreTreads) {
  ASSERT_GT(TrialDefaultsFor("stairs").belly.gain, 0.0);  // the course's default
  ExpectOnlyWithIt("0.2", [](TrialParams& p) { p.belly.gain = 0.0; });
}

}  // namespace
}  // namespace sarnwalk::experiment
