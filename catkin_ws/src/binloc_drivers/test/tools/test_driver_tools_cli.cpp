// The command lines of the drivers' executables (binloc/io/cli.h): --help exits 0 listing every
// option, a default and the exit statuses (binloc_can_bus --help and binloc_can_sim --help once
// failed with "missing value after --help"); --version prints package.xml's version; an unknown
// option exits 2 naming it on one line.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "binloc/testing/cli_expectations.h"

namespace {

using namespace binloc_test;

const std::vector<CliTool>& tools() {
  static const std::vector<CliTool> t = {
      {BINLOC_CAN_BUS_EXE, {"--socket", "--drop", "--delay-ms", "--seed"}, {"=/tmp/binloc_can.sock", "drop RATE"}},
      {BINLOC_CAN_SIM_EXE,
       {"--socket", "--node-id", "--initial-position", "--counts-per-rev", "--stop-min", "--stop-max"},
       {"=409600", "heartbeat-stop"}},
      {BINLOC_CAN_BENCH_EXE, {"--seconds", "--sync-ms", "--rt"}, {"=10"}},
      {BINLOC_FAKE_AUDIO_FEEDER_EXE,
       {"--shm", "--format", "--rate", "--channels", "--signal", "--lead-ms", "--duration", "--stall-at", "--stall-for",
        "--gap-at", "--gap-for", "--suspend-at", "--suspend-for", "--check-raw"},
       {"=/binloc_fake_audio", "=44100"}},
  };
  return t;
}

// --help lists every option, the defaults, the CSV columns and the exit statuses; --version is the
// package's; an unknown option is named with exit status 2.
TEST(DriverToolsCli, EveryToolHasTheStandardCommandLine) {
  for (const CliTool& tool : tools()) expectStandardCommandLine(tool, BINLOC_DRIVERS_PACKAGE_XML);
}

// roslaunch appends __name:= and __log:=: the feeder, run as a node, ignores them.
TEST(DriverToolsCli, TheFeederIgnoresRoslaunchArguments) {
  const CommandRun r =
      runCommand(std::string(BINLOC_FAKE_AUDIO_FEEDER_EXE) + " --help __name:=feeder __log:=/tmp/x.log");
  EXPECT_EQ(r.status, 0) << r.err;
  const CommandRun bad = runCommand(std::string(BINLOC_FAKE_AUDIO_FEEDER_EXE) + " --format S8 __name:=feeder");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--format S8"), std::string::npos) << bad.err;
}

}  // namespace
