#pragma once
/// @file commands.hpp
/// The subcommands of the `hamr` command-line tool.

#include <CLI/CLI.hpp>
#include <string>

namespace hamr::cli {

/// `hamr compile FILE.urdf -o DIR`: the airframe compiler.
void add_compile_command(CLI::App& app);

/// `hamr mission MISSION.yaml -o DIR [--ulog]`: the reference mission runner.
void add_mission_command(CLI::App& app);

/// `hamr export FILE.urdf --format px4|ardupilot|betaflight -o DIR`: autopilot files.
void add_export_command(CLI::App& app);

/// `hamr import --format px4 FILE.params -o DIR`: an airframe URDF from PX4 parameters.
void add_import_command(CLI::App& app);

/// `hamr assess LOG.ulg [-o DIR]`: the reliability assessment of a PX4 flight log.
void add_assess_command(CLI::App& app);

/// `hamr campaign CAMPAIGN.yaml -o DIR`: fault campaigns (prediction vs outcome).
void add_campaign_command(CLI::App& app);

/// `hamr calibrate MISSION.yaml [--fit LIST] [--observed FILE] [--check]`:
/// the free constants of the prognostics reading against observed maintenance times.
void add_calibrate_command(CLI::App& app);

/// `hamr pareto MISSION.yaml -o DIR [--points N]`: the Pareto front of the optimal allocation.
void add_pareto_command(CLI::App& app);

}  // namespace hamr::cli
