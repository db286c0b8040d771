#pragma once

#include <vector>

#include <Eigen/Core>

#include "estimation/navigation_filter.h"

namespace passo {

// The foot's anatomical frame in the sensor frame, found from the walk itself so the sensor may be
// mounted at any orientation (instep, lateral, heel): up from gravity at stance; the lateral (pitch) axis
// as the dominant rotation axis of the swings (principal component of the angular rate, orthogonal to
// up); forward completing the frame, signed so that the strides go forward.
struct FootFrame {
  Eigen::Vector3d forward = Eigen::Vector3d::UnitX();  // sensor frame
  Eigen::Vector3d left = Eigen::Vector3d::UnitY();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double sagittalShare = 0;  // share of the swing rotation about the lateral axis (1 = pure pitch)
};

FootFrame estimateFootFrame(const Recording& si, const std::vector<bool>& stationary, const NavigationSolution& nav);

// Pitch rate (toes up positive), rad/s, per sample.
std::vector<double> pitchRate(const Recording& si, const FootFrame& frame);

// Foot pitch angle (toes up positive, 0 = flat on level ground), rad, per sample.
std::vector<double> pitchAngle(const NavigationSolution& nav, const FootFrame& frame);

// Heading of the foot's forward axis in the nav frame (from x towards y), rad, at one sample.
double footHeading(const NavigationSolution& nav, const FootFrame& frame, std::size_t sample);

}  // namespace passo
