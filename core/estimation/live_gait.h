#pragma once

#include <cstddef>
#include <deque>
#include <optional>
#include <utility>

#include <Eigen/Core>

namespace passo {

// Strides counted as samples arrive (the Recording screen): a causal version of the stance detector. A
// foot is still when its angular rate and its specific force's departure from gravity are both small
// for minStillS; a stride ends at the first still sample after a swing (a stretch where the foot turned
// faster than swingRateRadps). The offline analysis (zero_velocity.h) decides what is reported; this
// only tells the clinician, live, that strides are being seen.
//
// Adaptive to walking speed as the offline detector is (ZeroVelocitySettings::adaptiveAboveRadps): a
// brisk walker's foot rolls on through its foot-flat, so after a swing that peaked faster than
// adaptiveAboveRadps the still rate grows in proportion (the offline statistic grows with the square of
// the rate, this limit with the rate itself), at most maxStillFactor times. Live, the swing before the
// foot-flat is the one known; the offline detector also has the one after.
//
// And to a slow walk: its swing's foot turns through zero rate twice, as it reverses from plantar- to
// dorsiflexion and back before landing, and looks still for 0.05-0.08 s each time (walk-frail, 2 s strides:
// 40 strides counted for 20). A foot-flat lasts a fifth of its gait cycle or more, so a stillness counts as
// one once it has lasted minStillShare of the cycle (from one swing's peak to the next, peaks under 0.4 s
// apart taken as one; the longer of the last two; at most maxCycleS; typicalCycleS until they are known),
// and at least minStillS.
class LiveStrideCounter {
 public:
  struct Settings {
    double stillRateRadps = 0.6;
    double stillForceMps2 = 1.5;
    double minStillS = 0.06;
    double swingRateRadps = 1.5;
    double gravityMps2 = 9.81;
    double adaptiveAboveRadps = 11.0;  // 0: a fixed still rate
    double maxStillFactor = 3.16;      // sqrt of the offline detector's 10: a swing peaking at 35 rad/s
    double minStillShare = 0.1;        // of the gait cycle, for a stillness to count as a foot-flat
    double maxCycleS = 2.5;
    double typicalCycleS = 1.0;  // the seed's fastest, 120 steps/min, until the walk's own cycle is known
  };

  LiveStrideCounter() = default;
  explicit LiveStrideCounter(Settings settings) : m_settings(settings) {}

  // Feeds one sample (SI units, time in seconds); returns the time of a foot-flat that ended a stride.
  std::optional<double> add(double time_s, const Eigen::Vector3d& acc, const Eigen::Vector3d& gyr);
  [[nodiscard]] std::size_t strides() const { return m_strides; }
  [[nodiscard]] bool footStill() const { return m_inStance; }

 private:
  Settings m_settings;
  std::size_t m_strides = 0;
  bool m_inStance = false;
  bool m_swingSeen = false;
  double m_swingPeakRadps = 0;  // the swing under way, or the last one while no new swing has started
  std::optional<double> m_stillSince;
  // The swings' peaks for the cycle: the latest candidate (its time and rate) and the last three confirmed.
  std::optional<std::pair<double, double>> m_peakCandidate;
  std::deque<double> m_peaks_s;

  [[nodiscard]] double stillRateRadps() const;
  void trackSwingPeaks(double time_s, double rate);
  [[nodiscard]] double shortestStillS() const;
};

// How long a sensor has been still, as samples arrive (the calibration wizard's meter): still while the
// angular rate is below stillRateRadps and the specific force stays within stillSpreadMps2 of its mean
// over the last windowS. The mean force of the still stretch tells which face is up (faceUp).
class LiveStillness {
 public:
  struct Settings {
    double stillRateRadps = 0.1;  // about 6 deg/s: a hand let go, a table
    double stillSpreadMps2 = 0.15;
    double windowS = 0.3;
  };

  LiveStillness() = default;
  explicit LiveStillness(Settings settings) : m_settings(settings) {}

  // Returns how long the sensor has been still (seconds of `time_s`), 0 when moving.
  double add(double time_s, const Eigen::Vector3d& acc, const Eigen::Vector3d& gyr);
  [[nodiscard]] const Eigen::Vector3d& meanForce() const { return m_mean; }
  void reset() { m_since.reset(); }

 private:
  Settings m_settings;
  std::deque<std::pair<double, Eigen::Vector3d>> m_recent;  // time, specific force
  std::optional<double> m_since;
  Eigen::Vector3d m_mean = Eigen::Vector3d::Zero();
};

// The face pointing up for a specific force at rest: 0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z (Face's order),
// and how far (degrees) the force is from that axis.
struct FaceUp {
  int face = 0;
  double offAxisDeg = 0;
};
FaceUp faceUp(const Eigen::Vector3d& force);

}  // namespace passo
