#pragma once

namespace passo {

// A quintic polynomial on [0, T] matching value, first and second derivative at both ends
// (C2-continuous joins: smooth rate and acceleration for the simulator's trajectories).
class QuinticSegment {
 public:
  QuinticSegment() = default;
  QuinticSegment(double duration, double p0, double v0, double a0, double p1, double v1, double a1);

  // Value, first and second derivative at time t in [0, T] (clamped).
  void evaluate(double t, double& p, double& v, double& a) const;

 private:
  double m_duration = 1;
  double m_c[6] = {0, 0, 0, 0, 0, 0};
};

}  // namespace passo
