#include <fictel/scenarios/two_arm_log.h>

namespace fictel::scenarios {

void appendTwoArmColumns(std::vector<std::string>& columns) {
  for (const char* arm : {"_left", "_right"}) {
    for (const char* name : {"q", "qd", "tau"}) {
      for (int i = 1; i <= kArmDof; ++i) columns.push_back(name + std::to_string(i) + arm);
    }
    for (const char* name : {"fx", "fy", "fz", "mx", "my", "mz"}) {
      columns.push_back(std::string(name) + arm);
    }
  }
}

void pushArm(sim::Recorder& rec, const robot::ArmState& state, const JointVec& tau,
             const Vec6& wrench) {
  rec.pushAll(state.q);
  rec.pushAll(state.qd);
  rec.pushAll(tau);
  rec.pushAll(wrench);
}

}  // namespace fictel::scenarios
