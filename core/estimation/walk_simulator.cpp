#include "estimation/walk_simulator.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "estimation/quintic.h"

namespace passo {

namespace {

constexpr double kRad = std::numbers::pi / 180;
constexpr double kFootFlatShare = 0.10;
constexpr double kHeelOffShare = 0.38;
constexpr double kToeOffShare = 0.60;

// Pitch rotation, positive toes up: about the foot's -y (y points left).
Eigen::Matrix3d pitchRotation(double theta) {
  return Eigen::AngleAxisd(-theta, Eigen::Vector3d::UnitY()).toRotationMatrix();
}
Eigen::Matrix3d yawRotation(double psi) {
  return Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}
// Roll about the foot's long axis (x forward, y left): positive raises the left edge.
Eigen::Matrix3d rollRotation(double phi) {
  return Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()).toRotationMatrix();
}

struct Knot {
  double t;
  double value;
  double rate;
};

// A C2 curve through knots with zero second derivative at each knot.
class KnotCurve {
 public:
  void add(double t, double value, double rate) { m_knots.push_back({t, value, rate}); }
  void evaluate(double t, double& p, double& v, double& a) const {
    auto it = std::upper_bound(m_knots.begin(), m_knots.end(), t, [](double x, const Knot& k) { return x < k.t; });
    if (it == m_knots.begin()) it = m_knots.begin() + 1;
    if (it == m_knots.end()) it = m_knots.end() - 1;
    const Knot& k0 = *(it - 1);
    const Knot& k1 = *it;
    QuinticSegment(k1.t - k0.t, k0.value, k0.rate, 0, k1.value, k1.rate, 0).evaluate(t - k0.t, p, v, a);
  }

 private:
  std::vector<Knot> m_knots;
};

struct Kinematics {
  Eigen::Vector3d p, v, a;
};

struct Stance {
  double heelStrike = -1;  // -1 for the first stance (standing)
  double footFlat = 0;
  double heelOff = -1;  // -1 for the last stance (standing to the end)
  double toeOff = -1;
  double yaw = 0;
  double slope = 0;                                // rad
  Eigen::Vector3d heel = Eigen::Vector3d::Zero();  // heel pivot on the ground, nav
};

// The foot-flat's roll: phi = A 64 tau^3 (1 - tau)^3 from foot-flat (tau 0) to heel-off (tau 1), zero in
// value, rate and acceleration at both ends, so the rockers either side join it smoothly. Its rate peaks
// at 3.4 A / (heel-off - foot-flat), at 28 % and 72 % of the foot-flat: 1.5 deg over walk-100's 0.34 s,
// 15 deg/s, as x-io's real foot-flats read.
struct Roll {
  double angle = 0, rate = 0, acc = 0;
};

Roll footFlatRoll(const Stance& st, double amplitudeRad, double t) {
  if (amplitudeRad == 0 || st.heelStrike < 0 || st.heelOff < 0 || t <= st.footFlat || t >= st.heelOff) return {};
  const double T = st.heelOff - st.footFlat;
  const double tau = (t - st.footFlat) / T;
  const double b = tau * (1 - tau);
  const double c = 1 - 2 * tau;
  return {amplitudeRad * 64 * b * b * b, amplitudeRad * 64 * 3 * b * b * c / T,
          amplitudeRad * 64 * (6 * b * c * c - 6 * b * b) / (T * T)};
}

// A point fixed to the foot at `offset` (foot frame) while the foot rotates in pitch about `pivot`.
Kinematics rocker(const Eigen::Vector3d& pivot, const Eigen::Vector3d& offset, double yaw, double theta,
                  double thetaRate, double thetaAcc) {
  const Eigen::Vector3d axis = yawRotation(yaw) * -Eigen::Vector3d::UnitY();
  const Eigen::Vector3d d = yawRotation(yaw) * pitchRotation(theta) * offset;
  return {pivot + d, thetaRate * axis.cross(d),
          thetaAcc * axis.cross(d) + thetaRate * thetaRate * axis.cross(axis.cross(d))};
}

}  // namespace

double seedStrideLengthM(double cadence) {
  constexpr std::array<std::pair<double, double>, 4> kTable{{{90, 1.16}, {100, 1.27}, {110, 1.33}, {120, 1.38}}};
  if (cadence <= kTable.front().first) return kTable.front().second;
  for (std::size_t i = 1; i < kTable.size(); ++i) {
    if (cadence <= kTable[i].first) {
      const double f = (cadence - kTable[i - 1].first) / (kTable[i].first - kTable[i - 1].first);
      return kTable[i - 1].second + f * (kTable[i].second - kTable[i - 1].second);
    }
  }
  return kTable.back().second;
}

WalkTruth simulateWalk(const WalkSpec& spec, double rateHz, double gravity) {
  const std::size_t n = spec.strides.size();
  // Timeline and ground geometry of every stance.
  std::vector<Stance> stances(n + 1);
  stances[0].slope = n > 0 ? std::atan(spec.strides[0].slopePct / 100) : 0.0;
  stances[0].heelOff = spec.standStill_s;
  if (n == 0) stances[0].heelOff = -1;
  for (std::size_t k = 1; k <= n; ++k) {
    const StrideSpec& s = spec.strides[k - 1];
    Stance& prev = stances[k - 1];
    if (k == 1) prev.toeOff = prev.heelOff + (kToeOffShare - kHeelOffShare) * s.duration_s;
    Stance& st = stances[k];
    st.heelStrike = prev.toeOff + (1 - kToeOffShare) * s.duration_s;
    st.footFlat = st.heelStrike + kFootFlatShare * s.duration_s;
    if (k < n) {
      st.heelOff = st.heelStrike + kHeelOffShare * s.duration_s;
      st.toeOff = st.heelStrike + kToeOffShare * s.duration_s;
    }
    st.yaw = prev.yaw + s.turnDeg * kRad;
    st.slope = std::atan(s.slopePct / 100);
    st.heel = prev.heel + yawRotation(st.yaw) * Eigen::Vector3d(s.length_m, 0, 0) + Eigen::Vector3d(0, 0, s.rise_m);
  }
  const double end = stances[n].footFlat + spec.standStill_s;

  // Pitch and yaw as C2 knot curves.
  KnotCurve pitch;
  KnotCurve yaw;
  pitch.add(0, stances[0].slope, 0);
  yaw.add(0, 0, 0);
  for (std::size_t k = 0; k <= n; ++k) {
    const Stance& st = stances[k];
    if (st.heelStrike >= 0) {
      // The heel rocker as a smooth step of the pitch rate: r(HS) = 2 dtheta / duration makes heel
      // strike the rate's negative peak (the event the seed's detector finds).
      const double rocker = st.footFlat - st.heelStrike;
      pitch.add(st.heelStrike, st.slope + spec.heelStrikePitchDeg * kRad, -2 * spec.heelStrikePitchDeg * kRad / rocker);
      pitch.add(st.footFlat, st.slope, 0);
      yaw.add(st.heelStrike, st.yaw, 0);
    }
    if (st.heelOff >= 0) {
      pitch.add(st.heelOff, st.slope, 0);
      // Likewise the toe rocker ends at its fastest plantarflexion: toe-off at the rate's negative peak.
      const double push = st.toeOff - st.heelOff;
      pitch.add(st.toeOff, st.slope + spec.toeOffPitchDeg * kRad, 2 * spec.toeOffPitchDeg * kRad / push);
      yaw.add(st.toeOff, st.yaw, 0);
    }
  }
  pitch.add(end, stances[n].slope, 0);
  yaw.add(end, stances[n].yaw, 0);

  const Eigen::Vector3d toeFromHeel(spec.footLength_m, 0, 0);
  auto toePivot = [&](const Stance& st) -> Eigen::Vector3d {
    return st.heel + yawRotation(st.yaw) * pitchRotation(st.slope) * toeFromHeel;
  };
  auto angles = [&](double t, double& th, double& thd, double& tha, double& ps, double& psd) {
    double psa = 0;
    pitch.evaluate(t, th, thd, tha);
    yaw.evaluate(t, ps, psd, psa);
  };
  // The sensor's position, velocity and acceleration on the ground contact of stance k at time t.
  const double rollAmplitude = spec.footFlatRollDeg * kRad;
  auto onStance = [&](const Stance& st, double t) -> Kinematics {
    double th, thd, tha, ps, psd;
    angles(t, th, thd, tha, ps, psd);
    if (const Roll r = footFlatRoll(st, rollAmplitude, t); r.rate != 0 || r.angle != 0) {
      // Rolling about the long axis through the heel's contact; pitch and yaw are constant here.
      const Eigen::Matrix3d flat = yawRotation(st.yaw) * pitchRotation(st.slope);
      const Eigen::Vector3d axis = flat * Eigen::Vector3d::UnitX();
      const Eigen::Vector3d d = flat * rollRotation(r.angle) * spec.sensorFromHeel_m;
      return {st.heel + d, r.rate * axis.cross(d), r.acc * axis.cross(d) + r.rate * r.rate * axis.cross(axis.cross(d))};
    }
    const bool onToe = st.heelOff >= 0 && t >= st.heelOff;
    return onToe ? rocker(toePivot(st), spec.sensorFromHeel_m - toeFromHeel, st.yaw, th, thd, tha)
                 : rocker(st.heel, spec.sensorFromHeel_m, st.yaw, th, thd, tha);
  };

  // Swing k: from stance k's toe-off to stance k+1's heel strike, C2, plus clearance.
  std::vector<std::array<QuinticSegment, 3>> swings(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Kinematics a = onStance(stances[k], stances[k].toeOff);
    const Kinematics b = onStance(stances[k + 1], stances[k + 1].heelStrike);
    const double duration = stances[k + 1].heelStrike - stances[k].toeOff;
    for (int axis = 0; axis < 3; ++axis) {
      swings[k][static_cast<std::size_t>(axis)] =
          QuinticSegment(duration, a.p[axis], a.v[axis], a.a[axis], b.p[axis], b.v[axis], b.a[axis]);
    }
  }

  // The stance whose ground contact (or swing, after its toe-off) time t is in, from `from` on.
  auto stanceAt = [&](double t, std::size_t from) {
    while (from < n && t >= stances[from].toeOff && stances[from].toeOff >= 0 && t >= stances[from + 1].heelStrike) {
      ++from;
    }
    return from;
  };
  // The sensor's pose, angular rate and specific force at one instant, in stance `stance`.
  auto motionAt = [&](double t, std::size_t stance) {
    double th, thd, tha, ps, psd;
    angles(t, th, thd, tha, ps, psd);
    Kinematics k;
    const Stance& st = stances[stance];
    const bool swinging = stance < n && st.toeOff >= 0 && t > st.toeOff;
    if (swinging) {
      const double duration = stances[stance + 1].heelStrike - st.toeOff;
      const double u = t - st.toeOff;
      for (int axis = 0; axis < 3; ++axis) {
        double p, v, a;
        swings[stance][static_cast<std::size_t>(axis)].evaluate(u, p, v, a);
        k.p[axis] = p;
        k.v[axis] = v;
        k.a[axis] = a;
      }
      // Clearance: c * 64 tau^3 (1 - tau)^3, zero in value, rate and acceleration at both ends.
      const double c = spec.strides[stance].clearance_m;
      const double tau = u / duration;
      const double b = tau * (1 - tau);
      k.p.z() += c * 64 * b * b * b;
      k.v.z() += c * 64 * 3 * b * b * (1 - 2 * tau) / duration;
      k.a.z() += c * 64 * (6 * b * (1 - 2 * tau) * (1 - 2 * tau) - 6 * b * b) / (duration * duration);
    } else {
      k = onStance(st, t);
      if (spec.heelStrikeImpacts && st.heelStrike >= 0 && t >= st.heelStrike && t < st.footFlat) {
        // Heel-strike vibration z = g(u) sin(w u), g = A (u/tau)^2 exp(-u/tau): it starts with zero
        // displacement, rate and acceleration (no velocity step the accelerometer could not see) and has
        // died out (< 1e-5 m) by foot-flat.
        constexpr double kAmplitude = 0.00015;  // about 20 m/s^2 peak (Voloshin 2000: 0.5-3 g at the foot)
        constexpr double kTau = 0.004;
        constexpr double kOmega = 2 * std::numbers::pi * 20;
        const double u = t - st.heelStrike;
        const double e = kAmplitude * std::exp(-u / kTau) / (kTau * kTau);
        const double g0 = e * u * u;
        const double g1 = e * (2 * u - u * u / kTau);
        const double g2 = e * (2 - 4 * u / kTau + u * u / (kTau * kTau));
        const double s = std::sin(kOmega * u);
        const double co = std::cos(kOmega * u);
        k.p.z() += g0 * s;
        k.v.z() += g1 * s + g0 * kOmega * co;
        k.a.z() += g2 * s + 2 * g1 * kOmega * co - g0 * kOmega * kOmega * s;
      }
    }
    const Roll roll = swinging ? Roll{} : footFlatRoll(st, rollAmplitude, t);
    const Eigen::Matrix3d footToNav = yawRotation(ps) * pitchRotation(th) * rollRotation(roll.angle);
    const Eigen::Vector3d omegaNav = psd * Eigen::Vector3d::UnitZ() +
                                     thd * (yawRotation(ps) * -Eigen::Vector3d::UnitY()) +
                                     roll.rate * (yawRotation(ps) * pitchRotation(th) * Eigen::Vector3d::UnitX());
    MotionSample m;
    m.time_s = t;
    m.sensorToNav = (Eigen::Quaterniond(footToNav) * spec.sensorToFoot).normalized();
    m.position_m = k.p;
    m.angularRate_radps = m.sensorToNav.conjugate() * omegaNav;
    m.specificForce_mps2 = m.sensorToNav.conjugate() * (k.a + Eigen::Vector3d(0, 0, gravity));
    return m;
  };

  // Each sample's rate and specific force are their means over the sample's interval, centred on its
  // time: the output of a sensor with an ideal anti-aliasing filter (its delta-angle and delta-velocity
  // over the interval, divided by it). Sampled at single instants, the heel strike's ringing (4 ms
  // decay: content well above 100 Hz) aliased at the same phase every stride, a velocity step the
  // samples integrate to that no real sensor shows: an ideal sensor's walk climbed 2 mm a stride at
  // 200 Hz (41 mm over walk-120's 20 strides; 0.25 mm a stride without impacts, 0.01 at 1000 Hz).
  // The pose stays the one at the sample's time. Where the motion is smooth, the mean differs from the
  // instant by dt^2 / 24 times its second derivative.
  constexpr int kSubsamples = 8;
  WalkTruth truth;
  const auto samples = static_cast<std::size_t>(std::floor(end * rateHz)) + 1;
  truth.motion.reserve(samples);
  std::size_t stance = 0;
  for (std::size_t i = 0; i < samples; ++i) {
    const double t = static_cast<double>(i) / rateHz;
    const double from = std::max(0.0, t - 0.5 / rateHz), to = std::min(end, t + 0.5 / rateHz);
    stance = stanceAt(from, stance);
    Eigen::Vector3d rate = Eigen::Vector3d::Zero(), force = Eigen::Vector3d::Zero();
    for (int j = 0; j < kSubsamples; ++j) {
      const double tj = from + (j + 0.5) / kSubsamples * (to - from);
      const MotionSample mj = motionAt(tj, stanceAt(tj, stance));
      rate += mj.angularRate_radps;
      force += mj.specificForce_mps2;
    }
    MotionSample m = motionAt(t, stanceAt(t, stance));
    m.angularRate_radps = rate / kSubsamples;
    m.specificForce_mps2 = force / kSubsamples;
    truth.motion.push_back(m);
  }

  // Positions relative to the start (interfaces.md: trajectories start at the origin).
  const Eigen::Vector3d origin = truth.motion.front().position_m;
  for (MotionSample& m : truth.motion) m.position_m -= origin;
  auto flatPosition = [&](const Stance& st) -> Eigen::Vector3d {
    return (st.heel + yawRotation(st.yaw) * pitchRotation(st.slope) * spec.sensorFromHeel_m) - origin;
  };
  for (std::size_t k = 1; k <= n; ++k) {
    StrideTruth s;
    const Stance& prev = stances[k - 1];
    const Stance& st = stances[k];
    s.heelStrike_s = st.heelStrike;
    s.footFlat_s = st.footFlat;
    s.heelOff_s = st.heelOff;
    s.toeOff_s = st.toeOff;
    s.previousHeelOff_s = prev.heelOff;
    s.previousToeOff_s = prev.toeOff;
    s.startPosition_m = flatPosition(prev);
    s.endPosition_m = flatPosition(st);
    s.length_m = (s.endPosition_m - s.startPosition_m).head<2>().norm();
    s.heightChange_m = s.endPosition_m.z() - s.startPosition_m.z();
    s.duration_s = prev.heelStrike >= 0 ? st.heelStrike - prev.heelStrike : 0;
    s.turnDeg = spec.strides[k - 1].turnDeg;
    truth.distance_m += s.length_m;
    truth.strides.push_back(s);
  }
  return truth;
}

}  // namespace passo
