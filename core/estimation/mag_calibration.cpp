#include "estimation/mag_calibration.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>

namespace passo {

namespace {

using Vector10 = Eigen::Matrix<double, 10, 1>;

// Symmetric square root of a symmetric positive definite matrix.
Eigen::Matrix3d sqrtSpd(const Eigen::Matrix3d& m) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m);
  return eig.eigenvectors() * eig.eigenvalues().cwiseMax(0).cwiseSqrt().asDiagonal() * eig.eigenvectors().transpose();
}

double median(std::vector<double> v) {
  auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// Levenberg-Marquardt on r = |W (u - c)| - 1 over W (symmetric, 6) and c (3).
Ellipsoid refine(const std::vector<Eigen::Vector3d>& u, Ellipsoid e) {
  using Vector9 = Eigen::Matrix<double, 9, 1>;
  using Matrix9 = Eigen::Matrix<double, 9, 9>;
  constexpr std::array<std::pair<int, int>, 6> kEntries{{{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}}};
  auto cost = [&](const Ellipsoid& x) {
    double c = 0;
    for (const Eigen::Vector3d& p : u) c += std::pow((x.shape * (p - x.centre)).norm() - 1, 2);
    return c;
  };
  double lambda = 1e-3;
  double current = cost(e);
  for (int iteration = 0; iteration < 100; ++iteration) {
    Matrix9 jtj = Matrix9::Zero();
    Vector9 jtr = Vector9::Zero();
    for (const Eigen::Vector3d& p : u) {
      const Eigen::Vector3d d = p - e.centre;
      const Eigen::Vector3d v = e.shape * d;
      const double norm = v.norm();
      Vector9 j;
      for (std::size_t k = 0; k < kEntries.size(); ++k) {
        const auto [a, b] = kEntries[k];
        j[static_cast<Eigen::Index>(k)] = (a == b ? v[a] * d[a] : v[a] * d[b] + v[b] * d[a]) / norm;
      }
      j.tail<3>() = -(e.shape * v) / norm;
      jtj += j * j.transpose();
      jtr += j * (norm - 1);
    }
    bool improved = false;
    while (lambda < 1e12) {
      Matrix9 damped = jtj;
      damped.diagonal() += lambda * jtj.diagonal().cwiseMax(1e-15);
      const Vector9 step = damped.ldlt().solve(-jtr);
      Ellipsoid next = e;
      for (std::size_t k = 0; k < kEntries.size(); ++k) {
        const auto [a, b] = kEntries[k];
        next.shape(a, b) += step[static_cast<Eigen::Index>(k)];
        if (a != b) next.shape(b, a) = next.shape(a, b);
      }
      next.centre += step.tail<3>();
      const double c = cost(next);
      if (c < current) {
        improved = current - c > 1e-14 * std::max(1e-300, current);
        e = next;
        current = c;
        lambda = std::max(lambda / 10, 1e-12);
        break;
      }
      lambda *= 10;
    }
    if (!improved) break;
  }
  return e;
}

}  // namespace

Result<Ellipsoid> fitEllipsoid(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 10) return fail("an ellipsoid fit needs at least 10 samples");
  // Centre and scale the data first: the normal equations of raw counts are badly conditioned.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  double scale = 0;
  for (const Eigen::Vector3d& p : points) scale += (p - mean).norm();
  scale /= static_cast<double>(points.size());
  if (scale <= 0) return fail("the magnetometer never changed: no rotation in the session");

  Eigen::Matrix<double, 10, 10> s = Eigen::Matrix<double, 10, 10>::Zero();
  for (const Eigen::Vector3d& raw : points) {
    const Eigen::Vector3d p = (raw - mean) / scale;
    Vector10 d;
    d << p.x() * p.x(), p.y() * p.y(), p.z() * p.z(), 2 * p.y() * p.z(), 2 * p.x() * p.z(), 2 * p.x() * p.y(),
        2 * p.x(), 2 * p.y(), 2 * p.z(), 1;
    s += d * d.transpose();
  }
  const Eigen::Matrix<double, 6, 6> s11 = s.topLeftCorner<6, 6>();
  const Eigen::Matrix<double, 6, 4> s12 = s.topRightCorner<6, 4>();
  const Eigen::Matrix<double, 4, 4> s22 = s.bottomRightCorner<4, 4>();
  const Eigen::Matrix<double, 4, 6> s22InvS21 = s22.ldlt().solve(s12.transpose());
  const Eigen::Matrix<double, 6, 6> reduced = s11 - s12 * s22InvS21;
  // The constraint matrix C1 of Li & Griffiths for k = 4.
  Eigen::Matrix<double, 6, 6> c1 = Eigen::Matrix<double, 6, 6>::Zero();
  c1.topLeftCorner<3, 3>() << -1, 1, 1, 1, -1, 1, 1, 1, -1;
  c1.bottomRightCorner<3, 3>() = -4 * Eigen::Matrix3d::Identity();
  const Eigen::EigenSolver<Eigen::Matrix<double, 6, 6>> eig(c1.inverse() * reduced);
  Eigen::Index best = -1;
  for (Eigen::Index i = 0; i < 6; ++i) {
    if (eig.eigenvalues()[i].real() > 0 && (best < 0 || eig.eigenvalues()[i].real() > eig.eigenvalues()[best].real())) {
      best = i;
    }
  }
  if (best < 0) return fail("the magnetometer samples do not lie on an ellipsoid");
  const Eigen::Matrix<double, 6, 1> v1 = eig.eigenvectors().col(best).real();
  const Eigen::Matrix<double, 4, 1> v2 = -s22InvS21 * v1;

  Eigen::Matrix3d m;
  m << v1[0], v1[5], v1[4], v1[5], v1[1], v1[3], v1[4], v1[3], v1[2];
  const Eigen::Vector3d n(v2[0], v2[1], v2[2]);
  const double d = v2[3];
  const Eigen::Vector3d centre = -m.lu().solve(n);
  const double k = centre.dot(m * centre) - d;  // (x - c)^T M (x - c) = k
  Eigen::Matrix3d normalised = m / k;
  if (normalised.determinant() <= 0 || normalised.trace() <= 0) {
    return fail("the magnetometer samples do not lie on an ellipsoid");
  }
  Ellipsoid out;
  out.shape = sqrtSpd(normalised) / scale;  // back to the input units
  out.centre = centre * scale + mean;
  return out;
}

double sphereCoveragePct(const std::vector<Eigen::Vector3d>& vectors) {
  // 10 bands equal in z (equal area, Archimedes) x 20 sectors in azimuth.
  constexpr int kBands = 10;
  constexpr int kSectors = 20;
  std::array<bool, kBands * kSectors> hit{};
  for (const Eigen::Vector3d& v : vectors) {
    const Eigen::Vector3d u = v.normalized();
    const int band = std::clamp(static_cast<int>((u.z() + 1) / 2 * kBands), 0, kBands - 1);
    const double azimuth = std::atan2(u.y(), u.x()) + std::numbers::pi;
    const int sector = std::clamp(static_cast<int>(azimuth / (2 * std::numbers::pi) * kSectors), 0, kSectors - 1);
    hit[static_cast<std::size_t>(band * kSectors + sector)] = true;
  }
  return 100.0 * static_cast<double>(std::count(hit.begin(), hit.end(), true)) / (kBands * kSectors);
}

namespace {

// The rotation R (magnetometer to accelerometer axes) and the constant c minimising
// sum (g_k . R m_k - c)^2 over unit gravity and field directions: Gauss-Newton on a rotation-vector
// increment, R <- R exp([delta]x). Empty when the orientations do not determine it.
std::optional<Eigen::Matrix3d> dipAlignment(const std::vector<Eigen::Vector3d>& g,
                                            const std::vector<Eigen::Vector3d>& m) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  double c = 0;
  for (std::size_t k = 0; k < g.size(); ++k) c += g[k].dot(m[k]);
  c /= static_cast<double>(g.size());
  for (int iteration = 0; iteration < 20; ++iteration) {
    Eigen::Matrix4d jtj = Eigen::Matrix4d::Zero();
    Eigen::Vector4d jtr = Eigen::Vector4d::Zero();
    for (std::size_t k = 0; k < g.size(); ++k) {
      const Eigen::Vector3d gInMag = r.transpose() * g[k];
      Eigen::Vector4d j;
      j << m[k].cross(gInMag), -1.0;  // d/d delta of g . R (m + delta x m) = (m x R^T g) . delta
      const double residual = gInMag.dot(m[k]) - c;
      jtj += j * j.transpose();
      jtr += j * residual;
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(jtj);
    if (eig.eigenvalues().minCoeff() < 1e-6 * eig.eigenvalues().maxCoeff()) return std::nullopt;
    const Eigen::Vector4d step = -jtj.ldlt().solve(jtr);
    const Eigen::Vector3d delta = step.head<3>();
    if (delta.norm() > 1e-12) r = r * Eigen::AngleAxisd(delta.norm(), delta.normalized()).toRotationMatrix();
    c += step(3);
    if (delta.norm() < 1e-9) break;
  }
  return r;
}

// Aligns `cal` (softIron <- softIron R^T, so that applyMag gives R m) with the accelerometer, from the
// session's slow moments: |f| within 3 % of its median (little besides gravity).
std::optional<double> alignWithAccelerometer(const Recording& session, const std::vector<bool>& inlier,
                                             const std::optional<AccelCalibration>& accel, MagCalibration& cal) {
  if (session.acc.size() != session.mag.size()) return std::nullopt;
  std::vector<Eigen::Vector3d> f(session.size());
  std::vector<double> norms(session.size());
  for (std::size_t k = 0; k < session.size(); ++k) {
    f[k] = accel ? applyAccel(*accel, session.acc[k]) : session.acc[k];
    norms[k] = f[k].norm();
  }
  std::vector<double> sorted = norms;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const double median = sorted[sorted.size() / 2];
  std::vector<Eigen::Vector3d> g, m;
  for (std::size_t k = 0; k < session.size(); ++k) {
    if (!inlier[k] || std::abs(norms[k] / median - 1) > 0.03) continue;
    g.push_back(f[k] / norms[k]);
    m.push_back(applyMag(cal, session.mag[k]).normalized());
  }
  if (g.size() < 50) return std::nullopt;
  const auto r = dipAlignment(g, m);
  if (!r) return std::nullopt;
  cal.softIron = cal.softIron * r->transpose();
  return Eigen::AngleAxisd(*r).angle() * 180 / std::numbers::pi;
}

}  // namespace

Result<MagCalibrationResult> calibrateMagnetometer(const Recording& session, const MagCalibrationSettings& settings) {
  if (!session.hasMag()) return fail("the session has no magnetometer columns (mag_x, mag_y, mag_z)");
  if (session.size() < settings.minSamples) {
    return fail("too few magnetometer samples for a calibration: " + std::to_string(session.size()) + ", at least " +
                std::to_string(settings.minSamples) + " needed");
  }
  auto fitted = fitEllipsoid(session.mag);
  if (!fitted) return tl::unexpected(fitted.error());
  Ellipsoid fit = *fitted;

  // Reject samples far from the fitted surface (a passing phone, a metal table leg), robustly, and fit
  // again without them, until the samples kept stop changing. One pass is not enough: a disturbance in a
  // tenth of the samples pulls the first fit towards itself, and its own samples then look close to it (a
  // phone carried past for 8 s of a minute: half of its samples kept and the field's direction 0.9 deg off
  // after one pass; all of its strong part rejected and 0.03 deg after the passes, as undisturbed).
  std::vector<Eigen::Vector3d> inliers;
  std::vector<bool> isInlier(session.size(), false);
  for (int pass = 0; pass < settings.maxRejectionPasses; ++pass) {
    std::vector<double> residual(session.size());
    for (std::size_t i = 0; i < session.size(); ++i) {
      residual[i] = (fit.shape * (session.mag[i] - fit.centre)).norm() - 1;
    }
    std::vector<double> absolute(residual.size());
    std::transform(residual.begin(), residual.end(), absolute.begin(), [](double r) { return std::abs(r); });
    const double sigma = std::max(1.4826 * median(absolute), 1e-9);
    std::vector<bool> kept(session.size(), false);
    for (std::size_t i = 0; i < session.size(); ++i) kept[i] = std::abs(residual[i]) <= settings.outlierSigmas * sigma;
    if (kept == isInlier) break;
    isInlier = std::move(kept);
    inliers.clear();
    for (std::size_t i = 0; i < session.size(); ++i) {
      if (isInlier[i]) inliers.push_back(session.mag[i]);
    }
    auto algebraic = fitEllipsoid(inliers);
    if (!algebraic) return tl::unexpected(algebraic.error());
    fit = refine(inliers, *algebraic);
  }

  MagCalibrationResult result;
  result.used = inliers.size();
  result.rejected = session.size() - inliers.size();
  MagCalibration& cal = result.calibration;
  cal.hardIron = fit.centre;
  cal.softIron = fit.shape.inverse() / settings.fieldUt;  // |soft^-1 (u - h)| = field
  cal.fieldUt = settings.fieldUt;
  cal.method = "ellipsoid";
  double sumSq = 0;
  std::vector<Eigen::Vector3d> directions;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& u : inliers) {
    const Eigen::Vector3d m = applyMag(cal, u);
    sumSq += std::pow(m.norm() - settings.fieldUt, 2);
    directions.push_back(m);
    scatter += m.normalized() * m.normalized().transpose();
  }
  cal.residualUt = std::sqrt(sumSq / static_cast<double>(inliers.size()));
  result.coveragePct = sphereCoveragePct(directions);
  result.planarity = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter / static_cast<double>(inliers.size()))
                         .eigenvalues()
                         .minCoeff();
  // Too little of the sphere leaves the soft iron undetermined: refuse, and say what to do.
  if (result.coveragePct < settings.minCoveragePct) {
    std::ostringstream why;
    why << "the rotation covered only " << result.coveragePct << " % of the sphere (at least "
        << settings.minCoveragePct << " % needed, " << inliers.size() << " samples over " << session.durationS()
        << " s): turn the sensor through every orientation and calibrate again";
    return fail(why.str());
  }
  if (result.planarity < settings.minPlanarity) {
    return fail("the rotation stayed mostly in one plane (" + std::to_string(session.durationS()) +
                " s looked at): tilt the sensor through every orientation, not only about one axis");
  }
  if (settings.alignToAccelerometer) {
    result.alignmentDeg = alignWithAccelerometer(session, isInlier, settings.accel, cal);
    if (!result.alignmentDeg) {
      result.warnings.emplace_back(
          "the magnetometer could not be aligned with the accelerometer (too few slow moments): headings may be off "
          "by the axes' misalignment");
    }
  }
  if (result.rejected > session.size() / 10) {
    // When, so that the clinician can tell what it was (a phone carried past, a chair's frame): the middle
    // 80 % of the rejected samples.
    std::vector<double> when;
    for (std::size_t i = 0; i < session.size(); ++i) {
      if (!isInlier[i]) when.push_back(session.time_s[i]);
    }
    std::ostringstream why;
    why << std::fixed << std::setprecision(1) << result.rejected << " samples were rejected as disturbed (most between "
        << when[when.size() / 10] << " and " << when[when.size() * 9 / 10] << " s): calibrate away from metal and "
        << "electronics";
    result.warnings.push_back(why.str());
  }
  return result;
}

}  // namespace passo
