#pragma once
// The figures of the report (report.h FigureRegistry), one producer each, and what they share.
// Each producer runs its experiment, writes its data into context.Dir(id) and returns its panels;
// the plots of its images are drawn by tools/report/plots.py from those data files (one drawing
// function per figure there, keyed by the same id).
//
//   fig3        reservoir scaling g and size N (prediction MSE on the training walk, several
//               reservoir seeds), the IP-adapted firing distribution, the adapted time constants
//   fig4        the readout weights of the right front leg over the training walk
//   fig5        prediction against contact per gait; the lag of the contact; noise and missing
//               input
//   fig6        the rough course: contact against prediction, errors, accumulators, frames
//   fig7        the two gaps: accumulated error, backbone and front-leg joints, frames, timing
//   fig8        the 0.15 m obstacle and the stairs: backbone and range signals, frames
//   fig9        the elasticity comparison (experiment elastic-terrain)
//   gap-width   the widest single gap each forward model crosses (experiment gap-width)
//   behaviours  every course with and without forward models (experiment behaviours)
//   generalization  every course family over its parameter (experiment generalization)
#include <string>
#include <vector>

#include "sarnwalk/io/files.h"
#include "sarnwalk/reproduce/report.h"

namespace sarnwalk::reproduce {

std::vector<Panel> ReservoirFigure(FigureContext& context);       // fig3
std::vector<Panel> WeightsFigure(FigureContext& context);         // fig4
std::vector<Panel> PredictionFigure(FigureContext& context);      // fig5
std::vector<Panel> RoughFigure(FigureContext& context);           // fig6
std::vector<Panel> GapFigure(FigureContext& context);             // fig7
std::vector<Panel> ClimbFigure(FigureContext& context);           // fig8
std::vector<Panel> ElasticFigure(FigureContext& context);         // fig9
std::vector<Panel> GapWidthFigure(FigureContext& context);        // gap-width
std::vector<Panel> BehavioursFigure(FigureContext& context);      // behaviours
std::vector<Panel> GeneralizationFigure(FigureContext& context);  // generalization
// the control condition (no forward models) on a single deep gap of the paper's 0.15 m and of
// `wide` m, seed 1: side-view frames as each pair of legs passes the gap, and how many feet stay on
// the ground while it does (part of gap-width).
Panel GapControlWalks(FigureContext& context, double wide);

// the verdict of `held` criteria out of `of`: all reproduced, some partly, none not reproduced.
Verdict FromChecks(int held, int of);
// "holds" or "fails", for the criteria in a panel's reason.
std::string Holds(bool held);

// printf-style text (for the measured texts).
std::string Format(const char* format, ...) __attribute__((format(printf, 1, 2)));

// writes `table` as CSV to <dir>/<name> and returns "<figure>/<name>" (relative to the report).
std::string WriteTable(const FigureContext& context, std::string_view figure,
                       const std::string& name, const io::Table& table);

}  // namespace sarnwalk::reproduce
