#pragma once
// A sweep runs many independent trials, and never loses one:
//   - trials run on `jobs` threads; each trial is seeded by its parameters alone, so results do not
//     depend on the number of jobs or the order in which threads finish;
//   - each trial is resolved once (trial.h ResolveTrial) and writes its own record
//     <records>/<id>.json atomically (its summary, see trial.h SummaryJson, plus the id, its
//     labels, its parameters and a checksum);
//   - a failed trial (bad parameters, instability, fall) is recorded with its status and reason,
//     never re-raised; the other trials go on;
//   - one sweep at a time uses a records folder: it is locked (records/.lock) for the whole sweep,
//     a second sweep on it fails at once with a UserError, and temporary files a killed sweep
//     left there are removed; a sweep may be split into shards (shard.h) that run side by side in
//     one records folder, each with its own lock, each removing only its own trials' temporaries;
//   - the records of a finished sweep, all its shards together, are read back by CollectSweep
//     (for the tables), which runs nothing;
//   - a record that cannot be written is an error of the sweep, not of the trial: the records
//     folder is checked before the first trial, and a later write failure stops the workers and is
//     raised (UserError) in the calling thread;
//   - a rerun with the same records folder skips the trials whose record exists, ended with status
//     "ok" (an error or unstable trial is run again) and was made with the same parameters and the
//     same commit of sarnwalk (with uncommitted changes, "<commit>+dirty" does not tell edits
//     apart: use a new records folder then).
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sarnwalk/experiment/shard.h"
#include "sarnwalk/experiment/trial.h"

namespace sarnwalk::experiment {

struct SweepTrial {
  std::string id;                             // unique within the sweep, usable as a file name
  std::map<std::string, std::string> labels;  // e.g. course, forward_model, elasticity
  TrialParams params;
};

struct SweepRecord {
  std::string id;
  nlohmann::json summary;  // SummaryJson fields plus "id", "labels"; "status" "error" if it threw
  bool reused = false;     // taken from an existing record
};

// number of worker threads for `jobs` (0 = all cores).
int EffectiveJobs(int jobs);

// the summary of a finished trial from the text of its record (<records>/<id>.json), if the record
// was written for a trial with `params` (the record's "params"), whatever its status; nullopt if
// the text is not a record as RunSweep writes it (a JSON object whose "checksum" matches its text,
// with "status" a string, "success" a bool, "labels" an object of strings, and "reason" a string
// and "fell" a bool if present: what the experiment's tables read) or was written for other
// parameters. Never throws.
std::optional<nlohmann::json> MatchingRecord(std::string_view text, const nlohmann::json& params);

// MatchingRecord, if the record can be reused for a trial with `params`: it also ended with status
// "ok" (an error or unstable trial is run again). Never throws.
std::optional<nlohmann::json> ReusableRecord(std::string_view text, const nlohmann::json& params);

// the FNV-1a hash (hex) of a record's compact JSON text without its "checksum" field: each record
// carries it, and a record whose text no longer matches it (edited, damaged) is not reused.
std::string RecordChecksum(const nlohmann::json& record);

// the records folder of a sweep and the part of the sweep that runs in it.
struct SweepFolder {
  std::filesystem::path records;  // "" = no records (and no reuse)
  std::optional<Shard> shard;     // run only this shard's trials (shard.h); none = all of them
  SweepFolder() = default;
  // a folder without shards (implicit: a path is a records folder)
  SweepFolder(const std::filesystem::path& path) : records(path) {}  // NOLINT
  SweepFolder(const char* path) : records(path) {}                   // NOLINT
  SweepFolder(std::filesystem::path path, std::optional<Shard> part)
      : records(std::move(path)), shard(part) {}
};

// runs every trial (of folder.shard only, if set); folder.records may be empty (no records, no
// reuse). A record in folder.records is reused only if its trial ended with status "ok" and it was
// written for the same parameters: the trial parameters, the course's resolved parameters
// (defaults included), the FNV-1a hashes of the robot model text and of the forward models, and
// the sarnwalk commit. An edit of an uncommitted tree keeps the commit ("+dirty"): run with a fresh
// records folder then. `progress(done, total)` is called from worker threads (serialized), total
// being the number of trials run here. Returns the records of the trials run, in the order of
// `trials`.
std::vector<SweepRecord> RunSweep(const std::vector<SweepTrial>& trials,
                                  const std::string& robot_xml, int jobs, const SweepFolder& folder,
                                  const std::function<void(int, int)>& progress = {});

// what the records folder holds of a sweep: the record of every trial that has one written for
// its parameters (MatchingRecord: any status, so a trial that ended in an error counts as done),
// in the order of `trials`, and the ids of the trials without one.
struct CollectedSweep {
  std::vector<SweepRecord> records;  // all marked reused
  std::vector<std::string> missing;  // no record
  std::vector<std::string> foreign;  // a record made with other parameters, or damaged
  bool complete() const { return missing.empty() && foreign.empty(); }
};

// reads the records of `trials` from `records` (no lock taken: it only reads, and every record is
// written whole); runs no trial and writes nothing.
CollectedSweep CollectSweep(const std::vector<SweepTrial>& trials, const std::string& robot_xml,
                            const std::filesystem::path& records);

}  // namespace sarnwalk::experiment
