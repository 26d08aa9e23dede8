// afmpc command-line tool: thin subcommands over the library.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "afmpc/io/config_error.hpp"
#include "afmpc/model/parameter_error.hpp"
#include "afmpc/version.hpp"
#include "certify_command.hpp"
#include "exit_codes.hpp"
#include "montecarlo_command.hpp"
#include "qp_command.hpp"
#include "reproduce_command.hpp"
#include "run_command.hpp"

int main(int argc, char** argv) {
  using namespace afmpc::cli;
  CLI::App app{"afmpc: disturbance-observer-based adaptive fuzzy MPC for quadrotor attitude control"};
  app.set_version_flag("--version", std::string("afmpc ") + afmpc::kVersion);
  app.require_subcommand(1);
  add_run_command(app);
  add_reproduce_command(app);
  add_qp_commands(app);
  add_montecarlo_commands(app);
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
