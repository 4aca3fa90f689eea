#include <cmath>

#include <nlohmann/json.hpp>

#include <fictel/console/console_input.h>

namespace fictel::console {
namespace {

using nlohmann::json;

ParsedInput failure(std::string message) {
  ParsedInput p;
  p.error = std::move(message);
  return p;
}

// A finite number in [lo, hi] at `field`, else an error naming it.
bool readNumber(const json& j, const std::string& field, double lo, double hi, double& out,
                std::string& error) {
  if (!j.is_number()) {
    error = "'" + field + "' must be a number";
    return false;
  }
  const double v = j.get<double>();
  if (!std::isfinite(v) || v < lo || v > hi) {
    error = "'" + field + "' must be a finite number in [" + json(lo).dump() + ", " +
            json(hi).dump() + "]";
    return false;
  }
  out = v;
  return true;
}

// The field "value", a finite number in [0, hi].
bool readValue(const json& msg, double hi, double& out, std::string& error) {
  const auto it = msg.find("value");
  if (it == msg.end()) {
    error = "'value' must be a number";
    return false;
  }
  return readNumber(*it, "value", 0.0, hi, out, error);
}

bool readVector(const json& msg, const char* key, std::array<double, 3>& out, std::string& error) {
  const auto it = msg.find(key);
  if (it == msg.end() || !it->is_array() || it->size() != 3) {
    error = std::string("'") + key + "' must be a list of 3 numbers";
    return false;
  }
  for (std::size_t i = 0; i < 3; ++i) {
    if (!readNumber((*it)[i], std::string(key) + "[" + std::to_string(i) + "]", -1.0, 1.0, out[i],
                    error)) {
      return false;
    }
  }
  return true;
}

template <std::size_t N>
bool readName(const json& msg, const std::array<std::string_view, N>& names, std::size_t& index,
              std::string& error) {
  const auto it = msg.find("name");
  if (it == msg.end() || !it->is_string()) {
    error = "'name' must be a string";
    return false;
  }
  const std::string& name = it->get_ref<const std::string&>();
  for (std::size_t i = 0; i < N; ++i) {
    if (names[i] == name) {
      index = i;
      return true;
    }
  }
  std::string known;
  for (const std::string_view n : names) known += (known.empty() ? "" : ", ") + std::string(n);
  error = "'name' is " + json(name).dump() + ": not one of " + known;
  return false;
}

bool readFlag(const json& msg, const char* key, bool& out, std::string& error) {
  const auto it = msg.find(key);
  if (it == msg.end() || !it->is_boolean()) {
    error = std::string("'") + key + "' must be true or false";
    return false;
  }
  out = it->get<bool>();
  return true;
}

}  // namespace

ParsedInput parseConsoleInput(std::string_view text) {
  const json msg = json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
  if (msg.is_discarded()) return failure("the message is not JSON");
  if (!msg.is_object()) return failure("the message must be a JSON object");
  const auto type_it = msg.find("type");
  if (type_it == msg.end() || !type_it->is_string()) return failure("'type' must be a string");
  const std::string& type = type_it->get_ref<const std::string&>();

  ParsedInput p;
  ConsoleInput& in = p.input;
  std::string error;
  std::size_t index = 0;
  bool ok = false;
  if (type == "drive") {
    in.kind = InputKind::kDrive;
    ok = readVector(msg, "v", in.v, error) && readVector(msg, "w", in.w, error);
  } else if (type == "button") {
    in.kind = InputKind::kButton;
    ok = readName(msg, kButtonNames, index, error) && readFlag(msg, "down", in.on, error);
    in.button = static_cast<ConsoleButton>(index);
  } else if (type == "grasp") {
    in.kind = InputKind::kGrasp;
    ok = readValue(msg, 1.0, in.value, error);
  } else if (type == "switch") {
    in.kind = InputKind::kSwitch;
    ok = readName(msg, kSwitchNames, index, error) && readFlag(msg, "on", in.on, error);
    in.which = static_cast<ConsoleSwitch>(index);
  } else if (type == "force") {
    in.kind = InputKind::kForceTarget;
    ok = readValue(msg, kMaxForceTarget_N, in.value, error);
  } else if (type == "link") {
    in.kind = InputKind::kLink;
    const auto d = msg.find("delay_s");
    const auto l = msg.find("loss");
    ok = d != msg.end() && l != msg.end() &&
         readNumber(*d, "delay_s", 0.0, kMaxConsoleDelay_s, in.delay_s, error) &&
         readNumber(*l, "loss", 0.0, 1.0, in.value, error);
    if (d == msg.end()) error = "'delay_s' must be a number";
    if (d != msg.end() && l == msg.end()) error = "'loss' must be a number";
  } else if (type == "arms") {
    in.kind = InputKind::kArms;
    bool left = false, right = false;
    ok = readFlag(msg, "left", left, error) && readFlag(msg, "right", right, error);
    if (ok && !left && !right) {
      ok = false;
      error = "'left' and 'right' are both false: the handle must move at least one arm";
    }
    in.arms = static_cast<std::uint8_t>((left ? 1u : 0u) | (right ? 2u : 0u));
  } else {
    return failure("'type' is " + json(type).dump() +
                   ": not one of drive, button, grasp, switch, force, link, arms");
  }
  if (!ok) return failure(error);
  p.ok = true;
  return p;
}

}  // namespace fictel::console
