// The 1 kHz paths of the MA and of the ArmController touch no heap. Eigen's dynamic matrices (the
// QP workspace) allocate through std::malloc, not operator new, so this executable counts both:
// it replaces operator new/delete and interposes glibc's malloc family, and counts every call made
// while a guard is armed, on every code path (ok, speed/limit/torque active, rejected target,
// QP failure, not reset, MA on and off).
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>
#include <random>

#include <gtest/gtest.h>

#include <fictel/config/gains.h>
#include <fictel/replica/arm_controller.h>

#include "retarget_test_support.h"

namespace {
std::atomic<bool> g_armed{false};
std::atomic<long> g_heap_calls{0};
void noteHeapCall() {
  if (g_armed.load(std::memory_order_relaxed)) g_heap_calls.fetch_add(1);
}

class HeapGuard {
 public:
  HeapGuard() : start_(g_heap_calls.load()) { g_armed = true; }
  ~HeapGuard() { g_armed = false; }
  HeapGuard(const HeapGuard&) = delete;
  HeapGuard& operator=(const HeapGuard&) = delete;
  long calls() const { return g_heap_calls.load() - start_; }

 private:
  long start_;
};
}  // namespace

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t align, std::size_t size);
void __libc_free(void* p);

void* malloc(std::size_t size) {
  noteHeapCall();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  noteHeapCall();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  noteHeapCall();
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t align, std::size_t size) {
  noteHeapCall();
  return __libc_memalign(align, size);
}
int posix_memalign(void** out, std::size_t align, std::size_t size) {
  noteHeapCall();
  *out = __libc_memalign(align, size);
  return *out != nullptr ? 0 : 12;  // ENOMEM
}
void free(void* p) {
  __libc_free(p);
}
}

void* operator new(std::size_t size) {
  noteHeapCall();
  if (void* p = __libc_malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  return operator new(size);
}
void operator delete(void* p) noexcept {
  __libc_free(p);
}
void operator delete[](void* p) noexcept {
  __libc_free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  __libc_free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  __libc_free(p);
}

namespace fictel::replica {
namespace {

// The counter is live: an Eigen dynamic vector and a std::vector are both seen.
TEST(RetargetAllocation, TheCounterSeesEigenAndOperatorNew) {
  HeapGuard guard;
  Eigen::VectorXd v(100);
  v.setZero();
  std::vector<int> w(10);
  EXPECT_GE(guard.calls(), 2) << v.sum() << w.size();
}

TEST(RetargetAllocation, MotionAdaptationUpdateDoesNotAllocate) {
  test::CorruptibleModel model(test::pandaPath());
  MotionAdaptation ma;
  ma.configure(RetargetParams{}, model.limits(), model);
  std::mt19937 rng(1);
  const LoadParams heavy = test::payloadOf(8.0);
  long calls = 0;
  int limit = 0, speed = 0, torque = 0, failed = 0;
  {
    HeapGuard guard;
    ma.update(model, math::Pose{});  // not reset yet
    ASSERT_TRUE(ma.reset(model, robot::panda::kHome));
    JointVec near_limit = robot::panda::kHome;
    near_limit[0] = 2.8;
    for (int k = 0; k < 3000; ++k) {
      math::Pose target =
          test::randomNearbyPose(rng, ma.output().x_adapted, k % 300 < 150 ? 0.02 : 1.5, 0.5);
      if (k >= 2000) {  // joint 1 near its limit, target further round: the limit binds
        if (k == 2000) {
          ASSERT_TRUE(ma.reset(model, near_limit));
        }
        target = ma.output().x_adapted;
        target.p = Eigen::AngleAxisd(0.5, Vec3::UnitZ()) * target.p;
      }
      if (k % 97 == 0) target.p.x() = std::numeric_limits<double>::quiet_NaN();
      model.corrupt = k % 500 == 250;
      const RetargetOutput& out = ma.update(model, target, k % 2 ? &heavy : nullptr);
      limit += out.active.joint_limit != 0;
      speed += out.active.velocity != 0;
      torque += out.active.torque != 0;
      failed += out.status == RetargetStatus::qp_failed;
    }
    calls = guard.calls();
  }
  EXPECT_EQ(calls, 0);
  // Every path was taken.
  EXPECT_GT(limit, 0);
  EXPECT_GT(speed, 0);
  EXPECT_GT(torque, 0);
  EXPECT_GT(failed, 0);
}

TEST(RetargetAllocation, ArmControllerUpdateDoesNotAllocate) {
  const auto cfg = config::readInteraction(
      config::Config::loadFile(FICTEL_SOURCE_DIR "/configs/gains.yaml"), 1e-3);
  for (bool ma_on : {true, false}) {
    robot::MujocoArmModel ma_model(test::pandaPath()), ic_model(test::pandaPath());
    ArmController c(ma_model, ic_model);
    ArmControllerParams p;
    p.ic = cfg.params;
    p.ic.load.payload_mass = 2.0;
    p.ma_enabled = ma_on;
    c.configure(p);
    robot::ArmState s;
    s.q = robot::panda::kHome;
    ArmCommand cmd;
    ArmControllerOutput out;
    long calls = 0;
    {
      HeapGuard guard;
      ASSERT_TRUE(c.reset(s, cfg.initial_switches));
      cmd.x_d = c.startPose();
      cmd.x_d.p.z() -= 0.1;
      cmd.switches = cfg.initial_switches;
      for (int k = 0; k < 1000; ++k) {
        s.q[0] = 0.05 * std::sin(0.002 * k);
        s.qd[0] = 0.1 * std::cos(0.002 * k);
        cmd.switches.postural = (k / 200) % 2 == 0;
        c.update(s, cmd, out);
      }
      calls = guard.calls();
    }
    EXPECT_EQ(calls, 0) << "MA " << (ma_on ? "on" : "off");
  }
}

}  // namespace
}  // namespace fictel::replica
