// One row of the teleoperation log.csv (docs/teleop_log.md). The columns' names and the values
// are listed once, in visit(): the header and every row come from the same list, so a new column
// cannot be pushed out of order.
#pragma once

#include <string>
#include <vector>

#include <fictel/math/types.h>
#include <fictel/sim/recorder.h>

namespace fictel::scenarios {

struct TeleopLogRow {
  double time = 0.0;
  double contact_force_n = 0.0;  ///< true |F| of the environment on the arm
  double h_e_norm = 0.0;         ///< |h_e| force as sent to the master
  double device_force_n = 0.0;   ///< |f| rendered on the handle
  Vec3 x = Vec3::Zero();         ///< replica TCP, measured
  Vec3 x_d = Vec3::Zero();       ///< the master's command now
  Vec3 x_r = Vec3::Zero();       ///< the command as the replica has it (delayed)
  JointVec q = JointVec::Zero();
  JointVec tau_cmd = JointVec::Zero();
  JointVec tau_meas = JointVec::Zero();
  Vec6 ft = Vec6::Zero();  ///< F/T wrench as sensed
  double k_h = 0.0;
  double kh_h_e_n = 0.0;
  double gate = 0.0;      ///< 1 following, 0 holding
  double op_state = 0.0;  ///< link::OperatorState as a number
  double err_norm = 0.0;
  double err_undelayed = 0.0;
  double tcp_speed = 0.0;
  double e_replica = 0.0, e_nlpd = 0.0, e_device = 0.0, e_total = 0.0;
  double fb_age = 0.0;
  double model_plane = 0.0;
  double model_depth_m = 0.0;
  Vec3 dx_d = Vec3::Zero();       ///< command relative to the start pose
  Vec3 dx = Vec3::Zero();         ///< TCP relative to the start pose
  double fc_active = 0.0;         ///< 1 while the replica's FC tracks a force
  Vec3 fc_offset = Vec3::Zero();  ///< the FC's displacement of the target [m]
  double op_push_n = 0.0;         ///< reactive operator: the push it perceives [N] (0: passive)
  double op_lean_m = 0.0;         ///< its lean from the script [m]
  double op_grip = 1.0;           ///< its co-contraction (1 relaxed)
  double k_eff = 0.0;             ///< the replica's FIC: effective translational stiffness [N/m]

  /// Calls f(stem, index, value) for every column in log order; index 0: the column is `stem`,
  /// index i ≥ 1: the column is stem followed by i (q1…q7).
  template <typename F>
  void visit(F&& f) const {
    f("time", 0, time);
    f("contact_force_n", 0, contact_force_n);
    f("h_e_norm", 0, h_e_norm);
    f("device_force_n", 0, device_force_n);
    xyz(f, "x", "y", "z", x);
    xyz(f, "x_d", "y_d", "z_d", x_d);
    xyz(f, "x_r", "y_r", "z_r", x_r);
    joints(f, "q", q);
    joints(f, "tau_cmd", tau_cmd);
    joints(f, "tau_meas", tau_meas);
    constexpr const char* kFt[] = {"ft_fx", "ft_fy", "ft_fz", "ft_mx", "ft_my", "ft_mz"};
    for (int i = 0; i < 6; ++i) f(kFt[i], 0, ft[i]);
    f("k_h", 0, k_h);
    f("kh_h_e_n", 0, kh_h_e_n);
    f("gate", 0, gate);
    f("op_state", 0, op_state);
    f("err_norm", 0, err_norm);
    f("err_undelayed", 0, err_undelayed);
    f("tcp_speed", 0, tcp_speed);
    f("e_replica", 0, e_replica);
    f("e_nlpd", 0, e_nlpd);
    f("e_device", 0, e_device);
    f("e_total", 0, e_total);
    f("fb_age", 0, fb_age);
    f("model_plane", 0, model_plane);
    f("model_depth_m", 0, model_depth_m);
    xyz(f, "dx_d", "dy_d", "dz_d", dx_d);
    xyz(f, "dx", "dy", "dz", dx);
    f("fc_active", 0, fc_active);
    xyz(f, "fc_dx", "fc_dy", "fc_dz", fc_offset);
    f("op_push_n", 0, op_push_n);
    f("op_lean_m", 0, op_lean_m);
    f("op_grip", 0, op_grip);
    f("k_eff", 0, k_eff);
  }

  /// The header: every column's name, in log order.
  static std::vector<std::string> columns();
  /// Appends this row to the log (false if the recorder refused it).
  bool writeTo(sim::Recorder& rec) const;

 private:
  template <typename F>
  static void xyz(F& f, const char* nx, const char* ny, const char* nz, const Vec3& v) {
    f(nx, 0, v.x());
    f(ny, 0, v.y());
    f(nz, 0, v.z());
  }
  template <typename F>
  static void joints(F& f, const char* stem, const JointVec& v) {
    for (int i = 0; i < kArmDof; ++i) f(stem, i + 1, v[i]);
  }
};

}  // namespace fictel::scenarios
