// Names of message fields as reported in CodecStatus::field. String literals, so a status can be
// returned from the 1 kHz path without allocating.
#pragma once

#include <fictel/link/messages.h>

namespace fictel::link::fields {

struct ArmCommandNames {
  const char* p_W_ee_d;
  const char* q_W_ee_d;
  const char* v_W_ee_d;
  const char* h_d_W;
  const char* force_enabled;
  const char* force_axes;
  const char* load_compensation;
  const char* postural_pd;
  const char* dynamics_compensation;
  const char* reserved;
  const char* channel_energy_j;
  const char* wave_integral;
};

#define FICTEL_LINK_ARM_COMMAND_NAMES(i)                                                           \
  ArmCommandNames {                                                                                \
    "command.arms[" #i "].p_W_ee_d", "command.arms[" #i "].q_W_ee_d",                              \
        "command.arms[" #i "].v_W_ee_d", "command.arms[" #i "].force.h_d_W",                       \
        "command.arms[" #i "].force.enabled", "command.arms[" #i "].force.axes",                   \
        "command.arms[" #i "].interaction.load_compensation",                                      \
        "command.arms[" #i "].interaction.postural_pd",                                            \
        "command.arms[" #i "].interaction.dynamics_compensation", "command.arms[" #i "].reserved", \
        "command.arms[" #i "].channel_energy_j", "command.arms[" #i "].wave_integral"              \
  }
inline constexpr ArmCommandNames kArmCommand[kMaxArms] = {FICTEL_LINK_ARM_COMMAND_NAMES(0),
                                                          FICTEL_LINK_ARM_COMMAND_NAMES(1)};
#undef FICTEL_LINK_ARM_COMMAND_NAMES

struct ArmFeedbackNames {
  const char* h_e_W;
  const char* p_W_ee;
  const char* q_W_ee;
  const char* status;
  const char* reserved;
  const char* channel_energy_j;
  const char* wave_integral;
};

#define FICTEL_LINK_ARM_FEEDBACK_NAMES(i)                                                          \
  ArmFeedbackNames {                                                                               \
    "feedback.arms[" #i "].h_e_W", "feedback.arms[" #i "].p_W_ee", "feedback.arms[" #i "].q_W_ee", \
        "feedback.arms[" #i "].status", "feedback.arms[" #i "].reserved",                          \
        "feedback.arms[" #i "].channel_energy_j", "feedback.arms[" #i "].wave_integral"            \
  }
inline constexpr ArmFeedbackNames kArmFeedback[kMaxArms] = {FICTEL_LINK_ARM_FEEDBACK_NAMES(0),
                                                            FICTEL_LINK_ARM_FEEDBACK_NAMES(1)};
#undef FICTEL_LINK_ARM_FEEDBACK_NAMES

static_assert(kMaxArms == 2, "extend the name tables above when kMaxArms changes");

}  // namespace fictel::link::fields
