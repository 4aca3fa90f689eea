#include <cstdio>

#include <fictel/replica/motion_adaptation.h>
#include <fictel/replica/motion_adaptation_ik.h>

namespace fictel::replica {

Status solvePoseByAdaptation(const MotionAdaptationParams& params, const robot::ArmModel& model,
                             const JointVec& q_start, const math::Pose& target, JointVec& q,
                             const PoseSolveTolerance& tol) {
  MotionAdaptation ma;
  if (Status s = ma.configure(params, model.limits(), model); !s.ok()) return s;
  robot::ArmData data = model.makeData();
  if (Status s = ma.reset(model, data, q_start); !s.ok()) return s;
  Vec6 e = math::poseError(target, ma.output().x_adapted);
  for (int k = 0; k < tol.max_ticks; ++k) {
    if (e.head<3>().norm() <= tol.position && e.tail<3>().norm() <= tol.rotation) {
      q = ma.output().q_adapted;
      return {};
    }
    ma.update(model, data, target);
    e = math::poseError(target, ma.output().x_adapted);
  }
  char msg[160];
  std::snprintf(msg, sizeof(msg),
                "motion adaptation: the pose is not reached in %d ticks (%.4f m, %.4f rad left)",
                tol.max_ticks, e.head<3>().norm(), e.tail<3>().norm());
  return Status::invalid(msg);
}

}  // namespace fictel::replica
