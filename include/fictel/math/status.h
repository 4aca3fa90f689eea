// The result of configure() and reset() in every controller (docs/contract.md): ok, or why not,
// naming the offending field by its configuration path ("interaction.nlpd.linear.stiffness (0)
// must be positive"). Building a message allocates: configure and reset run outside the 1 kHz loop.
// The loop's update() reports through its module's status enum instead, which never allocates.
#pragma once

#include <string>
#include <utility>

namespace fictel {

class [[nodiscard]] Status {
 public:
  /// Success.
  Status() = default;
  /// Failure; `message` names the field ("<path> (<value>) <requirement>").
  static Status invalid(std::string message) {
    Status s;
    s.message_ = message.empty() ? std::string("unspecified error") : std::move(message);
    return s;
  }
  /// Adapts the validate() convention: "" is success, anything else the failure message.
  static Status fromMessage(std::string message) {
    return message.empty() ? Status{} : invalid(std::move(message));
  }

  bool ok() const { return message_.empty(); }
  explicit operator bool() const { return ok(); }
  /// Empty on success.
  const std::string& message() const { return message_; }

 private:
  std::string message_;
};

}  // namespace fictel
