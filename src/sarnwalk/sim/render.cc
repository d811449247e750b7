#include "sarnwalk/sim/render.h"

#include <GL/osmesa.h>
#include <fcntl.h>
#include <lodepng.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <mutex>
#include <tuple>
#include <utility>

#include "sarnwalk/common/error.h"
#include "sarnwalk/io/files.h"

namespace sarnwalk::sim {
namespace {

// OSMesa context with its (unused) default framebuffer; MuJoCo renders into its own FBO.
class GlContext {
 public:
  GlContext(int width, int height) : buffer_(static_cast<size_t>(width) * height * 4) {
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (context_ == nullptr) throw UserError("rendering: OSMesaCreateContextExt failed");
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
      OSMesaDestroyContext(context_);
      throw UserError("rendering: OSMesaMakeCurrent failed");
    }
  }
  ~GlContext() { OSMesaDestroyContext(context_); }
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

 private:
  std::vector<unsigned char> buffer_;
  OSMesaContext context_ = nullptr;
};

constexpr int kMaxFigurePoints = mjMAXLINEPNT - 1;

// `text` into a fixed-size field of mjvFigure, cut to fit.
template <size_t N>
void CopyText(char (&field)[N], const std::string& text) {
  std::snprintf(field, N, "%s", text.c_str());
}

// the y-axis range of `panel` and its number of grid lines. The range: the values' range, padded
// (render.h, PlotPanel), then widened to whole multiples of the power of ten below its span, until
// stable: mjr_figure widens a range so itself (seen with MuJoCo 4.0.1), and a range it leaves
// alone keeps the grid lines on round values. The grid: 3 to 6 lines on a 1-2-2.5-5 step.
struct YAxis {
  float lo, hi;
  int grid;
};
YAxis FitY(const PlotPanel& panel) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const PlotLine& line : panel.lines) {
    for (float y : line.y) {
      if (!std::isfinite(y)) continue;
      lo = std::min<double>(lo, y);
      hi = std::max<double>(hi, y);
    }
  }
  if (!(lo <= hi)) lo = hi = 0.0;  // no finite value
  const double pad = hi - lo < 1e-6 * std::max(1.0, std::abs(hi)) ? 0.5 : 0.1 * (hi - lo);
  lo -= pad;
  hi += pad;
  double decade = 1.0;
  for (int i = 0; i < 3; ++i) {
    decade = std::pow(10.0, std::floor(std::log10(hi - lo)));
    lo = std::floor(lo / decade + 1e-9) * decade;
    hi = std::ceil(hi / decade - 1e-9) * decade;
  }
  const double span = hi - lo;
  int grid = 3;
  for (double m : {0.2, 0.25, 0.5, 1.0, 2.0, 5.0}) {
    const double intervals = span / (m * decade);
    if (std::abs(intervals - std::round(intervals)) < 1e-6 && intervals >= 2 && intervals <= 5) {
      grid = static_cast<int>(std::lround(intervals)) + 1;
      break;
    }
  }
  return {static_cast<float>(lo), static_cast<float>(hi), grid};
}

// the x-axis range of `panel`: its own, or the lines' x range.
std::pair<float, float> FitX(const PlotPanel& panel) {
  if (panel.x_min < panel.x_max) return {panel.x_min, panel.x_max};
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (const PlotLine& line : panel.lines) {
    if (line.x.empty()) continue;
    lo = std::min(lo, line.x.front());
    hi = std::max(hi, line.x.back());
  }
  if (!(lo < hi)) return {0.0f, 1.0f};
  return {lo, hi};
}

// `fig` set up for `panel`: the style (dark translucent background, white text, coloured lines,
// legend), the axis ranges and the points (every k-th of a line longer than MuJoCo's limit, the
// last one always).
void FillFigure(const PlotPanel& panel, mjvFigure& fig) {
  if (panel.lines.size() > static_cast<size_t>(kMaxPlotLines)) {
    throw UserError("plot '" + panel.title + "': at most " + std::to_string(kMaxPlotLines) +
                    " lines, got " + std::to_string(panel.lines.size()));
  }
  mjv_defaultFigure(&fig);
  fig.flg_legend = 1;
  fig.flg_ticklabel[0] = 1;
  fig.flg_ticklabel[1] = 1;
  fig.flg_extend = 0;  // the ranges set here, not widened to the grid
  fig.linewidth = 2.0f;
  fig.gridsize[0] = 6;
  const float figure_rgba[4] = {0.05f, 0.05f, 0.08f, 0.8f};
  const float pane_rgba[4] = {0.12f, 0.12f, 0.16f, 0.8f};
  const float legend_rgba[4] = {0.0f, 0.0f, 0.0f, 0.5f};
  std::copy(figure_rgba, figure_rgba + 4, fig.figurergba);
  std::copy(pane_rgba, pane_rgba + 4, fig.panergba);
  std::copy(legend_rgba, legend_rgba + 4, fig.legendrgba);
  std::fill(fig.gridrgb, fig.gridrgb + 3, 0.4f);
  std::fill(fig.textrgb, fig.textrgb + 3, 1.0f);
  CopyText(fig.xformat, "%.0f");
  CopyText(fig.yformat, "%.2g");
  CopyText(fig.minwidth, "-0.00");
  CopyText(fig.title, panel.title);
  CopyText(fig.xlabel, panel.x_label);
  std::tie(fig.range[0][0], fig.range[0][1]) = FitX(panel);
  const YAxis y = FitY(panel);
  fig.range[1][0] = y.lo;
  fig.range[1][1] = y.hi;
  fig.gridsize[1] = y.grid;
  for (size_t l = 0; l < panel.lines.size(); ++l) {
    const PlotLine& line = panel.lines[l];
    if (line.x.size() != line.y.size()) {
      throw UserError("plot line '" + line.name + "': " + std::to_string(line.x.size()) +
                      " x values but " + std::to_string(line.y.size()) + " y values");
    }
    CopyText(fig.linename[l], line.name);
    std::copy(kPlotColours[l], kPlotColours[l] + 3, fig.linergb[l]);
    const size_t n = line.x.size();
    const size_t stride = (n + kMaxFigurePoints - 1) / kMaxFigurePoints;
    int points = 0;
    for (size_t i = n == 0 ? 0 : (n - 1) % stride; i < n; i += stride, ++points) {
      fig.linedata[l][2 * points] = line.x[i];
      fig.linedata[l][2 * points + 1] = line.y[i];
    }
    fig.linepnt[l] = points;
  }
}

}  // namespace

struct Renderer::Impl {
  Impl(const mjModel* m, int width, int height) : gl(width, height), model(m) {
    mjv_defaultScene(&scene);
    mjr_defaultContext(&context);
    mjv_defaultOption(&option);
    mjv_defaultCamera(&camera);
  }
  ~Impl() {
    mjr_freeContext(&context);
    mjv_freeScene(&scene);
  }
  GlContext gl;  // first member: created first, destroyed last
  const mjModel* model;
  mjvScene scene;
  mjrContext context;
  mjvOption option;
  mjvCamera camera;
  std::vector<std::uint8_t> raw, rgb;
  std::unique_ptr<mjvFigure> figure;  // ~0.8 MB: made at the first plot
};

Renderer::Renderer(const mjModel* model, int width, int height, const RenderOptions& options)
    : width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width > model->vis.global.offwidth ||
      height > model->vis.global.offheight) {
    throw UserError("rendering: image size must be within the model's offscreen buffer " +
                    std::to_string(model->vis.global.offwidth) + "x" +
                    std::to_string(model->vis.global.offheight) + ", got " + std::to_string(width) +
                    "x" + std::to_string(height));
  }
  impl_ = std::make_unique<Impl>(model, width, height);
  mjv_makeScene(model, &impl_->scene, 4000);
  mjr_makeContext(model, &impl_->context, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &impl_->context);
  if (impl_->context.currentBuffer != mjFB_OFFSCREEN) {
    throw UserError("rendering: MuJoCo's offscreen framebuffer is not available");
  }
  impl_->scene.flags[mjRND_SHADOW] = options.shadows ? 1 : 0;
  impl_->scene.flags[mjRND_REFLECTION] = 0;
  impl_->option.flags[mjVIS_RANGEFINDER] = options.show_rays ? 1 : 0;
  impl_->option.flags[mjVIS_CONTACTFORCE] = options.show_contacts ? 1 : 0;
  impl_->option.sitegroup[3] = options.show_sites ? 1 : 0;
  impl_->raw.resize(static_cast<size_t>(width) * height * 3);
  impl_->rgb.resize(impl_->raw.size());
}

Renderer::~Renderer() = default;

const std::vector<std::uint8_t>& Renderer::Render(const mjData* data, int track_body,
                                                  const CameraView& view,
                                                  const std::string& overlay,
                                                  const std::vector<PlotPanel>& plots) {
  Impl& r = *impl_;
  mjvCamera& cam = r.camera;
  cam.type = mjCAMERA_FREE;  // a free camera re-aimed at the body each frame: exact tracking
  for (int i = 0; i < 3; ++i) cam.lookat[i] = data->xpos[3 * track_body + i];
  cam.lookat[2] += view.lookat_z;
  cam.distance = view.distance;
  cam.azimuth = view.azimuth;
  cam.elevation = view.elevation;
  // mjv_updateScene only reads the state; its signature takes a mutable mjData.
  mjv_updateScene(r.model, const_cast<mjData*>(data), &r.option, nullptr, &cam, mjCAT_ALL,
                  &r.scene);
  const mjrRect viewport{0, 0, width_, height_};
  mjr_render(viewport, &r.scene, &r.context);
  if (!overlay.empty()) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, overlay.c_str(), nullptr, &r.context);
  }
  if (!plots.empty()) {
    if (!r.figure) r.figure = std::make_unique<mjvFigure>();
    const int band = static_cast<int>(std::lround(kPlotBandFraction * height_));
    const int panel_width = width_ / static_cast<int>(plots.size());
    for (size_t i = 0; i < plots.size(); ++i) {
      FillFigure(plots[i], *r.figure);
      const mjrRect rect{static_cast<int>(i) * panel_width, 0, panel_width, band};
      mjr_figure(rect, r.figure.get(), &r.context);
    }
  }
  mjr_readPixels(r.raw.data(), nullptr, viewport, &r.context);
  const size_t row = static_cast<size_t>(width_) * 3;
  for (int y = 0; y < height_; ++y) {
    std::memcpy(r.rgb.data() + y * row, r.raw.data() + (height_ - 1 - y) * row, row);
  }
  return r.rgb;
}

void WritePng(const std::filesystem::path& path, const std::vector<std::uint8_t>& rgb, int width,
              int height) {
  if (rgb.size() != static_cast<size_t>(width) * height * 3) {
    throw UserError("WritePng: expected " + std::to_string(width * height * 3) + " bytes, got " +
                    std::to_string(rgb.size()));
  }
  std::vector<unsigned char> png;
  const unsigned error = lodepng::encode(png, rgb.data(), width, height, LCT_RGB, 8);
  if (error != 0) throw UserError(std::string("PNG encoding failed: ") + lodepng_error_text(error));
  io::WriteFileAtomic(path,
                      std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

VideoWriter::VideoWriter(const std::filesystem::path& path, int width, int height, double fps)
    // absolute, so that ffmpeg never reads a name such as "-x.mp4" as an option
    : path_(path),
      temp_path_(std::filesystem::absolute(path).string() + ".tmp"),
      width_(width),
      height_(height) {
  // a write to a dead ffmpeg must fail with EPIPE, not kill the process (process-wide setting)
  static std::once_flag once;
  std::call_once(once, [] { signal(SIGPIPE, SIG_IGN); });
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  int fds[2];
  if (pipe(fds) != 0) throw UserError("video: cannot create a pipe");
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  char rate[32];
  std::snprintf(rate, sizeof rate, "%g", fps);
  const std::string temp = temp_path_.string();
  std::vector<const char*> args = {"ffmpeg",     "-y",       "-loglevel", "error", "-f",
                                   "rawvideo",   "-pix_fmt", "rgb24",     "-s",    size.c_str(),
                                   "-r",         rate,       "-i",        "-",     "-c:v",
                                   "libx264",    "-pix_fmt", "yuv420p",   "-f",    "mp4",
                                   temp.c_str(), nullptr};
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    throw UserError("video: cannot start ffmpeg (fork failed)");
  }
  if (pid == 0) {
    dup2(fds[0], STDIN_FILENO);
    close(fds[0]);
    close(fds[1]);
    execvp("ffmpeg", const_cast<char* const*>(args.data()));
    _exit(127);
  }
  close(fds[0]);
  pipe_fd_ = fds[1];
  pid_ = pid;
}

VideoWriter::~VideoWriter() {
  if (pid_ >= 0) Abandon();
}

void VideoWriter::Abandon() {
  if (pipe_fd_ >= 0) close(pipe_fd_);
  pipe_fd_ = -1;
  if (pid_ >= 0) {
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
  }
  std::error_code ec;
  std::filesystem::remove(temp_path_, ec);
}

void VideoWriter::AddFrame(const std::vector<std::uint8_t>& rgb) {
  if (pipe_fd_ < 0) throw UserError("video: AddFrame after Finish");
  if (rgb.size() != static_cast<size_t>(width_) * height_ * 3) {
    throw UserError("video: frame of " + std::to_string(rgb.size()) + " bytes, expected " +
                    std::to_string(width_ * height_ * 3));
  }
  size_t done = 0;
  while (done < rgb.size()) {
    const ssize_t n = write(pipe_fd_, rgb.data() + done, rgb.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      Abandon();
      throw UserError("video: ffmpeg stopped accepting frames for " + path_.string());
    }
    done += static_cast<size_t>(n);
  }
  ++frames_;
}

void VideoWriter::Finish() {
  if (pid_ < 0) throw UserError("video: Finish called twice");
  close(pipe_fd_);
  pipe_fd_ = -1;
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  std::error_code ec;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || frames_ == 0) {
    std::filesystem::remove(temp_path_, ec);
    throw UserError("video: ffmpeg failed writing " + path_.string() +
                    (WIFEXITED(status) && WEXITSTATUS(status) == 127 ? " (ffmpeg not found)" : ""));
  }
  std::filesystem::rename(temp_path_, path_, ec);
  if (ec) {
    std::filesystem::remove(temp_path_, ec);
    throw UserError("video: cannot move the video into place at " + path_.string());
  }
}

}  // namespace sarnwalk::sim
