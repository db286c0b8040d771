#include "estimation/simulation_scenarios.h"

#include "estimation/calibration_sessions.h"

namespace passo {

std::vector<std::pair<std::string, std::string>> simulationScenarios() {
  return {
      {"six-position", "the six accelerometer flips, placed by hand (3 degrees off each face)"},
      {"ferraris", "the six flips plus a full turn about each axis (accelerometer and gyro)"},
      {"free-hand", "18 static poses in random orientations (accelerometer, no jig)"},
      {"gyro-rest", "30 s lying still (gyro bias)"},
      {"mag-rotation", "60 s of free rotation through every orientation (magnetometer)"},
      {"check-poses", "12 static poses to check a calibration against"},
  };
}

Result<SimulatedSession> simulateScenario(const std::string& name, std::uint64_t seed, double rateHz) {
  MotionScript script;
  if (name == "six-position") {
    script = sixPositionScript(seed, false);
  } else if (name == "ferraris") {
    script = sixPositionScript(seed, true);
  } else if (name == "free-hand") {
    script = freeHandScript(seed, 18);
  } else if (name == "gyro-rest") {
    script = restScript(30);
  } else if (name == "mag-rotation") {
    script = magRotationScript(seed, 60);
  } else if (name == "check-poses") {
    script = checkPosesScript(seed, 12);
  } else {
    std::string known;
    for (const auto& [n, d] : simulationScenarios()) known += (known.empty() ? "" : ", ") + n;
    return fail("unknown scenario '" + name + "' (known: " + known + ")");
  }
  SimulatedSession s;
  s.scenario = name;
  s.seed = seed;
  s.sampleRateHz = rateHz;
  s.model = randomImuModel(seed);
  s.truth = script.sample(rateHz, s.site.gravityMps2);
  s.recording = simulateImu(s.truth, s.model, s.site, seed + 1);
  s.recording.headerSampleRateHz = rateHz;
  s.recording.metadata.emplace_back("device", "passo-sim-unit-" + std::to_string(seed));
  s.recording.metadata.emplace_back("scenario", name);
  return s;
}

}  // namespace passo
