// The figures as gnuplot draws them (issue 13), when gnuplot is installed: every panel's y label
// is in the SVG and inside the canvas, also with wide tic labels (E2's disturbance estimate,
// ~1e-3 N m), and no partial or temporary file is left.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "afmpc/io/scenario_file.hpp"
#include "afmpc/report/plots.hpp"
#include "afmpc/report/scenario_runner.hpp"

namespace afmpc {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(PlotRender, EveryPanelsYLabelIsDrawnInsideTheCanvas) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not installed: the figures cannot be drawn here";
  const Scenario scenario =
      io::load_scenario(std::filesystem::path(AFMPC_SOURCE_DIR) / "scenarios" / "e2_tracking.yaml",
                        {io::parse_override("duration_s=4")});
  const std::vector<io::RunRecord> runs = run_scenario(scenario, {"pid", "do-afmpc"});
  const auto dir = std::filesystem::temp_directory_path() / "afmpc_plot_render_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (const io::RunRecord& r : runs) {
    std::ostringstream csv;
    io::write_trajectory_csv(csv, r.trajectory);
    io::write_file_atomically(dir / (r.spec->label + ".csv"), csv.str());
  }
  const auto scripts = trajectory_plot_scripts("E2", runs, "", input_bounds(scenario.nominal));
  const DrawnPlots drawn = draw_plots(dir, scripts);
  EXPECT_TRUE(drawn.errors.empty()) << drawn.errors.front();
  ASSERT_EQ(drawn.drawn.size(), scripts.size());
  // gnuplot writes a y label as a group translated to (x, y) and rotated by 270 degrees.
  const std::regex ylabel(
      R"re(<g transform="translate\(([-0-9.]+),[-0-9.]+\) rotate\(270\)"[^>]*>\s*<text>)re");
  for (const PlotFile& f : drawn.drawn) {
    const std::string svg = read_text(dir / f.svg);
    ASSERT_NE(svg.find("</svg>"), std::string::npos) << f.svg;
    std::size_t labels = 0;
    for (std::sregex_iterator it(svg.begin(), svg.end(), ylabel), end; it != end; ++it) {
      EXPECT_GT(std::stod((*it)[1]), 5.0) << f.svg << ": a y label at the canvas edge";
      ++labels;
    }
    EXPECT_EQ(labels, f.svg == "horizon.svg" ? 1u : 3u) << f.svg;
  }
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << entry.path();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace afmpc
