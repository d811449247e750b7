// `train` writes a JSON model file that `run --model` reads; `convert-model` turns a file of the
// earlier text format into one.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "cli/cli_test_util.h"

namespace sarnwalk {
namespace {

using testing::RunCli;

TEST(ModelFileCli, TrainWritesAJsonModelFileThatRunReads) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("sarnwalk_train_json_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  auto r = RunCli("train --forward-model adaptive-neuron --out " + dir.string() +
                  " --set gait_block=100 --set cycles=1 --set eval_ticks=10");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto file = dir / "forward_models.json";
  EXPECT_TRUE(std::filesystem::exists(file));
  EXPECT_NE(r.err.find("wrote " + file.string()), std::string::npos) << r.err;
  r = RunCli(
      "run flat --controller adaptive --forward-model adaptive-neuron --duration 0.2 --model " +
      file.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = RunCli("run flat --controller adaptive --forward-model sarn --duration 0.2 --model " +
             file.string());
  EXPECT_EQ(r.exit_code, 2);
  std::filesystem::remove_all(dir);
}

TEST(ModelFileCli, ConvertModelRewritesTheTextFormatAsJson) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("sarnwalk_convert_model_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string old =
      std::string(SARNWALK_SOURCE_DIR) + "/fuzz/corpus/legacy_model_file/sarn_units3.txt";
  const auto out = dir / "m.json";
  auto r = RunCli("convert-model " + old + " " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("wrote " + out.string() +
                       " (sarn forward models, converted from the text "
                       "format)"),
            std::string::npos)
      << r.err;
  // the converted file is the JSON seed of the fuzz corpus, byte for byte
  EXPECT_EQ(testing::Slurp(out), testing::Slurp(std::string(SARNWALK_SOURCE_DIR) +
                                                "/fuzz/corpus/model_file/sarn_units3.json"));
  // a JSON file is checked and written again unchanged
  r = RunCli("convert-model " + out.string() + " " + (dir / "again.json").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(testing::Slurp(dir / "again.json"), testing::Slurp(out));
  r = RunCli("convert-model " + std::string(SARNWALK_SOURCE_DIR) +
             "/fuzz/corpus/legacy_model_file/truncated.txt " + (dir / "t.json").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("truncated.txt: checksum line missing"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "t.json"));
  r = RunCli("convert-model " + old);
  EXPECT_EQ(r.exit_code, 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sarnwalk
