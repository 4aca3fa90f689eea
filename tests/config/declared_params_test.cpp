// Parameters declared once (math/param_table.h): the declarations and configs/gains.yaml list the
// same keys, and every declared bound is what loading enforces (naming the key and its unit).
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <fictel/config/declared_params.h>
#include <fictel/config/gains.h>
#include <fictel/config/param_loader.h>
#include <fictel/replica/arm_controller.h>
#include <fictel/replica/force_control.h>
#include <fictel/replica/squeeze_control.h>
#include <fictel/replica/tool_wrench_estimator.h>

#include "config_error_of.h"

namespace fictel::config {
namespace {

using test::errorOf;

Config gains() {
  return Config::loadFile(FICTEL_SOURCE_DIR "/configs/gains.yaml");
}

// Every declared number, with its full key, bounds, unit and length (1, 3 or 7).
struct Declared {
  std::string key;
  params::Info info;
  int size;
};
class Collector {
 public:
  explicit Collector(std::string_view prefix) : paths_(prefix) {}
  void enter(const char* key) { paths_.enter(key); }
  void leave() { paths_.leave(); }
  void operator()(const double&, const params::Info& i) { add(i, 1); }
  void operator()(const Vec3&, const params::Info& i) { add(i, 3); }
  void operator()(const JointVec&, const params::Info& i) { add(i, kArmDof); }
  void operator()(const bool&, const params::Info&) {}
  void operator()(const std::string&, const params::Info&) {}
  template <class E>
  void operator()(const params::Choice<E>&, const params::Info&) {}
  std::vector<Declared> numbers;

 private:
  void add(const params::Info& i, int size) { numbers.push_back({paths_.path(i.key), i, size}); }
  params::PathStack paths_;
};

std::vector<Declared> declaredNumbers() {
  const replica::ArmControllerParams arm;
  const replica::ToolWrenchParams wrench;
  const replica::ForceControlParams fc;
  const replica::SqueezeControlParams squeeze;
  Collector c(""), w("wrench_observer"), f("force_control"), q("squeeze_control");
  describeParams(arm, c);
  describeParams(wrench, w);
  describeParams(fc, f);
  describeParams(squeeze, q);
  std::vector<Declared> all = c.numbers;
  all.insert(all.end(), w.numbers.begin(), w.numbers.end());
  all.insert(all.end(), f.numbers.begin(), f.numbers.end());
  all.insert(all.end(), q.numbers.begin(), q.numbers.end());
  return all;
}

// A value the bounds refuse: just past the end that is not open-ended.
double outside(const params::Bounds& b) {
  if (!std::isinf(b.lo)) return b.lo_open ? b.lo : b.lo - 1.0;
  return b.hi_open ? b.hi : b.hi + 1.0;
}

std::string listOf(int size, int bad_index, double bad, double good) {
  if (size == 1) return std::to_string(bad);
  std::string s = "[";
  for (int i = 0; i < size; ++i) s += (i ? ", " : "") + std::to_string(i == bad_index ? bad : good);
  return s + "]";
}

TEST(DeclaredParams, TheDeclarationsAndGainsYamlListTheSameKeys) {
  const Config c = gains();
  std::set<std::string> declared;
  for (const params::TableRow& r : gainParameters(c)) {
    EXPECT_TRUE(declared.insert(r.key).second) << r.key << " declared twice";
  }
  std::set<std::string> in_file;
  for (const std::string& key : c.leafKeys()) {
    for (const char* section : {"interaction.", "motion_adaptation.", "wrench_observer.",
                                "force_control.", "bimanual.", "squeeze_control."}) {
      if (key.rfind(section, 0) == 0) in_file.insert(key);
    }
  }
  EXPECT_EQ(declared, in_file);
  EXPECT_GT(declared.size(), 50u);
}

TEST(DeclaredParams, EveryBoundIsEnforcedAtLoadNamingTheKeyAndTheUnit) {
  const std::vector<Declared> numbers = declaredNumbers();
  int bounded = 0;
  for (const Declared& d : numbers) {
    const params::Bounds& b = d.info.bounds;
    if (std::isinf(b.lo) && std::isinf(b.hi)) continue;  // any finite value
    ++bounded;
    Config c = gains();
    // A vector gets one bad entry among values inside the bounds.
    const double good = b.contains(1.0) ? 1.0 : 0.5;
    c.set(d.key, listOf(d.size, d.size - 1, outside(b), good));
    const std::string e = errorOf([&] { gainParameters(c); });
    const std::string shown = d.size == 1 ? d.key : d.key + "[" + std::to_string(d.size - 1) + "]";
    EXPECT_NE(e.find("'" + shown + "' must be " + b.describe()), std::string::npos)
        << d.key << " -> '" << e << "'";
    if (*d.info.unit) {
      EXPECT_NE(e.find(std::string("[") + d.info.unit + "]"), std::string::npos) << e;
    }
    // The replica's own reader refuses it too (for the sections it reads).
    if (d.key.rfind("interaction.", 0) == 0 || d.key.rfind("motion_adaptation.", 0) == 0) {
      EXPECT_NE(errorOf([&] { readArmController(c, 1e-3); }).find(shown), std::string::npos)
          << d.key;
    }
  }
  EXPECT_GT(bounded, 40);
}

TEST(DeclaredParams, AClosedBoundItselfLoads) {
  for (const Declared& d : declaredNumbers()) {
    const params::Bounds& b = d.info.bounds;
    if (std::isinf(b.lo) || b.lo_open) continue;
    Config c = gains();
    c.set(d.key, listOf(d.size, 0, b.lo, b.lo));
    EXPECT_EQ(errorOf([&] { gainParameters(c); }), "") << d.key << " = " << b.lo;
  }
}

}  // namespace
}  // namespace fictel::config
