// Honest verdicts for teleoperation runs: did the tool rest on the surface while the operator held
// it there, or did it bounce? Computed after the run from the recorded 1 kHz series, from the
// simulator's true contact force (ground truth, never a controller input).
//
// Still windows come from the operator script: every pair of consecutive keyframes with the same
// intended pose, at least min_still_s apart. Seen from the replica they start one link delay later
// and are evaluated once settled: from start + delay + settle_s + 2·delay (a round trip for the
// operator to feel the contact and answer) to end + delay. A still window whose median true
// contact force is at least contact_on_n is a hold. Per hold:
// - bounces: contact breaks (force below contact_off_n for release_s after being above
//   contact_on_n) inside the window;
// - within_band: the fraction of samples whose force is within ±band of the window's median;
// - oscillation: RMS of the force minus its 0.5 s moving mean, over max(median, contact_on_n):
//   the band energy of what a surgeon would feel as chatter;
// - felt error: mean |felt − K_H·|h_e|| (felt: the device force; h_e: the replica's measurement).
// Every still window (in contact or not) also reports the RMS of the TCP speed.
#pragma once

#include <span>
#include <vector>

#include <nlohmann/json.hpp>

namespace fictel::scenarios {

/// Contact with hysteresis: made when the force exceeds on_n, broken once it has stayed below
/// off_n for release_s (an impact's rebound shorter than that is not a break).
struct ContactHysteresis {
  double on_n = 2.0, off_n = 1.0, release_s = 0.005;
  bool in_contact = false;
  double below_s = 0.0;

  enum class Event { kNone, kMade, kBroken };
  Event step(double force_n, double dt) {
    below_s = force_n < off_n ? below_s + dt : 0.0;
    if (!in_contact && force_n > on_n) {
      in_contact = true;
      return Event::kMade;
    }
    if (in_contact && below_s >= release_s) {
      in_contact = false;
      return Event::kBroken;
    }
    return Event::kNone;
  }
};

struct StillInterval {
  double start_s = 0.0;  ///< operator time the pose is reached
  double end_s = 0.0;    ///< operator time it is left
};

struct HoldCriteria {
  double min_still_s = 1.5;        ///< [s] shorter still intervals are not evaluated
  double settle_s = 1.0;           ///< [s] besides a round trip
  double min_window_s = 0.5;       ///< [s] an evaluated window at least this long, else "too short"
  double contact_on_n = 2.0;       ///< [N]
  double contact_off_n = 1.0;      ///< [N]
  double release_s = 0.005;        ///< [s] below contact_off_n this long = a break
  double band = 0.3;               ///< ± fraction of the median
  double min_within_band = 0.9;    ///< required fraction of samples within the band
  double max_oscillation = 0.1;    ///< oscillation index limit
  double max_still_speed = 0.005;  ///< [m/s] TCP speed RMS limit in still windows
  double max_felt_error = 0.2;     ///< relative felt-force error limit (transparency)
};

struct HoldSeries {
  std::span<const double> time_s;
  std::span<const double> contact_force_n;  ///< |true contact force|
  std::span<const double> felt_force_n;     ///< |device force|
  std::span<const double> kh_h_e_n;         ///< K_H·|h_e| (replica measurement, undelayed)
  std::span<const double> tcp_speed_m_s;    ///< |TCP velocity|
};

struct HoldResult {
  double replica_start_s = 0.0, replica_end_s = 0.0;  ///< evaluated window (replica time)
  bool in_contact = false;
  double median_force_n = 0.0;
  double within_band = 0.0;
  int bounces = 0;
  double oscillation = 0.0;
  double felt_error_n = 0.0;    ///< mean |felt − K_H·h_e|
  double felt_error_rel = 0.0;  ///< felt_error_n / mean K_H·h_e
  double speed_rms_m_s = 0.0;
};

struct HoldReport {
  std::vector<HoldResult> windows;  ///< evaluated still windows, in order
  int skipped_too_short = 0;        ///< still windows cut too short by the end of the run
  int bounces_during_hold = 0;
  double oscillation_index = 0.0;     ///< max over holds
  double min_within_band = 1.0;       ///< min over holds
  double steady_force_error_n = 0.0;  ///< max over holds of the mean |felt − K_H·h_e|
  double steady_force_error_rel = 0.0;
  double still_speed_rms_m_s = 0.0;  ///< max over still windows
  int holds = 0;

  /// Every hold and still window within the criteria (ignores the transparency error).
  bool calm(const HoldCriteria& c) const;
  /// In every hold the felt force is within max_felt_error of K_H·|h_e| (reported, not part of
  /// the stability verdict: it is what a method may trade).
  bool transparent(const HoldCriteria& c) const {
    return steady_force_error_rel <= c.max_felt_error;
  }
  void writeTo(nlohmann::json& summary) const;
};

/// Consecutive keyframe times with the same pose (within 1e-9 m), at least min_still_s long.
std::vector<StillInterval> stillIntervals(std::span<const double> key_times,
                                          std::span<const double> key_x,
                                          std::span<const double> key_y,
                                          std::span<const double> key_z, double min_still_s);

/// Evaluates the still windows on the series (all of the same length, uniformly sampled), the
/// run ending at the series' last sample.
HoldReport evaluateHolds(const HoldSeries& s, const std::vector<StillInterval>& still,
                         double delay_s, const HoldCriteria& c);
/// The same with the run's end given: the series may then hold only the samples of the evaluated
/// windows (HoldSampler), in time order.
HoldReport evaluateHolds(const HoldSeries& s, const std::vector<StillInterval>& still,
                         double delay_s, const HoldCriteria& c, double t_end);

/// The evaluated window of a still interval in replica time: [start, end] (end before the run's).
StillInterval holdWindow(const StillInterval& still, double delay_s, const HoldCriteria& c);

/// Keeps, while a run goes, only the samples evaluateHolds looks at: those inside the hold
/// windows. Its memory is reserved at construction from the windows and the longest run, so it
/// does not grow with the run's length beyond the script's still windows (40 bytes per
/// millisecond of still window), and add() never allocates.
class HoldSampler {
 public:
  HoldSampler(std::vector<StillInterval> still, double delay_s, const HoldCriteria& c,
              double max_time_s, double dt);
  /// One sample per cycle, in time order.
  void add(double t, double contact_force_n, double felt_force_n, double kh_h_e_n,
           double tcp_speed_m_s);
  /// The report of a run that ended at t_end (its last sample's time).
  HoldReport report(double t_end) const;
  std::size_t capacity() const { return time_.capacity(); }
  std::size_t samples() const { return time_.size(); }

 private:
  std::vector<StillInterval> still_, windows_;
  double delay_s_;
  HoldCriteria criteria_;
  std::size_t next_ = 0;  // first window not yet passed
  std::vector<double> time_, contact_, felt_, kh_h_e_, speed_;
};

}  // namespace fictel::scenarios
