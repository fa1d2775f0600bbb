// MuJoCo's fatal errors inside a step end that step, not the process (sim/world/mujoco_guard.h):
// a stack cut below what contacts need overflows exactly when the contacts come.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include "sim/world/mujoco_guard.h"

namespace mocaman {
namespace {

// Twenty spheres dropped onto a plane: no contact for the first steps, many on landing.
constexpr const char* kXml = R"(<mujoco>
  <option timestep="0.002"/>
  <worldbody>
    <geom type="plane" size="5 5 0.1"/>
    <replicate/>
  </worldbody>
</mujoco>)";

std::string spheresXml() {
  std::string bodies;
  for (int i = 0; i < 20; ++i)
    bodies += "<body pos=\"" + std::to_string(0.3 * (i % 5)) + " " + std::to_string(0.3 * (i / 5)) +
              " 0.2\"><freejoint/><geom type=\"sphere\" size=\"0.1\"/></body>";
  std::string xml = kXml;
  xml.replace(xml.find("<replicate/>"), 12, bodies);
  return xml;
}

void onError(const char* msg) {
  jumpToGuard(msg);
  std::abort();  // an error outside a guarded step: this test has none
}

struct Model {
  mjModel* m = nullptr;
  Model() {
    mjVFS vfs;
    mj_defaultVFS(&vfs);
    const std::string xml = spheresXml();
    mj_makeEmptyFileVFS(&vfs, "spheres.xml", static_cast<int>(xml.size()));
    std::memcpy(vfs.filedata[0], xml.data(), xml.size());
    char err[256] = "";
    m = mj_loadXML("spheres.xml", &vfs, err, sizeof err);
    mj_deleteVFS(&vfs);
  }
  ~Model() { mj_deleteModel(m); }
};

// Steps until the first error (or n steps); the step index of the error, -1 for none.
long stepsUntilError(const mjModel* m, mjData* d, long n, std::string& error) {
  for (long k = 0; k < n; ++k)
    if (!guardedStep(m, d, error)) return k;
  return -1;
}

class MujocoGuard : public ::testing::Test {
 protected:
  void SetUp() override {
    previous_ = mju_user_error;
    mju_user_error = onError;
    ASSERT_NE(model_.m, nullptr);
  }
  void TearDown() override { mju_user_error = previous_; }
  // A data whose stack holds the free fall but not the landing's contacts.
  mjData* smallData() {
    const int full = model_.m->nstack;
    model_.m->nstack = 2000;
    mjData* d = mj_makeData(model_.m);
    model_.m->nstack = full;
    return d;
  }
  Model model_;
  void (*previous_)(const char*) = nullptr;
};

TEST_F(MujocoGuard, AStackOverflowOnLandingEndsTheStepNotTheProcess) {
  mjData* d = smallData();
  std::string error;
  const long k = stepsUntilError(model_.m, d, 500, error);
  EXPECT_GT(k, 10) << "the free fall itself overflowed: the stack is too small for this test";
  EXPECT_NE(k, -1) << "the landing did not overflow the stack";
  EXPECT_NE(error.find("Stack overflow"), std::string::npos) << error;
  EXPECT_EQ(d->pstack, 0);
  jumpToGuard("after the step");  // no step is under way now: it returns (or this test dies)
  // The state is readable (the spheres near the floor, everything finite).
  for (int i = 0; i < model_.m->nq; ++i) EXPECT_TRUE(std::isfinite(d->qpos[i]));
  mj_deleteData(d);
  // A data with the model's own stack steps the same scene through the landing.
  mjData* full = mj_makeData(model_.m);
  EXPECT_EQ(stepsUntilError(model_.m, full, 500, error), -1);
  mj_deleteData(full);
}

TEST_F(MujocoGuard, AnErrorBelongsToTheThreadThatRaisedIt) {
  mjData* small = smallData();
  mjData* full = mj_makeData(model_.m);
  std::string e_small, e_full;
  long k_small = 0, k_full = 0;
  std::thread a([&] { k_small = stepsUntilError(model_.m, small, 500, e_small); });
  std::thread b([&] { k_full = stepsUntilError(model_.m, full, 500, e_full); });
  a.join();
  b.join();
  EXPECT_NE(k_small, -1);
  EXPECT_EQ(k_full, -1) << e_full;
  EXPECT_TRUE(e_full.empty());
  mj_deleteData(small);
  mj_deleteData(full);
}

}  // namespace
}  // namespace mocaman
