// One fuzz iteration, shared by the GoogleTest fuzz test and the libFuzzer target: decode the
// bytes as each message type; whatever is rejected must name the field that failed, whatever is
// accepted must pass validate() (finite, in range) and re-encode to the very same bytes.
#pragma once

#include <array>
#include <cstring>
#include <span>

#include <fictel/link/codec.h>

namespace fictel::link::testing {

/// kRoundTripBroken is every property violation (the name is the first one it stood for).
enum class FuzzOutcome { kRejected, kAccepted, kRoundTripBroken };

template <typename Msg>
FuzzOutcome fuzzDecodeAs(std::span<const std::uint8_t> bytes) {
  Msg msg{};
  const CodecStatus status = decode(bytes, msg);
  if (!status.ok()) {
    // An unnamed rejection would leave an operator with nothing to look at.
    const bool named = status.field != nullptr && status.field[0] != '\0';
    return named ? FuzzOutcome::kRejected : FuzzOutcome::kRoundTripBroken;
  }
  if (!validate(msg).ok()) return FuzzOutcome::kRoundTripBroken;
  std::array<std::uint8_t, kMaxFrameBytes> again{};
  const EncodeResult enc = encode(msg, again);
  if (!enc.ok() || enc.size != bytes.size() ||
      std::memcmp(again.data(), bytes.data(), bytes.size()) != 0) {
    return FuzzOutcome::kRoundTripBroken;
  }
  return FuzzOutcome::kAccepted;
}

/// kRoundTripBroken if either decoding accepted the bytes but did not round-trip.
inline FuzzOutcome fuzzOneInput(std::span<const std::uint8_t> bytes) {
  const FuzzOutcome c = fuzzDecodeAs<Command>(bytes);
  const FuzzOutcome f = fuzzDecodeAs<Feedback>(bytes);
  if (c == FuzzOutcome::kRoundTripBroken || f == FuzzOutcome::kRoundTripBroken) {
    return FuzzOutcome::kRoundTripBroken;
  }
  // A frame has exactly one type: both accepting would be a bug as well.
  if (c == FuzzOutcome::kAccepted && f == FuzzOutcome::kAccepted) {
    return FuzzOutcome::kRoundTripBroken;
  }
  return (c == FuzzOutcome::kAccepted || f == FuzzOutcome::kAccepted) ? FuzzOutcome::kAccepted
                                                                      : FuzzOutcome::kRejected;
}

}  // namespace fictel::link::testing
