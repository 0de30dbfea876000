// The command lines of binloc_azimuth, binloc_replay and binloc_sim (binloc/io/cli.h): --help
// exits 0 listing every option, a default, the CSV columns written and the exit statuses;
// --version prints package.xml's version; an unknown option exits 2 naming it on one line.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "binloc/testing/cli_expectations.h"

namespace {

using namespace binloc_test;

const std::vector<CliTool>& tools() {
  static const std::vector<CliTool> t = {
      {BINLOC_AZIMUTH_EXE,
       {"--wav", "--out", "--hrtf", "--params"},
       {"=/usr/share/libmysofa/MIT_KEMAR_normal_pinna.sofa", "t,azimuth_deg,peak2_deg,active,statistic",
        "Exit status: 0 on success; 1 on bad input"}},
      {BINLOC_REPLAY_EXE,
       {"--wav", "--trajectory", "--bag", "--audio-topic", "--world-frame", "--head-frame", "--max-tf-gap", "--out",
        "--hrtf", "--params", "--export-wav", "--export-trajectory"},
       {"=/binloc/audio", "=0.25", "t,x_head,y_head,cov_xx,cov_xy,cov_yy,entropy,hypotheses,x_world,y_world",
        "Exit status: 0 on success; 1 on bad input"}},
      {BINLOC_SIM_EXE,
       {"--scenario", "--strategy", "--seed", "--out", "--hypotheses"},
       {"REQUIRED", "t,head_x,head_y,head_yaw,neck,", "t,index,weight,x_world,y_world,cov_xx,cov_xy,cov_yy",
        "Exit status: 0 on success; 1 on bad input"}},
  };
  return t;
}

// --help lists every option, the defaults, the CSV columns and the exit statuses; --version is the
// package's; an unknown option is named with exit status 2.
TEST(ToolsCli, EveryToolHasTheStandardCommandLine) {
  for (const CliTool& tool : tools()) expectStandardCommandLine(tool, BINLOC_PACKAGE_XML);
}

// A missing required option, a value of the wrong type or out of range, an exclusion: named too.
TEST(ToolsCli, AMissingMistypedOrConflictingValueIsNamed) {
  const std::string sim = BINLOC_SIM_EXE, replay = BINLOC_REPLAY_EXE;
  for (const auto& [args, named] : std::vector<std::pair<std::string, std::string>>{
           {sim + " --scenario x.yaml --strategy static --out x.csv", "--seed is required"},
           {sim + " --scenario x.yaml --strategy static --seed one --out x.csv", "--seed"},
           {replay + " --bag b.bag --out x.csv --max-tf-gap -1", "--max-tf-gap"},
           {replay + " --wav a.wav --bag b.bag --out x.csv", "--wav excludes --bag"},
           {replay + " --wav a.wav --trajectory t.csv --audio-topic /a --out x.csv", "--audio-topic requires --bag"},
           {replay + " --wav a.wav --trajectory t.csv", "give --out"}}) {
    const CommandRun r = runCommand(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find(named), std::string::npos) << args << ": " << r.err;
  }
}

}  // namespace
