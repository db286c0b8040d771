#pragma once

#include <optional>
#include <string>

#include "estimation/body_measures.h"
#include "estimation/error.h"
#include "estimation/recording.h"
#include "estimation/segment_analysis.h"
#include "estimation/stride_models.h"

namespace passo {

// What the stride-length models of the shank, thigh and lower back need: the patient record's measures,
// the person's constant and, for the double-segment model, the same leg's thigh sensor.
struct SegmentModelInputs {
  BodyMeasures body;
  std::optional<double> k;         // the person's constant (fitModelConstant); the model's general one otherwise
  std::string lengthModel;         // waist: "pendulum" (default) or "peak-to-peak"
  std::optional<Recording> thigh;  // shank: the same leg's thigh recording, one time base
  // The person's stride length against walking speed (the seed's walking-speed calibration, fitted on
  // walks at several paces): when given, every stride's length comes from its time through it, whatever
  // the placement (a thigh or a lower back with no leg length needs nothing else).
  std::optional<SpeedRegression> speedRegression;
};

// The analysis for a placement that is not a foot: shank_left/right, thigh_left/right, waist (the one
// dispatch the command line and the GUI share).
Result<SegmentAnalysis> analyzeSegmentPlacement(const Recording& si, const std::string& placement,
                                                const SegmentModelInputs& inputs = {});

// The stride-length model these inputs select: "pendulum" (thigh, shank alone, lower back by default),
// "peak-to-peak" (lower back), "double-segment" (a shank with its thigh), "speed-regression" (any). A personal constant
// belongs to one model: fitted for one, it means nothing in another.
std::string lengthModelName(const std::string& placement, const SegmentModelInputs& inputs);

// Whether a constant fitted for `model` applies to an analysis with these inputs (the lower back takes
// its model from the constant; the legs' model is fixed by the sensors worn).
bool constantApplies(const std::string& placement, const SegmentModelInputs& inputs, const std::string& model);

// A person's stored model applied to an analysis's inputs: the speed regression applies to any analysis
// of its placement; a constant only to the model it was fitted for (constantApplies; the lower back takes
// that model). False, the inputs unchanged, for a constant of another model.
bool applyPersonalModel(const std::string& placement, const std::string& lengthModel, double k,
                        const std::optional<SpeedRegression>& speedRegression, SegmentModelInputs& inputs);

// The lengths with K = 1 of a calibration walk, whose sum is the distance between its first and last
// heel strike (the lower back's steps, one leg's strides): fitModelConstant(these, distance) is K.
Result<std::vector<double>> calibrationWalkLengths(const Recording& si, const std::string& placement,
                                                   const SegmentModelInputs& inputs);

// One walk of the walking-speed calibration: `distance` walked between its first and last initial
// contact gives its mean speed and stride length (the lower back's contacts are steps, two to a stride).
struct CalibrationWalkPoint {
  double speed_mps = 0;
  double strideLength_m = 0;
};
Result<CalibrationWalkPoint> calibrationWalkPoint(const Recording& si, const std::string& placement,
                                                  const SegmentModelInputs& inputs, double distance_m);

}  // namespace passo
