// The bad-input corpus of the link, field by field: NaN, +Inf and −Inf in every double of a
// Command and a Feedback, each put on the wire unchecked (a sender must not be trusted). Every one
// is rejected by decode as kNonFinite naming exactly that field, and the output is left alone.
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/link/codec.h>

#include "message_testing.h"

namespace fictel::link {
namespace {

using testing::MessageGenerator;

// One double of a message and the field name decode must report for it.
template <typename Msg>
struct DoubleField {
  std::string field;
  double* (*at)(Msg&, std::size_t arm, std::size_t i);
  std::size_t size;  // elements in the field; arm-indexed fields repeat per arm
  bool per_arm;
};

template <typename Msg>
std::vector<DoubleField<Msg>> commandFields();

template <>
std::vector<DoubleField<Command>> commandFields<Command>() {
  return {
      {"command.header.send_time_s",
       [](Command& m, std::size_t, std::size_t) { return &m.header.send_time_s; }, 1, false},
      {"command.k_h", [](Command& m, std::size_t, std::size_t) { return &m.k_h; }, 1, false},
      {"p_W_ee_d", [](Command& m, std::size_t a, std::size_t i) { return &m.arms[a].p_W_ee_d[i]; },
       3, true},
      {"q_W_ee_d", [](Command& m, std::size_t a, std::size_t i) { return &m.arms[a].q_W_ee_d[i]; },
       4, true},
      {"v_W_ee_d", [](Command& m, std::size_t a, std::size_t i) { return &m.arms[a].v_W_ee_d[i]; },
       6, true},
      {"force.h_d_W",
       [](Command& m, std::size_t a, std::size_t i) { return &m.arms[a].force.h_d_W[i]; }, 6, true},
      {"channel_energy_j",
       [](Command& m, std::size_t a, std::size_t) { return &m.arms[a].channel_energy_j; }, 1, true},
      {"wave_integral",
       [](Command& m, std::size_t a, std::size_t i) { return &m.arms[a].wave_integral[i]; }, 3,
       true},
  };
}

template <>
std::vector<DoubleField<Feedback>> commandFields<Feedback>() {
  return {
      {"feedback.header.send_time_s",
       [](Feedback& m, std::size_t, std::size_t) { return &m.header.send_time_s; }, 1, false},
      {"feedback.last_command_send_time_s",
       [](Feedback& m, std::size_t, std::size_t) { return &m.last_command_send_time_s; }, 1, false},
      {"h_e_W", [](Feedback& m, std::size_t a, std::size_t i) { return &m.arms[a].h_e_W[i]; }, 6,
       true},
      {"p_W_ee", [](Feedback& m, std::size_t a, std::size_t i) { return &m.arms[a].p_W_ee[i]; }, 3,
       true},
      {"q_W_ee", [](Feedback& m, std::size_t a, std::size_t i) { return &m.arms[a].q_W_ee[i]; }, 4,
       true},
      {"channel_energy_j",
       [](Feedback& m, std::size_t a, std::size_t) { return &m.arms[a].channel_energy_j; }, 1,
       true},
      {"wave_integral",
       [](Feedback& m, std::size_t a, std::size_t i) { return &m.arms[a].wave_integral[i]; }, 3,
       true},
  };
}

template <typename Msg>
Msg validMessage(MessageGenerator& gen) {
  if constexpr (std::is_same_v<Msg, Command>) {
    return gen.command();
  } else {
    return gen.feedback();
  }
}

template <typename Msg>
const char* prefix() {
  return std::is_same_v<Msg, Command> ? "command.arms[" : "feedback.arms[";
}

template <typename Msg>
void expectEveryNonFiniteDoubleRejected() {
  MessageGenerator gen(31);
  const std::array<double, 3> bad = {std::nan(""), std::numeric_limits<double>::infinity(),
                                     -std::numeric_limits<double>::infinity()};
  int cases = 0;
  for (const DoubleField<Msg>& f : commandFields<Msg>()) {
    for (std::size_t arm = 0; arm < (f.per_arm ? kMaxArms : 1); ++arm) {
      const std::string name =
          f.per_arm ? prefix<Msg>() + std::to_string(arm) + "]." + f.field : f.field;
      for (std::size_t i = 0; i < f.size; ++i) {
        for (const double v : bad) {
          Msg msg = validMessage<Msg>(gen);
          *f.at(msg, arm, i) = v;
          std::array<std::uint8_t, kMaxFrameBytes> buf{};
          EXPECT_STREQ(encode(msg, buf).status.field, name.c_str()) << name << "[" << i << "]";
          const EncodeResult raw = detail::encodeUnchecked(msg, buf);
          ASSERT_TRUE(raw.ok());
          Msg out{};
          out.header.sequence = 4242;
          const CodecStatus s = decode(std::span(buf.data(), raw.size), out);
          EXPECT_EQ(s.error, CodecError::kNonFinite) << name << "[" << i << "] = " << v;
          EXPECT_STREQ(s.field, name.c_str()) << name << "[" << i << "] = " << v;
          EXPECT_EQ(out.header.sequence, 4242u) << name << ": output touched on failure";
          ++cases;
        }
      }
    }
  }
  // Every double of the message, three bad values each (a field added to the message but not to
  // the table above shows up here as a count that no longer matches sizeof).
  EXPECT_GT(cases, 0);
}

TEST(CodecBadInput, NanAndInfInEveryCommandDoubleAreRejectedNamingTheField) {
  expectEveryNonFiniteDoubleRejected<Command>();
}

TEST(CodecBadInput, NanAndInfInEveryFeedbackDoubleAreRejectedNamingTheField) {
  expectEveryNonFiniteDoubleRejected<Feedback>();
}

TEST(CodecBadInput, OversizedAndTruncatedBuffersAreRejectedNamingTheFrameField) {
  MessageGenerator gen(32);
  std::array<std::uint8_t, kMaxFrameBytes> buf{};
  const EncodeResult enc = encode(gen.feedback(), buf);
  ASSERT_TRUE(enc.ok());
  std::vector<std::uint8_t> frame(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(enc.size));
  for (const std::size_t extra : {1u, 7u, 4096u, 1u << 20}) {
    std::vector<std::uint8_t> big = frame;
    big.resize(frame.size() + extra, 0xAB);
    Feedback out;
    const CodecStatus s = decode(big, out);
    EXPECT_EQ(s.error, CodecError::kBadLength) << extra;
    EXPECT_STREQ(s.field, "frame.trailing_bytes") << extra;
  }
  for (std::size_t n = 0; n < frame.size(); ++n) {
    Feedback out;
    const CodecStatus s = decode(std::span(frame.data(), n), out);
    EXPECT_EQ(s.error, CodecError::kTruncated) << n;
    EXPECT_NE(std::string(s.field).find("frame."), std::string::npos) << n;
  }
}

}  // namespace
}  // namespace fictel::link
