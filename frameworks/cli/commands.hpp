#pragma once
/// @file commands.hpp
/// The subcommands of the `hamr` command-line tool.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

namespace hamr::cli {

/// A CLI11 check for a count: decimal digits only (no sign, no exponent)
/// with a value of at most `max`; the message names the bound, never a
/// floating-point range.
inline CLI::Validator count_at_most(std::uint64_t max) {
  return CLI::Validator(
      [max](std::string& s) -> std::string {
        const bool digits = !s.empty() && s.size() <= 19 && s.find_first_not_of("0123456789") == std::string::npos;
        if (!digits || std::stoull(s) > max) {
          return "must be a whole number from 0 to " + std::to_string(max) + ", not '" + s + "'";
        }
        return "";
      },
      "0.." + std::to_string(max));
}

/// `hamr compile FILE.urdf -o DIR`: the airframe compiler.
void add_compile_command(CLI::App& app);

/// `hamr mission MISSION.yaml -o DIR`: the reference mission runner.
void add_mission_command(CLI::App& app);

/// `hamr campaign CAMPAIGN.yaml -o DIR`: fault campaigns (prediction vs outcome).
void add_campaign_command(CLI::App& app);

}  // namespace hamr::cli
