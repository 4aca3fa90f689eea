#include <functional>

#include <gtest/gtest.h>

#include <fictel/config/config.h>

#include "config_error_of.h"

namespace fictel::config {
namespace {

const char* kYaml = R"(
fic:
  linear: {stiffness: 500, saturation: 0.06}
  enabled: true
  name: ee
  q: [0, 0, 0, -1.57, 0, 1.57, 0.78]
)";

using test::errorOf;

TEST(Config, ReadsTypedValues) {
  const Config c = Config::parse(kYaml);
  EXPECT_DOUBLE_EQ(c.number("fic.linear.stiffness"), 500.0);
  EXPECT_TRUE(c.flag("fic.enabled"));
  EXPECT_EQ(c.text("fic.name"), "ee");
  EXPECT_DOUBLE_EQ(c.joints("fic.q")[3], -1.57);
  EXPECT_TRUE(c.has("fic.linear"));
  EXPECT_FALSE(c.has("fic.angular"));
}

TEST(Config, ErrorsNameTheField) {
  const Config c = Config::parse(kYaml);
  EXPECT_NE(errorOf([&] { c.number("fic.angular.stiffness"); }).find("fic.angular"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { c.number("fic.name"); }).find("fic.name"), std::string::npos);
  EXPECT_NE(errorOf([&] { c.vec3("fic.q"); }).find("fic.q"), std::string::npos);
  EXPECT_NE(
      errorOf([&] { c.inRange("fic.linear.saturation", 0.1, 1.0); }).find("fic.linear.saturation"),
      std::string::npos);
  EXPECT_NE(errorOf([&] { Config::parse("a: [1, 2", "broken.yaml"); }).find("broken.yaml"),
            std::string::npos);
}

TEST(Config, RejectsNonFiniteNumbers) {
  const Config c = Config::parse("a: {b: .nan, c: .inf, d: -3}");
  EXPECT_NE(errorOf([&] { c.number("a.b"); }).find("a.b"), std::string::npos);
  EXPECT_NE(errorOf([&] { c.number("a.c"); }).find("a.c"), std::string::npos);
  EXPECT_NE(errorOf([&] { c.positive("a.d"); }).find("a.d"), std::string::npos);
}

TEST(Config, SetOverridesExistingKeysOnlyAndKeepsTypes) {
  Config c = Config::parse(kYaml);
  c.setAssignment("fic.linear.stiffness=800");
  EXPECT_DOUBLE_EQ(c.number("fic.linear.stiffness"), 800.0);
  c.set("fic.enabled", "false");
  EXPECT_FALSE(c.flag("fic.enabled"));
  c.set("fic.q", "[1, 1, 1, -1, 1, 1, 1]");
  EXPECT_DOUBLE_EQ(c.joints("fic.q")[0], 1.0);

  EXPECT_NE(errorOf([&] { c.set("fic.linear.stifness", "1"); }).find("fic.linear.stifness"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { c.set("fic.linear.stiffness", "soft"); }).find("fic.linear.stiffness"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { c.set("fic.linear.stiffness", "nan"); }).find("finite"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { c.set("fic.enabled", "3"); }).find("fic.enabled"), std::string::npos);
  EXPECT_NE(errorOf([&] { c.set("fic.q", "[1, 2]"); }).find("fic.q"), std::string::npos);
  EXPECT_NE(errorOf([&] { c.set("fic.linear", "3"); }).find("section"), std::string::npos);
  EXPECT_NE(errorOf([&] { c.setAssignment("novalue"); }).find("key=value"), std::string::npos);
  // A failed set leaves the value untouched.
  EXPECT_DOUBLE_EQ(c.number("fic.linear.stiffness"), 800.0);
}

TEST(Config, CopiesAreIndependent) {
  // yaml-cpp nodes are handles: a shallow copy would share (and change) the original's tree.
  const Config base = Config::parse(kYaml);
  Config copy = base;
  copy.set("fic.linear.stiffness", "900");
  copy.overlay(Config::parse("fic: {enabled: false}"));
  EXPECT_DOUBLE_EQ(base.number("fic.linear.stiffness"), 500.0);
  EXPECT_TRUE(base.flag("fic.enabled"));
  Config assigned;
  assigned = base;
  assigned.set("fic.name", "flange");
  EXPECT_EQ(base.text("fic.name"), "ee");
  EXPECT_EQ(copy.text("fic.name"), "ee");
}

TEST(Config, SetTakesATableOfAnyNumberOfRowsButAVectorOfItsLength) {
  Config c = Config::parse("t: {rows: [[0, 1], [2, 3]], none: [], v: [1, 2, 3]}");
  c.set("t.rows", "[[0, 1], [2, 3], [4, 5]]");
  EXPECT_EQ(c.rows("t.rows", 2).size(), 3u);
  c.set("t.none", "[[7, 8, 9]]");
  EXPECT_EQ(c.rows("t.none", 3).size(), 1u);
  c.set("t.none", "[]");
  EXPECT_TRUE(c.rows("t.none", 3).empty());
  EXPECT_NE(errorOf([&] { c.set("t.v", "[1, 2]"); }).find("list of 3"), std::string::npos);
  EXPECT_NE(errorOf([&] { c.set("t.rows", "5"); }).find("needs a list"), std::string::npos);
}

TEST(Config, SectionCopiesOneTopLevelSectionToOverlayIt) {
  Config c = Config::parse(kYaml);
  const Config fic = c.section("fic");
  EXPECT_DOUBLE_EQ(fic.number("fic.linear.stiffness"), 500.0);
  EXPECT_TRUE(c.section("absent").leafKeys().empty());
  for (const std::string& k : fic.leafKeys()) EXPECT_EQ(k.rfind("fic.", 0), 0u) << k;
  Config other = Config::parse("fic: {linear: {stiffness: 700}}");
  c.overlay(other.section("fic"));
  EXPECT_DOUBLE_EQ(c.number("fic.linear.stiffness"), 700.0);
  EXPECT_DOUBLE_EQ(fic.number("fic.linear.stiffness"), 500.0);  // a deep copy
}

TEST(Config, LookupDoesNotCreateKeys) {
  const Config c = Config::parse(kYaml);
  const auto before = c.leafKeys();
  EXPECT_FALSE(c.has("fic.missing.deeper"));
  EXPECT_EQ(c.leafKeys(), before);
}

TEST(Config, MergeRejectsDuplicateSections) {
  Config a = Config::parse("x: {v: 1}", "a.yaml");
  a.merge(Config::parse("y: {v: 2}", "b.yaml"));
  EXPECT_DOUBLE_EQ(a.number("y.v"), 2.0);
  EXPECT_NE(errorOf([&] { a.merge(Config::parse("x: {v: 3}", "c.yaml")); }).find("'x'"),
            std::string::npos);
}

TEST(Config, OverlayWritesAUsersFileOverTheScenarioListsAtAnyLength) {
  Config c = Config::parse(R"(
teleop:
  duration: 18
  keyframes: [[0, 0, 0, 0, 1, 0], [1, 0, 0, 0, 0.5, 0]]
link: {delay_s: 0.05, loss: 0.0}
)",
                           "scenario.yaml");
  c.overlay(Config::parse(R"(
teleop:
  duration: 40
  keyframes: [[0, 0, 0, 0, 1, 0], [1, 0, 0, 0, 0.5, 0], [5, 0, 0, -0.03, 0.5, 0]]
link: {delay_s: 1.0}
)",
                          "my_script.yaml"));
  EXPECT_DOUBLE_EQ(c.number("teleop.duration"), 40.0);
  EXPECT_EQ(c.rows("teleop.keyframes", 6).size(), 3u);
  EXPECT_DOUBLE_EQ(c.number("link.delay_s"), 1.0);
  EXPECT_DOUBLE_EQ(c.number("link.loss"), 0.0);  // untouched keys stay
  // --set after the overlay still keeps lengths (of the new list).
  c.set("teleop.keyframes", "[[0, 0, 0, 0, 1, 0], [1, 0, 0, 0, 0.5, 0], [6, 0, 0, -0.03, 0.5, 0]]");
  EXPECT_DOUBLE_EQ(c.rows("teleop.keyframes", 6)[2][0], 6.0);
}

TEST(Config, OverlayErrorsNameTheFileAndTheKey) {
  const Config base = Config::parse("link: {delay_s: 0.05, robust: true}\nteleop: {keys: [1, 2]}");
  const auto overlayError = [&](const std::string& text) {
    Config c = base;
    return errorOf([&] { c.overlay(Config::parse(text, "user.yaml")); });
  };
  std::string e = overlayError("link: {dealy_s: 1}");
  EXPECT_NE(e.find("user.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("link.dealy_s"), std::string::npos) << e;
  e = overlayError("link: {delay_s: fast}");
  EXPECT_NE(e.find("link.delay_s"), std::string::npos) << e;
  EXPECT_NE(e.find("number"), std::string::npos) << e;
  EXPECT_NE(overlayError("link: {robust: 3}").find("true or false"), std::string::npos);
  EXPECT_NE(overlayError("link: 4").find("section"), std::string::npos);
  EXPECT_NE(overlayError("teleop: {keys: 3}").find("list"), std::string::npos);
  EXPECT_NE(overlayError("link: {delay_s: .nan}").find("finite"), std::string::npos);
}

}  // namespace
}  // namespace fictel::config
