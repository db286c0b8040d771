#include "estimation/gyro_calibration.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "estimation/gyro_flips.h"

namespace passo {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

Eigen::Vector3d mean(const std::vector<Eigen::Vector3d>& v) {
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& x : v) s += x;
  return s / static_cast<double>(std::max<std::size_t>(1, v.size()));
}

// Ferraris eq. 15: the integrated rates of the turns, W = (K R) E, solved for K R (E: the known turns).
Eigen::Matrix3d gainFromTurns(const Eigen::Matrix3d& integrated, const Eigen::Matrix3d& expected) {
  return integrated * expected.inverse();
}

}  // namespace

FerrarisCalibration ferrarisCalibration(const FerrarisSections& s, double gravity, double turnAngleRad) {
  FerrarisCalibration out;
  std::array<Eigen::Vector3d, 6> faceAcc;
  for (std::size_t f = 0; f < 6; ++f) faceAcc[f] = mean(s.staticAcc[f]);
  out.accel = sixPositionCalibration(faceAcc, gravity);

  // Gyro bias: every static sample counts (the seed: "bias offset is determined when the gyro is steady,
  // irrespective of the orientation").
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t count = 0;
  for (const auto& pose : s.staticGyr) {
    for (const Eigen::Vector3d& x : pose) sum += x;
    count += pose.size();
  }
  GyroCalibration& gyro = out.gyro;
  gyro.bias = sum / static_cast<double>(count);

  // g-sensitivity (Ferraris eq. 9): each axis's rate with gravity along and against it.
  Eigen::Matrix3d gPlus;
  Eigen::Matrix3d gMinus;
  for (int axis = 0; axis < 3; ++axis) {
    gPlus.col(axis) = mean(s.staticGyr[static_cast<std::size_t>(2 * axis)]);
    gMinus.col(axis) = mean(s.staticGyr[static_cast<std::size_t>(2 * axis + 1)]);
  }
  gyro.gSensitivity = Eigen::Matrix3d((gPlus - gMinus) / (2 * gravity));

  // Integrated corrected rate of each turn (Ferraris eq. 13-14), then K R = W / angle (eq. 12, 15).
  Eigen::Matrix3d integrated;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    Eigen::Vector3d w = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < s.turnGyr[axis].size(); ++i) {
      const Eigen::Vector3d acc = applyAccel(out.accel, s.turnAcc[axis][i]);
      w += s.turnGyr[axis][i] - *gyro.gSensitivity * acc - gyro.bias;
    }
    integrated.col(static_cast<Eigen::Index>(axis)) = w / s.sampleRateHz;
  }
  gyro.gain = gainFromTurns(integrated, Eigen::Matrix3d::Identity() * turnAngleRad);
  gyro.method = "ferraris";
  return out;
}

Result<GyroCalibrationResult> calibrateGyroscope(const Recording& session, const std::optional<AccelCalibration>& accel,
                                                 const GyroCalibrationSettings& settings) {
  const std::vector<Segment> poses = findStaticSegments(session, settings.segments);
  const double rate = session.sampleRateHz();
  GyroCalibrationResult result;
  double still = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t count = 0;
  for (const Segment& p : poses) {
    for (std::size_t i = p.begin; i < p.end; ++i) sum += session.gyr[i];
    count += p.size();
    still += static_cast<double>(p.size()) / rate;
  }
  if (still < settings.minRestS) {
    std::ostringstream why;
    why << "the gyro was never still long enough: " << still << " s of rest found in " << session.durationS()
        << " s, at least " << settings.minRestS << " s needed";
    return fail(why.str());
  }
  GyroCalibration& cal = result.calibration;
  cal.bias = sum / static_cast<double>(count);
  cal.method = "rest";
  result.restS = still;

  // Nominal gain for the drift figure and the turn search in raw counts.
  const double nominal = session.gyrUnit == Unit::Raw && session.nominalGain.gyr ? *session.nominalGain.gyr
                         : siFactor(session.gyrUnit)                             ? 1.0 / *siFactor(session.gyrUnit)
                                                                                 : 1.0;
  const Eigen::Vector3d first = segmentMean(session.gyr, poses.front());
  const Eigen::Vector3d last = segmentMean(session.gyr, poses.back());
  result.biasDriftRadps = (last - first).norm() / nominal;
  if (poses.size() > 1 && result.biasDriftRadps > settings.warmupWarningRadps) {
    std::ostringstream w;
    w << "the gyro bias changed by " << result.biasDriftRadps * kDeg
      << " deg/s during the session: let the sensor warm up and calibrate again";
    result.warnings.push_back(w.str());
  }

  // g-sensitivity when the session holds the six faces (Ferraris eq. 9): the rate change between each
  // axis along and against gravity.
  std::array<int, 6> faces{-1, -1, -1, -1, -1, -1};
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const Eigen::Vector3d g = segmentMean(session.acc, poses[k]);
    Eigen::Index axis = 0;
    g.cwiseAbs().maxCoeff(&axis);
    if (std::abs(g[axis]) < std::cos(25.0 / kDeg) * g.norm()) continue;
    auto& slot = faces[static_cast<std::size_t>(2 * axis + (g[axis] < 0 ? 1 : 0))];
    if (slot < 0 || poses[k].size() > poses[static_cast<std::size_t>(slot)].size()) slot = static_cast<int>(k);
  }
  if (accel && std::all_of(faces.begin(), faces.end(), [](int f) { return f >= 0; })) {
    Eigen::Matrix3d sensitivity;
    for (int axis = 0; axis < 3; ++axis) {
      const Segment& plus = poses[static_cast<std::size_t>(faces[static_cast<std::size_t>(2 * axis)])];
      const Segment& minus = poses[static_cast<std::size_t>(faces[static_cast<std::size_t>(2 * axis + 1)])];
      const double span = (applyAccel(*accel, segmentMean(session.acc, plus)) -
                           applyAccel(*accel, segmentMean(session.acc, minus)))[axis];
      sensitivity.col(axis) = (segmentMean(session.gyr, plus) - segmentMean(session.gyr, minus)) / span;
    }
    cal.gSensitivity = sensitivity;
  }

  // Controlled turns: motion between two still poses with the same gravity direction, about one axis.
  std::vector<Eigen::Vector3d> integrated;
  std::vector<Eigen::Vector3d> expected;
  for (std::size_t k = 0; k + 1 < poses.size(); ++k) {
    const Segment motion{poses[k].end, poses[k + 1].begin};
    const Eigen::Vector3d before = segmentMean(session.acc, poses[k]).normalized();
    const Eigen::Vector3d after = segmentMean(session.acc, poses[k + 1]).normalized();
    if (before.dot(after) < std::cos(10.0 / kDeg)) continue;  // a flip, not a turn
    Eigen::Vector3d w = Eigen::Vector3d::Zero();
    for (std::size_t i = motion.begin; i < motion.end; ++i) {
      Eigen::Vector3d corrected = session.gyr[i] - cal.bias;
      if (accel && cal.gSensitivity) corrected -= *cal.gSensitivity * applyAccel(*accel, session.acc[i]);
      w += corrected;
    }
    w /= rate;
    Eigen::Index axis = 0;
    w.cwiseAbs().maxCoeff(&axis);
    const double turnRad = std::abs(w[axis]) / nominal;
    if (std::abs(w[axis]) < 0.95 * w.norm() || turnRad < 0.5 * settings.turnDeg / kDeg) continue;
    TurnReport turn;
    turn.segment = motion;
    turn.start_s = session.time_s[motion.begin] - session.time_s.front();
    turn.axis = static_cast<int>(axis);
    turn.expectedDeg = std::copysign(settings.turnDeg, w[axis]);
    result.turns.push_back(turn);
    integrated.push_back(w);
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    e[axis] = turn.expectedDeg / kDeg;
    expected.push_back(e);
  }
  bool axes[3] = {false, false, false};
  for (const TurnReport& t : result.turns) axes[t.axis] = true;
  if (axes[0] && axes[1] && axes[2]) {
    // W = G E over all turns, least squares: G = W E^T (E E^T)^-1.
    Eigen::Matrix3Xd wm(3, static_cast<Eigen::Index>(integrated.size()));
    Eigen::Matrix3Xd em(3, static_cast<Eigen::Index>(expected.size()));
    for (std::size_t i = 0; i < integrated.size(); ++i) {
      wm.col(static_cast<Eigen::Index>(i)) = integrated[i];
      em.col(static_cast<Eigen::Index>(i)) = expected[i];
    }
    cal.gain = wm * em.transpose() * (em * em.transpose()).inverse();
    cal.method = "rotations";
    for (std::size_t i = 0; i < result.turns.size(); ++i) {
      result.turns[i].measuredDeg = (cal.gain.lu().solve(integrated[i]))[result.turns[i].axis] * kDeg;
    }
  } else {
    cal.gain = Eigen::Matrix3d::Identity() * nominal;
  }
  if (accel && settings.alignToAccelerometer) {
    const std::vector<GyroFlip> flips = gyroFlips(session, poses, *accel, cal);
    result.flips = flips.size();
    if (cal.method == "rotations") {
      if (auto q = gyroAlignmentByFlips(flips, cal.gain)) {
        cal.gain = cal.gain * q->transpose();  // rates q G^-1 c = (G q^T)^-1 c
        result.alignmentDeg = Eigen::AngleAxisd(*q).angle() * kDeg;
        for (std::size_t i = 0; i < result.turns.size(); ++i) {
          result.turns[i].measuredDeg = (cal.gain.lu().solve(integrated[i]))[result.turns[i].axis] * kDeg;
        }
      }
    } else if (auto gain = gyroGainByFlips(flips, cal.gain)) {
      cal.gain = *gain;
      cal.method = "flips";
    }
  }
  if (cal.method == "rest" && !result.turns.empty()) {
    result.warnings.push_back("turns were found about some axes only: gain left at the nominal value");
  }
  result.split = splitGain(cal.gain);
  return result;
}

Result<GyroCalibration> gyroGainFromFlipSession(const Recording& flipSession, const AccelCalibration& accel,
                                                const GyroCalibration& rest, const GyroCalibrationSettings& settings) {
  const std::vector<Segment> poses = findStaticSegments(flipSession, settings.segments);
  auto gain = gyroGainByFlips(gyroFlips(flipSession, poses, accel, rest), rest.gain);
  if (!gain) return tl::unexpected(gain.error());
  GyroCalibration cal = rest;
  cal.gain = *gain;
  cal.method = "flips";
  return cal;
}

}  // namespace passo
