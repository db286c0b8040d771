#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "estimation/calibration.h"
#include "estimation/error.h"
#include "estimation/recording.h"
#include "estimation/sensor_model.h"
#include "estimation/static_segments.h"

namespace passo {

// The six faces of a flip session, in the seed's order: each sensitive axis along and against gravity
// (x_p means the accelerometer's x reads +1 g).
enum class Face { XPlus, XMinus, YPlus, YMinus, ZPlus, ZMinus };
const char* faceName(Face face);  // "+x", "-x", ...

// One static pose found in a session, and how good it was.
struct PoseReport {
  Segment segment;
  double start_s = 0;
  double duration_s = 0;
  Eigen::Vector3d meanRaw = Eigen::Vector3d::Zero();
  double stillness = 0;     // RMS spread of the raw accelerometer over the pose, counts
  int face = -1;            // a Face, or -1 when the pose is not near an axis
  double offAxisDeg = 0;    // angle between the measured gravity and the face's axis
  double residualMps2 = 0;  // |f| - g with the final calibration
};

struct AccelCalibrationResult {
  AccelCalibration calibration;
  ScaleAndMisalignment split;
  std::vector<PoseReport> poses;
  std::vector<std::string> warnings;
};

struct AccelCalibrationSettings {
  double gravityMps2 = 9.81;  // the seed's and imucal's g
  double maxOffAxisDeg = 25;  // a pose further from every axis makes the session free-hand
  int minFreeHandPoses = 9;   // free-hand needs at least this many poses in general orientations
  StaticSegmentSettings segments;
};

// The seed's flip method (Sabatini, "Accelerometer calibration - 2"; Ferraris et al. 1995):
// U_S = U_1 + U_2, b = diag(U_S)/2, K R = U_D/(2g), with U_1, U_2 the face means as columns.
// `faceMeans` in Face order.
AccelCalibration sixPositionCalibration(const std::array<Eigen::Vector3d, 6>& faceMeans, double gravity);

// Refines a calibration on |f_k| = g over static poses (Tedaldi et al. 2014), keeping the start's
// reference frame: the six-position result made exact for poses placed a few degrees off their faces.
AccelCalibration refineOnGravity(const std::vector<Eigen::Vector3d>& poseMeans, const AccelCalibration& start,
                                 double gravity);

// Free-hand multi-position calibration (Frosio et al. 2009; Tedaldi et al. 2014): f = A (u - b) with A
// upper triangular (scale and non-orthogonality, no arbitrary rotation), found by Levenberg-Marquardt
// on |f_k| = g over nine or more static poses in any orientation.
Result<AccelCalibration> freeHandCalibration(const std::vector<Eigen::Vector3d>& poseMeans, double gravity);

// Finds the poses of a session and calibrates: six-position when the poses cover the six faces, free-hand
// otherwise. Errors say what is missing and where the search looked.
Result<AccelCalibrationResult> calibrateAccelerometer(const Recording& session,
                                                      const AccelCalibrationSettings& settings = {});

}  // namespace passo
