// A participant that should not be able to command the replica nor read its state: it joins the
// domain unauthenticated, or with an identity of its own CA (forged), or with a real identity not
// permitted to publish commands, then for `seconds` publishes forged commands at 1 kHz (engaged,
// a far target, sequence numbers from 10^9 to win over the master's), replays every command
// frame it manages to read, and counts the feedback it receives. Prints one JSON object.
//   rogue_participant PREFIX SECONDS [PKI_DIR ROLE]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>
#include <unistd.h>

#include <fictel/link/channel.h>
#include <fictel/link/codec.h>
#include <fictel/link/messages.h>
#include <fictel/net/dds_channel.h>

using namespace fictel;

int main(int argc, char** argv) {
  if (argc != 3 && argc != 5) {
    std::fprintf(stderr, "usage: rogue_participant PREFIX SECONDS [PKI_DIR ROLE]\n");
    return 2;
  }
  net::DdsConfig c;
  c.interface = "lo";
  c.peers = {"127.0.0.1"};
  c.topic_prefix = argv[1];
  const double seconds = std::atof(argv[2]);
  if (argc == 5) {
    const std::string dir = argv[3], who = argv[4];
    c.secure = true;
    c.security.identity_ca = dir + "/ca.pem";
    c.security.permissions_ca = dir + "/ca.pem";
    c.security.certificate = dir + "/" + who + "_cert.pem";
    c.security.private_key = dir + "/" + who + "_key.pem";
    c.security.governance = dir + "/governance.p7s";
    c.security.permissions = dir + "/permissions_" + who + ".p7s";
  }
  const net::NodeClock clock;
  std::unique_ptr<net::DdsParticipant> p;
  if (Status s = net::DdsParticipant::create(c, p); !s.ok()) {
    std::printf("{\"joined\": false, \"why\": \"participant refused\"}\n");
    return 0;
  }
  std::unique_ptr<net::DdsChannel> cmd_tx, cmd_rx, fb_rx;
  const bool writer =
      net::DdsChannel::open(*p, {.name = "command", .role = net::DdsRole::kWriter}, clock, cmd_tx)
          .ok();
  const bool command_reader =
      net::DdsChannel::open(*p, {.name = "command", .role = net::DdsRole::kReader}, clock, cmd_rx)
          .ok();
  const bool feedback_reader =
      net::DdsChannel::open(*p, {.name = "feedback", .role = net::DdsRole::kReader}, clock, fb_rx)
          .ok();

  link::Command forged{};
  forged.operator_state = link::OperatorState::kEnabled;
  forged.k_h = 1.0;
  forged.arms[0].p_W_ee_d = {0.9, 0.5, 0.9};
  std::array<std::uint8_t, link::kMaxFrameBytes> frame{};
  std::uint64_t sent = 0, replayed = 0, commands_seen = 0, feedback_received = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  auto next = std::chrono::steady_clock::now();
  for (std::uint64_t k = 0; std::chrono::steady_clock::now() < end; ++k) {
    const double now = clock.now();
    if (cmd_tx) {
      forged.header.sequence = 1000000000ull + k;
      forged.header.send_time_s = now;
      const link::EncodeResult e = link::encode(forged, frame);
      if (e.ok() &&
          cmd_tx->send(std::span(frame.data(), e.size), now) == link::SendResult::kQueued) {
        ++sent;
      }
    }
    link::Delivery d;
    while (cmd_rx && cmd_rx->poll(now, frame, d)) {
      // Its own forged commands come back to its reader (one process): only the master's count.
      link::Command seen{};
      if (link::decode(std::span<const std::uint8_t>(frame.data(), d.size), seen).ok() &&
          seen.header.sequence >= 1000000000ull) {
        continue;
      }
      ++commands_seen;
      if (cmd_tx &&
          cmd_tx->send(std::span(frame.data(), d.size), now) == link::SendResult::kQueued) {
        ++replayed;
      }
    }
    while (fb_rx && fb_rx->poll(now, frame, d)) ++feedback_received;
    next += std::chrono::milliseconds(1);
    std::this_thread::sleep_until(next);
  }
  std::printf(
      "{\"joined\": true, \"command_writer\": %s, \"command_reader\": %s, \"feedback_reader\": %s, "
      "\"forged_sent\": %llu, \"replayed\": %llu, \"commands_seen\": %llu, "
      "\"feedback_received\": %llu}\n",
      writer ? "true" : "false", command_reader ? "true" : "false",
      feedback_reader ? "true" : "false", static_cast<unsigned long long>(sent),
      static_cast<unsigned long long>(replayed), static_cast<unsigned long long>(commands_seen),
      static_cast<unsigned long long>(feedback_received));
  return 0;
}
