#include "estimation/units.h"

#include <array>
#include <numbers>

namespace passo {

namespace {

struct Spelling {
  Quantity quantity;
  std::string_view text;
  Unit unit;
};

// Several spellings per unit are accepted because vendor tools write them differently.
constexpr std::array kSpellings{
    Spelling{Quantity::Acceleration, "m/s^2", Unit::MetresPerSecond2},
    Spelling{Quantity::Acceleration, "m/s2", Unit::MetresPerSecond2},
    Spelling{Quantity::Acceleration, "g", Unit::StandardGravity},
    Spelling{Quantity::Acceleration, "raw", Unit::Raw},
    Spelling{Quantity::AngularRate, "rad/s", Unit::RadiansPerSecond},
    Spelling{Quantity::AngularRate, "deg/s", Unit::DegreesPerSecond},
    Spelling{Quantity::AngularRate, "dps", Unit::DegreesPerSecond},
    Spelling{Quantity::AngularRate, "raw", Unit::Raw},
    Spelling{Quantity::MagneticField, "uT", Unit::Microtesla},
    Spelling{Quantity::MagneticField, "gauss", Unit::Gauss},
    Spelling{Quantity::MagneticField, "G", Unit::Gauss},
    Spelling{Quantity::MagneticField, "mG", Unit::Milligauss},
    Spelling{Quantity::MagneticField, "au", Unit::ArbitraryMagnetic},
    Spelling{Quantity::MagneticField, "raw", Unit::Raw},
};

}  // namespace

std::optional<Unit> parseUnit(Quantity quantity, std::string_view text) {
  for (const Spelling& s : kSpellings) {
    if (s.quantity == quantity && s.text == text) return s.unit;
  }
  return std::nullopt;
}

std::string_view unitName(Unit unit) {
  switch (unit) {
    case Unit::MetresPerSecond2: return "m/s^2";
    case Unit::StandardGravity: return "g";
    case Unit::RadiansPerSecond: return "rad/s";
    case Unit::DegreesPerSecond: return "deg/s";
    case Unit::Microtesla: return "uT";
    case Unit::Gauss: return "gauss";
    case Unit::Milligauss: return "mG";
    case Unit::ArbitraryMagnetic: return "au";
    case Unit::Raw: return "raw";
  }
  return "raw";
}

Unit siUnit(Quantity quantity) {
  switch (quantity) {
    case Quantity::Acceleration: return Unit::MetresPerSecond2;
    case Quantity::AngularRate: return Unit::RadiansPerSecond;
    case Quantity::MagneticField: return Unit::Microtesla;
  }
  return Unit::Raw;
}

std::optional<double> siFactor(Unit unit) {
  switch (unit) {
    case Unit::MetresPerSecond2: return 1.0;
    case Unit::StandardGravity: return kStandardGravity;
    case Unit::RadiansPerSecond: return 1.0;
    case Unit::DegreesPerSecond: return std::numbers::pi / 180.0;
    case Unit::Microtesla: return 1.0;
    case Unit::Gauss: return 100.0;
    case Unit::Milligauss: return 0.1;
    case Unit::ArbitraryMagnetic: return std::nullopt;
    case Unit::Raw: return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace passo
