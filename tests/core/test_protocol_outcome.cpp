// The test protocols' own results (the 10 m walk's speed, the 2- and 6-minute walks' distance, Timed Up
// and Go's time), on a walk of known progression and on the simulator's walks against their truth.
#include <gtest/gtest.h>

#include "estimation/calibration.h"
#include "estimation/foot_analysis.h"
#include "estimation/imu_simulator.h"
#include "estimation/placement_analysis.h"
#include "estimation/protocol_outcome.h"
#include "estimation/simulation_scenarios.h"

namespace passo {
namespace {

// Strides of `length_m` every `stride_s`, the first starting at `first_s`.
std::vector<StrideResult> steadyStrides(int count, double length_m, double stride_s, double first_s) {
  std::vector<StrideResult> strides(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    strides[static_cast<std::size_t>(k)].start_s = first_s + k * stride_s;
    strides[static_cast<std::size_t>(k)].end_s = first_s + (k + 1) * stride_s;
    strides[static_cast<std::size_t>(k)].length_m = length_m;
  }
  return strides;
}

double outcomeOf(const std::string& protocol, const WalkProgress& walk) {
  auto o = protocolOutcome(protocol, walk);
  EXPECT_TRUE(o && o->has_value()) << (o ? "no outcome" : o.error().message);
  return o && o->has_value() ? (*o)->value : -1;
}

TEST(ProtocolOutcome, TenMetresAndTimedWalksOfAKnownProgression) {
  // 12 strides of 1.25 m at one a second from 2 s: 15 m; 2 m reached at 3.6 s, 12 m at 11.6 s.
  const WalkProgress walk = progressOf(steadyStrides(12, 1.25, 1.0, 2.0), 0, 16);
  EXPECT_NEAR(*walk.timeAt(2), 3.6, 1e-12);
  EXPECT_NEAR(walk.distanceAt(11.6), 12, 1e-12);
  EXPECT_NEAR(outcomeOf("10 m walk", walk), 1.25, 1e-12);
  auto outcome = protocolOutcome("10 m walk", walk);
  EXPECT_EQ((*outcome)->detail, "10 m in 8.00 s; 15.0 m walked");

  // Too short for the middle 10 m: said, with what was walked.
  auto shortWalk = protocolOutcome("10 m walk", progressOf(steadyStrides(8, 1.25, 1.0, 2.0), 0, 12));
  ASSERT_FALSE(shortWalk);
  EXPECT_NE(shortWalk.error().message.find("covered 10.0 m"), std::string::npos) << shortWalk.error().message;

  // Two minutes of 1.25 m a second from 2 s: 118 s of walking.
  EXPECT_NEAR(outcomeOf("2-minute walk", progressOf(steadyStrides(130, 1.25, 1.0, 2.0), 0, 125)), 147.5, 1e-9);
  auto cutShort = protocolOutcome("6-minute walk", progressOf(steadyStrides(130, 1.25, 1.0, 2.0), 0, 125));
  ASSERT_FALSE(cutShort);
  EXPECT_NE(cutShort.error().message.find("lasted 125 s"), std::string::npos) << cutShort.error().message;

  auto freeWalk = protocolOutcome("free walk", walk);
  ASSERT_TRUE(freeWalk);
  EXPECT_FALSE(freeWalk->has_value());
  EXPECT_FALSE(protocolOutcome("10 m walk", WalkProgress{}));  // no strides with a length
}

// The simulator's walks through the whole foot analysis: the 10 m walk's speed on walk-100 (its truth:
// 1.27 m strides in 1.2 s) and the 2-minute distance on the outdoor route, against the truth's own
// progression.
TEST(ProtocolOutcome, SimulatedWalksAgainstTheirTruth) {
  for (const char* name : {"walk-100", "outdoor"}) {
    auto session = simulateScenario(name, 3);
    ASSERT_TRUE(session);
    auto si = applyCalibration(session->recording, truthCalibration(session->model, session->site.fieldUt));
    ASSERT_TRUE(si);
    auto a = analyzeFoot(*si);
    ASSERT_TRUE(a) << a.error().message;
    std::vector<StrideResult> truth(session->strides.size());
    for (std::size_t k = 0; k < truth.size(); ++k) {
      truth[k].start_s = k == 0 ? session->strides[k].previousToeOff_s : session->strides[k - 1].footFlat_s;
      truth[k].end_s = session->strides[k].footFlat_s;
      truth[k].length_m = session->strides[k].length_m;
    }
    const double start = si->time_s.front(), end = si->time_s.back();
    const WalkProgress measured = progressOf(*a);
    const WalkProgress expected = progressOf(truth, start, end);
    const std::string protocol = std::string(name) == "outdoor" ? "2-minute walk" : "10 m walk";
    const double got = outcomeOf(protocol, measured);
    const double want = outcomeOf(protocol, expected);
    std::printf("[ figures ] %s on %s: %.4f, truth %.4f (%+.2f %%)\n", protocol.c_str(), name, got, want,
                100 * (got / want - 1));
    EXPECT_NEAR(got / want, 1, 0.005) << name;
  }
}

// Timed Up and Go is timed between the clinician's way-points (the Recording page's W notes): the first
// and the last, on the analysis's own clock whichever the placement (a foot's strides are on the
// recording's clock, a shank's count from its first sample).
TEST(ProtocolOutcome, TimedUpAndGoBetweenTheWayPoints) {
  auto session = simulateScenario("walk-100", 3);
  ASSERT_TRUE(session);
  auto si = applyCalibration(session->recording, truthCalibration(session->model, session->site.fieldUt));
  ASSERT_TRUE(si);
  const double t0 = si->time_s.front();
  si->metadata.emplace_back("note", "waypoint 1 at device time " + std::to_string(t0 + 1.5) + " s");
  si->metadata.emplace_back("note", "reconnected");  // other notes are not way-points
  si->metadata.emplace_back("note", "waypoint 2 at device time " + std::to_string(t0 + 9.3) + " s");
  si->metadata.emplace_back("note", "waypoint 3 at device time " + std::to_string(t0 + 14.8) + " s");
  EXPECT_EQ(waypointTimes(*si).size(), 3u);
  auto a = analyzeFoot(*si);
  ASSERT_TRUE(a) << a.error().message;
  auto outcome = protocolOutcome("Timed Up and Go", progressOf(*a));
  ASSERT_TRUE(outcome && outcome->has_value()) << (outcome ? "none" : outcome.error().message);
  EXPECT_NEAR((*outcome)->value, 13.3, 1e-6);
  EXPECT_EQ((*outcome)->unit, "s");
  // Between consecutive way-points, the phases (rise and walk out, turn and walk back, ...).
  EXPECT_NE((*outcome)->detail.find("3 way-points (phases 7.8 / 5.5 s)"), std::string::npos) << (*outcome)->detail;

  // A shank: no stride length without a leg length, and the test is still timed.
  auto shank = simulateLegSession("shank-walk-100", 3);
  ASSERT_TRUE(shank);
  auto leg = applyCalibration(shank->recording, truthCalibration(shank->model, shank->site.fieldUt));
  ASSERT_TRUE(leg);
  for (double& t : leg->time_s) t += 100;  // a device clock that does not start at 0
  leg->metadata.emplace_back("note", "waypoint 1 at device time 102.000 s");
  leg->metadata.emplace_back("note", "waypoint 2 at device time 111.500 s");
  auto segment = analyzeSegmentPlacement(*leg, "shank_right");
  ASSERT_TRUE(segment) << segment.error().message;
  ASSERT_EQ(segment->waypoints_s.size(), 2u);
  EXPECT_NEAR(segment->waypoints_s.front(), 2.0 - (leg->time_s.front() - 100), 1e-9);
  auto timed = protocolOutcome("Timed Up and Go", progressOf(*segment));
  ASSERT_TRUE(timed && timed->has_value()) << (timed ? "none" : timed.error().message);
  EXPECT_NEAR((*timed)->value, 9.5, 1e-9);

  // One way-point is not a time: said, with how many were marked.
  a->waypoints_s.resize(1);
  auto one = protocolOutcome("Timed Up and Go", progressOf(*a));
  ASSERT_FALSE(one);
  EXPECT_NE(one.error().message.find("1 marked"), std::string::npos) << one.error().message;
}

// A foot's turns: strides turning the same way by kTurnDeg or more in a row, a stride of half that keeping a
// turn going, one stride less between two that keep it going a pause; a turn the other way, or two straight
// strides, end it; under kTugTurnDeg is a bend, no turn.
TEST(ProtocolOutcome, AFootsTurnsFromItsStrides) {
  auto stridesTurning = [](std::vector<double> degrees) {
    std::vector<StrideResult> strides = steadyStrides(static_cast<int>(degrees.size()), 1.0, 1.0, 0.0);
    for (std::size_t k = 0; k < degrees.size(); ++k) strides[k].turnDeg = degrees[k];
    return strides;
  };
  const auto turns = walkTurns(stridesTurning({0, 70, 15, 70, 40, 0, 0, -60, -60, -25, 5, 30, 30, 0}));
  ASSERT_EQ(turns.size(), 2u);
  EXPECT_NEAR(turns[0].deg, 195, 1e-9);
  EXPECT_NEAR(turns[0].start_s, 1.0, 1e-9);  // the first turning stride's start (no toe-off here)
  EXPECT_NEAR(turns[0].end_s, 5.0, 1e-9);    // the last one's foot-flat
  EXPECT_NEAR(turns[1].deg, -145, 1e-9);
  // 15 deg cannot start a turn, and 60 deg of turning is a bend.
  EXPECT_TRUE(walkTurns(stridesTurning({15, 15, 15, 15, 15, 15, 15})).empty());
  EXPECT_TRUE(walkTurns(stridesTurning({0, 30, 30, 0})).empty());
  // Left then right at once: two turns, not one of 10 deg.
  EXPECT_EQ(walkTurns(stridesTurning({50, 50, -50, -50})).size(), 2u);
  // One stride that turns less inside a turn is a pause in it (on the spot, the other foot turned): one turn of
  // 205 deg, where two of 100 were counted; a straight stride and another after it end the turn.
  const auto paused = walkTurns(stridesTurning({0, 100, 5, 100, 0}));
  ASSERT_EQ(paused.size(), 1u);
  EXPECT_NEAR(paused[0].deg, 205, 1e-9);
  EXPECT_EQ(walkTurns(stridesTurning({0, 100, 5, 0, 100, 0})).size(), 2u);
  EXPECT_EQ(walkTurns(stridesTurning({0, 100, -5, 100, 0})).size(), 1u);  // a paused stride may turn back a little
  EXPECT_EQ(walkTurns(stridesTurning({0, 100, 5, -100, 0})).size(), 2u);  // the other way: another turn
}

// A simulated Timed Up and Go (3 m out, 180 degrees, back, a turn to sit): the instrumented test's named
// phases from the foot's strides, against the simulator's true events.
TEST(ProtocolOutcome, TimedUpAndGoPhasesFromTheFoot) {
  auto session = simulateScenario("tug", 7);
  ASSERT_TRUE(session);
  auto si = applyCalibration(session->recording, truthCalibration(session->model, session->site.fieldUt));
  ASSERT_TRUE(si);
  const std::vector<StrideTruth>& truth = session->strides;
  ASSERT_EQ(truth.size(), 11u);
  const double go = truth.front().previousToeOff_s - 1.5;  // the patient rises for 1.5 s
  const double seated = truth.back().footFlat_s + 2.0;     // and sits down in 2 s
  si->metadata.emplace_back("note", "waypoint 1 at device time " + std::to_string(go) + " s");
  si->metadata.emplace_back("note", "waypoint 2 at device time " + std::to_string(seated) + " s");
  auto a = analyzeFoot(*si);
  ASSERT_TRUE(a) << a.error().message;
  ASSERT_EQ(a->strides.size(), truth.size());
  auto outcome = protocolOutcome("Timed Up and Go", progressOf(*a));
  ASSERT_TRUE(outcome && outcome->has_value()) << (outcome ? "none" : outcome.error().message);
  const ProtocolOutcome& o = **outcome;
  ASSERT_TRUE(o.breakdown) << o.detail;
  // Strides 3-5 turn at the line, 9-10 to sit down.
  const double want[] = {truth[0].previousToeOff_s - go, truth[3].previousToeOff_s - truth[0].previousToeOff_s,
                         truth[5].footFlat_s - truth[3].previousToeOff_s,
                         truth[9].previousToeOff_s - truth[5].footFlat_s, seated - truth[9].previousToeOff_s};
  const char* names[] = {"rise", "walk_out", "turn", "walk_back", "turn_and_sit"};
  ASSERT_EQ(o.breakdown->phases.size(), 5u);
  double sum = 0;
  for (std::size_t k = 0; k < 5; ++k) {
    const TimedPhase& p = o.breakdown->phases[k];
    std::printf("[ figures ] TUG %s %.3f s, truth %.3f s\n", p.name.c_str(), p.seconds, want[k]);
    EXPECT_EQ(p.name, names[k]);
    EXPECT_NEAR(p.seconds, want[k], 0.05) << p.name;
    sum += p.seconds;
  }
  EXPECT_NEAR(sum, o.value, 1e-9);  // the phases make up the test's time
  EXPECT_NEAR(o.breakdown->turnDeg, 180, 5);
  EXPECT_NE(o.detail.find("; turn "), std::string::npos) << o.detail;

  // Way-points marked after the first step: no phases, the time still stands.
  a->waypoints_s.front() = truth[1].previousToeOff_s;
  auto late = protocolOutcome("Timed Up and Go", progressOf(*a));
  ASSERT_TRUE(late && late->has_value());
  EXPECT_FALSE((*late)->breakdown);
  // A straight walk has no turn to name.
  auto straight = simulateScenario("walk-100", 7);
  ASSERT_TRUE(straight);
  auto walk = applyCalibration(straight->recording, truthCalibration(straight->model, straight->site.fieldUt));
  ASSERT_TRUE(walk);
  auto b = analyzeFoot(*walk);
  ASSERT_TRUE(b);
  b->waypoints_s = {1.0, b->strides.back().end_s + 1};
  auto noTurn = protocolOutcome("Timed Up and Go", progressOf(*b));
  ASSERT_TRUE(noTurn && noTurn->has_value());
  EXPECT_FALSE((*noTurn)->breakdown);
}

}  // namespace
}  // namespace passo
