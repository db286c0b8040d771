#include "estimation/navigation_filter.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

#include <Eigen/Cholesky>

#include "estimation/rotations.h"

namespace passo {

namespace {

using Matrix15 = Eigen::Matrix<double, 15, 15>;
using Vector15 = Eigen::Matrix<double, 15, 1>;
constexpr int kP = 0;  // error-state layout: position, velocity, attitude, acc bias, gyro bias
constexpr int kV = 3;
constexpr int kTheta = 6;
constexpr int kBa = 9;
constexpr int kBg = 12;

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();
// A measurement's noise that leaves its state as it was (a velocity known to a metre a second).
constexpr double kNoInformationMps = 1.0;

struct State {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Eigen::Vector3d ba = Eigen::Vector3d::Zero();
  Eigen::Vector3d bg = Eigen::Vector3d::Zero();
};

// Applies an error-state correction to a nominal state (attitude error in the nav frame).
void inject(State& s, const Vector15& dx) {
  s.p += dx.segment<3>(kP);
  s.v += dx.segment<3>(kV);
  s.q = (rotationVector(dx.segment<3>(kTheta)) * s.q).normalized();
  s.ba += dx.segment<3>(kBa);
  s.bg += dx.segment<3>(kBg);
}

// How long the stance that starts at sample `first` goes without a vertical update: the loading response,
// but never more than half the stance, so a brief foot-flat (a brisk walk's, an equinus gait's: a tenth of a
// second) still has its height held; the sole's compression is over by mid-stance.
double loadingResponseOf(const std::vector<double>& time_s, const std::vector<bool>& stationary, std::size_t first,
                         double loadingResponseS) {
  std::size_t last = first;
  while (last + 1 < stationary.size() && stationary[last + 1]) ++last;
  return std::min(loadingResponseS, 0.5 * (time_s[last] - time_s[first]));
}

// After a gap the attitude is unknown by however much the foot turned in it (a swing turns it by tens of
// degrees): the first stance after it aligns the tilt again on gravity, as at the start, by the smallest
// rotation (about a horizontal axis, so the heading is kept), with the velocity zero and the tilt's
// covariance fresh. `meanF`: the specific force averaged over that stance.
void realignTilt(State& s, Matrix15& P, const Eigen::Vector3d& meanF, double initialTiltVar) {
  s.q = (Eigen::Quaterniond::FromTwoVectors(s.q * meanF, kUp) * s.q).normalized();
  s.v.setZero();
  for (int i : {kV, kV + 1, kV + 2, kTheta, kTheta + 1}) {
    P.row(i).setZero();
    P.col(i).setZero();
  }
  P.block<3, 3>(kV, kV).diagonal().setConstant(1e-4);
  P(kTheta, kTheta) = P(kTheta + 1, kTheta + 1) = initialTiltVar;
}

// The zero-velocity update (Foxlin 2005), z = v = 0 with noise `sigma` per axis, with one departure from
// the optimal gain: the height is corrected by the vertical velocity residual alone, as the seed's per-stride
// velocity de-drift does it (Sabatini et al. 2005; x-io's Gait-Tracking the same), never by the horizontal
// one. The 15-state model reads a horizontal residual at stance as a tilt error held through the swing, and
// such a tilt tilts the whole stride: its end is off in height by the tilt times the stride's length, which
// the optimal gain corrects. A real foot sensor's swing-time errors (scale factors and cross-couplings under
// up to 5 g and 600 deg/s, which the model does not hold) leave horizontal residuals of the same sign at
// every stance, and the optimal gain turned them into a climb: x-io's level loops rose 19 and 16 mm a stride
// (0.31 and 0.53 m at their end, an incline of 1.2 % on a level floor; 0.12 and 0.10 m now, with the loading
// response below). The tilt and the horizontal position still take the horizontal residual. On the simulated
// walks, whose only errors are the model's, the end heights move by under 3 cm, 11 of 12 towards level (the
// treadmill's incline RMSE 0.03 -> 0.07 %); with uncalibrated simulated units neither gain holds the height
// better. The gain is not the optimal one, so the covariance takes Joseph's form, which holds for any gain:
// (I - K H) P (I - K H)^T + K R K^T. For the optimal gain less the entries d (the height's row, horizontal
// columns) that is the optimal update plus d^T S d on the height's variance, S the innovation's covariance:
// the cross terms cancel, because the optimal gain satisfies K S = P H^T.
Vector15 zeroVelocityUpdate(Matrix15& P, const Eigen::Vector3d& velocity, const Eigen::Vector3d& sigma) {
  const Eigen::Matrix<double, 3, 15> pv = P.middleRows<3>(kV);
  Eigen::Matrix3d s = pv.middleCols<3>(kV);
  s.diagonal() += sigma.cwiseAbs2();
  Eigen::Matrix<double, 15, 3> k = pv.transpose() * s.inverse();
  P -= k * pv;
  const Eigen::Vector3d d(k(kP + 2, 0), k(kP + 2, 1), 0);
  k(kP + 2, 0) = 0;
  k(kP + 2, 1) = 0;
  P(kP + 2, kP + 2) += d.dot(s * d);
  P = 0.5 * (P + P.transpose()).eval();
  return k * -velocity;
}

// The update of N states observed directly (from `first` on), innovation y, for a foot that stands (the
// zero-angular-rate and heading updates): it learns the biases and the attitude and never moves the foot,
// the gain's position and velocity rows zero (the zero-velocity update holds those). The optimal gain
// moves the position by the model's correlation of the gyro's bias or the heading with the whole walk's
// path (a heading error 100 m into a walk puts the foot 100 m x that error off): a revision of the past
// path, put into where the foot is now. A standing foot moved with every sample's noise (x-io's long loop:
// 17 cm down and 8 cm sideways in the 14 s it stands at its end), and through the smoother each stride
// took in the revision made at its end: the simulated loop's strides came out 0.31 cm RMSE, 0.04 cm held
// (outdoor 0.14 -> 0.04 cm). The end points lose what the revision knew (loop 0.08 -> 0.15 %, outdoor
// 0.01 -> 0.10 %). The filter stays consistent with the suboptimal gain through the Joseph form,
// P = (I - KH) P (I - KH)^T + K R K^T.
template <int N>
Vector15 updateHoldingTheFoot(Matrix15& P, int first, const Eigen::Matrix<double, N, 1>& y, double sigma) {
  using Gain = Eigen::Matrix<double, 15, N>;
  const Gain pht = P.middleCols<N>(first);
  Eigen::Matrix<double, N, N> s = P.block<N, N>(first, first);
  s.diagonal().array() += sigma * sigma;
  Gain k = pht * s.inverse();
  k.template middleRows<6>(kP).setZero();  // position and velocity
  const Matrix15 khp = k * pht.transpose();
  P += k * s * k.transpose() - khp - khp.transpose();
  P = 0.5 * (P + P.transpose()).eval();
  return k * y;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// The site's field seen at stance: strength and dip (angle below the horizontal), the references of the
// disturbance check. Dip needs only gravity, not heading, so it is known before navigation.
struct FieldReference {
  bool valid = false;
  double strength = 0;
  double dipRad = 0;
};

FieldReference fieldReference(const Recording& si, const std::vector<bool>& stationary) {
  std::vector<double> strength;
  std::vector<double> dip;
  for (std::size_t k = 0; k < si.size(); ++k) {
    if (!stationary[k]) continue;
    const double m = si.mag[k].norm();
    if (m <= 0) continue;
    strength.push_back(m);
    dip.push_back(std::asin(std::clamp(-si.mag[k].dot(si.acc[k].normalized()) / m, -1.0, 1.0)));
  }
  if (strength.size() < 10) return {};
  return {true, median(strength), median(dip)};
}

bool fieldTrustworthy(const FieldReference& ref, const Eigen::Vector3d& m, const Eigen::Vector3d& f,
                      const NavigationSettings& settings) {
  const double strength = m.norm();
  if (std::abs(strength - ref.strength) > settings.magStrengthTolerance * ref.strength) return false;
  const double dip = std::asin(std::clamp(-m.dot(f.normalized()) / strength, -1.0, 1.0));
  return std::abs(dip - ref.dipRad) * 180 / std::numbers::pi <= settings.magDipToleranceDeg;
}

// What the smoother needs of each swing step: the posterior at j, the transition j -> j+1, and the
// prior at j+1.
struct SmootherStep {
  std::size_t index;
  Matrix15 posterior;
  Matrix15 transition;
  Matrix15 prior;
};

// Rauch-Tung-Striebel backwards over one swing: e_j = P_j F_j^T P_{j+1|j}^-1 (e_{j+1} + correction_{j+1}),
// the correction being the update injected at the stance that ended the swing (Colomar, Nilsson and
// Handel 2012). Writes only the swing's own samples of `out`.
void smoothSwing(const std::vector<SmootherStep>& swing, const Vector15& correction, NavigationSolution& out) {
  Vector15 e = Vector15::Zero();
  Vector15 injected = correction;
  for (auto it = swing.rbegin(); it != swing.rend(); ++it) {
    const Vector15 y = it->prior.llt().solve(e + injected);
    e = it->posterior * (it->transition.transpose() * y);
    injected.setZero();
    const std::size_t j = it->index;
    out.position_m[j] += e.segment<3>(kP);
    out.velocity_mps[j] += e.segment<3>(kV);
    out.sensorToNav[j] = (rotationVector(e.segment<3>(kTheta)) * out.sensorToNav[j]).normalized();
  }
}

// Smooths swings on a second thread while the forward filter goes on: a swing's samples are final
// for the forward pass once the next stance begins, so the two never touch the same sample. On two
// cores this hides the smoother's cost (bench/README.md).
class SwingSmoother {
 public:
  explicit SwingSmoother(NavigationSolution& out) : m_out(out), m_worker([this] { run(); }) {}
  ~SwingSmoother() { finish(); }

  // Waits while kMaxQueued swings wait for the worker: the smoother is the slower of the two (1.2 s an
  // hour against the forward filter's 0.7), and each queued swing sample holds three 15x15 matrices
  // (5.4 kB). Unbounded, the queue held up to 40 % of an hour's swings: 230-700 MB from run to run on two
  // cores, as the scheduler went.
  void add(std::vector<SmootherStep> swing, const Vector15& correction) {
    {
      std::unique_lock lock(m_mutex);
      m_room.wait(lock, [this] { return m_jobs.size() < kMaxQueued; });
      m_jobs.push_back(Job{std::move(swing), correction});
    }
    m_wake.notify_one();
  }
  // Waits until every swing is smoothed.
  void finish() {
    {
      const std::lock_guard lock(m_mutex);
      m_done = true;
    }
    m_wake.notify_one();
    if (m_worker.joinable()) m_worker.join();
  }

 private:
  struct Job {
    std::vector<SmootherStep> swing;
    Vector15 correction;
  };
  void run() {
    while (true) {
      Job job;
      {
        std::unique_lock lock(m_mutex);
        m_wake.wait(lock, [this] { return m_done || !m_jobs.empty(); });
        if (m_jobs.empty()) return;
        job = std::move(m_jobs.front());
        m_jobs.pop_front();
      }
      m_room.notify_one();
      smoothSwing(job.swing, job.correction, m_out);
    }
  }

  NavigationSolution& m_out;
  std::mutex m_mutex;
  static constexpr std::size_t kMaxQueued = 8;
  std::condition_variable m_wake;
  std::condition_variable m_room;  // the queue has room again
  std::deque<Job> m_jobs;
  bool m_done = false;
  std::thread m_worker;  // last: starts once the members it uses exist
};

}  // namespace

Result<NavigationSolution> navigate(const Recording& si, const std::vector<bool>& stationary,
                                    const NavigationSettings& settings) {
  const std::size_t n = si.size();
  if (n < 2 || stationary.size() != n) return fail("the recording is too short to analyse");
  const auto firstStill = std::find(stationary.begin(), stationary.end(), true);
  if (firstStill == stationary.end()) {
    return fail("the foot never stands still: no zero-velocity period to align on (is the sensor on a foot?)");
  }

  // Initial alignment on the first still stretch: tilt from gravity, heading from the magnetometer when
  // there is one, gyro bias from the rest.
  const auto begin = static_cast<std::size_t>(firstStill - stationary.begin());
  std::size_t end = begin;
  Eigen::Vector3d meanF = Eigen::Vector3d::Zero();
  Eigen::Vector3d meanW = Eigen::Vector3d::Zero();
  Eigen::Vector3d meanM = Eigen::Vector3d::Zero();
  while (end < n && stationary[end]) {
    meanF += si.acc[end];
    meanW += si.gyr[end];
    if (si.hasMag()) meanM += si.mag[end];
    ++end;
  }
  const double count = static_cast<double>(end - begin);
  meanF /= count;
  meanW /= count;
  meanM /= count;

  NavigationSolution out;
  State s;
  s.q = Eigen::Quaterniond::FromTwoVectors(meanF, kUp);
  const FieldReference reference =
      settings.useMagnetometer && si.hasMag() ? fieldReference(si, stationary) : FieldReference{};
  if (reference.valid) {
    const Eigen::Vector3d m = s.q * meanM;  // horizontal part points to magnetic north (+y in ENU)
    s.q = (Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2 - std::atan2(m.y(), m.x()), kUp)) * s.q)
              .normalized();
    out.headingFromMagnetometer = true;
  }
  if ((si.time_s[end - 1] - si.time_s[begin]) >= settings.zaruAfterS) s.bg = meanW;

  Matrix15 P = Matrix15::Zero();
  P.block<3, 3>(kP, kP).diagonal().setConstant(1e-8);
  P.block<3, 3>(kV, kV).diagonal().setConstant(1e-4);
  constexpr double kInitialTiltVar = 1e-4;
  P.block<3, 3>(kTheta, kTheta).diagonal() << kInitialTiltVar, kInitialTiltVar, reference.valid ? 0.01 : 1e-8;
  P.block<3, 3>(kBa, kBa).diagonal().setConstant(settings.initialAccBias * settings.initialAccBias);
  P.block<3, 3>(kBg, kBg).diagonal().setConstant(settings.initialGyrBias * settings.initialGyrBias);

  out.time_s.resize(n);
  out.position_m.resize(n);
  out.velocity_mps.resize(n);
  out.sensorToNav.resize(n);
  const double t0 = si.time_s.front();
  // Navigation starts at the first stance, where the alignment holds. A recording started mid-stride
  // (the patient already walking) has samples before it whose attitude is unknown: integrating them
  // from the stance's attitude would carry the swing's rotation, tens of degrees, into every stride's
  // tilt. They keep the initial state (the first, partial stride is left out of the summary anyway).
  for (std::size_t k = 0; k <= begin; ++k) {
    out.time_s[k] = si.time_s[k] - t0;
    out.position_m[k] = s.p;
    out.velocity_mps[k] = s.v;
    out.sensorToNav[k] = s.q;
  }

  std::vector<SmootherStep> swing;
  swing.reserve(256);
  std::optional<SwingSmoother> smoother;
  if (settings.smooth) smoother.emplace(out);
  struct History {
    bool valid = false;
    double dt = 0;
    Eigen::Vector3d acc = Eigen::Vector3d::Zero();  // nav acceleration one step before the previous
    Eigen::Vector3d v = Eigen::Vector3d::Zero();    // velocity one step before the previous
    Eigen::Vector3d w = Eigen::Vector3d::Zero();    // corrected rate of the sample before the last
  } history;
  bool realignAfterGap = false;
  Eigen::Vector3d previousAcc = s.q * (si.acc[begin] - s.ba) - settings.gravityMps2 * kUp;
  double stillSince = si.time_s[begin];
  double loadingResponse = 0;  // of the stance under way (the first, standing, has none)
  double quietSince = si.time_s[begin];
  const double gyrVar = settings.gyrNoise * settings.gyrNoise;
  const double accVar = settings.accNoise * settings.accNoise;
  const double baVar = settings.accBiasWalk * settings.accBiasWalk;
  const double bgVar = settings.gyrBiasWalk * settings.gyrBiasWalk;

  for (std::size_t k = begin + 1; k < n; ++k) {
    if (settings.cancel && k % 4096 == 0 && settings.cancel->load(std::memory_order_relaxed)) {
      return fail("cancelled");
    }
    out.time_s[k] = si.time_s[k] - t0;
    const double dt = si.time_s[k] - si.time_s[k - 1];
    // The smoother needs the steps of a swing, up to and including the one into the stance that ends
    // it; a step from stance to stance is never smoothed, so nothing of it is kept.
    const bool keepStep =
        settings.smooth && dt > 0 && dt <= settings.maxIntegrationGapS && !(stationary[k - 1] && stationary[k]);
    Matrix15 posterior;
    if (keepStep) posterior = P;
    Matrix15 F = Matrix15::Identity();
    Matrix15 prior;
    if (dt > settings.maxIntegrationGapS) {
      // A gap: hold the state, never integrate across it; the foot may have moved meanwhile.
      out.gapsBefore.push_back(k);
      P.block<3, 3>(kP, kP).diagonal().array() += 1.0;
      P.block<3, 3>(kV, kV).diagonal().array() += 1.0;
      P.block<3, 3>(kTheta, kTheta).diagonal().array() += 0.01;
      swing.clear();
      history.valid = false;
      realignAfterGap = true;
      previousAcc = s.q * (si.acc[k] - s.ba) - settings.gravityMps2 * kUp;
    } else if (dt > 0) {
      // Strapdown mechanisation, third order: the rotation vector of a linearly changing rate with its
      // coning term, (w0 + w1) dt/2 + (w0 x w1) dt^2/12 (Savage 1998, "Strapdown inertial navigation
      // integration algorithm design"); velocity and position by the three-point Adams-Moulton rule
      // dt (5 x_k + 8 x_k-1 - x_k-2) / 12 over evenly spaced samples, trapezoidal otherwise. At 200 Hz a
      // brisk swing loses millimetres per stride to a plain trapezoid.
      const bool even = history.valid && std::abs(history.dt - dt) <= 0.05 * dt;
      const Eigen::Vector3d w0 = si.gyr[k - 1] - s.bg;
      const Eigen::Vector3d w1 = si.gyr[k] - s.bg;
      const Eigen::Vector3d angle =
          even ? Eigen::Vector3d(dt * (5 * w1 + 8 * w0 - history.w) / 12) : Eigen::Vector3d(0.5 * (w0 + w1) * dt);
      s.q = (s.q * rotationVector(angle + w0.cross(w1) * (dt * dt / 12))).normalized();
      const Eigen::Matrix3d r = s.q.toRotationMatrix();
      const Eigen::Vector3d specificNav = r * (si.acc[k] - s.ba);
      const Eigen::Vector3d acc = specificNav - settings.gravityMps2 * kUp;
      const Eigen::Vector3d v = even ? Eigen::Vector3d(s.v + dt * (5 * acc + 8 * previousAcc - history.acc) / 12)
                                     : Eigen::Vector3d(s.v + 0.5 * (previousAcc + acc) * dt);
      s.p += even ? Eigen::Vector3d(dt * (5 * v + 8 * s.v - history.v) / 12) : Eigen::Vector3d(0.5 * (s.v + v) * dt);
      history = {true, dt, previousAcc, s.v, w0};
      s.v = v;
      previousAcc = acc;

      const Eigen::Matrix3d velFromTheta = -skew(specificNav) * dt;
      const Eigen::Matrix3d velFromBa = -r * dt;
      const Eigen::Matrix3d thetaFromBg = -r * dt;
      F.block<3, 3>(kP, kV) = Eigen::Matrix3d::Identity() * dt;
      F.block<3, 3>(kV, kTheta) = velFromTheta;
      F.block<3, 3>(kV, kBa) = velFromBa;
      F.block<3, 3>(kTheta, kBg) = thetaFromBg;
      // P = F P F^T with F = I plus four 3x3 blocks: row blocks, then column blocks, an eighth of the
      // arithmetic of the dense product (the filter's cost per sample; bench/README.md).
      const Matrix15 fp = [&]() -> Matrix15 {
        Matrix15 m = P;
        m.middleRows<3>(kP) += dt * P.middleRows<3>(kV);
        m.middleRows<3>(kV) += velFromTheta * P.middleRows<3>(kTheta) + velFromBa * P.middleRows<3>(kBa);
        m.middleRows<3>(kTheta) += thetaFromBg * P.middleRows<3>(kBg);
        return m;
      }();
      P = fp;
      P.middleCols<3>(kP) += dt * fp.middleCols<3>(kV);
      P.middleCols<3>(kV) +=
          fp.middleCols<3>(kTheta) * velFromTheta.transpose() + fp.middleCols<3>(kBa) * velFromBa.transpose();
      P.middleCols<3>(kTheta) += fp.middleCols<3>(kBg) * thetaFromBg.transpose();
      P.block<3, 3>(kV, kV).diagonal().array() += accVar * dt;
      P.block<3, 3>(kTheta, kTheta).diagonal().array() += gyrVar * dt;
      P.block<3, 3>(kBa, kBa).diagonal().array() += baVar * dt;
      P.block<3, 3>(kBg, kBg).diagonal().array() += bgVar * dt;
      if (keepStep) prior = P;
    }

    Vector15 correction = Vector15::Zero();
    if (stationary[k] && realignAfterGap) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      std::size_t j = k;
      for (; j < n && stationary[j]; ++j) sum += si.acc[j];
      realignTilt(s, P, sum / static_cast<double>(j - k), kInitialTiltVar);
      realignAfterGap = false;
    }
    if (stationary[k]) {
      const bool stanceStart = !stationary[k - 1];
      if (stanceStart) {
        out.zuptResidualMps.emplace_back(k, s.v.norm());
        stillSince = si.time_s[k];
        loadingResponse = loadingResponseOf(si.time_s, stationary, k, settings.loadingResponseS);
      }
      Eigen::Vector3d sigma = Eigen::Vector3d::Constant(settings.zuptSigmaMps);
      if (si.time_s[k] - stillSince < loadingResponse) sigma.z() = kNoInformationMps;
      // A stance's foot rolls on the floor (the heel rocker, the sole, the toes): the sensor, h above the contact,
      // moves horizontally at h (w x z) whatever the contact's place along the sole (navigation_filter.h).
      const Eigen::Vector3d rolling = settings.sensorHeightM * (s.q * (si.gyr[k] - s.bg)).cross(kUp);
      Vector15 dx = zeroVelocityUpdate(P, s.v - rolling, sigma);
      inject(s, dx);
      correction += dx;
      // Gravity tilt re-alignment at rest: the accelerometer reads R^T g + b_a when the foot is still, so
      // f - (R^T g + b_a) = R^T [g z]x dtheta + db_a (tilt and accelerometer bias; heading unobservable).
      if (settings.gravityUpdate &&
          std::abs(si.acc[k].norm() - settings.gravityMps2) < settings.gravityUpdateToleranceMps2) {
        const Eigen::Matrix3d rt = s.q.toRotationMatrix().transpose();
        Eigen::Matrix<double, 3, 15> H = Eigen::Matrix<double, 3, 15>::Zero();
        H.block<3, 3>(0, kTheta) = rt * skew(settings.gravityMps2 * kUp);
        H.block<3, 3>(0, kBa) = Eigen::Matrix3d::Identity();
        const Eigen::Vector3d y = si.acc[k] - (rt * (settings.gravityMps2 * kUp) + s.ba);
        Eigen::Matrix3d S = H * P * H.transpose();
        S.diagonal().array() += settings.gravitySigmaMps2 * settings.gravitySigmaMps2;
        const Eigen::Matrix<double, 15, 3> K = P * H.transpose() * S.inverse();
        const Vector15 dg = K * y;
        P = ((Matrix15::Identity() - K * H) * P).eval();
        P = 0.5 * (P + P.transpose()).eval();
        inject(s, dg);
        correction += dg;
      }
      // Zero angular rate once the foot has been quiet a while (a foot-flat still rolls a little, so the
      // stance alone is not enough): observes the gyro bias, heading's too.
      if ((si.gyr[k] - s.bg).norm() > settings.zaruQuietRadps) quietSince = si.time_s[k];
      if (si.time_s[k] - quietSince >= settings.zaruAfterS) {
        dx = updateHoldingTheFoot<3>(P, kBg, si.gyr[k] - s.bg, settings.zaruSigmaRadps);
        inject(s, dx);
        correction += dx;
      }
      // Heading from the magnetometer at the start of each stance (and every 0.1 s of a long one),
      // when the field is the site's field.
      const bool magTime = stanceStart || std::fmod(si.time_s[k] - stillSince, 0.1) < dt;
      if (reference.valid && magTime) {
        if (fieldTrustworthy(reference, si.mag[k], si.acc[k], settings)) {
          const Eigen::Vector3d m = s.q * si.mag[k];
          const double headingError = std::atan2(m.x(), m.y());  // east component: a yaw error
          dx = updateHoldingTheFoot<1>(P, kTheta + 2, Eigen::Matrix<double, 1, 1>(headingError),
                                       settings.magHeadingSigmaRad);
          inject(s, dx);
          correction += dx;
          ++out.magUpdates;
        } else {
          ++out.magRejected;
        }
      }
    }

    if (keepStep) swing.push_back(SmootherStep{k - 1, posterior, F, prior});
    out.position_m[k] = s.p;
    out.velocity_mps[k] = s.v;
    out.sensorToNav[k] = s.q;

    if (stationary[k] && settings.smooth) {
      // The swing that just ended goes to the smoother with the correction injected here (smoothSwing).
      const bool hadSwing = swing.size() > 1;
      const double span = swing.empty() ? 0 : out.time_s[k] - out.time_s[swing.front().index];
      if (hadSwing && span <= settings.maxSmoothedSwingS) {
        smoother->add(std::move(swing), correction);
        swing = {};
        swing.reserve(256);
      }
      swing.clear();
    }
    if (!stationary[k]) {
      stillSince = si.time_s[k];
      quietSince = si.time_s[k];
    }
  }
  if (smoother) smoother->finish();  // before `out` is returned (moved)
  out.accBias = s.ba;
  out.gyrBias = s.bg;
  return out;
}

}  // namespace passo
