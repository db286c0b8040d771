#include "estimation/simulation_scenarios.h"

#include <cmath>
#include <numbers>
#include <optional>

#include "estimation/calibration_sessions.h"
#include "estimation/leg_simulator.h"

namespace passo {

namespace {

// A foot sensor strapped on the instep: turned 90 degrees on the foot and tilted 15 degrees (a sensor
// is never mounted square; the analysis finds the foot frame itself).
Eigen::Quaterniond instepMounting() {
  return Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(-15 * std::numbers::pi / 180, Eigen::Vector3d::UnitY()));
}

StrideSpec stride(double length, double duration) {
  StrideSpec s;
  s.length_m = length;
  s.duration_s = duration;
  return s;
}

}  // namespace

WalkSpec straightWalkSpec(double cadence, int strides) {
  WalkSpec spec;
  spec.sensorToFoot = instepMounting();
  // The seed's cadence counts steps per minute (walk_simulator.h): a stride takes 120 / cadence seconds.
  for (int i = 0; i < strides; ++i) spec.strides.push_back(stride(seedStrideLengthM(cadence), 120.0 / cadence));
  return spec;
}

namespace {

// A patient's walk: a flat landing, a weak push-off, little clearance, strides varying about 7 % in length
// and 4 % in time from one to the next.
WalkSpec patientWalkSpec(int strides, double length_m, double duration_s, double clearance_m) {
  WalkSpec spec;
  spec.sensorToFoot = instepMounting();
  spec.heelStrikePitchDeg = 5;  // a flat landing
  spec.toeOffPitchDeg = -25;    // a weak push-off
  for (int i = 0; i < strides; ++i) {
    StrideSpec s = stride(length_m * (1 + 0.1 * std::sin(1.7 * i)), duration_s * (1 + 0.06 * std::cos(2.3 * i)));
    s.clearance_m = clearance_m;
    spec.strides.push_back(s);
  }
  return spec;
}

}  // namespace

WalkSpec slowWalkSpec(int strides) {
  return patientWalkSpec(strides, 0.6, 1.7, 0.015);
}

WalkSpec frailWalkSpec(int strides) {
  return patientWalkSpec(strides, 0.4, 2.0, 0.01);
}

WalkSpec inclineWalkSpec(double speedKmh, double inclinePct, int strides) {
  WalkSpec spec;
  spec.sensorToFoot = instepMounting();
  const double length = 0.14 * speedKmh + 0.69;  // the seed: L_m = 0.14 V_m + 0.69
  for (int i = 0; i < strides; ++i) {
    StrideSpec s = stride(length, length / (speedKmh / 3.6));
    s.slopePct = inclinePct;
    s.rise_m = length * inclinePct / 100;
    spec.strides.push_back(s);
  }
  return spec;
}

WalkSpec treadmillWalkSpec(double beltKmh, double inclinePct, int strides) {
  WalkSpec spec;
  spec.sensorToFoot = instepMounting();
  const double along = 0.13 * beltKmh + 0.75;  // the seed: L_m = 0.13 V_t + 0.75
  const double grade = std::atan(inclinePct / 100);
  for (int i = 0; i < strides; ++i) {
    StrideSpec s = stride(along * std::cos(grade), along / (beltKmh / 3.6));
    s.slopePct = inclinePct;
    s.rise_m = along * std::sin(grade);
    spec.strides.push_back(s);
  }
  return spec;
}

WalkSpec loopWalkSpec(int laps) {
  WalkSpec spec;
  spec.sensorToFoot = instepMounting();
  const double length = 1.25;
  for (int lap = 0; lap < laps; ++lap) {
    for (int side = 0; side < 4; ++side) {
      const int straight = side % 2 == 0 ? 6 : 2;  // 10 m and 4 m sides, the turns' strides included
      for (int i = 0; i < straight; ++i) spec.strides.push_back(stride(length, 1.1));
      for (int i = 0; i < 3; ++i) {
        StrideSpec s = stride(0.8, 1.2);  // shorter, slower strides through a turn
        s.turnDeg = 30;
        spec.strides.push_back(s);
      }
    }
  }
  return spec;
}

WalkSpec timedUpAndGoSpec() {
  WalkSpec spec;
  spec.sensorToFoot = instepMounting();
  spec.standStill_s = 4;  // seated before "go" and after sitting down again
  auto straight = [&](std::initializer_list<double> lengths) {
    for (double length : lengths) spec.strides.push_back(stride(length, 1.15));
  };
  auto turn = [&](int strides, double totalDeg) {
    for (int i = 0; i < strides; ++i) {
      StrideSpec s = stride(0.45, 1.3);  // short, slow strides through a turn on the spot
      s.turnDeg = totalDeg / strides;
      spec.strides.push_back(s);
    }
  };
  straight({0.8, 1.1, 1.1});  // gait initiation, then 3 m out to the line
  turn(3, 180);
  straight({1.1, 1.1, 0.8});  // back to the chair
  turn(2, 180);               // turning to sit down
  return spec;
}

WalkSpec stairsWalkSpec(int steps) {
  WalkSpec spec;
  spec.sensorToFoot = instepMounting();
  spec.heelStrikePitchDeg = 5;  // on stairs the forefoot lands first: little heel rocker
  for (int i = 0; i < steps / 2; ++i) {
    StrideSpec s = stride(2 * 0.28, 1.3);
    s.rise_m = 2 * 0.17;
    s.clearance_m = 0.12;
    spec.strides.push_back(s);
  }
  return spec;
}

WalkSpec outdoorWalkSpec() {
  WalkSpec spec;
  spec.sensorToFoot = instepMounting();
  const double length = 1.33;
  const double grade = 40.0 / 340.0 * 100;  // 40 m up over 340 m, then down again
  for (int i = 0; i < 512; ++i) {
    StrideSpec s = stride(length, 1.09);
    const bool climbing = i < 256;
    const bool hairpin = i >= 250 && i < 262;  // the turn back at the top, 180 degrees
    s.slopePct = hairpin ? 0 : (climbing ? grade : -grade);
    s.rise_m = length * s.slopePct / 100;
    if (hairpin) s.turnDeg = 15;
    if (!hairpin && i % 40 == 20) s.turnDeg = i < 256 ? 10 : -10;  // gentle bends
    spec.strides.push_back(s);
  }
  return spec;
}

std::vector<std::pair<std::string, std::string>> simulationScenarios() {
  return {
      {"six-position", "the six accelerometer flips, placed by hand (3 degrees off each face)"},
      {"faces-and-edges", "the six faces, then six edges (the Calibration page: accelerometer and gyro gain)"},
      {"ferraris", "the six flips plus a full turn about each axis (accelerometer and gyro)"},
      {"free-hand", "18 static poses in random orientations (accelerometer, no jig)"},
      {"gyro-rest", "30 s lying still (gyro bias)"},
      {"mag-rotation", "60 s of free rotation through every orientation (magnetometer)"},
      {"check-poses", "12 static poses to check a calibration against"},
      {"walk-90", "20 strides on the level at the seed's cadence 90 (1.16 m, 1.33 s)"},
      {"walk-100", "20 strides at cadence 100 (1.27 m, 1.20 s)"},
      {"walk-110", "20 strides at cadence 110 (1.33 m, 1.09 s)"},
      {"walk-120", "20 strides at cadence 120 (1.38 m, 1.00 s)"},
      {"walk-slow",
       "20 slow, shuffling strides (0.6 m, 1.7 s, 0.35 m/s; a flat landing, a weak push-off, 1.5 cm clearance)"},
      {"walk-frail", "20 frail strides (0.4 m, 2.0 s, 0.2 m/s; a flat landing, a weak push-off, 1 cm clearance)"},
      {"treadmill", "40 strides on a belt at 4 km/h up a 5 % grade (the belt's frame)"},
      {"loop", "a 10 m x 4 m rectangle walked twice, with turns"},
      {"stairs", "up 16 steps of 17 cm"},
      {"tug", "a Timed Up and Go: 3 m out, a 180 degree turn, back, and a turn to sit (one foot's strides)"},
      {"outdoor", "the seed's outdoor trial: 680 m, 40 m up and down, magnetic disturbances"},
      {"left-walk-100",
       "walk-100 on the left foot, landing half a stride after walk-100's right foot (both feet "
       "of one walk: double support, step time); also 90, 110, 120"},
      {"shank-walk-100", "walk-100 seen by a sensor on the right shank (thigh and shank 0.45 m); also 90, 110, 120"},
      {"thigh-walk-100", "walk-100 seen by a sensor on the right thigh; also 90, 110, 120"},
  };
}

Result<SimulatedSession> simulateWalkSession(const std::string& name, const WalkSpec& spec, std::uint64_t seed,
                                             double rateHz, bool disturbances) {
  SimulatedSession s;
  s.scenario = name;
  s.seed = seed;
  s.sampleRateHz = rateHz;
  s.model = randomImuModel(seed);
  WalkTruth walk = simulateWalk(spec, rateHz, s.site.gravityMps2);
  if (disturbances) {
    // Ferrous objects beside the path (a parked car, a lamp post): 30 uT within about 1.5 m.
    for (std::size_t k = 40; k < walk.strides.size(); k += 100) {
      MagneticDisturbance d;
      d.position_m = walk.strides[k].endPosition_m + Eigen::Vector3d(0, 0.8, 0);
      d.field_uT = Eigen::Vector3d(20, -15, 15);
      d.radius_m = 1.5;
      s.site.disturbances.push_back(d);
    }
  }
  s.truth = std::move(walk.motion);
  s.strides = std::move(walk.strides);
  s.distance_m = walk.distance_m;
  s.recording = simulateImu(s.truth, s.model, s.site, seed + 1);
  s.recording.headerSampleRateHz = rateHz;
  s.recording.placement = "foot_right";
  s.recording.metadata.emplace_back("device", "passo-sim-unit-" + std::to_string(seed));
  s.recording.metadata.emplace_back("scenario", name);
  return s;
}

namespace {
// The seed's cadence a scenario's name ends in ("shank-walk-110": 110), if it is one of its four.
std::optional<double> seedCadenceOf(const std::string& name) {
  const std::string cadence = name.substr(name.rfind('-') + 1);
  if (cadence != "90" && cadence != "100" && cadence != "110" && cadence != "120") return std::nullopt;
  return std::stod(cadence);
}
}  // namespace

Result<SimulatedSession> simulateLeftFootSession(const std::string& name, std::uint64_t seed, double rateHz) {
  const auto cadence = seedCadenceOf(name);
  if (!cadence) return fail("unknown scenario '" + name + "' (left-walk-90/100/110/120)");
  // The feet alternate: the left lands half a stride after the right, on the same clock. The simulated
  // walk is straight and level, so the left foot's motion is the right's, later (the stance still at the
  // end is as much longer).
  WalkSpec spec = straightWalkSpec(*cadence, 20);
  spec.standStill_s += spec.strides.front().duration_s / 2;
  auto s = simulateWalkSession(name, spec, seed, rateHz);
  if (s) s->recording.placement = "foot_left";
  return s;
}

Result<SimulatedSession> simulateLegSession(const std::string& name, std::uint64_t seed, double rateHz) {
  // "shank-walk-110": the leg of walk-110 (the seed's cadences 90, 100, 110, 120).
  const auto cadence = seedCadenceOf(name);
  if (!cadence) return fail("unknown scenario '" + name + "' (shank-walk-90/100/110/120, thigh-walk-...)");
  const WalkSpec spec = straightWalkSpec(*cadence, 20);
  auto s = simulateWalkSession(name, spec, seed, rateHz);
  if (!s) return s;
  const WalkTruth foot{s->truth, s->strides, s->distance_m};
  const LegMotion leg = simulateLeg(spec, foot, LegSpec{}, rateHz, s->site.gravityMps2);
  const bool shank = name.starts_with("shank");
  s->truth = shank ? leg.shank : leg.thigh;
  s->recording = simulateImu(s->truth, s->model, s->site, seed + 1);
  s->recording.headerSampleRateHz = rateHz;
  s->recording.placement = shank ? "shank_right" : "thigh_right";
  s->recording.metadata.emplace_back("device", "passo-sim-unit-" + std::to_string(seed));
  s->recording.metadata.emplace_back("scenario", name);
  s->recording.metadata.emplace_back("leg_length_m", std::to_string(leg.hipHeight_m));
  return s;
}

Result<SimulatedSession> simulateScenario(const std::string& name, std::uint64_t seed, double rateHz) {
  std::optional<WalkSpec> walk;
  if (name == "walk-90" || name == "walk-100" || name == "walk-110" || name == "walk-120") {
    walk = straightWalkSpec(std::stod(name.substr(5)), 20);
  } else if (name == "walk-slow") {
    walk = slowWalkSpec(20);
  } else if (name == "walk-frail") {
    walk = frailWalkSpec(20);
  } else if (name == "treadmill") {
    walk = treadmillWalkSpec(4, 5, 40);
  } else if (name == "loop") {
    walk = loopWalkSpec(2);
  } else if (name == "stairs") {
    walk = stairsWalkSpec(16);
  } else if (name == "tug") {
    walk = timedUpAndGoSpec();
  } else if (name == "outdoor") {
    walk = outdoorWalkSpec();
  }
  if (walk) return simulateWalkSession(name, *walk, seed, rateHz, name == "outdoor");
  if (name.starts_with("left-walk-")) return simulateLeftFootSession(name, seed, rateHz);
  if (name.starts_with("shank-walk-") || name.starts_with("thigh-walk-")) return simulateLegSession(name, seed, rateHz);

  MotionScript script;
  if (name == "six-position") {
    script = sixPositionScript(seed, false);
  } else if (name == "faces-and-edges") {
    script = facesAndEdgesScript(seed);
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
