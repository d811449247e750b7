// Offscreen rendering: a frame of the standing robot is a real image, PNGs and MP4s are written
// whole (and only then).
#include "sarnwalk/sim/render.h"

#include <gtest/gtest.h>
#include <lodepng.h>

#include <filesystem>
#include <set>

#include "sarnwalk/common/error.h"
#include "sarnwalk/sim/joints.h"
#include "sarnwalk/sim/simulation.h"
#include "sim/sim_test_util.h"

namespace sarnwalk::sim {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("sarnwalk_render_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

class RenderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sim_ = new Simulation(test_util::RobotXml(), test_util::FlatWorld());
    renderer_ = new Renderer(sim_->model(), kWidth, kHeight, {.shadows = false});
  }
  static void TearDownTestSuite() {
    delete renderer_;
    delete sim_;
  }
  static constexpr int kWidth = 320, kHeight = 240;
  static Simulation* sim_;
  static Renderer* renderer_;
};
Simulation* RenderTest::sim_ = nullptr;
Renderer* RenderTest::renderer_ = nullptr;

TEST_F(RenderTest, FrameIsANonTrivialImage) {
  const auto& rgb = renderer_->Render(sim_->data(), sim_->rear_body_id(), kThreeQuarterView, "t=0");
  ASSERT_EQ(rgb.size(), size_t{kWidth} * kHeight * 3);
  std::set<int> colours;
  for (size_t i = 0; i < rgb.size(); i += 3)
    colours.insert(rgb[i] << 16 | rgb[i + 1] << 8 | rgb[i + 2]);
  EXPECT_GT(colours.size(), 100u);
  // the robot is in the middle of the view: the centre pixel differs from the top-left corner (sky)
  const size_t centre = (size_t{kHeight} / 2 * kWidth + kWidth / 2) * 3;
  EXPECT_NE(rgb[centre] + rgb[centre + 1] + rgb[centre + 2], rgb[0] + rgb[1] + rgb[2]);
  EXPECT_EQ(sim_->warning_count(), 0);
}

TEST_F(RenderTest, WritesAPng) {
  const fs::path dir = TempDir("png");
  const fs::path png = dir / "sub" / "frame.png";
  WritePng(png, renderer_->Render(sim_->data(), sim_->rear_body_id(), kSideView), kWidth, kHeight);
  ASSERT_TRUE(fs::exists(png));
  EXPECT_FALSE(fs::exists(png.string() + ".tmp"));
  std::vector<unsigned char> decoded;
  unsigned w = 0, h = 0;
  EXPECT_EQ(lodepng::decode(decoded, w, h, png.string(), LCT_RGB, 8), 0u);
  EXPECT_EQ(w, unsigned{kWidth});
  EXPECT_EQ(h, unsigned{kHeight});
  EXPECT_THROW(WritePng(dir / "bad.png", std::vector<std::uint8_t>(10), kWidth, kHeight),
               UserError);
  fs::remove_all(dir);
}

TEST_F(RenderTest, WritesAnMp4OnlyWhenFinished) {
  const fs::path dir = TempDir("mp4");
  const fs::path mp4 = dir / "walk.mp4";
  {
    VideoWriter video(mp4, kWidth, kHeight, 25);
    for (int i = 0; i < 10; ++i) {
      sim_->Step(StandingCommand());
      video.AddFrame(renderer_->Render(sim_->data(), sim_->rear_body_id(), kThreeQuarterView));
    }
    EXPECT_FALSE(fs::exists(mp4));  // still a temporary file
    video.Finish();
  }
  ASSERT_TRUE(fs::exists(mp4));
  EXPECT_GT(fs::file_size(mp4), 1000u);
  const fs::path abandoned = dir / "abandoned.mp4";
  {
    VideoWriter video(abandoned, kWidth, kHeight, 25);
    video.AddFrame(renderer_->Render(sim_->data(), sim_->rear_body_id(), kThreeQuarterView));
  }  // destroyed without Finish
  EXPECT_FALSE(fs::exists(abandoned));
  EXPECT_FALSE(fs::exists(abandoned.string() + ".tmp"));
  fs::remove_all(dir);
}

// the plots are drawn over the bottom band only, and what they draw follows the data.
TEST_F(RenderTest, PlotsDrawTheirDataInTheBottomBand) {
  const auto frame = [&](const std::vector<PlotPanel>& plots) {
    return renderer_->Render(sim_->data(), sim_->rear_body_id(), kThreeQuarterView, "", plots);
  };
  const auto line = [](bool rising) {
    PlotLine l{.name = rising ? "rising" : "falling"};
    for (int i = 0; i <= 100; ++i) {
      l.x.push_back(0.1f * i);
      l.y.push_back(rising ? 0.01f * i : 1.0f - 0.01f * i);
    }
    return std::vector<PlotPanel>{{.lines = {l}, .x_min = 0, .x_max = 10}};
  };
  const std::vector<std::uint8_t> scene = frame({}), rising = frame(line(true)),
                                  falling = frame(line(false));
  const size_t band_start = size_t{kWidth} * 3 * (kHeight - kHeight * 3 / 10);
  const auto band = [&](const std::vector<std::uint8_t>& rgb) {
    return std::vector<std::uint8_t>(rgb.begin() + band_start, rgb.end());
  };
  const auto above = [&](const std::vector<std::uint8_t>& rgb) {
    return std::vector<std::uint8_t>(rgb.begin(), rgb.begin() + band_start - size_t{kWidth} * 3);
  };
  EXPECT_EQ(above(rising), above(scene));  // the scene above the band is untouched
  EXPECT_NE(band(rising), band(scene));
  EXPECT_NE(band(rising), band(falling));
  EXPECT_EQ(frame({}), scene);  // without plots the band is the scene again
  PlotPanel crowded{.lines = std::vector<PlotLine>(kMaxPlotLines + 1)};
  EXPECT_THROW(frame({crowded}), UserError);
}

TEST(Renderer, RejectsAnImageLargerThanTheOffscreenBuffer) {
  Simulation sim(test_util::RobotXml(), test_util::FlatWorld());
  EXPECT_THROW(Renderer(sim.model(), 4000, 3000), UserError);
}

}  // namespace
}  // namespace sarnwalk::sim
