#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include <fictel/replica/tracking_margin.h>

namespace fictel::replica {
namespace {

double lagOf(double gain, double dt) {
  if (gain >= 1.0) return 0.0;
  const double rate = -std::log1p(-gain);  // per period
  return rate * kMaxTrackingLag_s > dt ? dt / rate : kMaxTrackingLag_s;
}

}  // namespace

TrackingMargin trackingMargin(const Jacobian& J, const MotionAdaptationParams& ma) {
  TrackingMargin m;
  if (!J.allFinite()) {
    m.gain = 0.0;
    m.lag_s = kMaxTrackingLag_s;
    return m;
  }
  Eigen::Matrix<double, 6, 1> w;
  w << Vec3::Constant(std::sqrt(ma.position_weight)), Vec3::Constant(std::sqrt(ma.rotation_weight));
  const Jacobian Jw = w.asDiagonal() * J;
  const Mat6 G = Jw * Jw.transpose();  // its eigenvalues are the σ², ascending below
  const Eigen::SelfAdjointEigenSolver<Mat6> eig(G);
  const double sigma2 = std::max(0.0, eig.eigenvalues()[0]);
  m.sigma = std::sqrt(sigma2);
  m.gain = sigma2 / (sigma2 + ma.step_weight);
  m.lag_s = lagOf(m.gain, ma.dt);
  // The weighted direction u back in task units: e = W^-½·u, normalised.
  const Vec6 e = eig.eigenvectors().col(0).cwiseQuotient(w);
  m.direction = e / e.norm();
  return m;
}

}  // namespace fictel::replica
