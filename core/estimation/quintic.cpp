#include "estimation/quintic.h"

#include <algorithm>

namespace passo {

QuinticSegment::QuinticSegment(double duration, double p0, double v0, double a0, double p1, double v1, double a1)
    : m_duration(duration) {
  // Coefficients of p(t) = sum c_i t^i from the six boundary conditions (closed form).
  const double t = duration;
  const double t2 = t * t;
  const double t3 = t2 * t;
  const double t4 = t3 * t;
  const double t5 = t4 * t;
  m_c[0] = p0;
  m_c[1] = v0;
  m_c[2] = a0 / 2;
  m_c[3] = (20 * (p1 - p0) - (8 * v1 + 12 * v0) * t - (3 * a0 - a1) * t2) / (2 * t3);
  m_c[4] = (30 * (p0 - p1) + (14 * v1 + 16 * v0) * t + (3 * a0 - 2 * a1) * t2) / (2 * t4);
  m_c[5] = (12 * (p1 - p0) - (6 * v1 + 6 * v0) * t - (a0 - a1) * t2) / (2 * t5);
}

void QuinticSegment::evaluate(double t, double& p, double& v, double& a) const {
  const double x = std::clamp(t, 0.0, m_duration);
  const double* c = m_c;
  p = c[0] + x * (c[1] + x * (c[2] + x * (c[3] + x * (c[4] + x * c[5]))));
  v = c[1] + x * (2 * c[2] + x * (3 * c[3] + x * (4 * c[4] + x * 5 * c[5])));
  a = 2 * c[2] + x * (6 * c[3] + x * (12 * c[4] + x * 20 * c[5]));
}

}  // namespace passo
