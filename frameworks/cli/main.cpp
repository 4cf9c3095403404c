// hamr: health-aware multirotor control. Command-line entry point.
// Every error is one line on stderr and a non-zero exit status:
//   2  bad input (the message names the file, the element and the problem),
//   1  any other failure.
#include <exception>
#include <iostream>

#include "commands.hpp"
#include "hamr/core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"hamr: health-aware multirotor control (airframe compiler and flight stack)", "hamr"};
  app.require_subcommand(1);
  hamr::cli::add_compile_command(app);
  hamr::cli::add_mission_command(app);
  hamr::cli::add_campaign_command(app);
  hamr::cli::add_calibrate_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const hamr::InputError& e) {
    std::cerr << "hamr: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "hamr: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
