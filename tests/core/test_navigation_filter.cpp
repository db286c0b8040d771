// The zero-velocity-aided filter itself (navigation_filter.h), on simulated walks whose true path is known.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "estimation/calibration.h"
#include "estimation/gait_events.h"
#include "estimation/navigation_filter.h"
#include "estimation/simulation_scenarios.h"
#include "estimation/zero_velocity.h"
#include "simulated_unit.h"

namespace passo {
namespace {

// Every stance cut to `keep_s` about its middle: the brief foot-flat of an equinus gait (a foot that lands on its
// forefoot and barely rests its heel) or of a brisk walk, where the foot stands still for a tenth of a second.
std::vector<bool> briefStances(const std::vector<bool>& stationary, const std::vector<double>& time_s, double keep_s) {
  std::vector<bool> out(stationary.size(), false);
  for (const Stance& s : stancesOf(stationary)) {
    const double middle = 0.5 * (time_s[s.first] + time_s[s.last]);
    for (std::size_t k = s.first; k <= s.last; ++k) out[k] = std::abs(time_s[k] - middle) <= 0.5 * keep_s;
  }
  return out;
}

// The largest error of the height at the stances' middles against the truth, from the first stance on.
double worstStanceHeightError(const NavigationSolution& nav, const SimulatedSession& session,
                              const std::vector<bool>& stationary) {
  const std::vector<Stance> stances = stancesOf(stationary);
  const std::size_t first = stances.front().first;
  double worst = 0;
  for (const Stance& s : stances) {
    const std::size_t k = (s.first + s.last) / 2;
    const double estimated = nav.position_m[k].z() - nav.position_m[first].z();
    const double truth = session.truth[k].position_m.z() - session.truth[first].position_m.z();
    worst = std::max(worst, std::abs(estimated - truth));
  }
  return worst;
}

}  // namespace

// The loading response's window without a vertical update (NavigationSettings::loadingResponseS, 0.1 s) is at
// most half the stance: a foot that stands still for 0.08 s still gets its vertical velocity zeroed, where the
// whole window would leave such stances with no vertical update at all, the vertical velocity left as the swing
// ended (1.6-3.2 mm/s here with seeds 3, 8, 21; 49-52 mm/s with a 0.05 m/s^2 accelerometer drift the
// calibration does not know, against 0.16-0.30 mm/s with the cap).
TEST(NavigationFilter, ABriefFootFlatStillHoldsTheHeight) {
  auto session = simulateScenario("walk-120", 8);
  ASSERT_TRUE(session);
  auto si = applyCalibration(session->recording, test::calibrateUnit(8));
  ASSERT_TRUE(si);
  ASSERT_EQ(session->truth.size(), si->size());
  const std::vector<bool> stationary = detectZeroVelocity(*si);

  auto whole = navigate(*si, stationary);
  ASSERT_TRUE(whole) << whole.error().describe();
  const double wholeError = worstStanceHeightError(*whole, *session, stationary);

  const std::vector<bool> brief = briefStances(stationary, si->time_s, 0.08);
  auto cut = navigate(*si, brief);
  ASSERT_TRUE(cut) << cut.error().describe();
  const double briefError = worstStanceHeightError(*cut, *session, brief);
  double worstVerticalSpeed = 0;  // at the end of each brief stance
  for (const Stance& st : stancesOf(brief))
    worstVerticalSpeed = std::max(worstVerticalSpeed, std::abs(cut->velocity_mps[st.last].z()));

  std::cout << "[ figures ] walk-120's worst stance height error: " << 1000 * wholeError << " mm with its stances, "
            << 1000 * briefError << " mm with 0.08 s of each, whose vertical velocity ends within "
            << 1000 * worstVerticalSpeed << " mm/s\n";
  // 0.10 mm/s (3.2 mm/s with the whole window in each brief stance). The heights: 12 and 7 mm (8.8 mm with the
  // whole window: over 20 strides an accurate sensor hardly drifts in height either way). They were 52 and
  // 81 mm while the simulator's samples aliased the heel strikes' ringing (walk_simulator.cpp): the walk
  // climbed 2.6 mm a stride.
  EXPECT_LT(worstVerticalSpeed, 0.0005);
  EXPECT_LT(wholeError, 0.02);
  EXPECT_LT(briefError, 0.012);
}

}  // namespace passo
