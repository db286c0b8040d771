#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "estimation/recording.h"

namespace passo {

// A stretch of a calibration session: samples [begin, end).
struct Segment {
  std::size_t begin = 0;
  std::size_t end = 0;
  [[nodiscard]] std::size_t size() const { return end - begin; }
};

// Static-pose detection that works in any units (raw counts included): a sample window is still when
// the spread of the accelerometer and of the gyro is within `noiseFactor` times the quietest windows
// of the same session (the noise floor). Still runs of at least `minDurationS` are poses.
struct StaticSegmentSettings {
  double windowS = 0.25;
  double noiseFactor = 4.0;
  double minDurationS = 1.0;
  double trimS = 0.1;  // dropped at both ends of a pose, where the hand lets go or takes hold
};

std::vector<Segment> findStaticSegments(const Recording& session, const StaticSegmentSettings& settings = {});

// The mean of a channel over a segment.
Eigen::Vector3d segmentMean(const std::vector<Eigen::Vector3d>& values, const Segment& segment);

}  // namespace passo
