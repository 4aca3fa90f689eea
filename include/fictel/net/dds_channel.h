// One direction of the link over DDS (Cyclone DDS), as a link::ByteChannel: the same codec
// frames the simulated channel carries, published on a ROS 2-style topic as
// `fictel::msg::dds_::Frame_` (a bounded octet sequence; docs/network.md). Best effort, keep last
// 1, automatic liveliness with the configured lease.
//
// The 1 kHz loop never calls DDS: send() and poll() only copy into or out of a lock-free ring
// (frame_ring.h); an I/O thread per channel publishes (writer) or takes and stamps arrivals
// (reader). Times are seconds on the node's clock (NodeClock): steady, since the node started.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>

#include <fictel/link/channel.h>
#include <fictel/math/status.h>
#include <fictel/net/dds_config.h>
#include <fictel/net/frame_ring.h>

namespace fictel::net {

/// A node's clock: steady seconds since `epoch`. Every time a node's channels and loop use.
struct NodeClock {
  std::chrono::steady_clock::time_point epoch = std::chrono::steady_clock::now();
  double now() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch).count();
  }
};

/// One node's DDS domain and participant. Create once per process side; channels refer to it.
/// The first participant of a domain in a process creates the domain with its configuration and
/// deletes it (and every participant in it) when destroyed: in a process with several (tests,
/// benchmarks), destroy that one last.
class DdsParticipant {
 public:
  /// Joins the domain with `c` (cycloneXml). Fails naming the field or Cyclone's error.
  static Status create(const DdsConfig& c, std::unique_ptr<DdsParticipant>& out);
  ~DdsParticipant();
  DdsParticipant(const DdsParticipant&) = delete;
  DdsParticipant& operator=(const DdsParticipant&) = delete;

  std::int32_t handle() const { return participant_; }
  const DdsConfig& config() const { return config_; }

 private:
  DdsParticipant() = default;
  DdsConfig config_;
  std::int32_t domain_ = 0;
  std::int32_t participant_ = 0;
};

enum class DdsRole : std::uint8_t { kWriter, kReader };

struct DdsChannelParams {
  std::string name;  ///< topic rt/<prefix>/<name>
  DdsRole role = DdsRole::kReader;
  /// Deadline QoS [s] (offered by the writer, requested by the reader): a reader that gets no
  /// sample for this long counts a deadline miss. 0: none.
  double deadline_s = 0.0;
  /// Writer: at most this many samples per second (the feedback's 10 Hz); send() refuses the
  /// rest with kRateLimited. 0: unlimited.
  double max_rate_hz = 0.0;
};

class DdsChannel final : public link::ByteChannel {
 public:
  /// Topic rt/<prefix>/<name> on `participant`, which must outlive the channel. Starts the I/O
  /// thread. Fails naming Cyclone's error.
  static Status open(DdsParticipant& participant, const DdsChannelParams& params,
                     const NodeClock& clock, std::unique_ptr<DdsChannel>& out);
  ~DdsChannel() override;
  DdsChannel(const DdsChannel&) = delete;
  DdsChannel& operator=(const DdsChannel&) = delete;

  /// Writer: queues the datagram for the I/O thread (kDroppedOverflow when its queue is full).
  link::SendResult send(std::span<const std::uint8_t> bytes, double now_s) override;
  /// Reader: the next datagram the I/O thread took, stamped with its arrival on the node clock.
  bool poll(double now_s, std::span<std::uint8_t> out, link::Delivery& delivery) override;
  const link::ChannelCounters& counters() const override;
  std::size_t maxDatagramBytes() const override { return link::kMaxFrameBytes; }
  /// Reader: false while DDS reports no live writer on the topic (liveliness lost or never
  /// seen). Writer: always true.
  bool peerAlive() const override;
  /// Reader: the deadline QoS reported missed and no sample taken since.
  bool overdue() const override { return overdue_.load(std::memory_order_acquire); }

  const std::string& topic() const { return topic_; }
  /// Reader: live writers matched now; writer: matched readers now.
  std::uint32_t matched() const { return matched_.load(std::memory_order_relaxed); }
  /// Reader: samples DDS reported lost (best effort, sample_lost status).
  std::uint64_t samplesLost() const { return lost_.load(std::memory_order_relaxed); }
  /// Reader: deadline misses DDS reported (requested_deadline_missed, total).
  std::uint64_t deadlineMisses() const { return deadline_misses_.load(std::memory_order_relaxed); }
  /// Writer: dds_write calls that failed.
  std::uint64_t writeErrors() const { return write_errors_.load(std::memory_order_relaxed); }

 private:
  static constexpr std::size_t kRingSlots = 64;
  DdsChannel(DdsParticipant& p, std::string topic, DdsRole role, const NodeClock& clock);
  Status start(double deadline_s);
  double min_period_s_ = 0.0;
  double last_accepted_s_ = 0.0;
  bool accepted_any_ = false;
  void writerLoop();
  void readerLoop();
  void refreshStatus();

  DdsParticipant& participant_;
  std::string topic_;
  DdsRole role_;
  NodeClock clock_;
  std::int32_t dds_topic_ = 0, endpoint_ = 0, waitset_ = 0, stop_guard_ = 0, read_cond_ = 0;
  FrameRing<kRingSlots, link::kMaxFrameBytes> ring_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint32_t> matched_{0};
  std::atomic<bool> alive_{false};
  std::atomic<bool> overdue_{false};
  std::atomic<std::uint64_t> lost_{0}, overflow_{0}, write_errors_{0}, deadline_misses_{0};
  std::atomic<std::uint32_t> wake_{0};  // the writer thread waits on it
  link::ChannelCounters own_{};         // counted by the loop's thread
  mutable link::ChannelCounters counters_{};
  std::thread io_;
};

}  // namespace fictel::net
