// The MuJoCo sarnwalk runs on: named by --version, and a library that is not the headers' one
// refused at start-up with a message (not a crash).
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include <string>

#include "cli/cli_test_util.h"
#include "sarnwalk/sim/mujoco_version.h"

namespace sarnwalk {
namespace {

using testing::RunCli;

TEST(MujocoCli, VersionNamesSarnwalkAndTheMujocoItRunsOn) {
  const auto r = RunCli("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find(", MuJoCo " + sim::MujocoVersion() + ")"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(commit "), std::string::npos) << r.out;
  EXPECT_EQ(sim::MujocoVersion(), std::to_string(mjVERSION_HEADER / 1000000) + "." +
                                      std::to_string(mjVERSION_HEADER / 1000 % 1000) + "." +
                                      std::to_string(mjVERSION_HEADER % 1000));
}

TEST(MujocoCli, AnotherMujocoLibraryIsRefusedAtStartUp) {
  // LD_PRELOAD puts a library whose mj_version() is 3.0.0 in front of the real one
  const auto r = RunCli("--version", std::string("LD_PRELOAD=") + SARNWALK_FAKE_MUJOCO_VERSION);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("sarnwalk: MuJoCo library 3.0.0 loaded, but sarnwalk was compiled against "
                       "the " +
                       sim::MujocoVersion() + " headers"),
            std::string::npos)
      << r.err;
}

TEST(MujocoVersion, MismatchMessageNamesBothVersions) {
  EXPECT_EQ(sim::MujocoVersionMismatch(4000001, 4000001), "");
  const std::string m = sim::MujocoVersionMismatch(4000001, 3017000);
  EXPECT_NE(m.find("library 3.17.0 loaded"), std::string::npos) << m;
  EXPECT_NE(m.find("against the 4.0.1 headers"), std::string::npos) << m;
}

}  // namespace
}  // namespace sarnwalk
