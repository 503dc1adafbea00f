// `overtop gui --script`: the action lines a test or a demo writes, and the one-line problems
// a bad line gets (README: Gui).
#include <gtest/gtest.h>

#include "app/gui/script.h"

#include <filesystem>
#include <fstream>

// Built only with the GUI (app/CMakeLists.txt: GLFW, X11 and ImGui found).
#ifdef OVERTOP_HAS_GUI

using namespace overtop::app;

TEST(GuiScript, ReadsEveryActionAndSkipsCommentsAndBlankLines) {
  const GuiScript s = parse_gui_script(
      "# demo\n\nopen cases/still_water.json\nset dr0=0.02\nsurface_viscosity toggle  # off\n"
      "nu_s 0.001\nscheme isph\ndr0 0.01\nsplit on\nfield pressure\ncolormap turbo\nrange 0 0.05\n"
      "range auto\nplay\npause\nstep\nrestart\nwait 0.25\nwait_frames 3\nscreenshot a.png\n"
      "record a.mp4\nrecord stop\nquit\n",
      "s.txt");
  ASSERT_TRUE(s.problems.empty()) << format_problems(s.problems);
  ASSERT_EQ(s.actions.size(), 21u);
  EXPECT_EQ(s.actions[0].kind, GuiActionKind::Open);
  EXPECT_EQ(s.actions[0].text, "cases/still_water.json");
  EXPECT_EQ(s.actions[0].line, 3);
  EXPECT_EQ(s.actions[2].kind, GuiActionKind::SurfaceViscosity);
  EXPECT_EQ(s.actions[2].text, "toggle");
  EXPECT_DOUBLE_EQ(s.actions[3].a, 0.001);
  EXPECT_EQ(s.actions[9].kind, GuiActionKind::Range);
  EXPECT_DOUBLE_EQ(s.actions[9].b, 0.05);
  EXPECT_EQ(s.actions[10].text, "auto");
  EXPECT_EQ(s.actions[15].kind, GuiActionKind::Wait);
  EXPECT_DOUBLE_EQ(s.actions[15].a, 0.25);
  EXPECT_EQ(s.actions[19].text, "stop");
  EXPECT_EQ(s.actions[20].kind, GuiActionKind::Quit);
}

// The View panel's style, camera and chart strip, and the panel column's scroll (issue 28).
TEST(GuiScript, ReadsStyleCameraChartAndScroll) {
  const GuiScript s = parse_gui_script(
      "style fluid\ncamera follow front\ncamera whole flume\nchart toe.eta on\nchart gate.volume off\n"
      "scroll_panels bottom\n",
      "s.txt");
  ASSERT_TRUE(s.problems.empty()) << format_problems(s.problems);
  ASSERT_EQ(s.actions.size(), 6u);
  EXPECT_EQ(s.actions[0].kind, GuiActionKind::Style);
  EXPECT_EQ(s.actions[0].text, "fluid");
  EXPECT_EQ(s.actions[1].kind, GuiActionKind::Camera);
  EXPECT_EQ(s.actions[1].text, "follow front");
  EXPECT_EQ(s.actions[2].text, "whole flume");
  EXPECT_EQ(s.actions[3].kind, GuiActionKind::Chart);
  EXPECT_EQ(s.actions[3].text, "toe.eta on");
  EXPECT_EQ(s.actions[5].kind, GuiActionKind::ScrollPanels);
  const GuiScript bad = parse_gui_script("style smooth\nchart toe.eta\nchart toe maybe\nscroll_panels middle\ncamera\n", "s.txt");
  ASSERT_EQ(bad.problems.size(), 5u);
  EXPECT_EQ(format_problem(bad.problems[0]), "s.txt: line 1: expected style particles|fluid, found 'style smooth'");
  EXPECT_EQ(format_problem(bad.problems[1]), "s.txt: line 2: expected chart PROBE.COLUMN on|off, found 'chart toe.eta'");
}

TEST(GuiScript, EveryBadLineIsOneProblemWithItsLine) {
  const GuiScript s = parse_gui_script("jump 3\nwait soon\nrange 2 1\nsurface_viscosity maybe\nquit now\n", "s.txt");
  ASSERT_EQ(s.problems.size(), 5u);
  EXPECT_EQ(format_problem(s.problems[1]), "s.txt: line 2: expected wait SECONDS (simulated, ≥ 0), found 'wait soon'");
  EXPECT_EQ(s.problems[2].pointer, "line 3");
  EXPECT_NE(s.problems[0].expected.find("screenshot"), std::string::npos);
  EXPECT_TRUE(s.actions.empty());
}

// Files a script cannot be: too large (a regular file, a device with no end), a directory, none.
// One problem naming the file, no actions, and nothing read past the limit.
TEST(GuiScript, OversizedOrUnreadableFilesAreRefused) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "overtop_gui_script_limits";
  std::filesystem::create_directories(dir);
  const std::filesystem::path big = dir / "big.txt";
  {
    std::ofstream out(big);
    for (int i = 0; i < 200; ++i) out << "wait 1\n";
  }
  struct Case {
    std::filesystem::path file;
    std::size_t limit;
    std::string expected;
  };
  for (const Case& c : {Case{big, 1000, "a script of at most 1000 bytes"},
                        Case{"/dev/zero", kMaxGuiScriptBytes, "a script of at most 1048576 bytes"},
                        Case{dir, kMaxGuiScriptBytes, "a readable script file"},
                        Case{dir / "missing.txt", kMaxGuiScriptBytes, "a readable script file"}}) {
    const GuiScript s = read_gui_script(c.file, c.limit);
    ASSERT_EQ(s.problems.size(), 1u) << c.file;
    EXPECT_EQ(s.problems[0].file, c.file.string());
    EXPECT_EQ(s.problems[0].expected, c.expected) << c.file;
    EXPECT_TRUE(s.actions.empty());
  }
  EXPECT_TRUE(read_gui_script(big, 2000).problems.empty());  // 1400 bytes: under the limit
}

#endif  // OVERTOP_HAS_GUI
