#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <vector>

#include <fictel/config/gains.h>
#include <fictel/config/param_loader.h>
#include <fictel/link/impaired_channel.h>
#include <fictel/link/message_conversions.h>
#include <fictel/net/dds_channel.h>
#include <fictel/scenarios/master_node.h>
#include <fictel/scenarios/node_runs.h>
#include <fictel/scenarios/operator_controls.h>
#include <fictel/scenarios/realtime_loop.h>
#include <fictel/scenarios/replica_node.h>
#include <fictel/scenarios/run_metrics.h>
#include <fictel/scenarios/simulated_link.h>
#include <fictel/scenarios/teleop_log_row.h>
#include <fictel/scenarios/teleop_metrics.h>
#include <fictel/scenarios/teleop_operator.h>
#include <fictel/scenarios/teleop_script.h>
#include <fictel/sim/recorder.h>

namespace fictel::scenarios {
namespace {

constexpr double kTick_s = 1e-3;
// After its script the master sends this long of Disabled commands before it leaves, so that the
// replica hears the session end rather than only the silence.
constexpr double kGoodbye_s = 0.05;

// One side's two topics: commands (master → replica) and feedback (replica → master). What
// arrives passes the receiver-side impairment stage (section link's delay, jitter and loss) when
// node.impairment is on: the same conditions as `fictel run`, over the real network's own.
struct NodeTransport {
  std::unique_ptr<net::DdsParticipant> participant;
  std::unique_ptr<net::DdsChannel> command, feedback;
  std::unique_ptr<link::ImpairedChannel> impaired;
  link::ByteChannel* out = nullptr;  // what this side writes
  link::ByteChannel* in = nullptr;   // what this side reads, impaired or not
};

NodeTransport openTransport(const config::Config& c, NodeRole role, const LinkConfig& l,
                            const net::NodeClock& clock) {
  NodeTransport t;
  if (Status s = net::DdsParticipant::create(readDdsConfig(c, role), t.participant); !s.ok()) {
    throw config::ConfigError(s.message());
  }
  const bool master = role == NodeRole::kMaster;
  // The deadlines are the watchdogs' own timeouts: the replica's command silence and the
  // master's feedback silence (link_ends.cpp).
  const net::DdsChannelParams command{
      .name = "command",
      .role = master ? net::DdsRole::kWriter : net::DdsRole::kReader,
      .deadline_s = l.command_timeout_s};
  const net::DdsChannelParams feedback{
      .name = "feedback",
      .role = master ? net::DdsRole::kReader : net::DdsRole::kWriter,
      .deadline_s = std::max(0.3, 3.0 / l.feedback_hz),
      .max_rate_hz = !master && l.feedback_hz < 1000.0 ? l.feedback_hz : 0.0};
  for (auto [params, out] : {std::pair{&command, &t.command}, std::pair{&feedback, &t.feedback}}) {
    if (Status s = net::DdsChannel::open(*t.participant, *params, clock, *out); !s.ok()) {
      throw config::ConfigError(s.message());
    }
  }
  t.out = master ? t.command.get() : t.feedback.get();
  t.in = master ? t.feedback.get() : t.command.get();
  if (c.flag("node.impairment")) {
    t.impaired = std::make_unique<link::ImpairedChannel>(*t.in);
    // The sender already keeps its rate (the feedback writer's limit): none here.
    const link::SimulatedChannelParams p = wireParams(l, 1000.0, master ? l.seed + 1 : l.seed);
    if (Status s = t.impaired->configure(p); !s.ok()) {
      throw config::ConfigError("link: " + s.message());
    }
    t.in = t.impaired.get();
  }
  return t;
}

// Real-time scheduling for the node's threads, before any is started (DDS's and the channels'
// inherit it): SCHED_FIFO at the configured priority, memory locked. What was granted is reported.
nlohmann::json enterRealtime(const NodeParams& p) {
  nlohmann::json j = {
      {"priority", p.realtime_priority}, {"scheduling", "normal"}, {"memory_locked", false}};
  if (p.lock_memory) {
    const bool locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
    j["memory_locked"] = locked;
    if (!locked) j["lock_memory_error"] = std::strerror(errno);
  }
  if (p.realtime_priority > 0) {
    sched_param sp{};
    sp.sched_priority = p.realtime_priority;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
    if (rc == 0) {
      j["scheduling"] = "fifo";
    } else {
      j["scheduling_error"] = std::strerror(rc);
    }
  }
  return j;
}

nlohmann::json counters(const link::ChannelCounters& k) {
  return {{"sent", k.sent},
          {"delivered", k.delivered},
          {"lost", k.lost},
          {"dropped_rate_limit", k.dropped_rate_limit},
          {"dropped_overflow", k.dropped_overflow},
          {"rejected_malformed", k.rejected_malformed}};
}

nlohmann::json ddsSummary(const config::Config& c, NodeRole role, const NodeTransport& t) {
  const net::DdsConfig d = readDdsConfig(c, role);
  return {{"domain_id", d.domain_id},
          {"secure", d.secure},
          {"interface", d.interface},
          {"peers", d.peers},
          {"command_topic", t.command->topic()},
          {"feedback_topic", t.feedback->topic()},
          {"command_deadline_misses", t.command->deadlineMisses()},
          {"feedback_deadline_misses", t.feedback->deadlineMisses()},
          {"write_errors", t.command->writeErrors() + t.feedback->writeErrors()}};
}

// What the receiver-side stage adds to the network (none when node.impairment is off), and what
// it did to what arrived.
nlohmann::json impairmentSummary(const config::Config& c, const LinkConfig& l,
                                 const NodeTransport& t) {
  const bool on = c.flag("node.impairment");
  nlohmann::json j = {{"enabled", on},
                      {"delay_s", on ? l.delay_s : 0.0},
                      {"jitter_s", on ? std::min(l.jitter_s, l.delay_s) : 0.0},
                      {"loss", on ? l.loss : 0.0}};
  if (t.impaired) {
    const link::ChannelCounters& k = t.impaired->stage().counters();
    j["offered"] = k.sent;  // what DDS delivered into the stage
    j["lost"] = k.lost;
  }
  return j;
}

// What both nodes' summaries end with: the impairment, DDS, the loop, the log.
void writeNodeSummary(nlohmann::json& s, const config::Config& c, NodeRole role,
                      const LinkConfig& l, const NodeTransport& t, const RealtimeLoop& loop,
                      const sim::Recorder& rec, const std::string& name) {
  s["impairment"] = impairmentSummary(c, l, t);
  s["dds"] = ddsSummary(c, role, t);
  loop.writeTo(s);
  s["log_rows"] = rec.rows();
  s["log_rows_dropped"] = rec.droppedRows();  // rows of the wrong width: 0 unless a bug
  s["scenario_run"] = name;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

using VirtualFeedbackParts = master::VirtualFeedbackOutput;

// The master's own log: what its side commanded, rendered and heard.
const std::vector<std::string>& masterColumns() {
  static const std::vector<std::string> cols = {"time",
                                                "node_time",
                                                "x_d",
                                                "y_d",
                                                "z_d",
                                                "handle_x",
                                                "handle_y",
                                                "handle_z",
                                                "device_force_n",
                                                "k_h",
                                                "op_state",
                                                "fb_age",
                                                "h_e_norm",
                                                "x",
                                                "y",
                                                "z",
                                                "rtt_s",
                                                "replica_alive",
                                                "felt_from_replica_n",
                                                "feedback_weight"};
  return cols;
}

}  // namespace

net::DdsConfig readDdsConfig(const config::Config& c, NodeRole role) {
  net::DdsConfig d;
  config::loadDeclared(c, "dds", d);
  d.interface = c.text("dds.interface");
  d.peers = c.texts("dds.peers");
  d.secure = c.flag("dds.secure");
  if (d.secure) {
    const std::string dir = c.text("dds.security.dir");
    if (dir.empty()) {
      throw config::ConfigError(
          "config field 'dds.security.dir' must name the security files' directory with "
          "dds.secure (scripts/make_test_security.sh DIR writes a test set)");
    }
    const std::string who = role == NodeRole::kMaster ? "master" : "replica";
    const std::filesystem::path root = std::filesystem::absolute(dir);
    d.security.identity_ca = (root / "ca.pem").string();
    d.security.permissions_ca = d.security.identity_ca;
    d.security.certificate = (root / (who + "_cert.pem")).string();
    d.security.private_key = (root / (who + "_key.pem")).string();
    d.security.governance = (root / "governance.p7s").string();
    d.security.permissions = (root / ("permissions_" + who + ".p7s")).string();
    d.security.plugin_dir = c.text("dds.security.plugin_dir");
  }
  if (Status s = Status::fromMessage(net::validate(d)); !s.ok()) {
    throw config::ConfigError("config field " + s.message());
  }
  return d;
}

NodeParams readNodeParams(const config::Config& c) {
  NodeParams p;
  p.wait_for_peer_s = c.positive("node.wait_for_peer_s");
  p.replica_stop_after_s = c.positive("node.replica_stop_after_s");
  p.max_session_s = c.positive("node.max_session_s");
  const int prio = c.integer("node.realtime_priority");
  if (prio < 0 || prio > 99) {
    throw config::ConfigError("config field 'node.realtime_priority' (" + std::to_string(prio) +
                              ") must be in [0, 99]");
  }
  p.realtime_priority = prio;
  p.lock_memory = c.flag("node.lock_memory");
  return p;
}

bool nodeScenarioSupported(const std::string& base) {
  return base == "free-space" || base == "contact" || base == "contact-hold";
}

nlohmann::json runMasterNode(const config::Config& c, const ScenarioContext& ctx,
                             const std::string& name) {
  refuseControls(c, "fictel master");
  const LinkConfig l = readLinkConfig(c);
  const NodeParams np = readNodeParams(c);
  const nlohmann::json realtime = enterRealtime(np);
  const net::NodeClock clock;
  NodeTransport transport = openTransport(c, NodeRole::kMaster, l, clock);
  MasterNode node(l, *transport.out, *transport.in);
  TeleopOperator op(c, kTick_s);
  const std::vector<ForceControlEvent> fc_events = readForceControlEvents(c);
  // C_M mirrors the replica's spring: the same gains file on both hosts.
  const fic::FicProfile replica_nlpd = config::readArmController(c, kTick_s).params.ic.nlpd.linear;
  const double duration = c.positive("teleop.duration");
  const auto cycles = static_cast<std::size_t>(std::ceil(duration / kTick_s));
  ctx.ready();
  sim::Recorder rec(masterColumns(), (std::filesystem::path(ctx.out_dir) / "log.csv").string());

  RealtimeLoop loop(clock, kTick_s);
  nlohmann::json s;
  s["role"] = "master";
  s["realtime"] = realtime;
  // The replica's first feedback says where its tool is: the master starts from there.
  double now = 0.0;
  const link::Feedback* first = nullptr;
  while (first == nullptr && !stopRequested() && now < np.wait_for_peer_s) {
    now = loop.waitNext();
    first = node.pollFeedback(now);
    loop.endCycle();
  }
  s["waited_for_replica_s"] = now;
  if (first == nullptr) {
    rec.close();
    s["completed"] = false;
    s["interrupted"] = stopRequested();
    s["stable"] = false;
    s["verdict"] = stopRequested() ? "interrupted" : "no replica";
    s["unstable_reasons"] = {"no feedback from a replica within node.wait_for_peer_s"};
    s["end_reason"] = stopRequested() ? "interrupted" : "no replica";
    return s;
  }
  node.start(c, link::measuredPose(first->arms[0]), replica_nlpd);
  const double t_begin = now + kTick_s;  // the session's t = 0 on this node's clock

  std::vector<double> rtt;
  rtt.reserve(static_cast<std::size_t>(duration * l.feedback_hz * 2.0) + 64);
  std::uint64_t last_fb_seq = first->header.sequence;
  double last_rtt = 0.0, max_device_force = 0.0, replica_lost_s = 0.0, feedback_stale_s = 0.0;
  const double lost_after_s = std::max(1.0, 10.0 / l.feedback_hz);
  std::size_t next_fc = 0, k = 0;
  const double goodbye_cycles = kGoodbye_s / kTick_s;
  for (; k < cycles + static_cast<std::size_t>(goodbye_cycles); ++k) {
    if (stopRequested()) break;
    now = loop.waitNext();
    const double t = node.device().time();  // = now - t_begin: one tick per cycle
    if (k == cycles) node.endSession();
    for (; next_fc < fc_events.size() && fc_events[next_fc].time_s <= t; ++next_fc) {
      if (!node.setForceControl(fc_events[next_fc].command)) {
        throw config::ConfigError("config field 'teleop.force_control[" + std::to_string(next_fc) +
                                  "]' is not a valid FC command");
      }
    }
    node.tick(op.intent(t, node.device(), node.hand()), now);
    const link::LatestReceiver<link::Feedback>& in = node.linkEnd().feedbackIn();
    const link::Feedback& fb = in.latest();
    if (fb.header.sequence != last_fb_seq && (fb.status & link::kReplicaCommandReceived) != 0) {
      // Echoed stamp (the session clock) against its arrival (this node's clock).
      last_rtt = in.monitor().lastArrivalTime() - (fb.last_command_send_time_s + t_begin);
      if (rtt.size() < rtt.capacity()) rtt.push_back(last_rtt);
    }
    last_fb_seq = fb.header.sequence;
    // Lost: the transport says so, or no feedback for ten of its periods (at least 1 s): a few
    // feedback messages lost in a row only make it stale for a while (feedback_stale_s).
    const double silence = in.hasMessage() ? now - in.monitor().lastArrivalTime() : now - t_begin;
    const bool alive = node.linkEnd().replicaAlive() && silence <= lost_after_s;
    if (!alive) replica_lost_s += kTick_s;
    if (in.stale(now)) feedback_stale_s += kTick_s;
    const master::MasterController& m = node.master();
    const double device_force = m.wrench().head<3>().norm();
    max_device_force = std::max(max_device_force, device_force);
    rec.beginRow();
    rec.push(t);
    rec.push(now);
    rec.pushAll(m.mapping().desired(0).p);
    rec.pushAll(node.device().pose().p);
    rec.push(device_force);
    rec.push(m.diagnostics().feedback.k_h);
    rec.push(static_cast<double>(m.state()));
    rec.push(m.diagnostics().feedback_age_s);
    rec.push(Eigen::Map<const Vec3>(fb.arms[0].h_e_W.data()).norm());
    rec.pushAll(link::measuredPose(fb.arms[0]).p);
    rec.push(last_rtt);
    rec.push(alive ? 1.0 : 0.0);
    // What of the felt force comes from the replica's feedback (h_e or its model, the replica's
    // limits): zero once that feedback has faded.
    const VirtualFeedbackParts& parts = m.diagnostics().feedback;
    rec.push((parts.haptic_D.head<3>() + parts.replica_limit_D.head<3>()).norm());
    rec.push(parts.feedback_weight);
    rec.endRow();
    loop.endCycle();
  }
  const bool interrupted = k < cycles;
  rec.close();

  std::vector<std::string> reasons;
  if (rtt.empty()) reasons.emplace_back("no feedback echoed a command");
  if (replica_lost_s > 0.0) reasons.emplace_back("replica lost during the session");
  if (max_device_force > node.device().limits().max_force_N + 1e-9) {
    reasons.emplace_back("device force limit");
  }
  // A session completes when the script ran to its end with the replica there throughout.
  const bool completed = !interrupted && replica_lost_s == 0.0;
  s["completed"] = completed;
  s["interrupted"] = interrupted;
  s["verdict"] = interrupted ? "interrupted" : reasons.empty() ? "stable" : "unstable";
  s["stable"] = completed && reasons.empty();
  s["unstable_reasons"] = reasons;
  s["end_reason"] = interrupted ? "interrupted" : "script ended";
  s["session_s"] = static_cast<double>(k) * kTick_s;
  s["measured_rtt_s"] = {{"median", median(rtt)},
                         {"min", rtt.empty() ? 0.0 : *std::min_element(rtt.begin(), rtt.end())},
                         {"max", rtt.empty() ? 0.0 : *std::max_element(rtt.begin(), rtt.end())},
                         {"samples", rtt.size()}};
  s["replica_lost_s"] = replica_lost_s;
  s["feedback_stale_s"] = feedback_stale_s;
  s["replica_losses"] = node.linkEnd().replicaLosses();
  s["device_force_peak_n"] = max_device_force;
  s["device_force_saturations"] = node.device().counters().force_saturations;
  s["master_feedback_messages"] = node.master().counters().feedback_messages;
  s["master_feedback_faults"] = node.master().counters().feedback_faults;
  s["command_link"] = counters(node.linkEnd().commandOut().counters());
  s["feedback_link"] = counters(transport.in->counters());
  writeNodeSummary(s, c, NodeRole::kMaster, l, transport, loop, rec, name);
  return s;
}

nlohmann::json runReplicaNode(const config::Config& c, const ScenarioContext& ctx,
                              const std::string& name) {
  const LinkConfig l = readLinkConfig(c);
  const NodeParams np = readNodeParams(c);
  const nlohmann::json realtime = enterRealtime(np);
  const net::NodeClock clock;
  NodeTransport transport = openTransport(c, NodeRole::kReplica, l, clock);
  ReplicaNode node(c, l, *transport.in, *transport.out);
  const ReplicaRig& replica = node.replica();

  // The verdict of `fictel run` on this side's rows (the felt force is the master's: not here).
  const TeleopOperator op(c, kTick_s);
  TeleopRunSpec spec;
  spec.dt = kTick_s;
  spec.duration_s = c.positive("teleop.duration");
  const double nominal_delay_s = c.flag("node.impairment") ? l.delay_s : 0.0;
  spec.delay_s = nominal_delay_s;
  spec.last_keyframe_s = op.script().keyframes().back().time_s;
  {
    std::vector<double> kt, kx, ky, kz;
    for (const sim::IntentKeyframe& f : op.script().keyframes()) {
      kt.push_back(f.time_s);
      kx.push_back(f.pose_D.p.x());
      ky.push_back(f.pose_D.p.y());
      kz.push_back(f.pose_D.p.z());
    }
    spec.still = stillIntervals(kt, kx, ky, kz, spec.criteria.min_still_s);
  }
  spec.device_force_limit_n = std::numeric_limits<double>::infinity();
  spec.f_max_n = c.positive("interaction.nlpd.linear.max_force");
  TeleopMetrics teleop(spec);
  RunMetrics metrics(replica.plant().limits(), kTick_s);
  ctx.ready();
  sim::Recorder rec(TeleopLogRow::columns(),
                    (std::filesystem::path(ctx.out_dir) / "log.csv").string());

  RealtimeLoop loop(clock, kTick_s);
  bool ok = true;
  // The session clock (the master's), estimated at the first command: its stamp plus the
  // nominal one-way delay, against its arrival here. The clocks are not synchronised.
  double offset = std::numeric_limits<double>::quiet_NaN();
  double first_command_s = -1.0, gone_since = -1.0, now = 0.0;
  std::string end_reason = "interrupted";
  const Vec3 p0 = replica.startPose().p;
  Vec3 p_prev = p0;
  link::OperatorState last_state = link::OperatorState::kDisabled;
  std::uint64_t held_cycles = 0;
  // Watchdog latency: from the last command that arrived to the cycle the replica held for it.
  double last_arrival_s = 0.0, watchdog_latency_s = 0.0;
  for (;;) {
    if (stopRequested()) break;
    now = loop.waitNext();
    ok = node.tick(now) && ok;
    const link::LatestReceiver<link::Command>& in = node.linkEnd().commandIn();
    if (in.hasMessage() && first_command_s < 0.0) {
      first_command_s = now;
      offset = in.latest().header.send_time_s + nominal_delay_s - in.monitor().lastArrivalTime();
    }
    if (first_command_s >= 0.0) {
      // A lost master's command is forgotten (link_ends.h): its last state is the one before.
      if (in.hasMessage()) last_state = in.latest().operator_state;
      const bool following = node.gate().state == replica::GateState::kFollowing;
      const bool present = node.linkEnd().masterAlive() && !in.stale(now);
      if (!present) {
        if (gone_since < 0.0) {
          gone_since = now;
          watchdog_latency_s = std::max(watchdog_latency_s, now - last_arrival_s);
        }
        ++held_cycles;
      } else {
        gone_since = -1.0;
        last_arrival_s = in.monitor().lastArrivalTime();
      }
      TeleopLogRow r;
      r.time = now + offset;
      r.contact_force_n = replica.plant().contactForce().norm();
      r.h_e_norm = replica.wrench().head<3>().norm();
      r.x = node.pose().p;
      r.x_d = node.gate().x_d.p;  // the master's command is not known here: the one received
      r.x_r = node.gate().x_d.p;
      const robot::ArmState& st = replica.state();
      r.q = st.q;
      r.tau_cmd = replica.output().tau;
      r.tau_meas = st.tau_measured;
      r.ft = st.wrench_flange;
      r.k_h = in.latest().k_h;
      r.kh_h_e_n = r.k_h * r.h_e_norm;
      r.gate = following ? 1.0 : 0.0;
      r.op_state = static_cast<double>(in.latest().operator_state);
      r.err_norm = (r.x_r - r.x).norm();
      r.err_undelayed = r.err_norm;
      r.tcp_speed = (r.x - p_prev).norm() / kTick_s;
      p_prev = r.x;
      r.e_replica = node.kineticEnergy();
      r.e_nlpd = node.nlpdEnergy();
      r.e_total = r.e_replica + r.e_nlpd;
      r.dx_d = r.x_d - p0;
      r.dx = r.x - p0;
      r.fc_active = node.forceControl().output().active() ? 1.0 : 0.0;
      r.fc_offset = node.forceControl().output().offset_W;
      r.k_eff = replica.controller().ic().nlpd().linear().effectiveStiffness();
      const double h_e_error = (replica.wrench().head<3>() - replica.plant().contactForce()).norm();
      teleop.add(r, h_e_error, replica.plant().faulted());
      metrics.addCycle(node.stateBefore(), r.tau_cmd, r.err_norm, replica.lastCycleUs());
      r.writeTo(rec);
      if (gone_since >= 0.0 && now - gone_since > np.replica_stop_after_s) {
        end_reason = last_state == link::OperatorState::kDisabled ? "master ended the session"
                                                                  : "master lost";
        loop.endCycle();
        break;
      }
    } else if (now > np.wait_for_peer_s) {
      end_reason = "no master";
      loop.endCycle();
      break;
    }
    if (now > np.max_session_s) {
      end_reason = "node.max_session_s";
      loop.endCycle();
      break;
    }
    if (ctx.progress && loop.cycles() % 1000 == 0) {
      std::fprintf(stderr, "\r[replica %s] t = %6.1f s  %s  |F contact| %5.1f N", name.c_str(), now,
                   first_command_s < 0.0 ? "waiting for a master" : "session",
                   replica.plant().contactForce().norm());
    }
    loop.endCycle();
  }
  if (ctx.progress) std::fprintf(stderr, "\n");
  const bool interrupted = end_reason == "interrupted";
  rec.close();

  const bool fault = replica.plant().faulted();
  const TeleopMetrics::End end{.faulted = fault,
                               .interrupted = interrupted,
                               .simulator_overflows = replica.plant().simulatorOverflows()};
  TeleopMetrics::Verdict v = teleop.verdict(metrics, end);
  if (end_reason == "master lost") {
    v.reasons.emplace_back("the master was lost while engaged");
    if (v.verdict == "stable") v.verdict = "unstable";
  }
  nlohmann::json s;
  s["role"] = "replica";
  s["realtime"] = realtime;
  metrics.writeTo(s);
  teleop.writeTo(s, metrics, end);
  // What the operator felt is the master's to say (its log and summary): not known here.
  for (const char* key : {"force_feedback_rms_n", "force_tracking_rel", "force_tracking_rms_n",
                          "max_device_force_n", "steady_force_error_n", "steady_force_error_rel",
                          "transparent", "tracking_rms_undelayed_m"}) {
    s.erase(key);
  }
  s["verdict"] = v.verdict;
  s["stable"] = v.stable();
  s["unstable_reasons"] = v.reasons;
  s["end_reason"] = end_reason;
  s["completed"] = ok && end_reason == "master ended the session";
  s["interrupted"] = interrupted;
  s["first_command_s"] = first_command_s;
  s["session_clock_offset_s"] = std::isfinite(offset) ? offset : 0.0;
  s["held_without_master_s"] = static_cast<double>(held_cycles) * kTick_s;
  s["watchdog_latency_s"] = watchdog_latency_s;
  s["master_losses"] = node.linkEnd().masterLosses();
  s["gate_holds"] = node.gateHolds();
  s["plant_fault"] = fault ? std::string(replica.plant().fault().message()) : "";
  s["command_link"] = counters(transport.in->counters());
  s["feedback_link"] = counters(transport.out->counters());
  writeNodeSummary(s, c, NodeRole::kReplica, l, transport, loop, rec, name);
  return s;
}

}  // namespace fictel::scenarios
