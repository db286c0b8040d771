#pragma once

#include <cstddef>
#include <string>

#include <Eigen/Core>

#include "estimation/recording.h"

namespace passo {

// Strides of a shank, thigh or lower-back sensor counted as samples arrive (the Recording screen). These
// segments have no foot-flat for a causal detector to wait for, and their swings are told from their
// stance rotations only along the axis the leg swings about, which takes seconds of walking to find. So
// the offline analysis itself (placement_analysis.h) runs every `everyS` over the last `windowS` of the
// recording, and each stride it finds is counted once, when its end is at least `settleS` old (its end
// contact is final once the next swing has begun). The live count is then Review's, made of the same
// contacts; finish() counts the last strides when the recording stops. Constant cost per run, whatever
// the recording's length: an hour is not analysed again every second (0.2-0.4 ms of work per second
// recorded). The legs' and a straight walk's count is Review's; in daily activities the lower back's may
// be a few per cent off (mobgap's Test11: 87 against 86): weak loading peaks near a window's edges come
// and go.
class LiveSegmentStrideCounter {
 public:
  struct Settings {
    double windowS = 20;  // several strides of the slowest walk, for the swing axis and the bouts
    double everyS = 1;
    // 0: the placement's. A leg's stride is final after the slowest stride the analyses accept (2.2 s): 2.5 s.
    // The lower back's vertical acceleration is taken from gravity's magnitude averaged over +-5 s: 5.5 s.
    double settleS = 0;
  };

  explicit LiveSegmentStrideCounter(std::string placement) : LiveSegmentStrideCounter(std::move(placement), {}) {}
  LiveSegmentStrideCounter(std::string placement, Settings settings);

  // Feeds one sample (SI units, time in seconds, increasing).
  void add(double time_s, const Eigen::Vector3d& acc, const Eigen::Vector3d& gyr);
  // The recording has stopped: the strides not yet settled are counted too.
  void finish();
  [[nodiscard]] std::size_t strides() const { return m_strides; }
  [[nodiscard]] const std::string& placement() const { return m_placement; }

 private:
  void count(double settledBefore_s);

  std::string m_placement;
  Settings m_settings;
  Recording m_window;           // the last windowS of samples (more, until the next trim)
  double m_lastRun_s = 0;       // the newest sample's time at the last analysis
  double m_countedUntil_s = 0;  // strides ending up to here are counted
  bool m_anyCounted = false;
  std::size_t m_strides = 0;
};

}  // namespace passo
