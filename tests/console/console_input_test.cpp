// The page's messages: each kind parsed, and every malformed one refused with its field named.
#include <random>
#include <string>

#include <gtest/gtest.h>

#include <fictel/console/console_input.h>

namespace fictel::console {
namespace {

TEST(ConsoleInput, ParsesEachKind) {
  ParsedInput p = parseConsoleInput(R"({"type":"drive","v":[1,-0.5,0],"w":[0,0,0.25]})");
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_EQ(p.input.kind, InputKind::kDrive);
  EXPECT_DOUBLE_EQ(p.input.v[1], -0.5);
  EXPECT_DOUBLE_EQ(p.input.w[2], 0.25);

  p = parseConsoleInput(R"({"type":"button","name":"clutch","down":true})");
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_EQ(p.input.button, ConsoleButton::kClutch);
  EXPECT_TRUE(p.input.on);

  p = parseConsoleInput(R"({"type":"switch","name":"postural_pd","on":false})");
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_EQ(p.input.which, ConsoleSwitch::kPosturalPd);
  EXPECT_FALSE(p.input.on);

  p = parseConsoleInput(R"({"type":"grasp","value":0.75})");
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_DOUBLE_EQ(p.input.value, 0.75);

  p = parseConsoleInput(R"({"type":"link","delay_s":0.25,"loss":0.1})");
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_EQ(p.input.kind, InputKind::kLink);
  EXPECT_DOUBLE_EQ(p.input.delay_s, 0.25);
  EXPECT_DOUBLE_EQ(p.input.value, 0.1);

  p = parseConsoleInput(R"({"type":"force","value":40})");
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_EQ(p.input.kind, InputKind::kForceTarget);
  EXPECT_DOUBLE_EQ(p.input.value, 40.0);

  p = parseConsoleInput(R"({"type":"arms","left":false,"right":true})");
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_EQ(p.input.kind, InputKind::kArms);
  EXPECT_EQ(p.input.arms, 2);
  p = parseConsoleInput(R"({"type":"arms","left":true,"right":true})");
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_EQ(p.input.arms, 3);
}

TEST(ConsoleInput, EverySwitchAndButtonNameParses) {
  for (const auto name : kSwitchNames) {
    const auto p =
        parseConsoleInput(R"({"type":"switch","name":")" + std::string(name) + R"(","on":true})");
    EXPECT_TRUE(p.ok) << name << ": " << p.error;
  }
  for (const auto name : kButtonNames) {
    const auto p =
        parseConsoleInput(R"({"type":"button","name":")" + std::string(name) + R"(","down":true})");
    EXPECT_TRUE(p.ok) << name << ": " << p.error;
  }
}

TEST(ConsoleInput, AMalformedMessageIsRefusedNamingItsField) {
  const struct {
    const char* text;
    const char* names;
  } cases[] = {
      {"", "not JSON"},
      {"{\"type\":", "not JSON"},
      {"[1,2]", "JSON object"},
      {"{}", "'type'"},
      {R"({"type":3})", "'type'"},
      {R"({"type":"teleport"})", "'type'"},
      {R"({"type":"drive","v":[1,0],"w":[0,0,0]})", "'v'"},
      {R"({"type":"drive","v":[1,0,0]})", "'w'"},
      {R"({"type":"drive","v":[1,"x",0],"w":[0,0,0]})", "'v[1]'"},
      {R"({"type":"drive","v":[1,0,2],"w":[0,0,0]})", "'v[2]'"},
      {R"({"type":"drive","v":[0,0,0],"w":[0,1e999,0]})", "not JSON"},  // out of a double's range
      {R"({"type":"button","name":"launch","down":true})", "'name'"},
      {R"({"type":"button","name":"stop"})", "'down'"},
      {R"({"type":"button","name":"stop","down":1})", "'down'"},
      {R"({"type":"switch","name":7,"on":true})", "'name'"},
      {R"({"type":"switch","name":"postural_pd","on":"yes"})", "'on'"},
      {R"({"type":"grasp","value":1.5})", "'value'"},
      {R"({"type":"grasp"})", "'value'"},
      {R"({"type":"arms","left":true})", "'right'"},
      {R"({"type":"arms","left":1,"right":true})", "'left'"},
      {R"({"type":"arms","left":false,"right":false})", "at least one arm"},
      {R"({"type":"force","value":-1})", "'value'"},
      {R"({"type":"force","value":1000})", "'value'"},
      {R"({"type":"link","loss":0.1})", "'delay_s'"},
      {R"({"type":"link","delay_s":0.2})", "'loss'"},
      {R"({"type":"link","delay_s":-1,"loss":0})", "'delay_s'"},
      {R"({"type":"link","delay_s":0.2,"loss":1.5})", "'loss'"},
  };
  for (const auto& c : cases) {
    const ParsedInput p = parseConsoleInput(c.text);
    EXPECT_FALSE(p.ok) << c.text;
    EXPECT_NE(p.error.find(c.names), std::string::npos) << c.text << " → " << p.error;
  }
}

TEST(ConsoleInput, RandomBytesNeverCrashAndAreEitherValidOrExplained) {
  std::mt19937 rng(7);
  const std::string seed = R"({"type":"drive","v":[0.5,0,0],"w":[0,0,0]})";
  for (int i = 0; i < 20000; ++i) {
    std::string text = seed;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      text[rng() % text.size()] = static_cast<char>(rng() % 256);
    }
    const ParsedInput p = parseConsoleInput(text);
    if (!p.ok) {
      EXPECT_FALSE(p.error.empty()) << text;
    } else {
      for (double x : p.input.v) EXPECT_TRUE(x >= -1.0 && x <= 1.0);
    }
  }
}

}  // namespace
}  // namespace fictel::console
