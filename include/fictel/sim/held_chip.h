// The chip between the two arms' tactile domes (sim/chip_between_domes.h) as the plant's
// environment: each step it reads both tool sites' motion, moves the chip, pushes each tool with
// its dome's force (at the contact point, so with its moment about the site), updates the domes'
// readings (sim/tactile_dome.h) and draws the chip and the domes where they are (mocap bodies of
// the scene, no collision geometry: the contact is this model's, not MuJoCo's).
//
// The domes are not in the arms' models: their mass (≈ 0.1 kg on a TacTip) is left out of the
// plant as of the controllers. apply() never allocates, never throws.
#pragma once

#include <array>
#include <string>

#include <fictel/sim/arm_plant.h>
#include <fictel/sim/chip_between_domes.h>
#include <fictel/sim/environment.h>
#include <fictel/sim/tactile_dome.h>

namespace fictel::sim {

struct HeldChipSetup {
  ChipParams chip;
  TactileDomeParams dome;                       ///< both domes, but for their calibration errors
  std::array<double, 2> scale_error{0.0, 0.0};  ///< each dome's (replaces dome.scale_error)
  std::array<std::string, 2> tool_sites{"left_ee", "right_ee"};  ///< where the domes sit
  std::string chip_body = "chip";  ///< a mocap body: the chip starts where it is
  std::array<std::string, 2> dome_bodies{"left_dome", "right_dome"};  ///< mocap; "" = not drawn
};

class HeldChip final : public Environment {
 public:
  /// Finds the sites and bodies; throws SimError naming "<prefix>.<field>" for a bad one.
  HeldChip(ArmPlant& plant, const HeldChipSetup& setup, const std::string& prefix);

  void apply(ArmPlant& plant) override;
  Vec3 forceOnArm(int arm) const override {
    return arm >= 0 && arm < 2 ? chip_.contact(arm).force_on_dome : Vec3::Zero();
  }

  void releaseHolder() { chip_.releaseHolder(); }
  void setPush(const Vec3& force) { chip_.setPush(force); }
  const ChipBetweenDomes& chip() const { return chip_; }
  /// Dome h's reported force on itself [N, world] (its software's estimate, at its frame rate).
  const Vec3& reading(int h) const { return reading_[h].force(); }
  /// Dome h's centre [m, world] at the last step.
  const Vec3& domeCenter(int h) const { return centre_[h]; }

 private:
  struct Ids {
    std::array<int, 2> site{-1, -1}, dome_mocap{-1, -1};
    int chip_mocap = -1;
  };
  static Ids resolve(const ArmPlant& plant, const HeldChipSetup& setup, const std::string& prefix);
  HeldChip(ArmPlant& plant, const HeldChipSetup& setup, const Ids& ids);
  DomeMotion motion(const ArmPlant& plant, int h) const;
  static TactileDomeParams domeOf(const HeldChipSetup& s, int h);
  void draw(ArmPlant& plant) const;

  ChipBetweenDomes chip_;
  std::array<TactileReading, 2> reading_;
  std::array<int, 2> site_{-1, -1}, dome_mocap_{-1, -1};
  std::array<Vec3, 2> centre_{Vec3::Zero(), Vec3::Zero()};
  int chip_mocap_ = -1;
  double offset_ = 0.0;
};

}  // namespace fictel::sim
