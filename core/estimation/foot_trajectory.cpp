#include "estimation/foot_trajectory.h"

#include <cmath>

#include "estimation/rotations.h"

namespace passo {

namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

// Initial tilt from the mean specific force over the first still stretch (heading is arbitrary: the
// nav frame's x is fixed later by the first stride). Returns the measured gravity magnitude too.
std::pair<Eigen::Quaterniond, double> alignOnGravity(const Recording& si, const std::vector<bool>& still) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t count = 0;
  for (std::size_t k = 0; k < si.size(); ++k) {
    if (still[k]) {
      sum += si.acc[k];
      ++count;
    } else if (count > 0) {
      break;
    }
  }
  const Eigen::Vector3d mean = sum / static_cast<double>(count);
  return {Eigen::Quaterniond::FromTwoVectors(mean, kUp), mean.norm()};
}

// Rotates the whole solution about z so that the first stride points along +x (interfaces.md frames).
void alignHeadingToFirstStride(FootTrajectory& out) {
  const std::size_t n = out.position_m.size();
  std::size_t k = 0;
  while (k < n && out.stationary[k]) ++k;   // into the first swing
  while (k < n && !out.stationary[k]) ++k;  // to the next stance
  if (k >= n) return;
  const Eigen::Vector3d step = out.position_m[k];
  if (std::hypot(step.x(), step.y()) < 1e-6) return;
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(-std::atan2(step.y(), step.x()), kUp));
  for (std::size_t i = 0; i < n; ++i) {
    out.position_m[i] = turn * out.position_m[i];
    out.velocity_mps[i] = turn * out.velocity_mps[i];
    out.sensorToNav[i] = turn * out.sensorToNav[i];
  }
}

}  // namespace

std::size_t FootTrajectory::stanceCount() const {
  std::size_t count = 0;
  for (std::size_t k = 0; k < stationary.size(); ++k) {
    if (stationary[k] && (k == 0 || !stationary[k - 1])) ++count;
  }
  return count;
}

double FootTrajectory::pathLengthM() const {
  double length = 0;
  for (std::size_t k = 1; k < position_m.size(); ++k) {
    length += (position_m[k] - position_m[k - 1]).head<2>().norm();
  }
  return length;
}

Result<FootTrajectory> trackFoot(const Recording& si, const FootTrajectorySettings& settings) {
  const std::size_t n = si.size();
  if (n < 2) return fail("the recording is too short to analyse (" + std::to_string(n) + " samples)");
  FootTrajectory out;
  out.stationary = detectZeroVelocity(si, settings.zeroVelocity);
  if (std::find(out.stationary.begin(), out.stationary.end(), true) == out.stationary.end()) {
    return fail("the foot never stands still: no zero-velocity period to align on (is the sensor on a foot?)");
  }
  out.time_s.resize(n);
  out.position_m.assign(n, Eigen::Vector3d::Zero());
  out.velocity_mps.assign(n, Eigen::Vector3d::Zero());
  out.sensorToNav.resize(n);

  auto [q, gravity] = alignOnGravity(si, out.stationary);
  const double t0 = si.time_s.front();
  out.time_s[0] = 0;
  out.sensorToNav[0] = q;
  Eigen::Vector3d previousAcc = q * si.acc[0] - gravity * kUp;
  std::size_t segmentStart = 0;  // the last still sample before the current swing

  for (std::size_t k = 1; k < n; ++k) {
    out.time_s[k] = si.time_s[k] - t0;
    double dt = si.time_s[k] - si.time_s[k - 1];
    if (dt > settings.maxIntegrationGapS) dt = 0;  // a gap: hold the state, never integrate across it

    Eigen::Vector3d rate = 0.5 * (si.gyr[k - 1] + si.gyr[k]);
    if (out.stationary[k]) {
      // Gravity tilt re-alignment (complementary filter, Mahony et al. 2008): the error between the
      // measured and the predicted "up" in the sensor frame drives the rate.
      const Eigen::Vector3d measuredUp = si.acc[k].normalized();
      const Eigen::Vector3d predictedUp = q.conjugate() * kUp;
      rate += settings.tiltGainPerS * measuredUp.cross(predictedUp);
    }
    q = (q * rotationVector(rate * dt)).normalized();
    out.sensorToNav[k] = q;

    const Eigen::Vector3d acc = q * si.acc[k] - gravity * kUp;
    out.velocity_mps[k] = out.velocity_mps[k - 1] + 0.5 * (previousAcc + acc) * dt;
    previousAcc = acc;

    if (out.stationary[k]) {
      if (!out.stationary[k - 1] && k > segmentStart) {
        // End of a swing: the velocity should be zero now; what is left is drift, removed linearly.
        const Eigen::Vector3d drift = out.velocity_mps[k];
        const double span = si.time_s[k] - si.time_s[segmentStart];
        for (std::size_t j = segmentStart + 1; j <= k; ++j) {
          const double fraction = span > 0 ? (si.time_s[j] - si.time_s[segmentStart]) / span : 1.0;
          out.velocity_mps[j] -= drift * fraction;
        }
        for (std::size_t j = segmentStart + 1; j <= k; ++j) {
          const double step = out.time_s[j] - out.time_s[j - 1];
          const double h = step > settings.maxIntegrationGapS ? 0.0 : step;
          out.position_m[j] = out.position_m[j - 1] + 0.5 * (out.velocity_mps[j - 1] + out.velocity_mps[j]) * h;
        }
      }
      out.velocity_mps[k].setZero();
      if (k > 0 && out.stationary[k - 1]) out.position_m[k] = out.position_m[k - 1];
      segmentStart = k;
    }
  }
  // A recording that ends mid-swing: integrate the tail without a drift correction.
  for (std::size_t j = segmentStart + 1; j < n; ++j) {
    const double step = out.time_s[j] - out.time_s[j - 1];
    const double h = step > settings.maxIntegrationGapS ? 0.0 : step;
    out.position_m[j] = out.position_m[j - 1] + 0.5 * (out.velocity_mps[j - 1] + out.velocity_mps[j]) * h;
  }
  alignHeadingToFirstStride(out);
  return out;
}

}  // namespace passo
