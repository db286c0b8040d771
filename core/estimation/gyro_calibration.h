#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "estimation/accel_calibration.h"
#include "estimation/calibration.h"
#include "estimation/error.h"
#include "estimation/recording.h"
#include "estimation/sensor_model.h"

namespace passo {

// A labelled Ferraris session (Ferraris et al. 1995; the seed's flips plus "method of controlled
// rotations"): the six static faces, in Face order, and one turn about each axis, in x, y, z order.
struct FerrarisSections {
  std::array<std::vector<Eigen::Vector3d>, 6> staticAcc;
  std::array<std::vector<Eigen::Vector3d>, 6> staticGyr;
  std::array<std::vector<Eigen::Vector3d>, 3> turnAcc;
  std::array<std::vector<Eigen::Vector3d>, 3> turnGyr;
  double sampleRateHz = 0;
};

struct FerrarisCalibration {
  AccelCalibration accel;
  GyroCalibration gyro;
};

// Equation by equation (Ferraris 1995, as the seed and imucal state it): accelerometer from the faces;
// gyro bias = mean over every static sample; g-sensitivity K_ga = (U_g+ - U_g-)/2g; gyro K R = W / angle,
// with W the integrated bias- and g-corrected rate of each turn (sum / sample rate).
FerrarisCalibration ferrarisCalibration(const FerrarisSections& sections, double gravity, double turnAngleRad);

struct TurnReport {
  Segment segment;
  double start_s = 0;
  int axis = -1;           // 0, 1, 2
  double expectedDeg = 0;  // the known turn, signed
  double measuredDeg = 0;  // integrated with the final calibration
};

struct GyroCalibrationResult {
  GyroCalibration calibration;
  ScaleAndMisalignment split;
  std::vector<TurnReport> turns;
  double restS = 0;                    // still time the bias came from
  double biasDriftRadps = 0;           // bias change from the first to the last static pose
  std::optional<double> alignmentDeg;  // the rotation found between gyro and accelerometer axes
  std::size_t flips = 0;               // motions between still poses that turned gravity (gyro_flips.h)
  std::vector<std::string> warnings;
};

struct GyroCalibrationSettings {
  double turnDeg = 360;  // the known angle of a controlled turn (its sign comes from the data)
  double warmupWarningRadps = 0.2 * 3.14159265358979 / 180;  // bias drift that suggests warm-up
  double minRestS = 2;
  // With `accel`, use the flips between the still poses: after turns, to turn the gyro's axes onto the
  // accelerometer's; without, for the whole gain (see calibrateGyroscope).
  bool alignToAccelerometer = true;
  StaticSegmentSettings segments;
};

// From a rest session: the bias (and its drift across the rest). From a session with a full turn about
// each axis between still poses: the gain and misalignment too ("rotations"); with the six faces also
// g-sensitivity. `accel` (when known) removes g-sensitivity with calibrated specific force, and:
// - after turns, aligns the gyro with the accelerometer by the flips between the poses (gyro_flips.h): the
//   navigation needs the two in one frame, and each calibration alone fixes its own (the accelerometer's
//   by the upper-triangular convention, the turns' by the axes they are made about), a degree or so apart
//   in a real unit;
// - without turns, takes the whole gain from six flips or more ("flips": a free-hand or six-position
//   session of the accelerometer, Tedaldi et al. 2014), which interfaces.md asks of a flip session.
// Either only when every flip then agrees within kFlipAgreementDeg.
Result<GyroCalibrationResult> calibrateGyroscope(const Recording& session,
                                                 const std::optional<AccelCalibration>& accel = std::nullopt,
                                                 const GyroCalibrationSettings& settings = {});

// A rest calibration's gain from another session's flips (the accelerometer's free-hand or faces-and-edges
// session, as the in-field calibration records it), its bias kept: "flips". An error saying why when that
// session's flips do not fix the gain (gyroGainByFlips).
Result<GyroCalibration> gyroGainFromFlipSession(const Recording& flipSession, const AccelCalibration& accel,
                                                const GyroCalibration& rest,
                                                const GyroCalibrationSettings& settings = {});

}  // namespace passo
