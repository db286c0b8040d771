#pragma once

#include <nlohmann/json.hpp>

#include "estimation/simulation_scenarios.h"

namespace passo {

// PREFIX.truth.json of `passo-cli simulate`: the scenario, the sensor unit's true error model, the
// ideal calibration in the calibration-file layout (what a perfect calibration would find), the site,
// and the true orientation at 10 Hz.
nlohmann::ordered_json simulationTruthJson(const SimulatedSession& session);

}  // namespace passo
