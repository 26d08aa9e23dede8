#include <CLI/CLI.hpp>
#include <cstdio>

#include "afmpc/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"afmpc: quadrotor attitude control (DO-AFMPC)"};
  app.set_version_flag("--version", afmpc::kVersion);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
