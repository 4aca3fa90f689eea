#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include <fictel/master/operator_state_machine.h>
#include <fictel/math/param_check.h>

namespace fictel::master {

std::string OperatorStateMachineParams::validate(std::string_view prefix) const {
  using params::fieldMessage;
  if (engage_button == 0) return params::join(prefix, "engage_button must name a button bit");
  if (clutch_button == 0) return params::join(prefix, "clutch_button must name a button bit");
  if (stop_button == 0) return params::join(prefix, "stop_button must name a button bit");
  if (deadman_button == 0) return params::join(prefix, "deadman_button must name a button bit");
  const std::pair<const char*, std::uint32_t> bits[] = {{"engage_button", engage_button},
                                                        {"clutch_button", clutch_button},
                                                        {"stop_button", stop_button},
                                                        {"deadman_button", deadman_button}};
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = i + 1; j < 4; ++j) {
      if ((bits[i].second & bits[j].second) != 0) {
        return params::join(
            prefix, std::string(bits[i].first) + " and " + bits[j].first + " must not share bits");
      }
    }
  }
  if (!std::isfinite(grasp_closed) || !(grasp_closed > 0.0) || grasp_closed > 1.0) {
    return fieldMessage(prefix, "grasp_closed", grasp_closed, "must be in (0, 1]");
  }
  if (!std::isfinite(alignment_tolerance_rad) || !(alignment_tolerance_rad > 0.0) ||
      alignment_tolerance_rad > std::numbers::pi) {
    return fieldMessage(prefix, "alignment_tolerance_rad", alignment_tolerance_rad,
                        "must be in (0, pi]");
  }
  return {};
}

const char* toString(TransitionCause cause) {
  switch (cause) {
    case TransitionCause::kGesture:
      return "gesture";
    case TransitionCause::kAligned:
      return "aligned";
    case TransitionCause::kClutchPressed:
      return "clutch pressed";
    case TransitionCause::kClutchReleased:
      return "clutch released";
    case TransitionCause::kEngagePressed:
      return "engage pressed";
    case TransitionCause::kFault:
      return "fault";
    case TransitionCause::kRequest:
      return "request";
    case TransitionCause::kStop:
      return "stop";
    case TransitionCause::kStopReset:
      return "stop reset";
    case TransitionCause::kDeadmanReleased:
      return "deadman released";
  }
  return "unknown";
}

const char* toString(OperatorState state) {
  switch (state) {
    case OperatorState::kDisabled:
      return "disabled";
    case OperatorState::kAligning:
      return "aligning";
    case OperatorState::kEnabled:
      return "enabled";
    case OperatorState::kClutched:
      return "clutched";
    case OperatorState::kStopped:
      return "stopped";
  }
  return "unknown";
}

Status OperatorStateMachine::configure(const OperatorStateMachineParams& params,
                                       std::string_view prefix) {
  if (std::string err = params.validate(prefix); !err.empty()) return Status::fromMessage(err);
  params_ = params;
  reset();
  return {};
}

void OperatorStateMachine::reset() {
  state_ = OperatorState::kDisabled;
  entered_enabled_ = false;
  engage_was_held_ = true;
  gesture_was_on_ = true;
  disable_requested_ = false;
  stop_requested_ = false;
  stop_reset_requested_ = false;
  events_ = {};
  event_count_ = 0;
}

void OperatorStateMachine::transition(double time_s, OperatorState to, TransitionCause cause) {
  if (to == state_) return;
  events_[event_count_ % kEventCapacity] = {time_s, state_, to, cause};
  ++event_count_;
  if (to == OperatorState::kEnabled) entered_enabled_ = true;
  state_ = to;
}

const OperatorEvent& OperatorStateMachine::event(std::size_t k) const {
  if (event_count_ == 0) return lastEvent();
  const std::uint64_t kept = event_count_ < kEventCapacity ? event_count_ : kEventCapacity;
  const std::uint64_t first = event_count_ - kept;
  return events_[(first + (k < kept ? k : kept - 1)) % kEventCapacity];
}

const OperatorEvent& OperatorStateMachine::lastEvent() const {
  static const OperatorEvent kNone{};
  if (event_count_ == 0) return kNone;
  return events_[(event_count_ - 1) % kEventCapacity];
}

OperatorState OperatorStateMachine::update(const OperatorInputs& in) {
  entered_enabled_ = false;
  const bool engage_held = (in.buttons & params_.engage_button) != 0;
  const bool clutch_held = (in.buttons & params_.clutch_button) != 0;
  const bool grasp_closed = std::isfinite(in.grasp) && in.grasp >= params_.grasp_closed;
  const bool gesture_on = engage_held && grasp_closed;
  const bool engage_pressed = engage_held && !engage_was_held_;
  const bool gesture = gesture_on && !gesture_was_on_;
  engage_was_held_ = engage_held;
  gesture_was_on_ = gesture_on;
  const bool aligned =
      !in.alignment_needed || (std::isfinite(in.alignment_error_rad) &&
                               in.alignment_error_rad <= params_.alignment_tolerance_rad);
  const double t = in.time_s;
  const bool stop_held = (in.buttons & params_.stop_button) != 0;
  const bool deadman_ok = !params_.require_deadman || (in.buttons & params_.deadman_button) != 0;
  // Held, not only pressed: a stop button stuck down keeps the stop in force after a reset.
  const bool stop = stop_requested_ || stop_held;
  stop_requested_ = false;

  if (state_ == OperatorState::kStopped) {
    // Latched: only an explicit reset, with the stop no longer asked for, leaves it.
    if (stop_reset_requested_ && !stop) {
      transition(t, OperatorState::kDisabled, TransitionCause::kStopReset);
    }
    stop_reset_requested_ = false;
    disable_requested_ = false;
    return state_;
  }
  stop_reset_requested_ = false;
  if (stop) {
    transition(t, OperatorState::kStopped, TransitionCause::kStop);
    disable_requested_ = false;
    return state_;
  }
  if (in.fault) {
    transition(t, OperatorState::kDisabled, TransitionCause::kFault);
    disable_requested_ = false;
    return state_;
  }
  if (disable_requested_) {
    disable_requested_ = false;
    transition(t, OperatorState::kDisabled, TransitionCause::kRequest);
    return state_;
  }
  switch (state_) {
    case OperatorState::kDisabled:
      if (gesture) {
        if (!in.alignment_needed) {
          transition(t, OperatorState::kEnabled, TransitionCause::kGesture);
        } else {
          transition(t, OperatorState::kAligning, TransitionCause::kGesture);
          if (aligned) transition(t, OperatorState::kEnabled, TransitionCause::kAligned);
        }
      }
      break;
    case OperatorState::kAligning:
      if (engage_pressed) {
        transition(t, OperatorState::kDisabled, TransitionCause::kEngagePressed);
      } else if (aligned) {
        transition(t, OperatorState::kEnabled, TransitionCause::kAligned);
      }
      break;
    case OperatorState::kEnabled:
      if (engage_pressed) {
        transition(t, OperatorState::kDisabled, TransitionCause::kEngagePressed);
      } else if (clutch_held) {
        transition(t, OperatorState::kClutched, TransitionCause::kClutchPressed);
      } else if (!deadman_ok) {
        transition(t, OperatorState::kClutched, TransitionCause::kDeadmanReleased);
      }
      break;
    case OperatorState::kClutched:
      if (engage_pressed) {
        transition(t, OperatorState::kDisabled, TransitionCause::kEngagePressed);
      } else if (!clutch_held && deadman_ok) {
        transition(t, OperatorState::kEnabled, TransitionCause::kClutchReleased);
      }
      break;
    case OperatorState::kStopped:
      break;  // handled above
  }
  return state_;
}

}  // namespace fictel::master
