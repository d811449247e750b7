// Fuzzes the sweep's record reader (experiment/sweep.h: ReusableRecord, the text of
// OUT/records/<id>.json read back by a rerun) and what a rerun does with a reused record: the
// experiment tables (TrialsCsv) and the CLI's list of trials that did not run to their end.
// ReusableRecord never throws: a record it cannot use means "run the trial again".
//
// Input: the record text. It is checked against fixed parameters and against its own "params" (if
// it has any), as it is and with its checksum repaired, so that the fuzzer reaches the reuse path
// without guessing a whole parameter set or a hash.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "fuzz/fuzz_util.h"
#include "sarnwalk/experiment/experiments.h"
#include "sarnwalk/experiment/sweep.h"

using namespace sarnwalk;

namespace {

void Use(const std::string& text, const nlohmann::json& params) {
  std::optional<nlohmann::json> summary;
  try {
    summary = experiment::ReusableRecord(text, params);
  } catch (const std::exception& e) {
    fuzz::Fail(std::string("ReusableRecord threw: ") + e.what());
  }
  if (!summary) return;
  experiment::ExperimentResult result;
  result.name = "behaviours";
  result.records.push_back({.id = "fuzz_1", .summary = *summary, .reused = true});
  try {
    (void)experiment::TrialsCsv(result);
    // as experiment_cmd.cc lists the trials that did not run to their end
    const auto& s = result.records[0].summary;
    if (s.value("status", "error") != "ok") (void)s.value("reason", "");
  } catch (const std::exception& e) {
    fuzz::Fail(std::string("a reused record breaks the experiment's tables: ") + e.what(), text);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  const std::string text(fuzz::Text(data, size));
  Use(text, nlohmann::json{{"course", "flat"}, {"seed", 1}});
  auto own = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (own.is_object() && own.contains("params")) {
    Use(text, own["params"]);
    // with its checksum repaired, so that the checks behind the checksum are reached too
    own["checksum"] = experiment::RecordChecksum(own);
    Use(own.dump(), own["params"]);
  }
  return 0;
}
