#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/link/codec.h>
#include <fictel/link/crc32.h>

#include "message_testing.h"

namespace fictel::link {
namespace {

using testing::firstDifference;
using testing::MessageGenerator;
using Frame = std::array<std::uint8_t, kMaxFrameBytes>;

std::uint64_t readLe(const std::uint8_t* p, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  return v;
}
void writeLe(std::uint8_t* p, std::uint64_t v, int n) {
  for (int i = 0; i < n; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
// Recomputes the trailer so that a deliberately edited frame passes the checksum.
void fixCrc(std::span<std::uint8_t> frame) {
  const std::size_t body = frame.size() - kFrameTrailerBytes;
  writeLe(frame.data() + body, crc32(frame.first(body)), 4);
}

// ---- round trip -----------------------------------------------------------------------------

TEST(Codec, CommandRoundTripIsBitExact) {
  MessageGenerator gen(11);
  Frame buf{};
  for (int i = 0; i < 5000; ++i) {
    const Command in = gen.command();
    const EncodeResult enc = encode(in, buf);
    ASSERT_TRUE(enc.ok()) << describe(enc.status);
    ASSERT_EQ(enc.size, kCommandFrameBytes);
    Command out;
    out.k_h = 0.123;  // something the decoder must overwrite
    const CodecStatus dec = decode(std::span(buf.data(), enc.size), out);
    ASSERT_TRUE(dec.ok()) << describe(dec);
    ASSERT_EQ(firstDifference(in, out), "") << "message " << i;
  }
}

TEST(Codec, FeedbackRoundTripIsBitExact) {
  MessageGenerator gen(12);
  Frame buf{};
  for (int i = 0; i < 5000; ++i) {
    const Feedback in = gen.feedback();
    const EncodeResult enc = encode(in, buf);
    ASSERT_TRUE(enc.ok()) << describe(enc.status);
    ASSERT_EQ(enc.size, kFeedbackFrameBytes);
    Feedback out;
    ASSERT_TRUE(decode(std::span(buf.data(), enc.size), out).ok());
    ASSERT_EQ(firstDifference(in, out), "") << "message " << i;
  }
}

TEST(Codec, SpecialButValidDoublesSurvive) {
  // −0.0, subnormals and the K_H interval ends must come back with the same bits.
  Command in;
  in.k_h = 1.0;
  in.header.send_time_s = -0.0;
  in.arms[0].p_W_ee_d = {-0.0, std::numeric_limits<double>::denorm_min(), kMaxAbsPosition_m};
  in.arms[1].v_W_ee_d = {-kMaxAbsTwist, 0, 0, 0, 0, std::numeric_limits<double>::min()};
  Frame buf{};
  const EncodeResult enc = encode(in, buf);
  ASSERT_TRUE(enc.ok()) << describe(enc.status);
  Command out;
  ASSERT_TRUE(decode(std::span(buf.data(), enc.size), out).ok());
  EXPECT_EQ(firstDifference(in, out), "");
  EXPECT_TRUE(std::signbit(out.arms[0].p_W_ee_d[0]));
}

// ---- layout ---------------------------------------------------------------------------------

TEST(Codec, FrameLayoutMatchesTheDocumentedOffsets) {
  MessageGenerator gen(13);
  const Command c = gen.command();
  Frame buf{};
  const EncodeResult enc = encode(c, buf);
  ASSERT_TRUE(enc.ok());
  const std::uint8_t* f = buf.data();
  EXPECT_EQ(std::memcmp(f, "FCTL", 4), 0);
  EXPECT_EQ(readLe(f + 4, 2), kProtocolVersion);
  EXPECT_EQ(f[6], static_cast<std::uint8_t>(MessageType::kCommand));
  EXPECT_EQ(f[7], 0);
  EXPECT_EQ(readLe(f + 8, 4), kCommandPayloadBytes);
  const std::uint8_t* p = f + kFrameHeaderBytes;
  EXPECT_EQ(readLe(p + 0, 8), c.header.sequence);
  EXPECT_EQ(readLe(p + 8, 8), std::bit_cast<std::uint64_t>(c.header.send_time_s));
  EXPECT_EQ(p[16], c.target_arms);
  EXPECT_EQ(p[17], static_cast<std::uint8_t>(c.mode));
  EXPECT_EQ(p[18], static_cast<std::uint8_t>(c.operator_state));
  EXPECT_EQ(p[19], c.relative_cartesian ? 1 : 0);
  EXPECT_EQ(p[20], c.multi_arm_coordination ? 1 : 0);
  EXPECT_EQ(p[21], static_cast<std::uint8_t>(c.channel_passivity));
  EXPECT_EQ(readLe(p + 24, 8), std::bit_cast<std::uint64_t>(c.k_h));
  for (std::size_t arm = 0; arm < 2; ++arm) {
    const std::uint8_t* a = p + 32 + 192 * arm;
    const ArmCommand& ac = c.arms[arm];
    EXPECT_EQ(readLe(a + 16, 8), std::bit_cast<std::uint64_t>(ac.p_W_ee_d[2]));
    EXPECT_EQ(readLe(a + 24, 8), std::bit_cast<std::uint64_t>(ac.q_W_ee_d[0]));  // w first
    EXPECT_EQ(readLe(a + 56 + 40, 8), std::bit_cast<std::uint64_t>(ac.v_W_ee_d[5]));
    EXPECT_EQ(readLe(a + 104, 8), std::bit_cast<std::uint64_t>(ac.force.h_d_W[0]));
    EXPECT_EQ(a[152], ac.force.enabled ? 1 : 0);
    EXPECT_EQ(a[153], ac.force.axes);
    EXPECT_EQ(a[156], ac.interaction.dynamics_compensation ? 1 : 0);
    EXPECT_EQ(readLe(a + 160, 8), std::bit_cast<std::uint64_t>(ac.channel_energy_j));
    EXPECT_EQ(readLe(a + 168 + 16, 8), std::bit_cast<std::uint64_t>(ac.wave_integral[2]));
  }
  EXPECT_EQ(readLe(f + kFrameHeaderBytes + kCommandPayloadBytes, 4),
            crc32(std::span(buf.data(), kFrameHeaderBytes + kCommandPayloadBytes)));

  const Feedback fb = gen.feedback();
  ASSERT_TRUE(encode(fb, buf).ok());
  EXPECT_EQ(f[6], static_cast<std::uint8_t>(MessageType::kFeedback));
  EXPECT_EQ(readLe(f + 8, 4), kFeedbackPayloadBytes);
  EXPECT_EQ(p[16], fb.active_arms);
  EXPECT_EQ(readLe(p + 20, 4), fb.status);
  EXPECT_EQ(readLe(p + 24, 8), fb.last_command_sequence);
  EXPECT_EQ(readLe(p + 32, 8), std::bit_cast<std::uint64_t>(fb.last_command_send_time_s));
  EXPECT_EQ(readLe(p + 40 + 144 + 72, 8), std::bit_cast<std::uint64_t>(fb.arms[1].q_W_ee[0]));
  EXPECT_EQ(readLe(p + 40 + 104, 4), fb.arms[0].status);
  EXPECT_EQ(readLe(p + 40 + 144 + 112, 8),
            std::bit_cast<std::uint64_t>(fb.arms[1].channel_energy_j));
  EXPECT_EQ(readLe(p + 40 + 120, 8), std::bit_cast<std::uint64_t>(fb.arms[0].wave_integral[0]));
}

TEST(Codec, PeekTypeRoutesFrames) {
  Frame buf{};
  std::uint8_t type = 0;
  ASSERT_TRUE(encode(Feedback{}, buf).ok());
  ASSERT_TRUE(peekType(buf, type));
  EXPECT_EQ(type, static_cast<std::uint8_t>(MessageType::kFeedback));
  EXPECT_FALSE(peekType(std::span(buf.data(), 5), type));
  buf[0] ^= 0xFF;
  EXPECT_FALSE(peekType(buf, type));
}

// ---- encode refuses ---------------------------------------------------------------------------

TEST(Codec, EncodeNeedsRoomForTheWholeFrame) {
  std::vector<std::uint8_t> small(kCommandFrameBytes - 1, 0xAB);
  const EncodeResult r = encode(Command{}, small);
  EXPECT_EQ(r.status.error, CodecError::kBufferTooSmall);
  EXPECT_EQ(r.size, 0u);
  for (const std::uint8_t b : small) ASSERT_EQ(b, 0xAB);  // nothing written
}

struct InvalidCase {
  const char* what;
  void (*mutate)(Command&);
  CodecError error;
  const char* field;
};

const InvalidCase kInvalidCommands[] = {
    {"k_h above 1", [](Command& c) { c.k_h = 1.0 + 1e-12; }, CodecError::kOutOfRange,
     "command.k_h"},
    {"k_h negative", [](Command& c) { c.k_h = -1e-300; }, CodecError::kOutOfRange, "command.k_h"},
    {"k_h NaN", [](Command& c) { c.k_h = std::nan(""); }, CodecError::kNonFinite, "command.k_h"},
    {"send time Inf",
     [](Command& c) { c.header.send_time_s = std::numeric_limits<double>::infinity(); },
     CodecError::kNonFinite, "command.header.send_time_s"},
    {"send time negative", [](Command& c) { c.header.send_time_s = -1.0; }, CodecError::kOutOfRange,
     "command.header.send_time_s"},
    {"position NaN", [](Command& c) { c.arms[1].p_W_ee_d[2] = std::nan(""); },
     CodecError::kNonFinite, "command.arms[1].p_W_ee_d"},
    {"position absurd", [](Command& c) { c.arms[0].p_W_ee_d[0] = 2 * kMaxAbsPosition_m; },
     CodecError::kOutOfRange, "command.arms[0].p_W_ee_d"},
    {"quaternion not unit",
     [](Command& c) {
       c.arms[0].q_W_ee_d = {1.0 + 1e-5, 0, 0, 0};
     },
     CodecError::kNotUnitQuaternion, "command.arms[0].q_W_ee_d"},
    {"quaternion zero",
     [](Command& c) {
       c.arms[1].q_W_ee_d = {0, 0, 0, 0};
     },
     CodecError::kNotUnitQuaternion, "command.arms[1].q_W_ee_d"},
    {"quaternion Inf",
     [](Command& c) { c.arms[1].q_W_ee_d[3] = -std::numeric_limits<double>::infinity(); },
     CodecError::kNonFinite, "command.arms[1].q_W_ee_d"},
    {"twist NaN", [](Command& c) { c.arms[0].v_W_ee_d[4] = std::nan(""); }, CodecError::kNonFinite,
     "command.arms[0].v_W_ee_d"},
    {"wrench absurd", [](Command& c) { c.arms[1].force.h_d_W[5] = -2 * kMaxAbsWrench; },
     CodecError::kOutOfRange, "command.arms[1].force.h_d_W"},
    {"axis mask bit 6", [](Command& c) { c.arms[1].force.axes = 0x40; }, CodecError::kOutOfRange,
     "command.arms[1].force.axes"},
    {"mode out of range", [](Command& c) { c.mode = static_cast<TeleopMode>(2); },
     CodecError::kBadEnum, "command.mode"},
    {"operator state out of range",
     [](Command& c) { c.operator_state = static_cast<OperatorState>(200); }, CodecError::kBadEnum,
     "command.operator_state"},
    {"no target arm", [](Command& c) { c.target_arms = 0; }, CodecError::kOutOfRange,
     "command.target_arms"},
    {"third arm", [](Command& c) { c.target_arms = 0x05; }, CodecError::kOutOfRange,
     "command.target_arms"},
    {"channel passivity out of range",
     [](Command& c) { c.channel_passivity = static_cast<ChannelPassivity>(3); },
     CodecError::kBadEnum, "command.channel_passivity"},
    {"channel energy NaN", [](Command& c) { c.arms[1].channel_energy_j = std::nan(""); },
     CodecError::kNonFinite, "command.arms[1].channel_energy_j"},
    {"channel energy negative", [](Command& c) { c.arms[0].channel_energy_j = -1e-9; },
     CodecError::kOutOfRange, "command.arms[0].channel_energy_j"},
    {"wave integral NaN", [](Command& c) { c.arms[0].wave_integral[1] = std::nan(""); },
     CodecError::kNonFinite, "command.arms[0].wave_integral"},
};

TEST(Codec, InvalidCommandsAreRefusedByEncodeAndRejectedByDecode) {
  MessageGenerator gen(14);
  for (const InvalidCase& tc : kInvalidCommands) {
    Command bad = gen.command();
    tc.mutate(bad);
    Frame buf{};
    const EncodeResult refused = encode(bad, buf);
    EXPECT_EQ(refused.status.error, tc.error) << tc.what;
    EXPECT_STREQ(refused.status.field, tc.field) << tc.what;
    // Put it on the wire anyway: the receiver must not trust the sender.
    const EncodeResult raw = detail::encodeUnchecked(bad, buf);
    ASSERT_TRUE(raw.ok()) << tc.what;
    Command out;
    out.header.sequence = 77;
    const CodecStatus s = decode(std::span(buf.data(), raw.size), out);
    EXPECT_EQ(s.error, tc.error) << tc.what << ": " << describe(s);
    EXPECT_STREQ(s.field, tc.field) << tc.what;
    EXPECT_EQ(out.header.sequence, 77u) << tc.what << ": output touched on failure";
    EXPECT_NE(describe(s).find(tc.field), std::string::npos);
  }
}

TEST(Codec, QuaternionToleranceIsTheDocumentedOne) {
  Command c;
  Frame buf{};
  c.arms[0].q_W_ee_d = {1.0 + 0.9 * kUnitQuaternionTolerance, 0, 0, 0};
  EXPECT_TRUE(encode(c, buf).ok());
  c.arms[0].q_W_ee_d = {1.0 - 1.1 * kUnitQuaternionTolerance, 0, 0, 0};
  EXPECT_EQ(encode(c, buf).status.error, CodecError::kNotUnitQuaternion);
}

TEST(Codec, InvalidFeedbackIsRejectedWithTheFieldName) {
  MessageGenerator gen(15);
  struct Case {
    void (*mutate)(Feedback&);
    CodecError error;
    const char* field;
  };
  const Case cases[] = {
      {[](Feedback& f) { f.arms[1].h_e_W[0] = std::nan(""); }, CodecError::kNonFinite,
       "feedback.arms[1].h_e_W"},
      {[](Feedback& f) {
         f.arms[0].q_W_ee = {0.5, 0.5, 0.5, 0.6};
       },
       CodecError::kNotUnitQuaternion, "feedback.arms[0].q_W_ee"},
      {[](Feedback& f) { f.arms[0].status = 1u << 31; }, CodecError::kOutOfRange,
       "feedback.arms[0].status"},
      {[](Feedback& f) { f.status = 1u << 8; }, CodecError::kOutOfRange, "feedback.status"},
      {[](Feedback& f) { f.active_arms = 0; }, CodecError::kOutOfRange, "feedback.active_arms"},
      {[](Feedback& f) { f.last_command_send_time_s = std::nan(""); }, CodecError::kNonFinite,
       "feedback.last_command_send_time_s"},
      {[](Feedback& f) { f.arms[0].channel_energy_j = std::numeric_limits<double>::infinity(); },
       CodecError::kNonFinite, "feedback.arms[0].channel_energy_j"},
      {[](Feedback& f) { f.arms[1].channel_energy_j = 2 * kMaxChannelEnergy_j; },
       CodecError::kOutOfRange, "feedback.arms[1].channel_energy_j"},
      {[](Feedback& f) { f.arms[1].wave_integral[2] = -2 * kMaxAbsWaveIntegral; },
       CodecError::kOutOfRange, "feedback.arms[1].wave_integral"},
  };
  for (const Case& tc : cases) {
    Feedback bad = gen.feedback();
    tc.mutate(bad);
    Frame buf{};
    EXPECT_STREQ(encode(bad, buf).status.field, tc.field);
    const EncodeResult raw = detail::encodeUnchecked(bad, buf);
    ASSERT_TRUE(raw.ok());
    Feedback out;
    const CodecStatus s = decode(std::span(buf.data(), raw.size), out);
    EXPECT_EQ(s.error, tc.error) << tc.field;
    EXPECT_STREQ(s.field, tc.field);
  }
}

// ---- frame-level rejections -------------------------------------------------------------------

class CodecFrame : public ::testing::Test {
 protected:
  void SetUp() override {
    MessageGenerator gen(16);
    msg_ = gen.command();
    const EncodeResult enc = encode(msg_, buf_);
    ASSERT_TRUE(enc.ok());
    frame_.assign(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(enc.size));
  }
  CodecStatus decodeFrame(const std::vector<std::uint8_t>& f) {
    Command out;
    return decode(std::span(f.data(), f.size()), out);
  }

  Command msg_;
  Frame buf_{};
  std::vector<std::uint8_t> frame_;
};

TEST_F(CodecFrame, EveryTruncationIsRejected) {
  for (std::size_t n = 0; n < frame_.size(); ++n) {
    const std::vector<std::uint8_t> cut(frame_.begin(), frame_.begin() + static_cast<long>(n));
    EXPECT_EQ(decodeFrame(cut).error, CodecError::kTruncated) << n << " bytes";
  }
}

TEST_F(CodecFrame, TrailingBytesAreRejected) {
  std::vector<std::uint8_t> longer = frame_;
  longer.push_back(0);
  EXPECT_EQ(decodeFrame(longer).error, CodecError::kBadLength);
}

TEST_F(CodecFrame, WrongMagicIsRejected) {
  frame_[3] = 'X';
  EXPECT_EQ(decodeFrame(frame_).error, CodecError::kBadMagic);
}

TEST_F(CodecFrame, OtherVersionIsRejectedAsSuch) {
  writeLe(frame_.data() + 4, kProtocolVersion + 1, 2);
  fixCrc(frame_);
  const CodecStatus s = decodeFrame(frame_);
  EXPECT_EQ(s.error, CodecError::kBadVersion);
  EXPECT_STREQ(s.field, "frame.version");
}

TEST_F(CodecFrame, WrongAndUnknownTypesAreRejected) {
  Feedback fb;
  // A valid Command frame is not a Feedback.
  EXPECT_EQ(decode(std::span(frame_.data(), frame_.size()), fb).error, CodecError::kBadType);
  frame_[6] = 0x7F;
  fixCrc(frame_);
  EXPECT_EQ(decodeFrame(frame_).error, CodecError::kBadType);
}

TEST_F(CodecFrame, LengthThatDoesNotFitTheTypeIsRejected) {
  // A consistent frame (length field matches the bytes, checksum right) of the wrong size.
  std::vector<std::uint8_t> f = frame_;
  f.insert(f.end() - 4, 8, 0);
  writeLe(f.data() + 8, kCommandPayloadBytes + 8, 4);
  fixCrc(f);
  EXPECT_EQ(decodeFrame(f).error, CodecError::kBadLength);
  // A length field larger than the bytes available.
  writeLe(frame_.data() + 8, 0xFFFFFFFFu, 4);
  EXPECT_EQ(decodeFrame(frame_).error, CodecError::kTruncated);
}

TEST_F(CodecFrame, ReservedBytesMustBeZero) {
  frame_[7] = 1;
  fixCrc(frame_);
  EXPECT_EQ(decodeFrame(frame_).error, CodecError::kOutOfRange);
  SetUp();
  frame_[kFrameHeaderBytes + 22] = 4;  // command.reserved
  fixCrc(frame_);
  const CodecStatus s = decodeFrame(frame_);
  EXPECT_EQ(s.error, CodecError::kOutOfRange);
  EXPECT_STREQ(s.field, "command.reserved");
}

TEST_F(CodecFrame, BooleanBytesOtherThanZeroOrOneAreRejected) {
  // Find each boolean's byte by encoding the message with that flag toggled: the layout is not
  // assumed here, only that a flag is one byte.
  struct Flag {
    bool* (*get)(Command&);
    const char* field;
  };
  const Flag flags[] = {
      {[](Command& c) { return &c.relative_cartesian; }, "command.relative_cartesian"},
      {[](Command& c) { return &c.multi_arm_coordination; }, "command.multi_arm_coordination"},
      {[](Command& c) { return &c.arms[0].force.enabled; }, "command.arms[0].force.enabled"},
      {[](Command& c) { return &c.arms[1].interaction.postural_pd; },
       "command.arms[1].interaction.postural_pd"},
  };
  for (const Flag& flag : flags) {
    Command toggled = msg_;
    *flag.get(toggled) = !*flag.get(toggled);
    Frame other{};
    ASSERT_TRUE(encode(toggled, other).ok());
    std::vector<std::size_t> diff;
    for (std::size_t i = 0; i + kFrameTrailerBytes < frame_.size(); ++i) {
      if (frame_[i] != other[i]) diff.push_back(i);
    }
    ASSERT_EQ(diff.size(), 1u) << flag.field;
    for (const int value : {2, 0x80, 0xFF}) {
      std::vector<std::uint8_t> f = frame_;
      f[diff[0]] = static_cast<std::uint8_t>(value);
      fixCrc(f);
      const CodecStatus s = decodeFrame(f);
      EXPECT_EQ(s.error, CodecError::kBadEnum) << flag.field;
      EXPECT_STREQ(s.field, flag.field);
    }
  }
}

TEST(Codec, EveryErrorHasAName) {
  for (int e = 0; e <= static_cast<int>(CodecError::kBadEnum); ++e) {
    EXPECT_STRNE(toString(static_cast<CodecError>(e)), "unknown codec error") << e;
  }
}

}  // namespace
}  // namespace fictel::link
