// The scalpel experiment's world as the plant's environment: the silicone pad
// (sim/incision_pad.h) between the left arm's hand, which holds it down, and the right arm's
// scalpel, which cuts it. Each step it reads both tool sites' motion, steps the pad, pushes each
// tool with the pad's force (the blade's at its tip, so with its moment about the site) and draws
// the pad, the palm and the blade where they are (mocap bodies of the scene, no collision
// geometry: the contact is the pad model's, not MuJoCo's); rendered scenes show the incisions too.
//
// The blade's heading is its site's x axis; its tip lies blade_tip_m along the site's z axis. The
// tools are not in the arms' models: their mass is left out of the plant as of the controllers.
// apply() never allocates, never throws.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include <fictel/sim/arm_plant.h>
#include <fictel/sim/environment.h>
#include <fictel/sim/incision_pad.h>

namespace fictel::sim {

struct CutPadSetup {
  IncisionPadParams pad;
  double blade_tip_m = 0.0;  ///< the tip along the scalpel site's z axis [m]
  std::array<std::string, 2> tool_sites{"left_ee", "right_ee"};  ///< the hand, the scalpel
  std::string pad_body = "pad";        ///< mocap: drawn where the pad has slid
  std::string palm_body = "palm";      ///< mocap; "" = not drawn
  std::string blade_body = "scalpel";  ///< mocap; "" = not drawn
  /// The incisions are drawn in rendered scenes (decorate) as marks this long, at most max_marks.
  double mark_length_m = 0.004;
  std::size_t max_marks = 1000;
};

class CutPadScene final : public Environment {
 public:
  /// Finds the sites and bodies; throws SimError naming "<prefix>.<field>" for a bad one.
  CutPadScene(ArmPlant& plant, const CutPadSetup& setup, const std::string& prefix);

  void apply(ArmPlant& plant) override;
  Vec3 forceOnArm(int arm) const override {
    return arm == 0 ? pad_.forceOnPalm() : arm == 1 ? pad_.forceOnBlade() : Vec3::Zero();
  }
  /// The incisions' marks on the pad's top, where it has slid.
  void decorate(mjvScene_& scene) const override;

  const IncisionPad& pad() const { return pad_; }
  /// The blade's tip [m] and heading (unit, world) at the last step.
  const Vec3& bladeTip() const { return tip_; }
  const Vec3& bladeHeading() const { return heading_; }
  std::size_t marksPlaced() const { return marks_used_; }
  std::size_t markCapacity() const { return mark_ends_.size(); }

 private:
  struct Ids {
    std::array<int, 2> site{-1, -1};
    int pad_mocap = -1, palm_mocap = -1, blade_mocap = -1;
  };
  static Ids resolve(const ArmPlant& plant, const CutPadSetup& setup, const std::string& prefix);
  void placeMarks();
  CutPadScene(ArmPlant& plant, const CutPadSetup& setup, const Ids& ids);
  ToolPoint motion(const ArmPlant& plant, int h, double offset) const;
  void draw(ArmPlant& plant) const;

  IncisionPad pad_;
  Ids ids_;
  double tip_offset_ = 0.0;
  // The marks: each placed one's ends (pad frame); the record read up to here.
  std::vector<std::pair<Vec2, Vec2>> mark_ends_;
  std::size_t marks_used_ = 0, marked_incisions_ = 0, marked_point_ = 0;
  Vec2 mark_anchor_ = Vec2::Zero();
  bool anchored_ = false;  // mark_anchor_ is on the incision being read
  double mark_length_ = 0.004;
  Vec3 tip_ = Vec3::Zero(), heading_ = Vec3::UnitX();
};

}  // namespace fictel::sim
