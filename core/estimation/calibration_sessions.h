#pragma once

#include <cstdint>
#include <vector>

#include "estimation/motion_script.h"

namespace passo {

// Calibration manoeuvres as a clinician performs them in the room (the seed's in-field procedure),
// as ground-truth motion for the simulator. Deterministic for a seed.

// The six flips, each face held `hold_s`, placed by hand: each pose off its ideal by up to
// `poseErrorDeg` and at a random heading. With `turns`, a full turn about each vertical axis
// (Ferraris: +x, +y, +z up in turn) as the method of controlled rotations.
MotionScript sixPositionScript(std::uint64_t seed, bool turns = true, double poseErrorDeg = 3, double hold_s = 4);

// The six faces (no turns), then the sensor resting on six of its edges, each `hold_s`: the Calibration
// page's accelerometer step. The flips between faces and edges turn it about every axis, which is what the
// gyro's gain from the flips needs (gyro_flips.h); six faces alone turn it too little.
MotionScript facesAndEdgesScript(std::uint64_t seed, double poseErrorDeg = 3, double hold_s = 4);

// `poses` static poses in random orientations (free-hand, no jig).
MotionScript freeHandScript(std::uint64_t seed, int poses = 18, double hold_s = 3);

// The sensor lying still for `duration_s` (gyro bias).
MotionScript restScript(double duration_s = 30);

// Continuous rotation through many orientations for `duration_s` (magnetometer).
MotionScript magRotationScript(std::uint64_t seed, double duration_s = 60);

// Still poses in random orientations, never the calibration's own: to check a calibration.
MotionScript checkPosesScript(std::uint64_t seed, int poses = 12, double hold_s = 2);

}  // namespace passo
