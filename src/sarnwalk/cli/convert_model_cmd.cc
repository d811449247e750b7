// `sarnwalk convert-model OLD NEW`: rewrites a forward-model file of the earlier text format as a
// JSON model file (forward_model/model_file.h); a JSON model file is checked and written again.
#include <iostream>

#include "sarnwalk/cli/commands.h"
#include "sarnwalk/forward_model/legacy_model_file.h"
#include "sarnwalk/forward_model/model_file.h"
#include "sarnwalk/io/files.h"

namespace sarnwalk::cli {
namespace {

struct ConvertArgs {
  std::string from, to;
};

void Convert(const ConvertArgs& args) {
  const std::string text = io::ReadFile(args.from);
  const bool legacy = forward_model::IsLegacyModelFile(text);
  const forward_model::LegModels models =
      legacy ? forward_model::ParseLegacyModelFile(text, args.from)
             : forward_model::DeserializeLegModels(text, args.from);
  io::WriteFileAtomic(args.to, forward_model::SerializeLegModels(models));
  std::cerr << "wrote " << args.to << " (" << models[0]->name() << " forward models"
            << (legacy ? ", converted from the text format" : "") << ")\n";
}

}  // namespace

void AddConvertModelCommand(CLI::App& app, Context&) {
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* sub =
      app.add_subcommand("convert-model",
                         "rewrite a forward-model file of the earlier text format (first line "
                         "'sarnwalk-forward-models 1') as a JSON model file");
  sub->add_option("OLD", args->from, "the model file to read")->required();
  sub->add_option("NEW", args->to, "the JSON model file to write")->required();
  sub->callback([args] { Convert(*args); });
}

}  // namespace sarnwalk::cli
