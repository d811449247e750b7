#pragma once
// The MuJoCo sarnwalk runs on, and the check that it is the one it was compiled against.
//
// sarnwalk is compiled against the headers of MuJoCo's official package (cmake/mujoco.cmake) and
// loads that package's libmujoco.so.<version> at run time. MuJoCo's structs change between
// releases, so a library other than the headers' (another libmujoco found first on
// LD_LIBRARY_PATH, a package upgraded after the build) would read and write memory wrongly: it is
// refused with a message before any model is made. Versions are MuJoCo's integers,
// major * 1000000 + minor * 1000 + patch (mjVERSION_HEADER, mj_version()).
#include <string>

namespace sarnwalk::sim {

// "4.0.1": the version of the MuJoCo library loaded at run time.
std::string MujocoVersion();

// "" if `header` == `library`, else a message naming both versions and what to do.
std::string MujocoVersionMismatch(int header, int library);

// throws UserError with MujocoVersionMismatch(mjVERSION_HEADER, mj_version()) if they differ.
void RequireMatchingMujoco();

}  // namespace sarnwalk::sim
