#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace passo {

// The quantities a recording carries, each with the units interfaces.md accepts for it.
enum class Quantity { Acceleration, AngularRate, MagneticField };

enum class Unit {
  MetresPerSecond2,   // "m/s^2" (SI, specific force)
  StandardGravity,    // "g", 9.80665 m/s^2
  RadiansPerSecond,   // "rad/s" (SI)
  DegreesPerSecond,   // "deg/s"
  Microtesla,         // "uT" (SI inside Passo)
  Gauss,              // "gauss", 100 uT
  Milligauss,         // "mG", 0.1 uT
  ArbitraryMagnetic,  // "au": 1 = the field at the device's factory calibration; direction only
  Raw,                // "raw": sensor counts, turned into physical units by a calibration or a nominal gain
};

// Parses a unit as written in a recording header for the given quantity; nullopt when it is not one
// of the accepted spellings for that quantity.
std::optional<Unit> parseUnit(Quantity quantity, std::string_view text);

// The spelling written to files ("m/s^2", "deg/s", ...).
std::string_view unitName(Unit unit);

// The SI unit Passo works in for a quantity (m/s^2, rad/s, uT).
Unit siUnit(Quantity quantity);

// Multiplier from `unit` to the quantity's SI unit; nullopt for raw and au, which need a calibration.
std::optional<double> siFactor(Unit unit);

// Standard gravity, used to convert g to m/s^2 (ISO 80000-3).
inline constexpr double kStandardGravity = 9.80665;

}  // namespace passo
