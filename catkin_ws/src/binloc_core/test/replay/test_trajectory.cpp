// Trajectory interpolation, the TRAJ.csv reader and the checks binloc_replay applies.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "binloc/rt/angles.h"
#include "binloc/replay/trajectory.h"

using namespace binloc;

namespace {

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string readError(const std::string& text) {
  try {
    readTrajectoryCsv(writeFile("traj_error.csv", text));
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Trajectory, InterpolatesLinearlyAndUnwrapsTheYaw) {
  Trajectory tr;
  tr.append(0.0, {0.0, 0.0, deg2rad(170.0)});
  tr.append(0.1, {1.0, -2.0, deg2rad(-170.0)});  // +20 deg through +-180, not -340
  const Pose2 p = tr.at(0.05);
  EXPECT_NEAR(p.x, 0.5, 1e-12);
  EXPECT_NEAR(p.y, -1.0, 1e-12);
  EXPECT_NEAR(angleDiff(p.yaw, kPi), 0.0, 1e-12);
  EXPECT_NEAR(angleDiff(tr.at(0.075).yaw, deg2rad(-175.0)), 0.0, 1e-12);
  EXPECT_NEAR(tr.at(0.1).x, 1.0, 1e-12);
  EXPECT_NEAR(tr.at(0.0).yaw, deg2rad(170.0), 1e-12);
  EXPECT_THROW(tr.at(0.1001), std::out_of_range);
  EXPECT_THROW(tr.at(-1e-6), std::out_of_range);
}

TEST(Trajectory, RejectsUnsortedOrNonFiniteSamples) {
  Trajectory tr;
  tr.append(1.0, {});
  EXPECT_THROW(tr.append(1.0, {}), std::invalid_argument);
  EXPECT_THROW(tr.append(0.5, {}), std::invalid_argument);
  EXPECT_THROW(tr.append(2.0, {std::nan(""), 0.0, 0.0}), std::invalid_argument);
}

TEST(Trajectory, ReadsTheCsvForm) {
  const Trajectory tr =
      readTrajectoryCsv(writeFile("traj_ok.csv", "t,x,y,yaw\r\n0,0,0,0\n0.05,0.1,0.2,0.3\n\n0.1,-1e-1,2.5E-1,-3.1\n"));
  ASSERT_EQ(tr.size(), 3u);
  EXPECT_DOUBLE_EQ(tr.pose(2).x, -0.1);
  EXPECT_DOUBLE_EQ(tr.pose(2).y, 0.25);
}

TEST(Trajectory, CsvErrorsNameTheFileAndLine) {
  EXPECT_NE(readError("time,x,y,yaw\n0,0,0,0\n").find("header must be exactly 't,x,y,yaw'"), std::string::npos);
  EXPECT_NE(readError("t,x,y,yaw\n0,0,0\n").find("line 2: expected four numbers"), std::string::npos);
  EXPECT_NE(readError("t,x,y,yaw\n0,0,0,0,5\n").find("line 2"), std::string::npos);
  EXPECT_NE(readError("t,x,y,yaw\n0,0,0,zero\n").find("line 2"), std::string::npos);
  const std::string unsorted = readError("t,x,y,yaw\n0,0,0,0\n0.1,0,0,0\n0.05,0,0,0\n");
  EXPECT_NE(unsorted.find("line 4"), std::string::npos) << unsorted;
  EXPECT_NE(unsorted.find("sorted"), std::string::npos) << unsorted;
  EXPECT_NE(readError("t,x,y,yaw\n").find("no trajectory samples"), std::string::npos);
  EXPECT_THROW(readTrajectoryCsv(::testing::TempDir() + "does_not_exist.csv"), std::runtime_error);
  EXPECT_EQ(readError("t,x,y,yaw\n0,0,0,0\n").find('\n'), std::string::npos);  // one line
}

TEST(Trajectory, ChecksRateAndCoverage) {
  Trajectory tr;
  for (int i = 0; i <= 100; ++i) tr.append(0.05 * i, {});  // 20 Hz for 5 s
  EXPECT_EQ(checkTrajectory(tr, 0.025, 4.975), "");
  EXPECT_NE(checkTrajectory(tr, 0.025, 5.5).find("shorter than the audio"), std::string::npos);
  EXPECT_NE(checkTrajectory(tr, 0.025, 4.975, 25.0).find("too sparse"), std::string::npos);

  Trajectory late;
  for (int i = 1; i <= 100; ++i) late.append(0.05 * i, {});
  EXPECT_NE(checkTrajectory(late, 0.025, 4.975).find("starts at"), std::string::npos);

  Trajectory gap;
  gap.append(0.0, {});
  gap.append(0.05, {});
  gap.append(0.5, {});
  EXPECT_NE(checkTrajectory(gap, 0.025, 0.475).find("0.45 s without a pose after t = 0.05 s"), std::string::npos);
}
