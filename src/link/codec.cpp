// Frame and payload layouts of protocol version 2 (offsets are from the start of the payload).
//
// Command payload (416 bytes)              Feedback payload (328 bytes)
//   0  u64 header.sequence                   0  u64 header.sequence
//   8  f64 header.send_time_s                8  f64 header.send_time_s
//  16  u8  target_arms                      16  u8  active_arms
//  17  u8  mode                             17  u8×3 reserved
//  18  u8  operator_state                   20  u32 status
//  19  u8  relative_cartesian               24  u64 last_command_sequence
//  20  u8  multi_arm_coordination           32  f64 last_command_send_time_s
//  21  u8  channel_passivity                 40  arms[0] (144), 184 arms[1] (144)
//  22  u8×2 reserved
//  24  f64 k_h
//  32  arms[0] (192), 224 arms[1] (192)
//
// ArmCommand (192 bytes)                   ArmFeedback (144 bytes)
//   0  f64×3 p_W_ee_d                        0  f64×6 h_e_W
//  24  f64×4 q_W_ee_d (w, x, y, z)          48  f64×3 p_W_ee
//  56  f64×6 v_W_ee_d                       72  f64×4 q_W_ee (w, x, y, z)
// 104  f64×6 force.h_d_W                   104  u32 status
// 152  u8 force.enabled                    108  u8×4 reserved
// 153  u8 force.axes                       112  f64 channel_energy_j
// 154  u8 interaction.load_compensation  120  f64×3 wave_integral
// 155  u8 interaction.postural_pd
// 156  u8 interaction.dynamics_compensation
// 157  u8×3 reserved
// 160  f64 channel_energy_j
// 168  f64×3 wave_integral
#include <fictel/link/codec.h>
#include <fictel/link/crc32.h>

#include "field_names.h"
#include "wire_io.h"

namespace fictel::link {
namespace {

constexpr CodecStatus kOk{};
constexpr std::size_t kArmCommandBytes = 192;
constexpr std::size_t kArmFeedbackBytes = 144;
static_assert(32 + kMaxArms * kArmCommandBytes == kCommandPayloadBytes);
static_assert(40 + kMaxArms * kArmFeedbackBytes == kFeedbackPayloadBytes);

// ---- encoding ------------------------------------------------------------------------------

void writeHeader(wire::Writer& w, const MessageHeader& h) {
  w.u64(h.sequence);
  w.f64(h.send_time_s);
}

void writePayload(wire::Writer& w, const Command& m) {
  writeHeader(w, m.header);
  w.u8(m.target_arms);
  w.u8(static_cast<std::uint8_t>(m.mode));
  w.u8(static_cast<std::uint8_t>(m.operator_state));
  w.boolean(m.relative_cartesian);
  w.boolean(m.multi_arm_coordination);
  w.u8(static_cast<std::uint8_t>(m.channel_passivity));
  w.zeros(2);
  w.f64(m.k_h);
  for (const ArmCommand& a : m.arms) {
    w.f64s(a.p_W_ee_d);
    w.f64s(a.q_W_ee_d);
    w.f64s(a.v_W_ee_d);
    w.f64s(a.force.h_d_W);
    w.boolean(a.force.enabled);
    w.u8(a.force.axes);
    w.boolean(a.interaction.load_compensation);
    w.boolean(a.interaction.postural_pd);
    w.boolean(a.interaction.dynamics_compensation);
    w.zeros(3);
    w.f64(a.channel_energy_j);
    w.f64s(a.wave_integral);
  }
}

void writePayload(wire::Writer& w, const Feedback& m) {
  writeHeader(w, m.header);
  w.u8(m.active_arms);
  w.zeros(3);
  w.u32(m.status);
  w.u64(m.last_command_sequence);
  w.f64(m.last_command_send_time_s);
  for (const ArmFeedback& a : m.arms) {
    w.f64s(a.h_e_W);
    w.f64s(a.p_W_ee);
    w.f64s(a.q_W_ee);
    w.u32(a.status);
    w.zeros(4);
    w.f64(a.channel_energy_j);
    w.f64s(a.wave_integral);
  }
}

template <typename Msg>
EncodeResult encodeFrame(const Msg& msg, std::span<std::uint8_t> out) {
  constexpr std::size_t kFrame = MessageTraits<Msg>::kFrameBytes;
  constexpr std::size_t kPayload = kFrame - kFrameHeaderBytes - kFrameTrailerBytes;
  if (out.size() < kFrame) return {{CodecError::kBufferTooSmall, "frame"}, 0};
  const std::span<std::uint8_t> frame = out.first(kFrame);
  wire::Writer w(frame);
  w.u32(kFrameMagic);
  w.u16(kProtocolVersion);
  w.u8(static_cast<std::uint8_t>(MessageTraits<Msg>::kType));
  w.u8(0);
  w.u32(static_cast<std::uint32_t>(kPayload));
  writePayload(w, msg);
  // A layout that does not add up is a bug in this file; the size tests catch it.
  if (!w.ok() || w.position() != kFrameHeaderBytes + kPayload) {
    return {{CodecError::kBadLength, "frame.payload"}, 0};
  }
  w.u32(crc32(frame.first(kFrameHeaderBytes + kPayload)));
  return {kOk, kFrame};
}

// ---- decoding ------------------------------------------------------------------------------

CodecStatus readBool(wire::Reader& r, bool& out, const char* field) {
  const std::uint8_t b = r.u8();
  if (b > 1) return {CodecError::kBadEnum, field};
  out = (b == 1);
  return kOk;
}

CodecStatus readReserved(wire::Reader& r, std::size_t n, const char* field) {
  bool all_zero = true;
  for (std::size_t i = 0; i < n; ++i) all_zero = (r.u8() == 0) && all_zero;
  return all_zero ? kOk : CodecStatus{CodecError::kOutOfRange, field};
}

void readHeader(wire::Reader& r, MessageHeader& h) {
  h.protocol_version = kProtocolVersion;  // the frame check has established it
  h.sequence = r.u64();
  h.send_time_s = r.f64();
}

// Enums are range-checked here, before the cast, so no out-of-range enum value is ever formed.
CodecStatus readPayload(wire::Reader& r, Command& m) {
  readHeader(r, m.header);
  m.target_arms = r.u8();
  const std::uint8_t mode = r.u8();
  if (mode >= kTeleopModeCount) return {CodecError::kBadEnum, "command.mode"};
  m.mode = static_cast<TeleopMode>(mode);
  const std::uint8_t state = r.u8();
  if (state >= kOperatorStateCount) return {CodecError::kBadEnum, "command.operator_state"};
  m.operator_state = static_cast<OperatorState>(state);
  if (auto s = readBool(r, m.relative_cartesian, "command.relative_cartesian"); !s.ok()) return s;
  if (auto s = readBool(r, m.multi_arm_coordination, "command.multi_arm_coordination"); !s.ok()) {
    return s;
  }
  const std::uint8_t passivity = r.u8();
  if (passivity >= kChannelPassivityCount)
    return {CodecError::kBadEnum, "command.channel_passivity"};
  m.channel_passivity = static_cast<ChannelPassivity>(passivity);
  if (auto s = readReserved(r, 2, "command.reserved"); !s.ok()) return s;
  m.k_h = r.f64();
  for (std::size_t i = 0; i < static_cast<std::size_t>(kMaxArms); ++i) {
    ArmCommand& a = m.arms[i];
    const fields::ArmCommandNames& n = fields::kArmCommand[i];
    r.f64s(a.p_W_ee_d);
    r.f64s(a.q_W_ee_d);
    r.f64s(a.v_W_ee_d);
    r.f64s(a.force.h_d_W);
    if (auto s = readBool(r, a.force.enabled, n.force_enabled); !s.ok()) return s;
    a.force.axes = r.u8();
    if (auto s = readBool(r, a.interaction.load_compensation, n.load_compensation); !s.ok()) {
      return s;
    }
    if (auto s = readBool(r, a.interaction.postural_pd, n.postural_pd); !s.ok()) return s;
    if (auto s = readBool(r, a.interaction.dynamics_compensation, n.dynamics_compensation);
        !s.ok()) {
      return s;
    }
    if (auto s = readReserved(r, 3, n.reserved); !s.ok()) return s;
    a.channel_energy_j = r.f64();
    r.f64s(a.wave_integral);
  }
  return kOk;
}

CodecStatus readPayload(wire::Reader& r, Feedback& m) {
  readHeader(r, m.header);
  m.active_arms = r.u8();
  if (auto s = readReserved(r, 3, "feedback.reserved"); !s.ok()) return s;
  m.status = r.u32();
  m.last_command_sequence = r.u64();
  m.last_command_send_time_s = r.f64();
  for (std::size_t i = 0; i < static_cast<std::size_t>(kMaxArms); ++i) {
    ArmFeedback& a = m.arms[i];
    r.f64s(a.h_e_W);
    r.f64s(a.p_W_ee);
    r.f64s(a.q_W_ee);
    a.status = r.u32();
    if (auto s = readReserved(r, 4, fields::kArmFeedback[i].reserved); !s.ok()) return s;
    a.channel_energy_j = r.f64();
    r.f64s(a.wave_integral);
  }
  return kOk;
}

// Checks the frame around the payload. The checksum is verified before version and type so that
// corruption is reported as such, and a clean frame of another version as a version mismatch.
CodecStatus checkFrame(std::span<const std::uint8_t> frame, MessageType expected_type,
                       std::size_t expected_payload) {
  if (frame.size() < kFrameHeaderBytes + kFrameTrailerBytes) {
    return {CodecError::kTruncated, "frame.header"};
  }
  wire::Reader r(frame);
  if (r.u32() != kFrameMagic) return {CodecError::kBadMagic, "frame.magic"};
  const std::uint16_t version = r.u16();
  const std::uint8_t type = r.u8();
  const std::uint8_t flags = r.u8();
  const std::uint64_t payload = r.u32();
  const std::uint64_t declared = kFrameHeaderBytes + payload + kFrameTrailerBytes;
  if (frame.size() < declared) return {CodecError::kTruncated, "frame.length"};
  if (frame.size() > declared) return {CodecError::kBadLength, "frame.trailing_bytes"};
  const std::size_t body = kFrameHeaderBytes + static_cast<std::size_t>(payload);
  wire::Reader crc_reader(frame.subspan(body));
  if (crc_reader.u32() != crc32(frame.first(body))) {
    return {CodecError::kBadChecksum, "frame.crc"};
  }
  if (version != kProtocolVersion) return {CodecError::kBadVersion, "frame.version"};
  if (type != static_cast<std::uint8_t>(expected_type)) return {CodecError::kBadType, "frame.type"};
  if (flags != 0) return {CodecError::kOutOfRange, "frame.reserved"};
  if (payload != expected_payload) return {CodecError::kBadLength, "frame.length"};
  return kOk;
}

template <typename Msg>
CodecStatus decodeFrame(std::span<const std::uint8_t> frame, Msg& out) {
  constexpr std::size_t kPayload =
      MessageTraits<Msg>::kFrameBytes - kFrameHeaderBytes - kFrameTrailerBytes;
  if (auto s = checkFrame(frame, MessageTraits<Msg>::kType, kPayload); !s.ok()) return s;
  wire::Reader r(frame.subspan(kFrameHeaderBytes, kPayload));
  Msg msg{};
  if (auto s = readPayload(r, msg); !s.ok()) return s;
  if (!r.ok() || r.position() != kPayload) return {CodecError::kBadLength, "frame.payload"};
  if (auto s = validate(msg); !s.ok()) return s;
  out = msg;
  return kOk;
}

}  // namespace

EncodeResult encode(const Command& msg, std::span<std::uint8_t> out) {
  if (auto s = validate(msg); !s.ok()) return {s, 0};
  return encodeFrame(msg, out);
}
EncodeResult encode(const Feedback& msg, std::span<std::uint8_t> out) {
  if (auto s = validate(msg); !s.ok()) return {s, 0};
  return encodeFrame(msg, out);
}

CodecStatus decode(std::span<const std::uint8_t> frame, Command& out) {
  return decodeFrame(frame, out);
}
CodecStatus decode(std::span<const std::uint8_t> frame, Feedback& out) {
  return decodeFrame(frame, out);
}

bool peekType(std::span<const std::uint8_t> frame, std::uint8_t& type) {
  if (frame.size() < kFrameHeaderBytes) return false;
  wire::Reader r(frame);
  if (r.u32() != kFrameMagic) return false;
  r.u16();
  type = r.u8();
  return true;
}

namespace detail {
EncodeResult encodeUnchecked(const Command& msg, std::span<std::uint8_t> out) {
  return encodeFrame(msg, out);
}
EncodeResult encodeUnchecked(const Feedback& msg, std::span<std::uint8_t> out) {
  return encodeFrame(msg, out);
}
}  // namespace detail

}  // namespace fictel::link
