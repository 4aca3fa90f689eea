#include <algorithm>
#include <cmath>

#include <fictel/scenarios/hold_metrics.h>

namespace fictel::scenarios {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// Index range [i0, i1) of samples with t in [t0, t1].
std::pair<std::size_t, std::size_t> range(std::span<const double> t, double t0, double t1) {
  const auto b = std::lower_bound(t.begin(), t.end(), t0);
  const auto e = std::upper_bound(t.begin(), t.end(), t1);
  return {static_cast<std::size_t>(b - t.begin()), static_cast<std::size_t>(e - t.begin())};
}

HoldResult evaluateWindow(const HoldSeries& s, std::size_t i0, std::size_t i1,
                          std::size_t i_master_end, const HoldCriteria& c) {
  HoldResult r;
  const std::size_t n = i1 - i0;
  const double dt = n > 1 ? (s.time_s[i1 - 1] - s.time_s[i0]) / static_cast<double>(n - 1) : 1e-3;
  std::vector<double> f(s.contact_force_n.begin() + static_cast<std::ptrdiff_t>(i0),
                        s.contact_force_n.begin() + static_cast<std::ptrdiff_t>(i1));
  r.median_force_n = median(f);
  r.in_contact = r.median_force_n >= c.contact_on_n;

  double speed2 = 0.0;
  for (std::size_t i = i0; i < i1; ++i) speed2 += s.tcp_speed_m_s[i] * s.tcp_speed_m_s[i];
  r.speed_rms_m_s = std::sqrt(speed2 / static_cast<double>(n));
  if (!r.in_contact) return r;

  // Within the band around the median.
  std::size_t inside = 0;
  for (double v : f) inside += std::abs(v - r.median_force_n) <= c.band * r.median_force_n;
  r.within_band = static_cast<double>(inside) / static_cast<double>(n);

  // Contact breaks, with hysteresis: on above contact_on_n, off after release_s below off.
  ContactHysteresis contact{c.contact_on_n, c.contact_off_n, c.release_s,
                            f.front() >= c.contact_off_n};
  for (double v : f) r.bounces += contact.step(v, dt) == ContactHysteresis::Event::kBroken;

  // Band energy: the force minus its 0.5 s centred moving mean (prefix sums).
  const auto half = static_cast<std::size_t>(std::max(1.0, std::round(0.25 / dt)));
  std::vector<double> prefix(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + f[i];
  double osc2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i > half ? i - half : 0, b = std::min(n, i + half + 1);
    const double mean = (prefix[b] - prefix[a]) / static_cast<double>(b - a);
    osc2 += (f[i] - mean) * (f[i] - mean);
  }
  r.oscillation =
      std::sqrt(osc2 / static_cast<double>(n)) / std::max(r.median_force_n, c.contact_on_n);

  // Felt against K_H·h_e while both sides are still (the master leaves a delay earlier).
  double err = 0.0, ref = 0.0;
  const std::size_t i_end = std::max(i0 + 1, std::min(i1, i_master_end));
  for (std::size_t i = i0; i < i_end; ++i) {
    err += std::abs(s.felt_force_n[i] - s.kh_h_e_n[i]);
    ref += s.kh_h_e_n[i];
  }
  r.felt_error_n = err / static_cast<double>(i_end - i0);
  r.felt_error_rel = ref > 0.0 ? err / ref : 0.0;
  return r;
}

}  // namespace

bool HoldReport::calm(const HoldCriteria& c) const {
  return bounces_during_hold == 0 && min_within_band >= c.min_within_band &&
         oscillation_index <= c.max_oscillation && still_speed_rms_m_s <= c.max_still_speed;
}

void HoldReport::writeTo(nlohmann::json& s) const {
  s["holds"] = holds;
  s["bounces_during_hold"] = bounces_during_hold;
  s["oscillation_index"] = oscillation_index;
  s["hold_min_within_band"] = min_within_band;
  s["steady_force_error_n"] = steady_force_error_n;
  s["steady_force_error_rel"] = steady_force_error_rel;
  s["still_speed_rms_m_s"] = still_speed_rms_m_s;
  s["still_windows_too_short"] = skipped_too_short;
  nlohmann::json w = nlohmann::json::array();
  for (const HoldResult& r : windows) {
    w.push_back({{"start_s", r.replica_start_s},
                 {"end_s", r.replica_end_s},
                 {"in_contact", r.in_contact},
                 {"median_force_n", r.median_force_n},
                 {"within_band", r.within_band},
                 {"bounces", r.bounces},
                 {"oscillation", r.oscillation},
                 {"felt_error_n", r.felt_error_n},
                 {"felt_error_rel", r.felt_error_rel},
                 {"speed_rms_m_s", r.speed_rms_m_s}});
  }
  s["still_windows"] = w;
}

std::vector<StillInterval> stillIntervals(std::span<const double> t, std::span<const double> x,
                                          std::span<const double> y, std::span<const double> z,
                                          double min_still_s) {
  std::vector<StillInterval> out;
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    // Merge runs of equal poses into one interval.
    std::size_t j = i;
    while (j + 1 < t.size() && std::abs(x[j + 1] - x[i]) < 1e-9 &&
           std::abs(y[j + 1] - y[i]) < 1e-9 && std::abs(z[j + 1] - z[i]) < 1e-9) {
      ++j;
    }
    if (j > i && t[j] - t[i] >= min_still_s) out.push_back({t[i], t[j]});
    i = std::max(i, j > i ? j - 1 : i);
  }
  return out;
}

StillInterval holdWindow(const StillInterval& iv, double delay_s, const HoldCriteria& c) {
  return {iv.start_s + delay_s + c.settle_s + 2.0 * delay_s, iv.end_s + delay_s};
}

HoldReport evaluateHolds(const HoldSeries& s, const std::vector<StillInterval>& still,
                         double delay_s, const HoldCriteria& c) {
  return evaluateHolds(s, still, delay_s, c, s.time_s.empty() ? 0.0 : s.time_s.back());
}

HoldReport evaluateHolds(const HoldSeries& s, const std::vector<StillInterval>& still,
                         double delay_s, const HoldCriteria& c, double t_end) {
  HoldReport rep;
  for (const StillInterval& iv : still) {
    const StillInterval w = holdWindow(iv, delay_s, c);
    const double a = w.start_s;
    const double b_full = w.end_s;
    const double b = std::min(b_full, t_end);
    if (b - a < c.min_window_s) {
      // Too short for this delay by itself (e.g. the engage gesture): not a hold to judge. Cut
      // short by the end of the run: the run is too short to judge.
      if (b_full - a >= c.min_window_s) ++rep.skipped_too_short;
      continue;
    }
    const auto [i0, i1] = range(s.time_s, a, b);
    if (i1 <= i0 + 1) {
      ++rep.skipped_too_short;
      continue;
    }
    const std::size_t i_master_end = range(s.time_s, a, iv.end_s).second;
    HoldResult r = evaluateWindow(s, i0, i1, i_master_end, c);
    r.replica_start_s = a;
    r.replica_end_s = b;
    rep.still_speed_rms_m_s = std::max(rep.still_speed_rms_m_s, r.speed_rms_m_s);
    if (r.in_contact) {
      ++rep.holds;
      rep.bounces_during_hold += r.bounces;
      rep.oscillation_index = std::max(rep.oscillation_index, r.oscillation);
      rep.min_within_band = std::min(rep.min_within_band, r.within_band);
      rep.steady_force_error_n = std::max(rep.steady_force_error_n, r.felt_error_n);
      rep.steady_force_error_rel = std::max(rep.steady_force_error_rel, r.felt_error_rel);
    }
    rep.windows.push_back(r);
  }
  return rep;
}

HoldSampler::HoldSampler(std::vector<StillInterval> still, double delay_s, const HoldCriteria& c,
                         double max_time_s, double dt)
    : still_(std::move(still)), delay_s_(delay_s), criteria_(c) {
  std::size_t n = 0;
  for (const StillInterval& iv : still_) {
    const StillInterval w = holdWindow(iv, delay_s, c);
    windows_.push_back(w);
    const double len = std::min(w.end_s, max_time_s) - w.start_s;
    if (len >= 0.0) n += static_cast<std::size_t>(std::ceil(len / dt)) + 4;
  }
  for (std::vector<double>* v : {&time_, &contact_, &felt_, &kh_h_e_, &speed_}) v->reserve(n);
}

void HoldSampler::add(double t, double contact_force_n, double felt_force_n, double kh_h_e_n,
                      double tcp_speed_m_s) {
  // Windows are disjoint and in time order (each starts after the previous one's still interval
  // ended, plus the same delay).
  while (next_ < windows_.size() && t > windows_[next_].end_s) ++next_;
  if (next_ == windows_.size() || t < windows_[next_].start_s) return;
  time_.push_back(t);
  contact_.push_back(contact_force_n);
  felt_.push_back(felt_force_n);
  kh_h_e_.push_back(kh_h_e_n);
  speed_.push_back(tcp_speed_m_s);
}

HoldReport HoldSampler::report(double t_end) const {
  return evaluateHolds({time_, contact_, felt_, kh_h_e_, speed_}, still_, delay_s_, criteria_,
                       t_end);
}

}  // namespace fictel::scenarios
