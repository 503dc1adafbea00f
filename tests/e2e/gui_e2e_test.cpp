// `overtop gui` as a user (or a demo script) runs it: under xvfb-run, a scripted session on a
// tiny still-water tank toggles surface viscosity and writes two screenshots of the window;
// without a display it says so in one line. Screenshots are decoded by ffmpeg (another program).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "tests/support/decoded_image.h"
#include "tests/support/process.h"
#include "tests/support/run_support.h"

// Built only with the GUI (app/CMakeLists.txt: GLFW, X11 and ImGui found).
#ifdef OVERTOP_HAS_GUI

using namespace overtop::test;
namespace fs = std::filesystem;

namespace {

const std::string kSource = OVERTOP_SOURCE_DIR;
constexpr int kWidth = 800, kHeight = 400;
constexpr int kPanelWidth = 340;  // app/gui/panels.h: the panels' column on the left

bool have_program(const std::string& name) {
  return std::system(("command -v " + name + " >/dev/null 2>&1").c_str()) == 0;
}

// A colour map's colour: not the white, greys and black of background, walls, text and panels.
bool coloured(const unsigned char* p) {
  const int hi = std::max({p[0], p[1], p[2]}), lo = std::min({p[0], p[1], p[2]});
  return hi - lo > 60;
}

bool dark(const unsigned char* p) { return std::max({p[0], p[1], p[2]}) < 90; }

std::string quoted(const std::string& s) { return "'" + s + "'"; }

std::string command_output(const std::string& cmd) {
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return {};
  std::string text;
  char buf[256];
  while (fgets(buf, sizeof buf, pipe)) text += buf;
  pclose(pipe);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

int video_frames(const fs::path& mp4) {
  const std::string n = command_output("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                                       "stream=nb_read_frames -of csv=p=0 " + quoted(mp4.string()));
  return n.empty() ? -1 : std::atoi(n.c_str());
}

std::string video_size(const fs::path& mp4) {
  return command_output("ffprobe -v error -select_streams v:0 -show_entries stream=width,height -of csv=p=0 " +
                        quoted(mp4.string()));
}

// `overtop gui --script session.txt ARGS` in `dir` under xvfb-run, at kWidth × kHeight; the
// exit status and what it printed (dir/gui.log).
struct GuiRun {
  int status = -1;
  std::string log;
};
GuiRun run_gui_script(const fs::path& dir, const std::string& args) {
  const std::string cmd = "cd " + quoted(dir.string()) + " && xvfb-run -a -s '-screen 0 1024x768x24' " +
                          quoted(OVERTOP_BINARY) + " gui --script session.txt " + args + " --width " +
                          std::to_string(kWidth) + " --height " + std::to_string(kHeight) + " > gui.log 2>&1";
  GuiRun run;
  run.status = std::system(cmd.c_str());
  run.log = read_text(dir / "gui.log");
  return run;
}

}  // namespace

TEST(GuiE2e, ScriptedSessionTogglesSurfaceViscosityAndScreenshotsShowPanelsAndParticles) {
  if (!have_program("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (scripts/install-deps.sh installs it)";
  const fs::path dir = scratch_dir("gui_script");
  fs::create_directories(dir);
  const fs::path on_png = dir / "sv_on.png", off_png = dir / "sv_off.png";
  {
    std::ofstream script(dir / "session.txt");
    script << "# still water with surface viscosity (the preset's), then without\n"
           << "open " << kSource << "/cases/still_water.json\n"
           << "record session.mp4\n"
           << "wait 0.2\n"
           << "screenshot " << on_png.string() << "\n"
           << "surface_viscosity toggle   # restarts from t = 0 without it\n"
           << "wait 0.2\n"
           << "screenshot " << off_png.string() << "\n"
           << "record stop\n"
           << "quit\n";
  }
  // Tiny tank (dr0 = 2 cm: about 450 fluid particles) so that the session takes seconds.
  const auto [status, log] = run_gui_script(dir, "--set dr0=0.02 --set duration=0.6");
  ASSERT_TRUE(WIFEXITED(status)) << log;
  ASSERT_EQ(WEXITSTATUS(status), 0) << log;
  ASSERT_TRUE(fs::exists(on_png)) << log;
  ASSERT_TRUE(fs::exists(off_png)) << log;
  // The recording is the window (panels included), one frame per output instant shown:
  // at least the 0.2 s after the restart, 0.02 s apart.
  EXPECT_EQ(video_size(dir / "session.mp4"), std::to_string(kWidth) + "," + std::to_string(kHeight));
  EXPECT_GE(video_frames(dir / "session.mp4"), 10);

  const Rgb on = decode(on_png, kWidth, kHeight), off = decode(off_png, kWidth, kHeight);
  ASSERT_EQ(on.width, kWidth) << "screenshot is not the window's size, or ffmpeg failed";
  ASSERT_EQ(off.width, kWidth);

  // (a) The panels are in the picture: the left column is ImGui's dark window (a frame drawn
  // without panels is white there), with light text on it.
  for (const Rgb* image : {&on, &off}) {
    int dark_px = 0, light_px = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kPanelWidth - 10; ++x) {
        dark_px += dark(image->at(x, y));
        light_px += std::min({image->at(x, y)[0], image->at(x, y)[1], image->at(x, y)[2]}) > 180;
      }
    const int area = kHeight * (kPanelWidth - 10);
    EXPECT_GT(dark_px, area / 2) << "panel column is not mostly dark";
    EXPECT_GT(light_px, area / 200) << "no text on the panels";
  }

  // (b) The particles are drawn right of the panels, and they differ between the two runs.
  int on_coloured = 0, off_coloured = 0, differing = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = kPanelWidth; x < kWidth; ++x) {
      const bool a = coloured(on.at(x, y)), b = coloured(off.at(x, y));
      on_coloured += a;
      off_coloured += b;
      if (a || b) {
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(on.at(x, y)[c] - off.at(x, y)[c]));
        differing += d > 24;
      }
    }
  EXPECT_GT(on_coloured, 5000) << "no particles in the surface-viscosity-on screenshot";
  EXPECT_GT(off_coloured, 5000) << "no particles in the surface-viscosity-off screenshot";
  EXPECT_GT(differing, std::min(on_coloured, off_coloured) / 100)
      << "the particles look the same with and without surface viscosity";
  // No panel pixel is in the scene column and the scene is not all panel: the scene's left
  // edge next to the panels is the renderer's white background or a particle colour.
  int scene_dark = 0;
  for (int y = 0; y < kHeight; ++y) scene_dark += dark(on.at(kPanelWidth + 2, y));
  EXPECT_LT(scene_dark, kHeight / 4);
}

// The View panel's style, camera and chart strip through a script (issue 28): the dam break
// split into two members in the fluid style with the surge front's chart under each, the camera
// then on the gate... which the dam break has not: exit code 2 naming the cameras it has.
TEST(GuiE2e, StyleCameraAndChartStripFromAScript) {
  if (!have_program("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (scripts/install-deps.sh installs it)";
  const fs::path dir = scratch_dir("gui_view_panel");
  fs::create_directories(dir);
  const fs::path png = dir / "fluid_charts.png";
  {
    std::ofstream script(dir / "session.txt");
    script << "open " << kSource << "/cases/dam_break.json\n"
           << "split on\nstyle fluid\nchart front.front_x on\ncamera follow front\nscroll_panels bottom\n"
           << "wait 0.1\n"
           << "screenshot " << png.string() << "\n"
           << "camera gate\n"
           << "quit\n";
  }
  const auto [status, log] = run_gui_script(dir, "--set dr0=0.02 --set duration=0.3");
  ASSERT_TRUE(WIFEXITED(status)) << log;
  EXPECT_EQ(WEXITSTATUS(status), 2) << log;
  EXPECT_NE(log.find("session.txt: line 9: expected a camera of this case (whole flume, front, follow front, "
                     "wall_pressure), found 'gate'"),
            std::string::npos)
      << log;
  ASSERT_TRUE(fs::exists(png)) << log;
  const Rgb image = decode(png, kWidth, kHeight);
  ASSERT_EQ(image.width, kWidth);
  // Two chart strips' time cursors (the chart module's vermilion 213, 94, 0, a thin line that
  // blends to about 232, 167, 115 on white), one under each member, in the lower half of the
  // scene column; no colour-map colour (viridis) is that red.
  auto vermilion = [](const unsigned char* p) { return p[0] > 200 && p[0] - p[2] > 80 && p[1] < 190 && p[1] > p[2]; };
  int left = 0, right = 0;
  const int middle = kPanelWidth + (kWidth - kPanelWidth) / 2;
  for (int y = kHeight / 2; y < kHeight; ++y)
    for (int x = kPanelWidth; x < kWidth; ++x)
      if (vermilion(image.at(x, y))) ++(x < middle ? left : right);
  EXPECT_GT(left, 10) << "no chart cursor under the first member";
  EXPECT_GT(right, 10) << "no chart cursor under the second member";
}

// A spacing that leaves the water short of its still level is run, as `run` runs it, with the
// loader's warning printed once (the restart reloads the same preset). The panel's copy of it
// is not read here.
TEST(GuiE2e, FillWarningOfANewSpacingIsPrintedOnce) {
  if (!have_program("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (scripts/install-deps.sh installs it)";
  const fs::path dir = scratch_dir("gui_fill_warning");
  fs::create_directories(dir);
  {
    std::ofstream script(dir / "session.txt");
    script << "open " << kSource << "/cases/still_water.json\n"
           << "wait 0.02\n"
           << "dr0 0.04   # 0.3 m deep: 7.5 rows, so 7 rows fill 0.28 m (0.6 m wide: 15 whole columns)\n"
           << "wait 0.02\n"
           << "quit\n";
  }
  const auto [status, log] = run_gui_script(dir, "--set dr0=0.03");
  ASSERT_TRUE(WIFEXITED(status)) << log;
  ASSERT_EQ(WEXITSTATUS(status), 0) << log;
  const std::string warning = "warning: ";
  const std::size_t first = log.find(warning);
  ASSERT_NE(first, std::string::npos) << log;
  EXPECT_NE(log.find("/fluid/0/box", first), std::string::npos) << log;
  EXPECT_NE(log.find("rows", first), std::string::npos) << log;
  EXPECT_EQ(log.find(warning, first + 1), std::string::npos) << "printed more than once:\n" << log;
}

TEST(GuiE2e, WithoutDisplaySaysSoInOneLineAndExitsThree) {
  const fs::path dir = scratch_dir("gui_no_display");
  fs::create_directories(dir);
  const char* display = std::getenv("DISPLAY");
  const std::string saved = display ? display : "";
  unsetenv("DISPLAY");
  std::string output;
  const int code = run_overtop({"gui", kSource + "/cases/still_water.json"}, dir, &output);
  if (display) setenv("DISPLAY", saved.c_str(), 1);
  EXPECT_EQ(code, 3) << output;
  EXPECT_EQ(std::count(output.begin(), output.end(), '\n'), 1) << output;
  EXPECT_NE(output.find("no display"), std::string::npos) << output;
  EXPECT_NE(output.find("overtop run"), std::string::npos) << output;
}

// DESIGN §3: libGL and libOSMesa export the same gl* symbols, so the executable must not
// depend on libGL or libGLX (the window has no GL context; GLFW would only dlopen them for one).
TEST(GuiE2e, ExecutableLinksOsMesaAndNotLibGl) {
  if (!have_program("ldd")) GTEST_SKIP() << "ldd is not installed";
  FILE* pipe = popen(("ldd '" + std::string(OVERTOP_BINARY) + "'").c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string text;
  char buf[512];
  while (fgets(buf, sizeof buf, pipe)) text += buf;
  pclose(pipe);
  EXPECT_NE(text.find("libOSMesa"), std::string::npos) << text;
  EXPECT_EQ(text.find("libGL.so"), std::string::npos) << text;
  EXPECT_EQ(text.find("libGLX"), std::string::npos) << text;
}

#endif  // OVERTOP_HAS_GUI
