#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "estimation/error.h"
#include "estimation/imu_simulator.h"
#include "estimation/motion_script.h"
#include "estimation/recording.h"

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
  Recording recording;  // raw counts, nominal_gain in the header
};

// The scenario names `passo-cli simulate` accepts, with a one-line description each.
std::vector<std::pair<std::string, std::string>> simulationScenarios();

// Deterministic for (name, seed): the sensor unit is drawn from the seed too.
Result<SimulatedSession> simulateScenario(const std::string& name, std::uint64_t seed, double rateHz = 200);

}  // namespace passo
