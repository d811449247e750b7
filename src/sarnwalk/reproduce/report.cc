#include "sarnwalk/reproduce/report.h"

#include <chrono>

#include "sarnwalk/common/error.h"
#include "sarnwalk/common/json_text.h"
#include "sarnwalk/common/names.h"
#include "sarnwalk/experiment/provenance.h"
#include "sarnwalk/experiment/sweep.h"
#include "sarnwalk/io/files.h"

namespace sarnwalk::reproduce {

std::string_view VerdictName(Verdict v) {
  switch (v) {
    case Verdict::kReproduced:
      return "reproduced";
    case Verdict::kPartly:
      return "partly";
    case Verdict::kNotReproduced:
      break;
  }
  return "not reproduced";
}

nlohmann::json PanelJson(const Panel& p) {
  nlohmann::json tables = nlohmann::json::array();
  for (const auto& t : p.tables) {
    tables.push_back({{"caption", t.caption}, {"columns", t.columns}, {"rows", t.rows}});
  }
  return {{"id", p.id},           {"title", p.title},
          {"paper", p.paper},     {"measured", p.measured},
          {"numbers", p.numbers}, {"verdict", VerdictName(p.verdict)},
          {"reason", p.reason},   {"images", p.images},
          {"videos", p.videos},   {"tables", tables},
          {"command", p.command}};
}

FigureContext::FigureContext(std::filesystem::path out, const ReproduceParams& params,
                             std::string robot_xml, std::function<void(const std::string&)> log)
    : out_(std::move(out)),
      params_(params),
      robot_xml_(std::move(robot_xml)),
      log_(std::move(log)) {}

std::filesystem::path FigureContext::Dir(std::string_view figure) const {
  const auto dir = out_ / figure;
  std::filesystem::create_directories(dir);
  return dir;
}

const experiment::WalkRecord& FigureContext::Walk() {
  if (!walk_) {
    Log("training walk on flat ground (wave, tetrapod, caterpillar; " +
        std::to_string(3 * training_params_.gait_block * training_params_.cycles) + " ticks)");
    walk_ = std::make_unique<experiment::WalkRecord>(
        experiment::RecordTrainingWalk(training_params_, robot_xml_));
    if (walk_->status != "ok") throw UserError("the training walk failed: " + walk_->reason);
  }
  return *walk_;
}

const experiment::TrainingResult& FigureContext::Training(const std::string& kind) {
  for (const auto& [k, t] : trainings_) {
    if (k == kind) return *t;
  }
  const experiment::WalkRecord& walk = Walk();
  Log("training the " + kind + " forward models on the recorded walk");
  experiment::TrainingParams p = training_params_;
  p.forward_model = kind;
  auto result = std::make_unique<experiment::TrainingResult>(experiment::LearnFromWalk(p, walk));
  if (result->status != "ok") {
    throw UserError("training the " + kind + " forward models failed: " + result->reason);
  }
  trainings_.emplace_back(kind, std::move(result));
  return *trainings_.back().second;
}

std::shared_ptr<const forward_model::LegModels> FigureContext::Models(const std::string& kind) {
  for (const auto& [k, m] : models_) {
    if (k == kind) return m;
  }
  const experiment::TrainingResult& t = Training(kind);
  auto models = std::make_shared<forward_model::LegModels>();
  for (int l = 0; l < kNumLegs; ++l) (*models)[l] = t.models[l]->Clone();
  models_.emplace_back(kind, models);
  return models;
}

std::string FigureIds() { return JoinNames(FigureRegistry()); }

const FigureEntry& FindFigure(std::string_view id) {
  return FindByName(FigureRegistry(), id, "figure");
}

void ValidateReproduce(const ReproduceParams& params) {
  if (params.jobs < 0 || params.jobs > 1024) {
    throw UserError("jobs must be in [0, 1024] (0 = all cores), got " +
                    std::to_string(params.jobs));
  }
  for (const auto& id : params.only) FindFigure(id);
}

std::string FigureCommand(std::string_view id, const ReproduceParams& params) {
  return "sarnwalk reproduce --only " + std::string(id) + (params.quick ? " --quick" : "");
}

namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

bool Chosen(const ReproduceParams& params, std::string_view id) {
  if (params.only.empty()) return true;
  for (const auto& o : params.only) {
    if (o == id) return true;
  }
  return false;
}

}  // namespace

ReproduceResult RunReproduce(const std::filesystem::path& out, const ReproduceParams& params,
                             const std::string& robot_xml,
                             const std::function<void(const std::string&)>& log) {
  ValidateReproduce(params);
  io::RequireCreatableDirectory(out);
  std::filesystem::create_directories(out);
  FigureContext context(out, params, robot_xml, log);
  ReproduceResult result;
  nlohmann::json figures = nlohmann::json::array();
  const auto t0 = std::chrono::steady_clock::now();
  int chosen = 0, done = 0;
  for (const auto& f : FigureRegistry()) chosen += Chosen(params, f.name) ? 1 : 0;
  for (const auto& f : FigureRegistry()) {
    if (!Chosen(params, f.name)) continue;
    log("[" + std::to_string(++done) + "/" + std::to_string(chosen) + "] " + std::string(f.title));
    const auto t = std::chrono::steady_clock::now();
    nlohmann::json panels = nlohmann::json::array();
    for (Panel& p : f.run(context)) {
      p.command = FigureCommand(f.name, params);
      panels.push_back(PanelJson(p));
    }
    figures.push_back({{"id", f.name}, {"title", f.title}, {"panels", panels}});
    result.timing[std::string(f.name)] = Seconds(t);
    log("    done in " + FormatNumber(std::round(Seconds(t) * 10) / 10) + " s");
  }
  result.timing["total"] = Seconds(t0);
  result.timing["jobs"] = experiment::EffectiveJobs(params.jobs);
  std::string command = "sarnwalk reproduce";
  if (params.quick) command += " --quick";
  if (!params.only.empty()) command += " --only " + JoinNames(params.only);
  const nlohmann::json provenance = experiment::Provenance();
  result.report = {{"format", "sarnwalk-report/1"},
                   {"title", "sarnwalk: reproduction of Dasgupta et al. 2015"},
                   {"mode", params.quick ? "quick" : "full"},
                   {"command", command},
                   {"provenance",
                    {{"sarnwalk", provenance.value("commit", "")},
                     {"version", provenance.value("sarnwalk", "")},
                     {"mujoco", provenance.value("mujoco", "")}}},
                   {"figures", figures}};
  io::WriteFileAtomic(out / "report.json", PrettyJson(result.report));
  io::WriteFileAtomic(out / "timing.json", PrettyJson(result.timing));
  return result;
}

}  // namespace sarnwalk::reproduce
