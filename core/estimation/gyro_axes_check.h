#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "estimation/gait_events.h"
#include "estimation/recording.h"

namespace passo {

// Whether the gyroscope's axes are the accelerometer's, read from a foot's walk: each movement from one
// stance to the next, navigated from rest on the two sensors alone (no filter, no update), comes back to
// rest at the next stance when the gyroscope turns gravity as the sensor turned; with its axes exchanged
// or reversed, gravity is put where it was not and the foot arrives at metres per second. A device whose
// gyroscope is mounted turned against its accelerometer (eGait's Shimmer2R: x and y exchanged, z reversed)
// or an export that maps them differently gives such a walk. A foot turns mostly about one axis, so the
// signs of the other two matter little to its walk: of the readings that bring it to rest, the best is
// named, its main axis sure, the others' signs not always (a simulated walk's are found reversed).
struct GyroAxesMismatch {
  Eigen::Matrix3d axes;      // the signed permutation that brings the movements to rest: gyro' = axes * gyro
  double asRecordedMps = 0;  // the movements' median speed at the next stance, as recorded
  double remappedMps = 0;    // ... with the gyroscope read through `axes`
};

// A mismatch when one of the 47 other signed permutations of the gyroscope's axes brings the movements
// clearly closer to rest than the recording's own (kMismatchRatio times, by kMismatchMps at least);
// nothing when its own is as good as any, or there are no movements to tell.
std::optional<GyroAxesMismatch> gyroAxesMismatch(const Recording& si, const std::vector<Stance>& stances);

// "(y, x, -z)": gyro' x, y, z as the recorded axes they are read from.
std::string describeAxes(const Eigen::Matrix3d& axes);

}  // namespace passo
