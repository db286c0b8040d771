#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "estimation/error.h"
#include "estimation/imu_simulator.h"
#include "estimation/motion_script.h"
#include "estimation/recording.h"
#include "estimation/walk_simulator.h"

namespace passo {

// A synthetic session with its ground truth: the raw recording a sensor unit would produce, the true
// motion, and the unit's true error model (so the ideal calibration is known).
struct SimulatedSession {
  std::string scenario;
  std::uint64_t seed = 0;
  double sampleRateHz = 0;
  ImuModel model;
  SiteField site;
  std::vector<MotionSample> truth;
  std::vector<StrideTruth> strides;  // walking scenarios only
  double distance_m = 0;             // walking scenarios only
  Recording recording;               // raw counts, nominal_gain in the header
};

// Walking scenarios, as specifications (tests build variants of them).
// Level walking at one of the seed's cadences (steps per minute, as its table counts them).
WalkSpec straightWalkSpec(double cadence, int strides);

// A patient's slow, shuffling walk (0.35 m/s): short strides varying from one to the next, a flat landing,
// a weak push-off, little clearance. Below the seed's cadences, where the foot's rockers turn slowly.
WalkSpec slowWalkSpec(int strides);
// Slower still, a frail patient's (0.2 m/s): 0.4 m strides in 2 s, 1 cm clearance.
WalkSpec frailWalkSpec(int strides);

// Constant speed up or down a constant grade; stride length from the seed's treadmill regression
// (L = 0.14 V + 0.69, V in km/h).
WalkSpec inclineWalkSpec(double speedKmh, double inclinePct, int strides);
// A treadmill at `beltKmh` and `inclinePct` grade, in the belt's frame (where the foot stands still in
// stance): strides along the belt from the seed's treadmill regression (L = 0.13 V_t + 0.75, V_t in km/h),
// at the belt's speed.
WalkSpec treadmillWalkSpec(double beltKmh, double inclinePct, int strides);
// A closed rectangular loop (10 m x 4 m) walked `laps` times, with 90-degree turns over three strides.
WalkSpec loopWalkSpec(int laps);
// Up a staircase: `steps` steps of 0.17 m rise and 0.28 m going, two steps a stride.
WalkSpec stairsWalkSpec(int steps);
// A Timed Up and Go (Podsiadlo and Richardson 1991): seated, 3 m out, a 180 degree turn, 3 m back, a turn
// to sit down, seated.
WalkSpec timedUpAndGoSpec();
// The seed's outdoor trial: about 680 m with 40 m of climb and descent and gentle turns.
WalkSpec outdoorWalkSpec();

// The scenario names `passo-cli simulate` accepts, with a one-line description each.
std::vector<std::pair<std::string, std::string>> simulationScenarios();

// A walk of a foot-mounted sensor (right foot) through its unit's error models; `disturbances` adds
// ferrous objects beside the path.
Result<SimulatedSession> simulateWalkSession(const std::string& name, const WalkSpec& spec, std::uint64_t seed,
                                             double rateHz = 200, bool disturbances = false);

// walk-100 (or 90, 110, 120: "left-walk-110") on the left foot, landing half a stride after the right
// foot's walk of the same cadence: the two feet of one walk when both start together.
Result<SimulatedSession> simulateLeftFootSession(const std::string& name, std::uint64_t seed, double rateHz = 200);

// walk-100 seen by a sensor on the right shank or thigh of the simulated leg (leg_simulator.h); the truth
// is the foot's strides, the motion the segment's; `leg_length_m` in the metadata is the hip's height.
Result<SimulatedSession> simulateLegSession(const std::string& name, std::uint64_t seed, double rateHz = 200);

// Deterministic for (name, seed): the sensor unit is drawn from the seed too.
Result<SimulatedSession> simulateScenario(const std::string& name, std::uint64_t seed, double rateHz = 200);

}  // namespace passo
