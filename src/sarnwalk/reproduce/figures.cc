#include "sarnwalk/reproduce/figures.h"

#include <cstdarg>
#include <cstdio>

namespace sarnwalk::reproduce {

const std::vector<FigureEntry>& FigureRegistry() {
  static const std::vector<FigureEntry> kFigures = {
      {"fig3", "Fig. 3: reservoir scaling and size, intrinsic plasticity, time constants",
       ReservoirFigure},
      {"fig4", "Fig. 4: readout weights during online learning", WeightsFigure},
      {"fig5", "Fig. 5: signal transformation, noise and missing input", PredictionFigure},
      {"fig6", "Fig. 6: rough terrain", RoughFigure},
      {"fig7", "Fig. 7: crossing a 15 cm and an 11 cm gap", GapFigure},
      {"fig8", "Fig. 8: climbing a 15 cm obstacle and stairs", ClimbFigure},
      {"fig9", "Fig. 9: uneven terrain of three elasticities, SARN against the adaptive neuron",
       ElasticFigure},
      {"gap-width", "The widest gap: single gaps of 0.10-0.30 m", GapWidthFigure},
      {"behaviours", "Behaviours: every course with and without forward models", BehavioursFigure},
      {"generalization", "Generalization: every course family over its parameter",
       GeneralizationFigure},
  };
  return kFigures;
}

Verdict FromChecks(int held, int of) {
  return held == of ? Verdict::kReproduced : held > 0 ? Verdict::kPartly : Verdict::kNotReproduced;
}

std::string Holds(bool held) { return held ? "holds" : "fails"; }

std::string Format(const char* format, ...) {
  char buf[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  return buf;
}

std::string WriteTable(const FigureContext& context, std::string_view figure,
                       const std::string& name, const io::Table& table) {
  io::WriteFileAtomic(context.Dir(figure) / name, table.ToCsv());
  return std::string(figure) + "/" + name;
}

}  // namespace sarnwalk::reproduce
