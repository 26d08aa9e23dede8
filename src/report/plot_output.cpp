#include "afmpc/report/plot_output.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>

#include "afmpc/io/run_output.hpp"

namespace afmpc {
namespace {

/// `text` in single quotes for /bin/sh.
std::string shell_quoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

bool gnuplot_available() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

std::string run_gnuplot(const std::filesystem::path& dir, const std::filesystem::path& script_path,
                        const std::filesystem::path& svg_path, const std::string& script) {
  io::write_file_atomically(script_path, script);
  // gnuplot writes the SVG to the pipe, not to the file: an interrupted or failed gnuplot
  // leaves no partial SVG, and SIGINT reaches afmpc (std::system would ignore it meanwhile).
  const std::string command =
      fmt::format("cd {} && gnuplot -e 'afmpc_to_stdout = 1' {} 2>/dev/null", shell_quoted(dir.string()),
                  shell_quoted(std::filesystem::absolute(script_path).string()));
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return "cannot start gnuplot for " + script_path.string();
  std::string svg;
  char buffer[65536];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) svg.append(buffer, n);
  const int status = ::pclose(pipe);
  if (status != 0) return fmt::format("gnuplot exited with status {} on {}", status, script_path.string());
  if (svg.find("</svg>") == std::string::npos) return "gnuplot drew no SVG from " + script_path.string();
  io::write_file_atomically(svg_path, svg);
  return "";
}

DrawnPlots draw_plots(const std::filesystem::path& dir, const std::vector<PlotScript>& scripts) {
  DrawnPlots out;
  for (const PlotScript& p : scripts) {
    const std::filesystem::path svg = dir / p.plot.svg;
    const std::string error =
        run_gnuplot(dir, std::filesystem::path(svg).replace_extension(".gp"), svg, p.script);
    if (error.empty()) {
      out.drawn.push_back(p.plot);
    } else {
      out.errors.push_back(error);
    }
  }
  return out;
}

}  // namespace afmpc
