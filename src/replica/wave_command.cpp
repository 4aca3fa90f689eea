#include <cmath>

#include <fictel/math/param_check.h>
#include <fictel/replica/wave_command.h>

namespace fictel::replica {

std::string WaveCommandParams::validate(std::string_view prefix) const {
  return params::checkFields(prefix, {{"wave_impedance", wave_impedance, true}});
}

Status WaveCommand::configure(const WaveCommandParams& params, double dt, std::string_view prefix) {
  if (auto e = params.validate(prefix); !e.empty()) return Status::fromMessage(e);
  if (auto e = params::checkNonNegative(prefix, "dt", dt, true); !e.empty()) {
    return Status::fromMessage(e);
  }
  params_ = params;
  dt_ = dt;
  reset(Vec3::Zero(), Vec3::Zero());
  return {};
}

void WaveCommand::reset(const Vec3& x0, const Vec3& f_tare) {
  rx_.reset();
  x_ = x0.allFinite() ? x0 : Vec3::Zero();
  tare_ = f_tare.allFinite() ? f_tare : Vec3::Zero();
  return_integral_.setZero();
  energy_back_ = delivered_ = 0.0;
}

Vec3 WaveCommand::update(bool fresh, double send_time_s, const Vec3& wave_integral,
                         const Vec3& f_r) {
  if (fresh) rx_.receive(send_time_s, wave_integral);
  const Vec3 u = rx_.play(dt_);
  const Vec3 f = f_r.allFinite() ? Vec3(f_r - tare_) : Vec3::Zero();
  const double b = params_.wave_impedance;
  const Vec3 rate = (std::sqrt(2.0 * b) * u - f) / b;
  const Vec3 v = u - std::sqrt(2.0 / b) * f;
  return_integral_ += v * dt_;
  energy_back_ += 0.5 * v.squaredNorm() * dt_;
  delivered_ += rate.dot(f) * dt_;
  x_ += rate * dt_;
  return x_;
}

}  // namespace fictel::replica
