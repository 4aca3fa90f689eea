#include <cmath>
#include <cstdio>
#include <string>

#include <fictel/replica/motion_adaptation.h>
#include <fictel/replica/motion_adaptation_ik.h>

namespace fictel::replica {

Status solvePoseByAdaptation(const MotionAdaptationParams& params, const robot::ArmModel& model,
                             const JointVec& q_start, const math::Pose& target, JointVec& q,
                             const PoseSolveTolerance& tol) {
  // A solver of poses, not a motion: the tool's speed bound would only take it more ticks.
  MotionAdaptationParams solver_params = params;
  solver_params.envelope.max_speed = solver_params.envelope.max_angular_speed = 0.0;
  MotionAdaptation ma;
  if (Status s = ma.configure(solver_params, model.limits(), model); !s.ok()) return s;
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

Status solveFacingHands(const MotionAdaptationParams& params,
                        const std::array<const robot::ArmModel*, 2>& models,
                        const JointVec& q_start, const Vec3& center, double half_width,
                        std::array<JointVec, 2>& q, const PoseSolveTolerance& tol) {
  std::array<JointVec, 2> found;
  for (int h = 0; h < 2; ++h) {
    const robot::ArmModel& model = *models[h];
    const int site = model.siteId(params.control_site);
    if (site < 0) {
      return Status::invalid("motion_adaptation.control_site: the model has no site '" +
                             params.control_site + "'");
    }
    robot::ArmData data = model.makeData();
    model.compute(q_start, JointVec::Zero(), data);
    const double side = h == 0 ? 1.0 : -1.0;
    const math::Pose target{
        center + Vec3(0.0, side * half_width, 0.0),
        (Quat(Eigen::AngleAxisd(-side * M_PI / 2, Vec3::UnitX())) * data.sitePose(site).q)
            .normalized()};
    if (Status s = solvePoseByAdaptation(params, model, q_start, target, found[h], tol); !s.ok()) {
      return Status::invalid(std::string(h == 0 ? "the left" : "the right") +
                             " hand: " + s.message());
    }
  }
  q = found;
  return {};
}

Status solveArmPoses(const MotionAdaptationParams& params,
                     const std::array<const robot::ArmModel*, 2>& models, const JointVec& q_start,
                     const std::array<math::Pose, 2>& targets, std::array<JointVec, 2>& q,
                     const PoseSolveTolerance& tol) {
  std::array<JointVec, 2> found;
  for (int h = 0; h < 2; ++h) {
    if (Status s = solvePoseByAdaptation(params, *models[h], q_start, targets[h], found[h], tol);
        !s.ok()) {
      return Status::invalid(std::string(h == 0 ? "the left" : "the right") +
                             " arm: " + s.message());
    }
  }
  q = found;
  return {};
}

Quat siteOrientationTurned(const MotionAdaptationParams& params, const robot::ArmModel& model,
                           const JointVec& q_start, double yaw) {
  const int site = model.siteId(params.control_site);
  if (site < 0) return Quat::Identity();
  robot::ArmData data = model.makeData();
  model.compute(q_start, JointVec::Zero(), data);
  return (Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ())) * data.sitePose(site).q).normalized();
}

}  // namespace fictel::replica
