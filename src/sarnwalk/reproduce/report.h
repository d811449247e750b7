#pragma once
// The reproduction report (`sarnwalk reproduce`): each of the paper's figures is remade from its
// own experiment, as data, a plot, a number and a verdict beside the paper's statement.
//
//   - A figure (FigureEntry, one list looked up by id) runs its experiment through a
//     FigureContext, writes its data into <out>/<id>/ and returns its panels.
//   - A panel is one claim: the paper's statement with its number, what was measured, every
//     number, a verdict (reproduced / partly / not reproduced) with its reason, the images and
//     videos that show it (drawn by tools/report/plots.py from the data) and the command that
//     remakes it.
//   - <out>/report.json holds every panel (format "sarnwalk-report/1", docs/report.md); it has
//     no wall-clock time in it, so the same code gives the same file, bit for bit, for any number
//     of jobs. Timings go to <out>/timing.json, progress to standard error and <out>/reproduce.log.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "sarnwalk/experiment/training.h"
#include "sarnwalk/forward_model/forward_model.h"

namespace sarnwalk::reproduce {

enum class Verdict { kReproduced, kPartly, kNotReproduced };
std::string_view VerdictName(Verdict v);

struct PanelTable {
  std::string caption;
  std::vector<std::string> columns;
  std::vector<std::vector<nlohmann::json>> rows;
};

struct Panel {
  std::string id;  // unique in the report, e.g. "fig7-timing"
  std::string title;
  std::string paper;     // the paper's statement, with its number
  std::string measured;  // what was measured, in words and numbers
  nlohmann::json numbers = nlohmann::json::object();
  Verdict verdict = Verdict::kNotReproduced;
  std::string reason;                       // why this verdict
  std::vector<std::string> images, videos;  // relative to the report folder
  std::vector<PanelTable> tables;
  std::string command;  // set by the report: the command that remakes the panel's figure
};

nlohmann::json PanelJson(const Panel& panel);

struct ReproduceParams {
  bool quick = false;             // fewer trials and seeds, no videos: a check in under 3 minutes
  int jobs = 0;                   // worker threads of the sweeps, 0 = all cores
  std::vector<std::string> only;  // figure ids to run; empty = all
};

// what a figure's experiment works with: the report folder, the mode, and the shared training
// (the paper's flat-ground training walk and the forward models trained on it, made once on first
// use and reused by every figure).
class FigureContext {
 public:
  FigureContext(std::filesystem::path out, const ReproduceParams& params, std::string robot_xml,
                std::function<void(const std::string&)> log);

  // <out>/<figure>, created.
  std::filesystem::path Dir(std::string_view figure) const;
  const std::filesystem::path& out() const { return out_; }
  bool quick() const { return params_.quick; }
  int jobs() const { return params_.jobs; }
  const std::string& robot_xml() const { return robot_xml_; }
  void Log(const std::string& line) const { log_(line); }

  // the training protocol's parameters (training.h defaults) and its recorded walk.
  const experiment::TrainingParams& training_params() const { return training_params_; }
  const experiment::WalkRecord& Walk();
  // the training of a forward-model kind on Walk() (training.h LearnFromWalk); throws UserError
  // if it failed. The same models as `sarnwalk train --forward-model KIND`.
  const experiment::TrainingResult& Training(const std::string& kind);
  // the trained models of a kind, shared with the trials.
  std::shared_ptr<const forward_model::LegModels> Models(const std::string& kind);

 private:
  std::filesystem::path out_;
  ReproduceParams params_;
  std::string robot_xml_;
  std::function<void(const std::string&)> log_;
  experiment::TrainingParams training_params_;
  std::unique_ptr<experiment::WalkRecord> walk_;
  std::vector<std::pair<std::string, std::unique_ptr<experiment::TrainingResult>>> trainings_;
  std::vector<std::pair<std::string, std::shared_ptr<const forward_model::LegModels>>> models_;
};

struct FigureEntry {
  std::string_view name;   // the figure's id: "fig3", ...
  std::string_view title;  // "Fig. 3: reservoir size, scaling, IP and time constants"
  std::vector<Panel> (*run)(FigureContext& context);
};

// the figures in the report's order.
const std::vector<FigureEntry>& FigureRegistry();
std::string FigureIds();
// throws UserError naming the id and listing the valid ones.
const FigureEntry& FindFigure(std::string_view id);

// checks params (jobs range, every id of `only` known); throws UserError.
void ValidateReproduce(const ReproduceParams& params);

// the command that remakes a figure in this mode: "sarnwalk reproduce --only ID [--quick]".
std::string FigureCommand(std::string_view id, const ReproduceParams& params);

struct ReproduceResult {
  nlohmann::json report;  // what report.json holds
  nlohmann::json timing;  // wall-clock seconds per figure (not reproducible)
};

// runs the chosen figures and writes <out>/report.json and <out>/timing.json; the figure
// producers write their own data files. Throws UserError for bad params (before anything runs).
ReproduceResult RunReproduce(const std::filesystem::path& out, const ReproduceParams& params,
                             const std::string& robot_xml,
                             const std::function<void(const std::string&)>& log);

}  // namespace sarnwalk::reproduce
