// A shared library for LD_PRELOAD whose mj_version() says MuJoCo 3.0.0: it stands in for a
// libmujoco other than the one sarnwalk was compiled against (mujoco_cli_test.cc).
extern "C" int mj_version() { return 3000000; }
extern "C" const char* mj_versionString() { return "3.0.0"; }
