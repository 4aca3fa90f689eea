#include <algorithm>
#include <cmath>
#include <utility>

#include <fictel/link/messages.h>
#include <fictel/scenarios/teleop_metrics.h>

namespace fictel::scenarios {

TailBuffer::TailBuffer(double window_s, double dt)
    : t_(static_cast<std::size_t>(std::ceil(window_s / dt)) + 16), v_(t_.size()) {}

void TailBuffer::add(double t, double v) {
  t_[head_] = t;
  v_[head_] = v;
  head_ = (head_ + 1) % t_.size();
  count_ = std::min(count_ + 1, t_.size());
}

double TailBuffer::peakToPeak(double t0, double t1) const {
  PeakToPeak p{t0, t1};
  for (std::size_t i = 0; i < count_; ++i) {  // oldest first
    const std::size_t j = (head_ + t_.size() - count_ + i) % t_.size();
    p.add(t_[j], v_[j]);
  }
  return p.value();
}

TeleopMetrics::TeleopMetrics(TeleopRunSpec spec)
    : spec_(std::move(spec)),
      energy_first_unengaged_{spec_.delay_s, spec_.delay_s + kEnergyWindow_s},
      energy_tail_(kEnergyWindow_s, spec_.dt),
      hold_samples_(spec_.still, spec_.delay_s, spec_.criteria,
                    std::ceil(spec_.duration_s / spec_.dt) * spec_.dt, spec_.dt),
      episodes_{kContactOn_N, kContactOff_N, kContactRelease_s},
      h_e_delayed_(static_cast<std::size_t>(std::lround(spec_.delay_s / spec_.dt)) + 1, 0.0) {}

void TeleopMetrics::add(const TeleopLogRow& row, double h_e_error_n, bool faulted) {
  const double t = row.time;
  if (fault_s_ < 0.0 && faulted) fault_s_ = t;
  if (engage_time_ < 0.0 && row.op_state == static_cast<double>(link::OperatorState::kEnabled)) {
    engage_time_ = t;
    // The first window starts when the engagement reaches the replica (one delay later).
    energy_first_.t0 = engage_time_ + spec_.delay_s;
    energy_first_.t1 = energy_first_.t0 + kEnergyWindow_s;
  }
  // How well h_e matches the true contact force, in contact and in free space.
  const double contact = row.contact_force_n;
  if (contact > kContactOn_N) {
    h_e_err2_contact_ += h_e_error_n * h_e_error_n;
    ++h_e_contact_cycles_;
  } else if (contact == 0.0) {
    h_e_err2_free_ += h_e_error_n * h_e_error_n;
    ++h_e_free_cycles_;
  }
  max_contact_ = std::max(max_contact_, contact);
  if (first_contact_s_ < 0.0 && contact > kContactOn_N) first_contact_s_ = t;
  // Contact episodes with hysteresis: on above 2 N, off after 50 ms below 1 N (an impact's rebound
  // of a few ms is not a new episode). Two presses give two; a bouncing tool gives more.
  contact_episodes_ += episodes_.step(contact, spec_.dt) == ContactHysteresis::Event::kMade;
  const double dev_f = row.device_force_n;
  max_dev_force_ = std::max(max_dev_force_, dev_f);
  sum_dev_f2_ += dev_f * dev_f;

  // Force tracking: the felt force against K_H·|h_e| as the link delays it (the best a master
  // can render); before the first feedback could arrive that is zero.
  h_e_delayed_[h_e_head_] = row.h_e_norm;
  h_e_head_ = (h_e_head_ + 1) % h_e_delayed_.size();
  const double h_e_then = h_e_delayed_[h_e_head_];
  if (engage_time_ >= 0.0) {
    sum_err2_undelayed_ += row.err_undelayed * row.err_undelayed;
    const double force_err = dev_f - row.k_h * h_e_then;
    sum_force_err2_ += force_err * force_err;
    sum_force_ref2_ += row.k_h * h_e_then * row.k_h * h_e_then;
    ++engaged_cycles_;
  }
  if (row.gate != 0.0) {
    sum_err2_ += row.err_norm * row.err_norm;
    ++followed_cycles_;
  }

  if (engage_time_ >= 0.0) energy_first_.add(t, row.e_total);
  energy_first_unengaged_.add(t, row.e_total);
  energy_tail_.add(t, row.e_total);
  hold_samples_.add(t, contact, dev_f, row.kh_h_e_n, row.tcp_speed);
  // The peak from 0.5 s after the first contact on, until a fault (braked, the arm is no longer
  // controlled: the fault is the verdict).
  if (first_contact_s_ >= 0.0 && !(fault_s_ >= 0.0 && t >= fault_s_) &&
      t >= first_contact_s_ + 0.5) {
    peak_after_impact_ = std::max(peak_after_impact_, contact);
  }
  t_last_ = t;
  ++cycles_;
}

// The energy ratio means "energy keeps oscillating with the operator at rest" only when the last
// window starts after the last scripted move has gone to the replica and back (two delays).
bool TeleopMetrics::energyWindowValid() const {
  return endTime() - kEnergyWindow_s >= spec_.last_keyframe_s + 2.0 * spec_.delay_s;
}

double TeleopMetrics::energyFirst() const {
  return engage_time_ < 0.0 ? energy_first_unengaged_.value() : energy_first_.value();
}

double TeleopMetrics::energyLast() const {
  return energy_tail_.peakToPeak(endTime() - kEnergyWindow_s, endTime());
}

double TeleopMetrics::peakLimit() const {
  return std::min(1.2 * spec_.f_max_n, 70.0);
}

TeleopMetrics::Verdict TeleopMetrics::verdict(const RunMetrics& run, const End& end) const {
  // Energy growth: peak-to-peak of the total energy over the last window against the first window
  // after engagement. A passive loop with the operator at rest at the end only loses energy.
  const double ratio = energyLast() / std::max(energyFirst(), 1e-6);
  const bool window_valid = energyWindowValid();
  const HoldReport h = holds();
  const HoldCriteria& c = spec_.criteria;
  Verdict v;
  std::vector<std::string>& r = v.reasons;
  if (followed_cycles_ == 0) r.emplace_back("no command reached the replica");
  if (end.faulted) r.emplace_back("plant fault");
  if (end.simulator_overflows > 0) r.emplace_back("simulator contact buffers full");
  if (window_valid && !(ratio <= 1.0)) r.emplace_back("energy still oscillating at the end");
  if (max_dev_force_ > spec_.device_force_limit_n + 1e-9) r.emplace_back("device force limit");
  if (run.limitViolations() > 0) r.emplace_back("joint limit violations");
  if (h.bounces_during_hold > 0) r.emplace_back("bounces during a hold");
  if (h.min_within_band < c.min_within_band) {
    r.emplace_back("hold force outside ±30 % of its median");
  }
  if (h.oscillation_index > c.max_oscillation) r.emplace_back("force oscillation");
  if (h.still_speed_rms_m_s > c.max_still_speed) {
    r.emplace_back("tool moving while the operator is still");
  }
  if (peak_after_impact_ > peakLimit()) r.emplace_back("contact force peak after impact");
  if (followed_cycles_ == 0) {
    v.verdict = "no teleoperation";
  } else if (!r.empty()) {
    v.verdict = "unstable";
  } else if (!window_valid || h.skipped_too_short > 0 || engage_time_ < 0.0) {
    v.verdict = "too short";
  } else {
    v.verdict = "stable";
  }
  if (end.interrupted) v.verdict = "interrupted";  // the metrics of what ran, no verdict
  return v;
}

void TeleopMetrics::writeTo(nlohmann::json& s, const RunMetrics& run, const End& end) const {
  const Verdict v = verdict(run, end);
  const HoldReport h = holds();
  const auto rms = [](double sum2, long n) {
    return n > 0 ? std::sqrt(sum2 / static_cast<double>(n)) : 0.0;
  };
  s["verdict"] = v.verdict;
  s["stable"] = v.stable();
  s["unstable_reasons"] = v.reasons;
  s["h_e_error_rms_contact_n"] = rms(h_e_err2_contact_, h_e_contact_cycles_);
  s["h_e_error_rms_free_n"] = rms(h_e_err2_free_, h_e_free_cycles_);
  // Against the command the replica had (delayed by the link), while it followed commands.
  s["tracking_rms_m"] = rms(sum_err2_, followed_cycles_);
  s["tracking_rms_undelayed_m"] = rms(sum_err2_undelayed_, engaged_cycles_);
  s["force_tracking_rms_n"] = rms(sum_force_err2_, engaged_cycles_);
  // Relative to the RMS of what was to be rendered: a method that presses less is not better.
  s["force_tracking_rel"] =
      sum_force_ref2_ > 0.0 ? std::sqrt(sum_force_err2_ / sum_force_ref2_) : 0.0;
  s["force_feedback_rms_n"] =
      std::sqrt(sum_dev_f2_ / static_cast<double>(std::max<std::size_t>(cycles_, 1)));
  s["max_device_force_n"] = max_dev_force_;
  s["max_contact_force_n"] = max_contact_;
  s["max_contact_force_after_impact_n"] = peak_after_impact_;
  s["contact_force_peak_limit_n"] = peakLimit();
  s["contact_episodes"] = contact_episodes_;
  h.writeTo(s);
  s["transparent"] = h.transparent(spec_.criteria);
  const double first = energyFirst(), last = energyLast();
  s["energy_first_ptp_j"] = first;
  s["energy_last_ptp_j"] = last;
  s["energy_growth_ratio"] = last / std::max(first, 1e-6);
  s["energy_window_after_rest"] = energyWindowValid();
  s["engage_time_s"] = engage_time_;
  s["sim_seconds"] = endTime();
  s["simulator_overflows"] = end.simulator_overflows;
}

}  // namespace fictel::scenarios
