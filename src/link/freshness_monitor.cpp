#include <cmath>
#include <sstream>
#include <stdexcept>

#include <fictel/link/freshness_monitor.h>

namespace fictel::link {

std::string FreshnessParams::validate() const {
  std::ostringstream os;
  if (!(std::isfinite(silence_timeout_s) && silence_timeout_s > 0.0)) {
    os << "FreshnessParams.silence_timeout_s must be finite and > 0 (got " << silence_timeout_s
       << ")";
  } else if (!(std::isfinite(max_age_s) && max_age_s >= 0.0)) {
    os << "FreshnessParams.max_age_s must be finite and >= 0, 0 = off (got " << max_age_s << ")";
  }
  return os.str();
}

Status FreshnessMonitor::configure(const FreshnessParams& params) {
  if (std::string err = params.validate(); !err.empty()) return Status::invalid(std::move(err));
  params_ = params;
  reset();
  return {};
}

void FreshnessMonitor::reset() {
  counters_ = FreshnessCounters{};
  has_accepted_ = false;
  last_sequence_ = 0;
  last_send_s_ = 0.0;
  last_arrival_s_ = 0.0;
}

FreshnessVerdict FreshnessMonitor::offer(const MessageHeader& header, double arrival_time_s) {
  if (!std::isfinite(header.send_time_s) || !std::isfinite(arrival_time_s)) {
    ++counters_.bad_time;
    return FreshnessVerdict::kBadTime;
  }
  if (has_accepted_) {
    if (header.sequence == last_sequence_) {
      ++counters_.duplicates;
      return FreshnessVerdict::kDuplicate;
    }
    if (header.sequence < last_sequence_) {
      ++counters_.out_of_order;
      return FreshnessVerdict::kOutOfOrder;
    }
  }
  has_accepted_ = true;
  last_sequence_ = header.sequence;
  last_send_s_ = header.send_time_s;
  last_arrival_s_ = arrival_time_s;
  ++counters_.accepted;
  return FreshnessVerdict::kAccepted;
}

bool FreshnessMonitor::stale(double now_s) const {
  if (!has_accepted_) return true;
  // Written as negations so that a NaN now_s reads as stale.
  if (!(now_s - last_arrival_s_ <= params_.silence_timeout_s)) return true;
  if (params_.max_age_s > 0.0 && !(now_s - last_send_s_ <= params_.max_age_s)) return true;
  return false;
}

}  // namespace fictel::link
