#pragma once
// Offscreen rendering of a simulation: an OSMesa (software GL) context, MuJoCo's offscreen
// framebuffer, a camera that tracks the robot's rear body, PNG snapshots (lodepng) and MP4 videos
// (raw RGB frames piped to ffmpeg, libx264). How and at what cost: docs/mujoco.md, "Headless
// rendering".
//
// - Renderer owns the GL context and the mjrContext (RAII); it is bound to one compiled model
//   (textures and heightfields are uploaded once). One renderer per process at a time: OSMesa makes
//   its context current on the calling thread, and the renderer must be used from that thread.
// - The image size must not exceed the model's offscreen buffer (<visual><global offwidth
//   offheight> in models/amos2.xml: 1280 x 720).
// - Frames are RGB24, rows top to bottom (MuJoCo reads bottom-up; Render flips them).
// - Live plots (PlotPanel) are MuJoCo's own 2D figures (mjvFigure, mjr_figure), drawn over the
//   scene in a band along the bottom of the image, one panel per PlotPanel, side by side.
// - Files are written whole or not at all: PNGs through a temporary file and rename; a video goes
//   to a temporary name that is renamed when ffmpeg exits cleanly and deleted otherwise.
#include <mujoco/mujoco.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace sarnwalk::sim {

struct CameraView {
  double distance = 0.9;     // m, camera to the tracked point
  double azimuth = 135.0;    // deg; 0 looks along +x (from behind), 90 from the robot's right side
  double elevation = -20.0;  // deg; negative looks down
  double lookat_z = 0.0;     // m, added to the tracked point's height
};

// a few standard views.
inline constexpr CameraView kThreeQuarterView{0.9, 135.0, -20.0, 0.0};  // front right, from above
inline constexpr CameraView kSideView{0.8, 90.0, -5.0, 0.0};            // from the right side
inline constexpr CameraView kFrontView{0.8, 180.0, -10.0, 0.0};         // head-on

struct RenderOptions {
  bool shadows = true;         // costs ~40 % per frame with llvmpipe
  bool show_rays = false;      // draw the rangefinder rays
  bool show_contacts = false;  // draw contact forces
  bool show_sites = false;     // draw sensor sites (group 3)
};

// one line of a plot: its legend name and its points (x[i], y[i]).
struct PlotLine {
  std::string name;
  std::vector<float> x, y;  // same length; of a longer line about 1000 points are drawn, evenly
};

// one plot panel: its lines share the axes. The y-axis is fitted to the lines' values (padded by
// a tenth of their span on each side; a constant line gets +-0.5 around its value).
struct PlotPanel {
  std::string title;            // above the panel ("" = none)
  std::string x_label;          // below the x-axis ("" = none)
  std::vector<PlotLine> lines;  // at most kMaxPlotLines, coloured in order (kPlotColours)
  float x_min = 0, x_max = 0;   // x-axis range; x_min >= x_max: fitted to the lines
};

inline constexpr int kMaxPlotLines = 6;
inline constexpr float kPlotColours[kMaxPlotLines][3] = {{1.0f, 0.35f, 0.25f}, {0.3f, 0.75f, 1.0f},
                                                         {1.0f, 0.85f, 0.2f},  {0.4f, 0.95f, 0.4f},
                                                         {1.0f, 0.45f, 1.0f},  {1.0f, 1.0f, 1.0f}};
// the plot band's height, as a fraction of the image height.
inline constexpr double kPlotBandFraction = 0.3;

class Renderer {
 public:
  // creates the GL context and MuJoCo's render context for `model`, with images of width x height
  // pixels; throws UserError if OSMesa or the offscreen buffer is unavailable or too small.
  Renderer(const mjModel* model, int width, int height, const RenderOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // renders `data` (of the model given at construction) from `view`, tracking body `track_body`;
  // returns width x height x 3 bytes, rows top to bottom. `overlay` is drawn top left if not empty;
  // `plots` over the bottom kPlotBandFraction of the image, side by side in equal widths (throws
  // UserError for a panel with more than kMaxPlotLines lines or lines of unequal x and y lengths).
  const std::vector<std::uint8_t>& Render(const mjData* data, int track_body,
                                          const CameraView& view, const std::string& overlay = "",
                                          const std::vector<PlotPanel>& plots = {});

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_;
};

// writes an RGB24 image (rows top to bottom) as PNG, atomically; throws UserError on failure.
void WritePng(const std::filesystem::path& path, const std::vector<std::uint8_t>& rgb, int width,
              int height);

// an MP4 being written by an ffmpeg child process.
class VideoWriter {
 public:
  // starts ffmpeg writing to a temporary file next to `path`; throws UserError if it cannot start.
  VideoWriter(const std::filesystem::path& path, int width, int height, double fps);
  // an unfinished video is abandoned: ffmpeg is stopped and the temporary file deleted.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // appends one RGB24 frame (width x height x 3, rows top to bottom); throws UserError on failure.
  void AddFrame(const std::vector<std::uint8_t>& rgb);
  // closes the stream, waits for ffmpeg and renames the file into place; throws UserError if
  // ffmpeg failed (the temporary file is then deleted).
  void Finish();
  int frames() const { return frames_; }

 private:
  void Abandon();

  std::filesystem::path path_, temp_path_;
  int width_, height_;
  int pipe_fd_ = -1;  // write end of ffmpeg's stdin
  int pid_ = -1;      // ffmpeg's process id
  int frames_ = 0;
};

}  // namespace sarnwalk::sim
