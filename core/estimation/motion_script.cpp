#include "estimation/motion_script.h"

#include <cmath>

namespace passo {

MotionScript::MotionScript(const Eigen::Quaterniond& start) : m_current(start.normalized()) {}

MotionScript& MotionScript::hold(double duration_s) {
  m_steps.push_back(Step{duration_s, m_current, Eigen::Vector3d::UnitX(), 0.0});
  return *this;
}

MotionScript& MotionScript::rotate(const Eigen::Vector3d& axisSensor, double angle_rad, double duration_s) {
  const Eigen::Vector3d axis = axisSensor.normalized();
  m_steps.push_back(Step{duration_s, m_current, axis, angle_rad});
  m_current = (m_current * Eigen::Quaterniond(Eigen::AngleAxisd(angle_rad, axis))).normalized();
  return *this;
}

MotionScript& MotionScript::rotateTo(const Eigen::Quaterniond& target, double duration_s) {
  Eigen::Quaterniond delta = m_current.conjugate() * target.normalized();  // in the sensor frame
  if (delta.w() < 0) delta.coeffs() = -delta.coeffs();                     // the shorter way round
  const Eigen::AngleAxisd aa(delta);
  if (aa.angle() < 1e-12) return hold(duration_s);
  return rotate(aa.axis(), aa.angle(), duration_s);
}

double MotionScript::duration_s() const {
  double total = 0;
  for (const Step& s : m_steps) total += s.duration_s;
  return total;
}

std::vector<MotionSample> MotionScript::sample(double rateHz, double gravity) const {
  std::vector<MotionSample> out;
  const double total = duration_s();
  const auto n = static_cast<std::size_t>(std::floor(total * rateHz)) + 1;
  out.reserve(n);
  std::size_t step = 0;
  double stepStart = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / rateHz;
    while (step + 1 < m_steps.size() && t >= stepStart + m_steps[step].duration_s) {
      stepStart += m_steps[step].duration_s;
      ++step;
    }
    MotionSample s;
    s.time_s = t;
    if (m_steps.empty()) {
      s.sensorToNav = m_current;
    } else {
      const Step& st = m_steps[step];
      // Minimum-jerk progress p(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 and its rate.
      const double tau = std::clamp((t - stepStart) / st.duration_s, 0.0, 1.0);
      const double p = tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
      const double dp = 30 * tau * tau * (1 - tau) * (1 - tau) / st.duration_s;
      s.sensorToNav = (st.start * Eigen::Quaterniond(Eigen::AngleAxisd(p * st.angle_rad, st.axis))).normalized();
      s.angularRate_radps = st.axis * (dp * st.angle_rad);  // rotation about a fixed sensor axis
    }
    s.specificForce_mps2 = s.sensorToNav.conjugate() * Eigen::Vector3d(0, 0, gravity);
    out.push_back(s);
  }
  return out;
}

}  // namespace passo
