// What the operator does in the console page, as the 1 kHz loop receives it: one fixed-size
// value per message (the web server parses the page's JSON on its own thread; the loop never
// sees text). The page's messages, each a JSON object with a "type":
//
//   {"type":"drive","v":[vx,vy,vz],"w":[wx,wy,wz]}  hand velocity, each component in [-1, 1] of
//                                                    the console's drive speed, device frame D
//   {"type":"button","name":"engage|clutch|stop|reset","down":true|false}
//   {"type":"grasp","value":g}                       the grasp DoF, 0 open … 1 closed (sets K_H)
//   {"type":"switch","name":NAME,"on":true|false}    an online switch (kSwitchNames)
//   {"type":"force","value":F}                       the FC's target push [N], 0 … 60
//   {"type":"link","delay_s":d,"loss":p}             the simulated link's one-way delay [s] and
//                                                    loss probability, both directions
//   {"type":"arms","left":true|false,"right":true|false}  two arms: which the handle moves (at
//                                                    least one)
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace fictel::console {

enum class InputKind : std::uint8_t {
  kDrive,
  kButton,
  kGrasp,
  kSwitch,
  kForceTarget,
  kLink,
  kArms
};

enum class ConsoleButton : std::uint8_t { kEngage, kClutch, kStop, kReset };
inline constexpr std::array<std::string_view, 4> kButtonNames = {"engage", "clutch", "stop",
                                                                 "reset"};

/// The online switches the console offers (the master's MasterSwitches). With two arms the FC
/// acts on the arms the handle moves, the IC terms on both.
enum class ConsoleSwitch : std::uint8_t {
  kForceControl,          ///< FC, along −z of W with the force target
  kLoadCompensation,      ///< IC term
  kPosturalPd,            ///< IC term
  kDynamicsCompensation,  ///< IC term
  kHapticFeedback,        ///< the K_H path (off: K_H = 0)
  kLimitFeedback,         ///< C_M's residual range of motion
  kVelocityMode,          ///< T_M in velocity mode (off: position mode)
  kCoordination,          ///< two arms: the multi-arm MA (the handle moves the object)
  kRelativeCartesian,     ///< two arms: the IC's relative Cartesian term
};
inline constexpr std::array<std::string_view, 9> kSwitchNames = {
    "force_control",         "load_compensation", "postural_pd",
    "dynamics_compensation", "haptic_feedback",   "limit_feedback",
    "velocity_mode",         "coordination",      "relative_cartesian"};
/// The switches of a one-arm rig (the first seven).
inline constexpr std::size_t kOneArmSwitches = 7;

/// Largest FC target the console sends [N] (the rehabilitation phases need ≈ 40 N).
inline constexpr double kMaxForceTarget_N = 60.0;
/// Longest one-way delay a page may ask for [s] (the loop refuses more than its link is sized for).
inline constexpr double kMaxConsoleDelay_s = 30.0;

/// Where an input came from: the hand's drives and clutches of each are kept apart and summed.
inline constexpr std::uint8_t kSourcePage = 0;
inline constexpr std::uint8_t kSourceSpaceMouse = 1;  ///< console/space_mouse.h
inline constexpr std::size_t kInputSources = 2;

struct ConsoleInput {
  InputKind kind = InputKind::kDrive;
  std::uint8_t source = kSourcePage;
  std::array<double, 3> v{};  ///< kDrive: linear, each in [-1, 1]
  std::array<double, 3> w{};  ///< kDrive: angular, each in [-1, 1]
  ConsoleButton button = ConsoleButton::kEngage;
  ConsoleSwitch which = ConsoleSwitch::kForceControl;
  bool on = false;        ///< kButton: pressed (down); kSwitch: on
  double value = 0.0;     ///< kGrasp [0, 1]; kForceTarget [N]; kLink: the loss [0, 1]
  double delay_s = 0.0;   ///< kLink: the one-way delay [s], [0, kMaxConsoleDelay_s]
  std::uint8_t arms = 0;  ///< kArms: bit 0 the left arm (arm 0), bit 1 the right; non-zero
};

struct ParsedInput {
  bool ok = false;
  ConsoleInput input;
  std::string error;  ///< when !ok: what is wrong, naming the field ('type', 'v[1]', ...)
};

/// Parses one message of the page. Never throws: malformed JSON, a missing or mistyped field, a
/// non-finite or out-of-range number give ok = false and an error naming the field.
ParsedInput parseConsoleInput(std::string_view text);

}  // namespace fictel::console
