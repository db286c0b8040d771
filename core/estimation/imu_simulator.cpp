#include "estimation/imu_simulator.h"

#include <cmath>
#include <numbers>

namespace passo {

namespace {

constexpr double kRad = std::numbers::pi / 180;

}  // namespace

Eigen::Vector3d drawVector(std::uniform_real_distribution<double>& u, std::mt19937_64& rng) {
  const double z = u(rng);
  const double y = u(rng);
  const double x = u(rng);
  return {x, y, z};
}

namespace {

Eigen::Vector3d gaussian(std::mt19937_64& rng, double sigma) {
  std::normal_distribution<double> n(0.0, 1.0);
  const double z = n(rng);  // drawn z first: the order of drawVector
  const double y = n(rng);
  const double x = n(rng);
  return Eigen::Vector3d(x, y, z) * sigma;
}

Eigen::Vector3d quantiseAndClip(const Eigen::Vector3d& counts, double lsb, double limit) {
  Eigen::Vector3d out = counts;
  for (int i = 0; i < 3; ++i) {
    if (lsb > 0) out[i] = std::round(out[i] / lsb) * lsb;
    out[i] = std::clamp(out[i], -limit, limit);
  }
  return out;
}

// Scale factors near `nominal` (relative spread `scaleSpread`) times unit rows near the axes (angle
// spread `misalignRad`): a gain K R as a real triad has it.
Eigen::Matrix3d randomGain(std::mt19937_64& rng, double nominal, double scaleSpread, double misalignRad) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Matrix3d gain;
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d row = Eigen::Vector3d::Unit(i);
    for (int j = 0; j < 3; ++j) {
      if (j != i) row[j] = u(rng) * misalignRad;
    }
    gain.row(i) = row.normalized().transpose() * nominal * (1 + scaleSpread * u(rng));
  }
  return gain;
}

}  // namespace

Eigen::Vector3d SiteField::magneticFieldNav() const {
  const double dip = dipDeg * kRad;
  const double dec = declinationDeg * kRad;
  const double horizontal = fieldUt * std::cos(dip);
  return {horizontal * std::sin(dec), horizontal * std::cos(dec), -fieldUt * std::sin(dip)};
}

Eigen::Vector3d SiteField::magneticFieldAt(const Eigen::Vector3d& position_m) const {
  Eigen::Vector3d field = magneticFieldNav();
  for (const MagneticDisturbance& d : disturbances) {
    const double r2 = (position_m - d.position_m).squaredNorm();
    field += d.field_uT * std::exp(-r2 / (2 * d.radius_m * d.radius_m));
  }
  return field;
}

Calibration truthCalibration(const ImuModel& m, double fieldUt) {
  Calibration c;
  c.accel = AccelCalibration{m.accel.bias, m.accel.gain, 0.0, "truth"};
  c.gyro = GyroCalibration{m.gyro.bias, m.gyro.gain, m.gyro.gSensitivity, "truth"};
  c.mag = MagCalibration{m.mag.hardIron, m.mag.softIron, fieldUt, 0.0, "truth"};
  return c;
}

Eigen::Quaterniond randomOrientation(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double u1 = u(rng);
  const double u2 = 2 * std::numbers::pi * u(rng);
  const double u3 = 2 * std::numbers::pi * u(rng);
  const double a = std::sqrt(1 - u1);
  const double b = std::sqrt(u1);
  return Eigen::Quaterniond(a * std::sin(u2), a * std::cos(u2), b * std::sin(u3), b * std::cos(u3)).normalized();
}

ImuModel randomImuModel(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ImuModel m;
  // Accelerometer: 400 counts per m/s^2 (about 3920 per g), 3 % scale, 1 degree axes, 0.3 m/s^2 bias.
  m.accel.gain = randomGain(rng, 400, 0.03, 1.0 * kRad);
  m.accel.bias = m.accel.gain * drawVector(u, rng) * 0.3;
  m.accel.noiseMps2 = 0.02;
  m.accel.lsbCounts = 1;
  // Gyro: 938.7 counts per rad/s (16.4 per deg/s), 3 % scale, 1 degree axes, 2 deg/s bias, instability.
  m.gyro.gain = randomGain(rng, 938.7, 0.03, 1.0 * kRad);
  m.gyro.bias = m.gyro.gain * drawVector(u, rng) * 2 * kRad;
  // From the seed too (Eigen's Random() is std::rand's: the same unit's g-sensitivity changed with what
  // the process had simulated before), on a generator of its own so that the other draws keep their values.
  {
    std::mt19937_64 sensitivity(seed ^ 0x9e3779b97f4a7c15ULL);
    for (int i = 0; i < 9; ++i) m.gyro.gSensitivity(i / 3, i % 3) = u(sensitivity) * (938.7 * 0.002 * kRad);
  }
  m.gyro.biasInstability = GaussMarkov{0.02 * kRad, 100};
  m.gyro.noiseRadps = 0.07 * kRad;
  m.gyro.lsbCounts = 1;
  // Magnetometer: 6.67 counts per uT, symmetric soft iron within 8 %, hard iron up to 30 uT.
  Eigen::Matrix3d soft = Eigen::Matrix3d::Identity();
  for (int i = 0; i < 3; ++i) {
    soft(i, i) += 0.08 * u(rng);
    for (int j = i + 1; j < 3; ++j) soft(i, j) = soft(j, i) = 0.04 * u(rng);
  }
  m.mag.softIron = soft * 6.67;
  m.mag.hardIron = drawVector(u, rng) * 30 * 6.67;
  m.mag.noiseUt = 0.3;
  m.mag.lsbCounts = 1;
  return m;
}

Recording simulateImu(const std::vector<MotionSample>& motion, const ImuModel& model, const SiteField& site,
                      std::uint64_t seed, bool withMag) {
  std::mt19937_64 rng(seed);
  Recording rec;
  rec.accUnit = Unit::Raw;
  rec.gyrUnit = Unit::Raw;
  rec.magUnit = Unit::Raw;
  rec.nominalGain.acc = model.accel.gain.diagonal().mean();
  rec.nominalGain.gyr = model.gyro.gain.diagonal().mean();
  rec.nominalGain.mag = model.mag.softIron.diagonal().mean();
  const Eigen::Vector3d fieldNav = site.magneticFieldNav();
  // Saturation as a MEMS part has it: the output register pins at its full-scale code, the nominal
  // sensitivity times the range (e.g. 16.4 counts per deg/s x 2000 deg/s = int16); a pinned axis reads
  // the same count sample after sample, whatever the noise.
  const double accLimit = model.accel.gain.diagonal().cwiseAbs().mean() * model.accel.rangeMps2;
  const double gyrLimit = model.gyro.gain.diagonal().cwiseAbs().mean() * model.gyro.rangeRadps;
  Eigen::Vector3d instability = gaussian(rng, model.gyro.biasInstability.sigma);
  double previous = motion.empty() ? 0.0 : motion.front().time_s;
  for (const MotionSample& s : motion) {
    // First-order Gauss-Markov bias: b1 <- exp(-dt/tau) b1 + sigma sqrt(1 - exp(-2 dt/tau)) w.
    const double dt = s.time_s - previous;
    previous = s.time_s;
    const double phi = std::exp(-dt / model.gyro.biasInstability.tauS);
    instability = phi * instability + gaussian(rng, model.gyro.biasInstability.sigma * std::sqrt(1 - phi * phi));
    const double warmup = model.gyro.warmupDriftRadps * (1 - std::exp(-s.time_s / model.gyro.warmupTauS));

    const Eigen::Vector3d& f = s.specificForce_mps2;
    const Eigen::Vector3d accCounts = model.accel.gain * (f + gaussian(rng, model.accel.noiseMps2)) + model.accel.bias;
    const Eigen::Vector3d& w = s.angularRate_radps;
    const Eigen::Vector3d gyrCounts =
        model.gyro.gain * (w + instability + Eigen::Vector3d::Constant(warmup) + gaussian(rng, model.gyro.noiseRadps)) +
        model.gyro.gSensitivity * s.specificForce_mps2 + model.gyro.bias;
    rec.time_s.push_back(s.time_s);
    rec.acc.push_back(quantiseAndClip(accCounts, model.accel.lsbCounts, accLimit));
    rec.gyr.push_back(quantiseAndClip(gyrCounts, model.gyro.lsbCounts, gyrLimit));
    if (withMag) {
      const Eigen::Vector3d local = site.disturbances.empty() ? fieldNav : site.magneticFieldAt(s.position_m);
      const Eigen::Vector3d m = s.sensorToNav.conjugate() * local + gaussian(rng, model.mag.noiseUt);
      rec.mag.push_back(quantiseAndClip(model.mag.softIron * m + model.mag.hardIron, model.mag.lsbCounts, 1e9));
    }
  }
  return rec;
}

}  // namespace passo
