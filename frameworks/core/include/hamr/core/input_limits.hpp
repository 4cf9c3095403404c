#pragma once
/// @file input_limits.hpp
/// Every size, count and plausibility limit hamr applies to its input files,
/// in one place (docs/input_limits.md gives each with its reason).
///
/// Why plausibility limits: the compiler multiplies input numbers (positions
/// times thrust limits in the zonotope's generators, their 4 x 4 determinants
/// in the exact verdicts, masses times squared distances in the composite
/// inertia, weights in the Riccati equation). A finite but huge value (a joint
/// at 1e200 m) makes such a product overflow to inf, and inf reaching the
/// exact arithmetic (GMP) or a NaN reaching a report is a crash or garbage,
/// far from the key that caused it. Every number an input file gives is
/// therefore range-checked at load, with the key named, against limits chosen
/// (a) far outside anything physical, so that no real airframe or mission is
/// refused, and (b) small enough that every product the later stages form
/// stays finite and normal: any product of up to 30 numbers within
/// [1e-9, 1e9] lies within [1e-270, 1e270].

#include <cstddef>
#include <cstdint>

#include "hamr/core/input_file.hpp"
#include "hamr/core/number.hpp"

namespace hamr::limits {

// ---- Files ---------------------------------------------------------------

/// A URDF airframe file: at most 64 MiB (the shipped airframes are 5-13 kB;
/// a 100 000-link chain written out is about 13 MB).
inline constexpr FileLimit kAirframeFile{"a URDF airframe", std::size_t{64} << 20};
/// A mission or campaign YAML file: at most 1 MiB (the reference files are
/// 1-4 kB).
inline constexpr FileLimit kYamlFile{"a YAML file", std::size_t{1} << 20};
/// An earlier report of `hamr compile` in -o (NAME.json), read for the robot
/// name it holds: at most 64 MiB (the reports are 5-50 kB; a 20-rotor report
/// with its structure terms is a few MB).
inline constexpr FileLimit kReportFile{"a hamr compile report", std::size_t{64} << 20};
/// A QGroundControl parameter file (`hamr import --format px4`): at most
/// 1 MiB (a full PX4 parameter dump is about 1500 lines, 60 kB).
inline constexpr FileLimit kParameterFile{"a parameter file", std::size_t{1} << 20};

// ---- Numbers without a limit of their own --------------------------------

/// Any number of an input file not listed below.
inline constexpr Bounds kAnyNumber = closed(-1e9, 1e9);
/// Any non-negative number not listed below.
inline constexpr Bounds kNonNegative = closed(0.0, 1e9);
/// Any positive number not listed below: at least 1e-9, so that quotients
/// stay finite too.
inline constexpr Bounds kPositive = closed(1e-9, 1e9);
/// Any whole number not listed below.
inline constexpr long long kMaxWhole = 1'000'000'000;

// ---- Airframe (URDF + RotorS motor blocks) -------------------------------

/// A coordinate of a joint or inertial origin, and of every link frame and
/// centre of mass composed through the joint tree into the root frame [m].
inline constexpr Bounds kPosition = closed(-1e3, 1e3, "m");
/// A roll, pitch or yaw angle of an origin [rad] (about 160 turns).
inline constexpr Bounds kAngle = closed(-1e3, 1e3, "rad");
/// A component of a joint axis; the axis must also have a length of at
/// least kMinAxisLength (it is normalised).
inline constexpr Bounds kAxisComponent = closed(-1e3, 1e3);
inline constexpr double kMinAxisLength = 1e-6;
/// The mass of one link [kg].
inline constexpr Bounds kLinkMass = closed(0.0, 1e6, "kg");
/// The composite mass of the airframe [kg]: from 1 g to 1000 t.
inline constexpr Bounds kAirframeMass = closed(1e-3, 1e6, "kg");
/// An entry of a link's inertia tensor [kg m^2] (1e6 kg at 1e3 m).
inline constexpr Bounds kInertia = closed(-1e12, 1e12, "kg m^2");
/// A principal moment of inertia given as an option (`hamr import --inertia`)
/// [kg m^2]: non-negative, within kInertia.
inline constexpr Bounds kPrincipalInertia = closed(0.0, kInertia.hi, "kg m^2");
/// RotorS motorConstant k_b [N s^2] (RotorS models: about 1e-5).
inline constexpr Bounds kMotorConstant = closed(1e-12, 1e3, "N s^2");
/// RotorS momentConstant k_d / k_b [m] (RotorS models: about 0.016).
inline constexpr Bounds kMomentConstant = closed(1e-12, 1e3, "m");
/// RotorS maxRotVelocity [rad/s] (1e5 rad/s is about 950 000 rpm).
inline constexpr Bounds kMaxRotVelocity = closed(1e-3, 1e5, "rad/s");
/// RotorS timeConstantUp / timeConstantDown [s] (RotorS models: 1/80 s, 1/40 s).
inline constexpr Bounds kMotorTimeConstant = closed(1e-6, 1e3, "s");
/// The thrust limit u_max = k_b w_max^2 of one rotor [N].
inline constexpr Bounds kThrustLimit = closed(1e-9, 1e9, "N");
/// RotorS motorNumber (0-based).
inline constexpr long long kMaxMotorNumber = 1'000'000;
/// Links and joints of one URDF (each; LoadOptions::max_links): a multirotor
/// has tens. The loader is linear in their number however deep the joint
/// tree (docs/input_limits.md has the benchmark); the cap bounds the work a
/// hostile file can ask for.
inline constexpr std::size_t kMaxLinks = 10'000;
/// Gravity [m/s^2] (LoadOptions, the mission's `gravity`, `hamr compile
/// --gravity`): from a small moon to 100 g.
inline constexpr Bounds kGravity = closed(1e-2, 1e3, "m/s^2");

// ---- The airframe compiler: the size of the controllability structure -----

/// Rotors `hamr compile` accepts: every rotor count the loader does (one bit
/// per rotor). What binds is the structure's size below, not the count.
inline constexpr int kMaxCompiledRotors = 31;
/// Orbits of rotor sets one enumeration of the controllable sets visits
/// (hamr::controllability::enumerate_structure, CompileOptions::max_orbits):
/// the uncontrollable sets whose subsets are all uncontrollable, one per
/// orbit of the airframe's symmetry group, each one verdict (< 0.1 ms) and
/// some 50 bytes. The large airframes of tests/data/large_airframes visit at
/// most 28 532; a 24-rotor ring of thrust-to-weight 2.5 205 194.
inline constexpr std::size_t kMaxEnumeratedOrbits = std::size_t{1} << 18;
/// Nodes BuDDy may allocate to build the decision diagram of a set family
/// (the structure function from its path sets, the minimal transversals),
/// about 20 bytes each (80 MB). The 20-rotor ring's diagram has 4 620 nodes.
inline constexpr int kMaxDiagramBuildNodes = 1 << 22;

// ---- Mission files -------------------------------------------------------

/// trajectory.duration [s]: one day (battery multirotors fly for an hour).
inline constexpr Bounds kDuration = closed(1e-3, 86'400.0, "s");
/// simulation.integration_step, controller.inner_sample, outer_sample,
/// simulation.output_sample [s].
inline constexpr Bounds kTimeStep = closed(1e-6, 3'600.0, "s");
/// A delay or a hold (fdd.detection_delay, trajectory.hold, the campaign's
/// detection_delays) [s]: at most the longest mission.
inline constexpr Bounds kDelay = closed(0.0, 86'400.0, "s");
/// A distance of the path (trajectory.field_length, field_width,
/// lane_spacing, altitude) [m].
inline constexpr Bounds kDistance = closed(1e-3, 1e6, "m");
/// A speed (trajectory.climb_speed) [m/s], an acceleration
/// (trajectory.max_acceleration) [m/s^2], a turn rate (trajectory.yaw_rate)
/// [rad/s].
inline constexpr Bounds kSpeed = closed(1e-6, 1e3, "m/s");
inline constexpr Bounds kAcceleration = closed(1e-6, 1e3, "m/s^2");
inline constexpr Bounds kTurnRate = closed(1e-6, 1e3, "rad/s");
/// Plant (RK4) steps of one run, trajectory.duration /
/// simulation.integration_step: 1e8 (the reference run has 136 800;
/// a run at the limit takes minutes).
inline constexpr double kMaxPlantSteps = 1e8;
/// Samples recorded per run, trajectory.duration / simulation.output_sample
/// (each holds the state, the references, thrusts and reliabilities: about
/// 350 bytes for 8 rotors) and over all runs of `hamr mission`.
inline constexpr double kMaxRecordedSamples = 4e6;
/// Inner samples per run, trajectory.duration / controller.inner_sample, of
/// `hamr mission --ulog`: each run is recorded at every inner sample (80 bytes
/// for 8 rotors, at most 172 for 31) and written as a ULog of about 300 bytes
/// per sample, so a run's log stays below the reader's kUlogFile (about 600
/// MB at the limit). The reference run has 13 680.
inline constexpr double kMaxTraceSamples = 2e6;
/// The memory the recorded samples of all runs of `hamr mission` (or of one
/// hamr.fly) may need together [bytes]: 4 GiB (hamr::mission::sample_memory
/// per sample: 688 bytes for 8 rotors, 1.4 kB for 31, so for many rotors
/// this binds before kMaxRecordedSamples).
inline constexpr std::uint64_t kMaxMissionMemory = std::uint64_t{4} << 30;
/// Runs of `hamr mission` (the cases of all scenarios together).
inline constexpr std::size_t kMaxMissionRuns = 1'000;

// ---- YAML structure ------------------------------------------------------

/// Longest key of a YAML map [characters].
inline constexpr std::size_t kMaxKeyLength = 200;
/// Deepest nesting of maps and lists (the mission file nests 4 levels).
inline constexpr std::size_t kMaxYamlDepth = 32;

// ---- Campaigns -----------------------------------------------------------

/// Runs a campaign may have unless its file raises `run_limit`.
inline constexpr std::uint64_t kDefaultCampaignRuns = 100'000;
/// The highest `run_limit`. The count alone is not the bound on memory: the
/// plan, the records, the results text and the summary are held in memory
/// (hamr::campaign::campaign_memory estimates them: at most 6.8 kB per run
/// of an octorotor, when every run is listed in the summary), and that
/// estimate must stay within kMaxCampaignMemory (about 600 000 runs).
inline constexpr std::uint64_t kMaxCampaignRuns = 10'000'000;

/// The memory a campaign may plan to hold [bytes]: 4 GiB, checked against
/// hamr::campaign::campaign_memory() before the plan is enumerated (a plan
/// of 1e7 runs, within run_limit, needs up to 70 GB and ended in
/// std::bad_alloc after 20 s). Each MPI rank holds the whole plan.
inline constexpr std::uint64_t kMaxCampaignMemory = std::uint64_t{4} << 30;

/// A campaign's own files read back on resume (results.partial*.csv,
/// summary.json): at most the memory budget.
inline constexpr FileLimit kCampaignFile{"a campaign results file", static_cast<std::size_t>(kMaxCampaignMemory)};

/// Fault-free runs of a campaign per R0 sample and case (`fault_free.runs`),
/// each with its own sensor noise seed: enough for a false-alarm rate of
/// 1e-5 per run, small enough that the run count alone cannot exhaust
/// run_limit's memory budget.
inline constexpr long long kMaxFaultFreeRuns = 100'000;

/// Worker threads per process (`hamr campaign -j`).
inline constexpr long long kMaxThreads = 1024;

// ---- ULog flight logs (hamr::flightlog, docs/flightlog.md) -----------------

/// A ULog file: at most 1 GiB. The reader holds the file, its rows and its
/// strings in memory (at most about 5 times the file size, docs/flightlog.md);
/// the PX4 test logs are 1.6 MB for 31 s of SITL and 0.9 MB for a 20-minute
/// flight.
inline constexpr FileLimit kUlogFile{"a ULog flight log", std::size_t{1} << 30};
/// Formats ('F' messages) of one log: PX4 logs define about 100 (105 in the
/// SITL test log, 82 in the CubeOrange one).
inline constexpr std::size_t kMaxUlogFormats = 10'000;
/// Fields of one format (the largest of the SITL test log has 73), and of all
/// formats together (that log: 1 427 in 105 formats; each costs about 100
/// bytes of memory, 25 times its bytes in the file).
inline constexpr std::size_t kMaxUlogFields = 1'000;
inline constexpr std::size_t kMaxUlogFieldsTotal = 100'000;
/// Format nesting (a field whose type is another format): PX4 nests 2 levels
/// (esc_status -> esc_report). With kMaxUlogName it bounds a flattened column
/// name ("esc[7].esc_rpm") to about 8 x 136 bytes.
inline constexpr std::size_t kMaxUlogNesting = 8;
/// Bytes of a message or field name (PX4's longest: 43).
inline constexpr std::size_t kMaxUlogName = 128;
/// Subscriptions ('A' messages; a msg_id is 16 bits): PX4 logs have 70-90.
inline constexpr std::size_t kMaxUlogSubscriptions = 10'000;
/// Info and multi-info entries ('I', 'M'; PX4: about 200), initial and
/// default parameters ('P', 'Q' in the definitions; PX4: about 1000 each).
inline constexpr std::size_t kMaxUlogInfo = 100'000;
inline constexpr std::size_t kMaxUlogParameters = 100'000;
/// Parameter changes, logged strings and dropouts of the data section
/// (each costs 40-100 bytes of memory; a message of 5 bytes could otherwise
/// cost 20 times its size).
inline constexpr std::size_t kMaxUlogEvents = 1'000'000;

// ---- hamr assess (docs/assess.md) ------------------------------------------

/// Thrust samples `hamr assess` replays, read from the log's in-air part or
/// made by --resample: each keeps n thrusts and n reliabilities (16 n bytes,
/// 128 for 8 rotors: 512 MB at the limit). An hour at 100 Hz is 360 000; at
/// 1 kHz 3.6e6.
inline constexpr double kMaxAssessSamples = 4e6;
/// `hamr assess --resample HZ`: the rate of the uniform grid [Hz].
inline constexpr Bounds kResampleRate = closed(1e-3, 1e4, "Hz");

}  // namespace hamr::limits
