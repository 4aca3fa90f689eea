// libFuzzer target for the link decoder, Command and Feedback frames (FICTEL_FUZZ=ON, Clang):
//   build-fuzz/fuzz/fuzz_link_codec fuzz/corpus/link_codec -runs=100000
// The first input byte picks how the rest is used: even → decoded as it is (frame checks);
// odd → wrapped in a valid header and checksum first, so the fuzzer reaches the field checks
// instead of dying on the CRC. Aborts on any broken property of
// link/codec_fuzz_body.h: an unnamed rejection, an accepted invalid message, a broken round trip.
#include <array>
#include <cstdlib>
#include <cstring>

#include <fictel/link/codec.h>
#include <fictel/link/crc32.h>

#include "link/codec_fuzz_body.h"

namespace {

using namespace fictel::link;

void putLe(std::uint8_t* p, std::uint64_t v, int n) {
  for (int i = 0; i < n; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t mode = data[0];
  const std::span<const std::uint8_t> rest(data + 1, size - 1);
  if ((mode & 1u) == 0) {
    if (testing::fuzzOneInput(rest) == testing::FuzzOutcome::kRoundTripBroken) std::abort();
    return 0;
  }
  const bool command = (mode & 2u) != 0;
  const std::size_t frame_size = command ? kCommandFrameBytes : kFeedbackFrameBytes;
  const std::size_t payload = frame_size - kFrameHeaderBytes - kFrameTrailerBytes;
  std::array<std::uint8_t, kMaxFrameBytes> frame{};
  putLe(frame.data(), kFrameMagic, 4);
  putLe(frame.data() + 4, kProtocolVersion, 2);
  frame[6] = static_cast<std::uint8_t>(command ? MessageType::kCommand : MessageType::kFeedback);
  putLe(frame.data() + 8, payload, 4);
  std::memcpy(frame.data() + kFrameHeaderBytes, rest.data(), std::min(rest.size(), payload));
  const std::size_t body = kFrameHeaderBytes + payload;
  putLe(frame.data() + body, crc32(std::span<const std::uint8_t>(frame.data(), body)), 4);
  if (testing::fuzzOneInput(std::span<const std::uint8_t>(frame.data(), frame_size)) ==
      testing::FuzzOutcome::kRoundTripBroken) {
    std::abort();
  }
  return 0;
}
