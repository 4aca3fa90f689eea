// Fuzz-style tests of the decoder with fixed seeds: random bytes, random bit flips, truncations
// and checksum-repaired mutations. Nothing may crash (run these under ASan/UBSan to be sure), no
// corruption may pass, and everything accepted must round-trip.
#include <cstdio>
#include <cstring>
#include <map>
#include <random>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/link/codec.h>
#include <fictel/link/crc32.h>

#include "codec_fuzz_body.h"
#include "message_testing.h"

namespace fictel::link {
namespace {

using testing::fuzzOneInput;
using testing::FuzzOutcome;
using testing::MessageGenerator;

void putLe(std::uint8_t* p, std::uint64_t v, int n) {
  for (int i = 0; i < n; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
void fixCrc(std::vector<std::uint8_t>& f) {
  const std::size_t body = f.size() - kFrameTrailerBytes;
  putLe(f.data() + body, crc32(std::span(f.data(), body)), 4);
}

std::vector<std::uint8_t> validFrame(MessageGenerator& gen) {
  std::array<std::uint8_t, kMaxFrameBytes> buf{};
  const EncodeResult enc =
      (gen.bits() & 1u) ? encode(gen.command(), buf) : encode(gen.feedback(), buf);
  EXPECT_TRUE(enc.ok());
  return {buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(enc.size)};
}

bool isFrameLevel(CodecError e) {
  return e == CodecError::kTruncated || e == CodecError::kBadMagic || e == CodecError::kBadLength ||
         e == CodecError::kBadChecksum || e == CodecError::kBadVersion || e == CodecError::kBadType;
}

TEST(CodecFuzz, RandomByteStringsNeverCrashOrPass) {
  std::mt19937_64 rng(101);
  int reached_fields = 0;
  int accepted = 0;
  for (int i = 0; i < 100'000; ++i) {
    std::vector<std::uint8_t> bytes(rng() % (2 * kMaxFrameBytes + 1));
    for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
    // A third get a well-formed frame around random payload, so the field checks are fuzzed
    // too and not only the magic and the checksum.
    if (i % 3 == 0) {
      const bool cmd = (rng() & 1u) != 0;
      bytes.resize(cmd ? kCommandFrameBytes : kFeedbackFrameBytes);
      putLe(bytes.data(), kFrameMagic, 4);
      putLe(bytes.data() + 4, kProtocolVersion, 2);
      bytes[6] = static_cast<std::uint8_t>(cmd ? MessageType::kCommand : MessageType::kFeedback);
      bytes[7] = 0;
      putLe(bytes.data() + 8, bytes.size() - kFrameHeaderBytes - kFrameTrailerBytes, 4);
      fixCrc(bytes);
    }
    const FuzzOutcome r = fuzzOneInput(bytes);
    ASSERT_NE(r, FuzzOutcome::kRoundTripBroken) << "input " << i;
    accepted += r == FuzzOutcome::kAccepted;
    Command c;
    const CodecStatus s = decode(bytes, c);
    if (!s.ok() && !isFrameLevel(s.error)) ++reached_fields;
  }
  // Random doubles are almost never unit quaternions, so acceptance is (practically) impossible;
  // but a third of the inputs must have been judged on their fields.
  std::printf("random bytes: %d accepted, %d judged on fields\n", accepted, reached_fields);
  EXPECT_EQ(accepted, 0);
  EXPECT_GT(reached_fields, 15'000);
}

TEST(CodecFuzz, EveryOneToThreeBitCorruptionIsRejected) {
  // CRC-32 has Hamming distance ≥ 4 at these frame lengths: detection is guaranteed, not lucky.
  MessageGenerator gen(102);
  std::map<CodecError, int> reasons;
  for (int i = 0; i < 100'000; ++i) {
    std::vector<std::uint8_t> f = validFrame(gen);
    const int flips = 1 + static_cast<int>(gen.bits() % 3);
    std::set<std::size_t> bits;
    while (static_cast<int>(bits.size()) < flips) bits.insert(gen.bits() % (f.size() * 8));
    for (const std::size_t b : bits) f[b / 8] ^= static_cast<std::uint8_t>(1u << (b % 8));
    Command c;
    Feedback fb;
    const CodecStatus sc = decode(f, c);
    const CodecStatus sf = decode(f, fb);
    ASSERT_FALSE(sc.ok()) << "input " << i;
    ASSERT_FALSE(sf.ok()) << "input " << i;
    ++reasons[f[6] == static_cast<std::uint8_t>(MessageType::kCommand) ? sc.error : sf.error];
  }
  // Most flips land in the body and trip the checksum; flips in magic and length are caught
  // before it.
  for (const auto& [e, n] : reasons) std::printf("1-3 bit flips: %s %d\n", toString(e), n);
  EXPECT_GT(reasons[CodecError::kBadChecksum], 90'000);
  EXPECT_GT(reasons[CodecError::kBadMagic], 0);
}

TEST(CodecFuzz, ManyBitFlipsAndTruncationsNeverCrash) {
  MessageGenerator gen(103);
  for (int i = 0; i < 100'000; ++i) {
    std::vector<std::uint8_t> f = validFrame(gen);
    switch (i % 3) {
      case 0: {  // many flips
        const int flips = 4 + static_cast<int>(gen.bits() % 29);
        for (int k = 0; k < flips; ++k) {
          const std::size_t b = gen.bits() % (f.size() * 8);
          f[b / 8] ^= static_cast<std::uint8_t>(1u << (b % 8));
        }
        break;
      }
      case 1:  // truncation
        f.resize(gen.bits() % f.size());
        break;
      default:  // random tail appended
        f.resize(f.size() + 1 + gen.bits() % 64, static_cast<std::uint8_t>(gen.bits()));
        break;
    }
    ASSERT_EQ(fuzzOneInput(f), FuzzOutcome::kRejected) << "input " << i;
  }
}

TEST(CodecFuzz, ChecksumRepairedMutationsAreJudgedOnTheirFields) {
  // An adversary (or a bug upstream of the CRC) can produce frames with a valid checksum: the
  // field checks are the last line. Whatever they accept must be a valid message that
  // round-trips; whatever they reject must name a field.
  MessageGenerator gen(104);
  int accepted = 0;
  int rejected = 0;
  std::set<std::string> fields;
  for (int i = 0; i < 100'000; ++i) {
    std::vector<std::uint8_t> f = validFrame(gen);
    const std::size_t payload = f.size() - kFrameHeaderBytes - kFrameTrailerBytes;
    const int edits = 1 + static_cast<int>(gen.bits() % 4);
    for (int k = 0; k < edits; ++k) {
      const std::size_t at = kFrameHeaderBytes + gen.bits() % payload;
      if (gen.bits() & 1u) {
        f[at] ^= static_cast<std::uint8_t>(1u << (gen.bits() % 8));
      } else {
        f[at] = static_cast<std::uint8_t>(gen.bits());
      }
    }
    fixCrc(f);
    const FuzzOutcome r = fuzzOneInput(f);
    ASSERT_NE(r, FuzzOutcome::kRoundTripBroken) << "input " << i;
    if (r == FuzzOutcome::kAccepted) {
      ++accepted;
    } else {
      ++rejected;
      Command c;
      Feedback fb;
      const CodecStatus s =
          f[6] == static_cast<std::uint8_t>(MessageType::kCommand) ? decode(f, c) : decode(f, fb);
      ASSERT_FALSE(s.ok());
      ASSERT_GT(std::strlen(s.field), 0u);
      fields.insert(s.field);
    }
  }
  std::printf("crc-repaired mutations: %d accepted, %d rejected, %zu distinct fields\n", accepted,
              rejected, fields.size());
  EXPECT_GT(accepted, 10'000);
  EXPECT_GT(rejected, 10'000);
  EXPECT_GT(fields.size(), 20u);  // many different fields were caught, not just one
}

}  // namespace
}  // namespace fictel::link
