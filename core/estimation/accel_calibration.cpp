#include "estimation/accel_calibration.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/QR>

namespace passo {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

double rms(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return v.empty() ? 0.0 : std::sqrt(s / static_cast<double>(v.size()));
}

// Which face a mean raw accelerometer vector is nearest to, and how far off (the largest component
// gives the axis and its sign the direction).
std::pair<int, double> nearestFace(const Eigen::Vector3d& mean) {
  Eigen::Index axis = 0;
  mean.cwiseAbs().maxCoeff(&axis);
  const int face = static_cast<int>(2 * axis + (mean[axis] < 0 ? 1 : 0));
  const double offAxis = std::acos(std::clamp(std::abs(mean[axis]) / mean.norm(), 0.0, 1.0)) * kDeg;
  return {face, offAxis};
}

// Levenberg-Marquardt on r_k = |A (u_k - b)| - g; parameters: A's six upper-triangular entries (scale
// and non-orthogonality; an upper-triangular A fixes the frame's free rotation), then b.
AccelCalibration levenbergMarquardt(const std::vector<Eigen::Vector3d>& u, double g, Eigen::Matrix3d a,
                                    Eigen::Vector3d b) {
  using Vector9 = Eigen::Matrix<double, 9, 1>;
  using Matrix9 = Eigen::Matrix<double, 9, 9>;
  constexpr std::array<std::pair<int, int>, 6> kEntries{{{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}}};
  auto cost = [&](const Eigen::Matrix3d& aa, const Eigen::Vector3d& bb) {
    double c = 0;
    for (const Eigen::Vector3d& x : u) c += std::pow((aa * (x - bb)).norm() - g, 2);
    return c;
  };
  double lambda = 1e-3;
  double current = cost(a, b);
  for (int iteration = 0; iteration < 200; ++iteration) {
    Matrix9 jtj = Matrix9::Zero();
    Vector9 jtr = Vector9::Zero();
    for (const Eigen::Vector3d& x : u) {
      const Eigen::Vector3d d = x - b;
      const Eigen::Vector3d f = a * d;
      const double norm = f.norm();
      Vector9 j;
      for (std::size_t e = 0; e < kEntries.size(); ++e) {
        j[static_cast<Eigen::Index>(e)] = f[kEntries[e].first] * d[kEntries[e].second] / norm;
      }
      j.tail<3>() = -(a.transpose() * f) / norm;
      jtj += j * j.transpose();
      jtr += j * (norm - g);
    }
    bool improved = false;
    while (lambda < 1e12) {
      Matrix9 damped = jtj;
      damped.diagonal() += lambda * jtj.diagonal().cwiseMax(1e-12);
      const Vector9 step = damped.ldlt().solve(-jtr);
      Eigen::Matrix3d a2 = a;
      for (std::size_t e = 0; e < kEntries.size(); ++e) {
        a2(kEntries[e].first, kEntries[e].second) += step[static_cast<Eigen::Index>(e)];
      }
      const Eigen::Vector3d b2 = b + step.tail<3>();
      const double next = cost(a2, b2);
      if (next < current) {
        const double gain = current - next;
        a = a2;
        b = b2;
        current = next;
        lambda = std::max(lambda / 10, 1e-12);
        improved = gain > 1e-15 * std::max(1.0, current);
        break;
      }
      lambda *= 10;
    }
    if (!improved) break;
  }
  AccelCalibration cal;
  cal.gain = a.inverse();
  cal.bias = b;
  cal.method = "free-hand";
  return cal;
}

std::vector<Eigen::Vector3d> poseMeansOf(const std::vector<PoseReport>& poses) {
  std::vector<Eigen::Vector3d> means;
  for (const PoseReport& p : poses) means.push_back(p.meanRaw);
  return means;
}

// Poses whose gravity directions differ by more than 10 degrees: only those constrain |f| = g.
int distinctDirections(const std::vector<Eigen::Vector3d>& means) {
  std::vector<Eigen::Vector3d> kept;
  for (const Eigen::Vector3d& m : means) {
    const Eigen::Vector3d u = m.normalized();
    const bool seen = std::any_of(kept.begin(), kept.end(),
                                  [&](const Eigen::Vector3d& k) { return k.dot(u) > std::cos(10.0 / kDeg); });
    if (!seen) kept.push_back(u);
  }
  return static_cast<int>(kept.size());
}

}  // namespace

const char* faceName(Face face) {
  switch (face) {
    case Face::XPlus: return "+x";
    case Face::XMinus: return "-x";
    case Face::YPlus: return "+y";
    case Face::YMinus: return "-y";
    case Face::ZPlus: return "+z";
    case Face::ZMinus: return "-z";
  }
  return "?";
}

AccelCalibration sixPositionCalibration(const std::array<Eigen::Vector3d, 6>& faceMeans, double gravity) {
  Eigen::Matrix3d u1;  // columns: x, y, z axis along gravity (reading +g)
  Eigen::Matrix3d u2;  // columns: against gravity
  for (int axis = 0; axis < 3; ++axis) {
    u1.col(axis) = faceMeans[static_cast<std::size_t>(2 * axis)];
    u2.col(axis) = faceMeans[static_cast<std::size_t>(2 * axis + 1)];
  }
  const Eigen::Matrix3d uSum = u1 + u2;   // seed: U_aS
  const Eigen::Matrix3d uDiff = u1 - u2;  // seed: U_aD
  AccelCalibration cal;
  cal.bias = (uSum / 2).diagonal();  // seed: B_a = U_aS / 2; each axis from its own pair
  cal.gain = uDiff / (2 * gravity);  // seed: K_a R_a = U_aD / 2g
  cal.method = "six-position";
  return cal;
}

AccelCalibration refineOnGravity(const std::vector<Eigen::Vector3d>& poseMeans, const AccelCalibration& start,
                                 double gravity) {
  // f = G^-1 (u - b) = Q A (u - b) with A upper triangular (QR of G^-1): refine A and b, keep Q, the
  // rotation of the start's reference frame (the jig's faces), which |f| = g cannot see.
  const Eigen::HouseholderQR<Eigen::Matrix3d> qr(start.gain.inverse());
  Eigen::Matrix3d q = qr.householderQ();
  Eigen::Matrix3d a = qr.matrixQR().triangularView<Eigen::Upper>();
  for (int i = 0; i < 3; ++i) {
    if (a(i, i) < 0) {  // positive scale factors
      a.row(i) *= -1;
      q.col(i) *= -1;
    }
  }
  AccelCalibration refined = levenbergMarquardt(poseMeans, gravity, a, start.bias);
  refined.gain = refined.gain * q.transpose();  // G = (Q A)^-1 = A^-1 Q^T
  refined.method = start.method;
  return refined;
}

Result<AccelCalibration> freeHandCalibration(const std::vector<Eigen::Vector3d>& poseMeans, double gravity) {
  if (poseMeans.size() < 9) {
    return fail("free-hand calibration needs at least 9 static poses, found " + std::to_string(poseMeans.size()));
  }
  // Start: no bias, one isotropic scale that maps the mean raw magnitude onto g.
  double meanNorm = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& u : poseMeans) {
    meanNorm += u.norm();
    centre += u;
  }
  meanNorm /= static_cast<double>(poseMeans.size());
  const Eigen::Matrix3d a0 = Eigen::Matrix3d::Identity() * (gravity / meanNorm);
  AccelCalibration cal = levenbergMarquardt(poseMeans, gravity, a0, Eigen::Vector3d::Zero());
  return cal;
}

Result<AccelCalibrationResult> calibrateAccelerometer(const Recording& session,
                                                      const AccelCalibrationSettings& settings) {
  const std::vector<Segment> segments = findStaticSegments(session, settings.segments);
  AccelCalibrationResult result;
  std::array<int, 6> best{-1, -1, -1, -1, -1, -1};  // the stillest pose of each face
  bool allNearAxes = true;
  for (const Segment& s : segments) {
    PoseReport pose;
    pose.segment = s;
    pose.start_s = session.time_s[s.begin] - session.time_s.front();
    pose.duration_s = session.time_s[s.end - 1] - session.time_s[s.begin];
    pose.meanRaw = segmentMean(session.acc, s);
    double spread = 0;
    for (std::size_t i = s.begin; i < s.end; ++i) spread += (session.acc[i] - pose.meanRaw).squaredNorm();
    pose.stillness = std::sqrt(spread / static_cast<double>(s.size()));
    const auto [face, offAxis] = nearestFace(pose.meanRaw);
    pose.offAxisDeg = offAxis;
    if (offAxis <= settings.maxOffAxisDeg) {
      pose.face = face;
      auto& slot = best[static_cast<std::size_t>(face)];
      if (slot < 0 || pose.stillness < result.poses[static_cast<std::size_t>(slot)].stillness) {
        slot = static_cast<int>(result.poses.size());
      }
    } else {
      allNearAxes = false;
    }
    result.poses.push_back(pose);
  }
  const std::string where = " (looked at " + std::to_string(session.durationS()) + " s, found " +
                            std::to_string(result.poses.size()) + " static poses of at least " +
                            std::to_string(settings.segments.minDurationS) + " s)";
  const bool sixFaces = std::all_of(best.begin(), best.end(), [](int i) { return i >= 0; });

  if (sixFaces && (allNearAxes || distinctDirections(poseMeansOf(result.poses)) < settings.minFreeHandPoses)) {
    std::array<Eigen::Vector3d, 6> means;
    for (std::size_t f = 0; f < 6; ++f) means[f] = result.poses[static_cast<std::size_t>(best[f])].meanRaw;
    result.calibration = sixPositionCalibration(means, settings.gravityMps2);
    // The seed's equations take each face as exactly along gravity; a pose placed by hand is a few
    // degrees off. With enough poses, refine on |f| = g (Tedaldi et al. 2014) from that start.
    const std::vector<Eigen::Vector3d> all = poseMeansOf(result.poses);
    if (distinctDirections(all) >= settings.minFreeHandPoses) {
      result.calibration = refineOnGravity(all, result.calibration, settings.gravityMps2);
      result.calibration.method = "six-position+refined";
    }
  } else if (std::vector<Eigen::Vector3d> means = poseMeansOf(result.poses);
             distinctDirections(means) >= settings.minFreeHandPoses) {
    auto cal = freeHandCalibration(means, settings.gravityMps2);
    if (!cal) return tl::unexpected(cal.error());
    result.calibration = *cal;
  } else {
    std::string missing;
    for (std::size_t f = 0; f < 6; ++f) {
      if (best[f] < 0) missing += std::string(missing.empty() ? "" : ", ") + faceName(static_cast<Face>(f));
    }
    return fail("not enough static poses: no pose with the " + missing + " axis along gravity, and fewer than " +
                std::to_string(settings.minFreeHandPoses) + " distinct poses for a free-hand calibration" + where);
  }

  std::vector<double> residuals;
  for (PoseReport& p : result.poses) {
    p.residualMps2 = applyAccel(result.calibration, p.meanRaw).norm() - settings.gravityMps2;
    residuals.push_back(p.residualMps2);
  }
  result.calibration.residualMps2 = rms(residuals);
  result.split = splitGain(result.calibration.gain);
  for (const PoseReport& p : result.poses) {
    if (std::abs(p.residualMps2) > 0.05) {
      std::ostringstream w;
      w << "the pose at " << p.start_s << " s does not fit the calibration (|f| - g = " << p.residualMps2
        << " m/s^2): was the sensor still?";
      result.warnings.push_back(w.str());
    }
  }
  return result;
}

}  // namespace passo
