// Versioned binary encoding of Command and Feedback. Nothing received is trusted: decode checks
// every byte it reads and every value it returns, and reports the first problem with a code and
// the name of the field. encode/decode never allocate and never throw.
//
// Frame (all integers little-endian, doubles IEEE-754 binary64 little-endian):
//
//   offset  size  field
//   0       4     magic "FCTL" (0x46 0x43 0x54 0x4C)
//   4       2     protocol version (kProtocolVersion)
//   6       1     message type (MessageType)
//   7       1     reserved, 0
//   8       4     payload length N in bytes (fixed per type and version)
//   12      N     payload (layouts in codec.cpp, see kCommandPayloadBytes / kFeedbackPayloadBytes)
//   12+N    4     CRC-32 (crc32.h) of bytes [0, 12+N)
//
// Booleans are one byte, 0 or 1; enums one byte; reserved bytes must be 0. A frame must fill the
// buffer given to decode exactly (datagram semantics): trailing bytes are an error. Magic, length
// field and trailing CRC keep their places in every version, so decode checks the checksum
// before the version: corruption reads as kBadChecksum, a clean frame of another version as
// kBadVersion.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include <fictel/link/messages.h>
#include <fictel/math/tolerances.h>

namespace fictel::link {

inline constexpr std::uint32_t kFrameMagic = 0x4C544346u;  // "FCTL" as little-endian bytes
inline constexpr std::size_t kFrameHeaderBytes = 12;
inline constexpr std::size_t kFrameTrailerBytes = 4;  // CRC-32
inline constexpr std::size_t kCommandPayloadBytes = 416;
inline constexpr std::size_t kFeedbackPayloadBytes = 328;
inline constexpr std::size_t kCommandFrameBytes =
    kFrameHeaderBytes + kCommandPayloadBytes + kFrameTrailerBytes;
inline constexpr std::size_t kFeedbackFrameBytes =
    kFrameHeaderBytes + kFeedbackPayloadBytes + kFrameTrailerBytes;
inline constexpr std::size_t kMaxFrameBytes =
    kCommandFrameBytes > kFeedbackFrameBytes ? kCommandFrameBytes : kFeedbackFrameBytes;

/// Accepted deviation of a quaternion norm from 1: the one every module uses (math/tolerances.h).
inline constexpr double kUnitQuaternionTolerance = math::kUnitQuaternionTolerance;
// Sanity bounds against absurd values (not robot limits; the replica enforces those).
inline constexpr double kMaxAbsPosition_m = 1e3;
inline constexpr double kMaxAbsTwist = 1e3;         ///< per component [m/s] or [rad/s]
inline constexpr double kMaxAbsWrench = 1e5;        ///< per component [N] or [N·m]
inline constexpr double kMaxChannelEnergy_j = 1e9;  ///< channel_energy_j [J]
inline constexpr double kMaxAbsWaveIntegral = 1e9;  ///< wave_integral, per component [√W·s]

enum class CodecError : std::uint8_t {
  kOk = 0,
  kBufferTooSmall,     ///< encode: output span shorter than the frame
  kTruncated,          ///< decode: fewer bytes than the header or the declared length needs
  kBadMagic,           ///< decode: not a fictel frame
  kBadLength,          ///< decode: length field wrong for the type, or trailing bytes
  kBadChecksum,        ///< decode: CRC-32 mismatch (corruption)
  kBadVersion,         ///< decode: protocol version we do not speak
  kBadType,            ///< decode: unknown type, or not the type asked for
  kNonFinite,          ///< NaN or ±Inf in a floating-point field
  kOutOfRange,         ///< value outside its allowed interval (K_H, bounds, masks, reserved ≠ 0)
  kNotUnitQuaternion,  ///< |‖q‖ − 1| > kUnitQuaternionTolerance
  kBadEnum,            ///< enum or boolean byte outside its values
};

/// The brief's name for the decode side of the same codes.
using DecodeError = CodecError;

/// Result of validate / encode / decode. `field` names the offending field (a string literal,
/// e.g. "command.arms[1].q_W_ee_d"), or is empty when ok.
struct CodecStatus {
  CodecError error = CodecError::kOk;
  const char* field = "";

  bool ok() const { return error == CodecError::kOk; }
};

const char* toString(CodecError error);
/// "<error> in <field>", for logs (allocates: not for the 1 kHz path).
std::string describe(const CodecStatus& status);

struct EncodeResult {
  CodecStatus status;
  std::size_t size = 0;  ///< bytes written (the frame size) when ok, else 0

  bool ok() const { return status.ok(); }
};

/// Checks every field of a message against the rules decode enforces (finite, ranges, unit
/// quaternions, enums, masks). encode() refuses what this refuses.
CodecStatus validate(const Command& msg);
CodecStatus validate(const Feedback& msg);

/// Validates `msg` and writes its frame to the front of `out`.
EncodeResult encode(const Command& msg, std::span<std::uint8_t> out);
EncodeResult encode(const Feedback& msg, std::span<std::uint8_t> out);

/// Decodes one frame that fills `frame` exactly. On success `out` holds the message (header
/// protocol_version included); on failure `out` is left unchanged.
CodecStatus decode(std::span<const std::uint8_t> frame, Command& out);
CodecStatus decode(std::span<const std::uint8_t> frame, Feedback& out);

/// Reads the message type of a frame without checking anything past the magic (for routing).
/// Returns false when the buffer is too short or the magic is wrong.
bool peekType(std::span<const std::uint8_t> frame, std::uint8_t& type);

/// Compile-time facts per message type, for generic code (Channel<Msg>).
template <typename Msg>
struct MessageTraits;
template <>
struct MessageTraits<Command> {
  static constexpr MessageType kType = MessageType::kCommand;
  static constexpr std::size_t kFrameBytes = kCommandFrameBytes;
};
template <>
struct MessageTraits<Feedback> {
  static constexpr MessageType kType = MessageType::kFeedback;
  static constexpr std::size_t kFrameBytes = kFeedbackFrameBytes;
};

namespace detail {
/// Writes the frame of `msg` without validating it: only for tests that need to put invalid
/// values on the wire to prove that decode rejects them. Production code calls encode().
EncodeResult encodeUnchecked(const Command& msg, std::span<std::uint8_t> out);
EncodeResult encodeUnchecked(const Feedback& msg, std::span<std::uint8_t> out);
}  // namespace detail

}  // namespace fictel::link
