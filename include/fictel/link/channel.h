// The link as the controllers see it. Two layers:
//   ByteChannel  — moves opaque datagrams; implemented by SimulatedChannel (delay, jitter, loss,
//                  ...) now and by a network transport (DDS) later.
//   Channel<Msg> — one typed endpoint over a ByteChannel: encodes on send, decodes and rejects
//                  malformed frames on poll.
// Time is always passed in explicitly (`now_s`, the caller's clock; in simulation the simulation
// clock). send() and poll() never allocate and never throw.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include <fictel/link/codec.h>

namespace fictel::link {

/// Event counts of one channel since configure/reset. Identity for a SimulatedChannel:
/// sent + duplicated = delivered + lost + dropped_overflow + dropped_receive_buffer + in flight.
struct ChannelCounters {
  std::uint64_t sent = 0;                    ///< datagrams accepted by send() (lost ones included)
  std::uint64_t delivered = 0;               ///< datagrams handed out by poll()
  std::uint64_t lost = 0;                    ///< dropped by the (simulated) network
  std::uint64_t duplicated = 0;              ///< extra copies created by the network
  std::uint64_t reordered = 0;               ///< delivered after a datagram sent later than them
  std::uint64_t dropped_overflow = 0;        ///< dropped because the in-flight queue was full
  std::uint64_t dropped_rate_limit = 0;      ///< refused by send(): faster than the rate limit
  std::uint64_t rejected_oversize = 0;       ///< refused by send(): larger than the datagram size
  std::uint64_t dropped_receive_buffer = 0;  ///< discarded by poll(): larger than its buffer
  /// Delivered datagrams whose bytes the simulated network damaged (one bit flipped).
  std::uint64_t corrupted = 0;
  std::uint64_t rejected_malformed = 0;  ///< (typed endpoint) frames that failed to decode
};

enum class SendResult : std::uint8_t {
  kQueued,           ///< handed to the network (it may still be lost: the sender cannot know)
  kRateLimited,      ///< refused: less than 1/max_rate_hz since the last accepted send
  kOversize,         ///< refused: larger than the channel's datagram size
  kDroppedOverflow,  ///< refused: queue full and the policy drops the newest
  kInvalidMessage,   ///< (typed endpoint) the message failed validation; nothing sent
  kBadTime,          ///< refused: now_s not finite
};

/// One datagram handed out by poll().
struct Delivery {
  std::size_t size = 0;         ///< bytes written to the output buffer
  double arrival_time_s = 0.0;  ///< when it arrived [s, receiver clock] (≤ the poll time)
};

class ByteChannel {
 public:
  virtual ~ByteChannel() = default;

  /// Sends one datagram at time now_s [s].
  virtual SendResult send(std::span<const std::uint8_t> bytes, double now_s) = 0;
  /// Moves the next datagram that has arrived by now_s into `out`. Returns false when there is
  /// none. A datagram larger than `out` is discarded and counted in dropped_receive_buffer.
  virtual bool poll(double now_s, std::span<std::uint8_t> out, Delivery& delivery) = 0;
  virtual const ChannelCounters& counters() const = 0;
  /// Largest datagram send() accepts [bytes].
  virtual std::size_t maxDatagramBytes() const = 0;
  /// What the transport itself knows of the other end: false once it reports the sender gone
  /// (DDS liveliness). A simulated wire has no such knowledge: always true.
  virtual bool peerAlive() const { return true; }
  /// The transport's own deadline: true while it has reported the sender overdue (DDS deadline
  /// QoS missed) and no datagram has come since. A simulated wire has none: always false.
  virtual bool overdue() const { return false; }
};

/// Typed endpoint. Holds a reference to the transport, which must outlive it. Each side of a link
/// owns one endpoint per direction it uses (the master: Channel<Command> to send, Channel<Feedback>
/// to receive, each over its own ByteChannel).
template <typename Msg>
class Channel {
 public:
  explicit Channel(ByteChannel& transport) : transport_(&transport) {}

  /// Validates, encodes and sends `msg` as it is (header untouched).
  SendResult send(const Msg& msg, double now_s) {
    const EncodeResult enc = encode(msg, buffer_);
    if (!enc.ok()) {
      last_encode_error_ = enc.status;
      return SendResult::kInvalidMessage;
    }
    return transport_->send(std::span<const std::uint8_t>(buffer_.data(), enc.size), now_s);
  }

  /// Stamps the header (sequence = next, send time = now_s) and sends. The sequence number is
  /// consumed only when the transport takes the message, so gaps at the receiver mean loss.
  SendResult publish(Msg msg, double now_s) {
    msg.header.protocol_version = kProtocolVersion;
    msg.header.sequence = next_sequence_;
    msg.header.send_time_s = now_s;
    const SendResult r = send(msg, now_s);
    if (r == SendResult::kQueued) ++next_sequence_;
    return r;
  }

  /// Decodes the next well-formed message that has arrived by now_s. Malformed frames are
  /// skipped and counted (rejected_malformed); the last reason is kept in lastDecodeError().
  bool poll(double now_s, Msg& out, double* arrival_time_s = nullptr) {
    Delivery d;
    while (transport_->poll(now_s, buffer_, d)) {
      const CodecStatus s = decode(std::span<const std::uint8_t>(buffer_.data(), d.size), out);
      if (s.ok()) {
        if (arrival_time_s != nullptr) *arrival_time_s = d.arrival_time_s;
        return true;
      }
      ++rejected_malformed_;
      last_decode_error_ = s;
    }
    return false;
  }

  /// Transport counters plus this endpoint's rejected_malformed.
  ChannelCounters counters() const {
    ChannelCounters c = transport_->counters();
    c.rejected_malformed += rejected_malformed_;
    return c;
  }
  /// The transport's own view of the other end (ByteChannel::peerAlive).
  bool peerAlive() const { return transport_->peerAlive(); }
  bool overdue() const { return transport_->overdue(); }
  CodecStatus lastDecodeError() const { return last_decode_error_; }
  CodecStatus lastEncodeError() const { return last_encode_error_; }
  std::uint64_t nextSequence() const { return next_sequence_; }

 private:
  ByteChannel* transport_;
  std::array<std::uint8_t, kMaxFrameBytes> buffer_{};
  std::uint64_t next_sequence_ = 0;
  std::uint64_t rejected_malformed_ = 0;
  CodecStatus last_decode_error_{};
  CodecStatus last_encode_error_{};
};

}  // namespace fictel::link
