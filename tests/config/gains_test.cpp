// configs/gains.yaml loads, and every kind of bad value is rejected at load naming its key.
#include <gtest/gtest.h>

#include <fictel/config/gains.h>

namespace fictel::config {
namespace {

Config gains() {
  return Config::loadFile(FICTEL_SOURCE_DIR "/configs/gains.yaml");
}

std::string loadError(const std::string& key, const std::string& value) {
  Config c = gains();
  c.set(key, value);
  try {
    readInteraction(c, 1e-3);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Gains, TheCommittedGainSetIsValid) {
  const InteractionConfig ic = readInteraction(gains(), 1e-3);
  EXPECT_TRUE(ic.params.validate().empty());
  EXPECT_GT(ic.params.nlpd.linear.max_force, 0.0);
  EXPECT_EQ(ic.params.control_site, "ee");
}

TEST(Gains, BadValuesAreRejectedNamingTheField) {
  const std::string lin = "interaction.nlpd.linear.";
  EXPECT_NE(loadError(lin + "stiffness", "-100").find(lin + "stiffness"), std::string::npos);
  EXPECT_NE(loadError(lin + "saturation", "0.01").find(lin + "saturation"), std::string::npos);
  EXPECT_NE(loadError(lin + "max_force", "1").find(lin + "max_force"), std::string::npos);
  EXPECT_NE(loadError("interaction.nlpd.angular_damping", "-1").find("angular_damping"),
            std::string::npos);
  EXPECT_NE(loadError("interaction.postural.stiffness", "[1, 1, 1, -1, 1, 1, 1]")
                .find("interaction.postural.stiffness[3]"),
            std::string::npos);
  EXPECT_NE(loadError("interaction.torque.rate_max", "0").find("interaction.torque.rate_max"),
            std::string::npos);
  EXPECT_NE(loadError("interaction.speed_guard.onset_ratio", "0.95").find("speed_guard"),
            std::string::npos);
}

TEST(Gains, NanAndMissingFieldsAreRejected) {
  // set() refuses NaN outright; a NaN written in the file is caught when read.
  Config c =
      Config::parse("interaction: {control_site: ee, flange_site: flange, switch_ramp_s: .nan}");
  try {
    readInteraction(c, 1e-3);
    FAIL() << "NaN accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("interaction.switch_ramp_s"), std::string::npos);
  }
  Config missing = Config::parse("interaction: {control_site: ee, flange_site: flange}");
  try {
    readInteraction(missing, 1e-3);
    FAIL() << "missing field accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("interaction.switch_ramp_s"), std::string::npos);
  }
}

}  // namespace
}  // namespace fictel::config
