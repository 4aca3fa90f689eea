// The named phases of a scenario (`teleop.phases`: `names` and `spans` rows [start s, end s],
// operator time, in order, not overlapping): per phase the peak and RMS of the true force the
// environment applies to the tool, the peak of h_e as the replica estimated it, and the force's
// chatter: the RMS of the force through a second-order Butterworth high-pass at 1 Hz. The
// therapy motions run at ≈ 0.2 Hz (their second harmonic is cut 5×) and a second-order high-pass
// passes no ramp, so a force that merely rises and falls with the motion reads ≈ 0, while an
// admittance or a teleoperation loop hunting at 1–10 Hz does not. In memory fixed before the run.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <fictel/config/config.h>

namespace fictel::scenarios {

struct PhaseSpan {
  std::string name;
  double start_s = 0.0, end_s = 0.0;
};

/// `teleop.phases` (none when absent); throws config::ConfigError naming the field.
std::vector<PhaseSpan> readPhases(const config::Config& c);

struct PhaseReport {
  PhaseSpan span;
  double peak_force_n = 0.0, rms_force_n = 0.0, peak_h_e_n = 0.0, chatter_rms_n = 0.0;
  long samples = 0;
};

class PhaseMetrics {
 public:
  /// Chatter above max(kMaxChatter_n, kMaxChatterShare × the phase's RMS force) makes the run
  /// unstable ("force oscillation during <phase>"): measured, the default rehabilitation run has
  /// 0.3, 0.6 and 1.2 N (of 5.7, 6.9 and 23 N RMS); an FC hunting at 1.4 Hz over the patient's
  /// motion 1.4 N of 9.4 N.
  static constexpr double kMaxChatter_n = 1.0;
  static constexpr double kMaxChatterShare = 0.12;
  static constexpr double kChatterCutoff_hz = 1.0;

  PhaseMetrics(std::vector<PhaseSpan> phases, double dt);
  /// One cycle: operator time, |true force| and |h_e| [N].
  void add(double t, double force_n, double h_e_n);
  std::vector<PhaseReport> reports() const;
  /// The phases whose chatter exceeded their limit, as verdict reasons.
  std::vector<std::string> reasons() const;
  /// `phases`: [{name, start_s, end_s, peak_force_n, rms_force_n, peak_h_e_n, chatter_rms_n}].
  void writeTo(nlohmann::json& s) const;
  bool empty() const { return phases_.empty(); }

 private:
  struct Sums {
    double peak = 0.0, sum2 = 0.0, peak_h_e = 0.0, chatter2 = 0.0;
    long n = 0;
  };
  std::vector<PhaseSpan> phases_;
  std::vector<Sums> sums_;
  // The high-pass biquad (bilinear transform, direct form I).
  double b0_ = 0.0, b1_ = 0.0, b2_ = 0.0, a1_ = 0.0, a2_ = 0.0;
  double x1_ = 0.0, x2_ = 0.0, y1_ = 0.0, y2_ = 0.0;
  bool started_ = false;
};

}  // namespace fictel::scenarios
