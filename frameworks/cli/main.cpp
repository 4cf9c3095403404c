// hamr: health-aware multirotor control. Command-line entry point.
//
// The exit-status contract of every subcommand and every path:
//   0    success (also --help);
//   2    bad input: a file or a command-line argument (the message names the
//        file, the element and the problem; CLI11's parse errors included);
//   1    any other failure (an output that cannot be written, gnuplot or dot
//        failing, an internal error);
//   130  hamr campaign stopped by Ctrl-C (resumable).
// Every failure prints exactly one line "hamr: error: ..." on stderr (under
// mpirun only rank 0 prints; the other ranks exit with the same status).
#include <exception>
#include <iostream>
#include <new>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "hamr/core/error.hpp"
#include "hamr/core/escape.hpp"

namespace {

/// The subcommand as typed ("campaign"), for a message that names no file.
std::string command_of(int argc, char** argv) { return hamr::printable(argc > 1 ? argv[1] : "hamr"); }

int fail(int status, const char* message) {
  std::cerr << "hamr: error: " << hamr::one_line(message) << "\n";
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hamr: health-aware multirotor control (airframe compiler and flight stack)", "hamr"};
  // The one version: CMake's project(VERSION), also hamr.__version__ and a ULog's ver_sw.
  app.set_version_flag("--version", std::string("hamr ") + HAMR_VERSION);
  app.require_subcommand(1);
  hamr::cli::add_compile_command(app);
  hamr::cli::add_mission_command(app);
  hamr::cli::add_campaign_command(app);
  hamr::cli::add_calibrate_command(app);
  hamr::cli::add_pareto_command(app);
  hamr::cli::add_export_command(app);
  hamr::cli::add_import_command(app);
  hamr::cli::add_assess_command(app);
  try {
    if (argc > 1 && argv[1][0] != '-') {  // a command word (options such as --version, --help pass)
      bool known = false;
      std::string names;
      for (const CLI::App* sub : app.get_subcommands({})) {
        known = known || sub->check_name(argv[1]);
        names += (names.empty() ? "" : ", ") + sub->get_name();
      }
      if (!known) {
        return fail(2, ("unknown command '" + hamr::printable(argv[1]) + "' (the commands: " + names + ")").c_str());
      }
    }
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::RuntimeError& e) {
    // Thrown by the commands for an exit without a message of their own: a
    // rank other than 0 (rank 0 prints the message) or an interrupted campaign.
    if (e.get_exit_code() == 130) return fail(130, "interrupted; run the same command again to resume");
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    return fail(2, e.what());
  } catch (const hamr::InputError& e) {
    return fail(2, e.what());
  } catch (const std::bad_alloc&) {  // never "std::bad_alloc" alone: the command, and what to do
    return fail(1, (command_of(argc, argv) + ": out of memory: the input asks for more memory than this machine "
                                             "gives (the limits: docs/input_limits.md)")
                       .c_str());
  } catch (const std::logic_error& e) {  // std::length_error, std::out_of_range, ...: hamr's fault, named so
    return fail(1, (command_of(argc, argv) + ": internal error: " + e.what()).c_str());
  } catch (const std::exception& e) {
    return fail(1, e.what());
  } catch (...) {
    return fail(1, "unknown internal error");
  }
  return 0;
}
