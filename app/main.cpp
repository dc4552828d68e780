// The `uvms` command-line tool (design §8): builds the CLI11 app, registers the subcommands and
// turns every failure into one message on standard error and an exit code.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <new>

#include "commands.hpp"
#include "uvms/model/error.hpp"
#include "uvms/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Underwater vehicle-manipulator system simulation (Bin Ambar, Sagara & Takemura 2015)",
      "uvms"};
  app.set_version_flag("--version", uvms::kVersion);
  app.require_subcommand(1);
  uvms::app::add_model_check(app);
  uvms::app::add_dynamics(app);
  uvms::app::add_run(app);
  uvms::app::add_sweep(app);
  uvms::app::add_plot(app);
  uvms::app::add_export(app);

  // the subcommands run inside parse(), so their exceptions arrive here too
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const uvms::app::ExitCode& e) {
    return e.code;
  } catch (const uvms::InputError& e) {
    std::cerr << "uvms: error: " << e.what() << '\n';
    return uvms::app::kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::cerr << "uvms: error: out of memory\n";
    return uvms::app::kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "uvms: error: " << e.what() << '\n';
    return uvms::app::kExitFailure;
  }
  return 0;
}
