// Fuzzes the TOML config loader (io/config.h: LoadToml, as `--config FILE`) on the field lists of
// the trial parameters (experiment::TrialParams, what `run --config` loads, at the top level) and of
// the locomotion network (neural::LocomotionParams, `cpg --config`, in [locomotion]). Properties checked beyond
// "UserError or nothing": a config that loads is in range, and its `--show-config` text (ToToml)
// loads back to exactly the same values.
#include <string>

#include "fuzz/fuzz_util.h"
#include "sarnwalk/common/params.h"
#include "sarnwalk/experiment/trial.h"
#include "sarnwalk/io/config.h"
#include "sarnwalk/neural/locomotion_network.h"

using namespace sarnwalk;

namespace {

struct FuzzConfig {
  experiment::TrialParams trial;
  neural::LocomotionParams locomotion;

  template <class V>
  void Visit(V& v) {
    trial.Visit(v);
    v.Section("locomotion", locomotion);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  const std::string_view text = fuzz::Text(data, size);
  FuzzConfig params;
  const auto fields = Flatten(params);
  if (!fuzz::Accepts([&] {
        io::LoadToml(text, "fuzz.toml", fields);
        CheckFields(fields);
      })) {
    return 0;
  }
  const std::string shown = io::ToToml(fields);
  FuzzConfig again;
  const auto again_fields = Flatten(again);
  try {
    io::LoadToml(shown, "shown.toml", again_fields);
    CheckFields(again_fields);
  } catch (const UserError& e) {
    fuzz::Fail(std::string("the --show-config text of an accepted config does not load: ") + e.what(),
               shown);
  }
  if (io::ToJson(fields) != io::ToJson(again_fields)) {
    fuzz::Fail("the --show-config text loads to other values: " + io::ToJson(fields).dump() +
                   " vs " + io::ToJson(again_fields).dump(),
               shown);
  }
  return 0;
}
