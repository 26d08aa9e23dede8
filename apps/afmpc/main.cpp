// afmpc command-line tool: thin subcommands over the library.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstring>
#include <exception>
#include <iostream>

#include "afmpc/io/config_error.hpp"
#include "afmpc/io/run_output.hpp"
#include "afmpc/model/parameter_error.hpp"
#include "afmpc/version.hpp"
#include "certify_command.hpp"
#include "exit_codes.hpp"
#include "montecarlo_command.hpp"
#include "qp_command.hpp"
#include "reproduce_command.hpp"
#include "run_command.hpp"
#include "sweep_command.hpp"

namespace {

/// SIGINT/SIGTERM: remove the temporary of a result file being written (every result file is
/// written to a temporary and renamed, so the files already present are complete), then exit
/// with 128 + signal (130, 143). Only async-signal-safe calls.
extern "C" void on_interrupt(int signal_number) {
  if (const char* pending = afmpc::io::pending_atomic_write(); pending != nullptr) ::unlink(pending);
  static const char kMessage[] = "afmpc: interrupted; no partial result file left\n";
  [[maybe_unused]] const ssize_t ignored = ::write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
  ::_exit(128 + signal_number);
}

void install_interrupt_handlers() {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  sigaddset(&action.sa_mask, SIGINT);
  sigaddset(&action.sa_mask, SIGTERM);
  for (const int signal_number : {SIGINT, SIGTERM}) ::sigaction(signal_number, &action, nullptr);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace afmpc::cli;
  install_interrupt_handlers();
  CLI::App app{"afmpc: disturbance-observer-based adaptive fuzzy MPC for quadrotor attitude control"};
  app.set_version_flag("--version", std::string("afmpc ") + afmpc::kVersion);
  app.require_subcommand(1);
  add_run_command(app);
  add_reproduce_command(app);
  add_qp_commands(app);
  add_montecarlo_commands(app);
  add_sweep_command(app);
  add_certify_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a subcommand finished with this code
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOk : kBadInput;
  } catch (const afmpc::io::ConfigError& e) {
    std::cerr << "afmpc: " << e.what() << "\n";
    return kBadInput;
  } catch (const afmpc::ParameterError& e) {
    std::cerr << "afmpc: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "afmpc: internal error: " << e.what() << "\n";
    return kInternalError;
  }
  return kOk;
}
