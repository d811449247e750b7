#pragma once
// Where a result comes from, written into every output (the run and training summaries, each
// experiment record, conditions.json): {"sarnwalk": version, "commit": the git commit built
// ("+dirty" with uncommitted changes), "mujoco": the MuJoCo library's version}. With the effective
// parameters that each output carries beside it, a result can be traced to the code and the
// settings that made it.
#include <nlohmann/json.hpp>

namespace sarnwalk::experiment {

nlohmann::json Provenance();

}  // namespace sarnwalk::experiment
