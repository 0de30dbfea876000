// OfflinePipeline: streaming, timing, output frames and rows, against a rendered recording.
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "binloc/rt/angles.h"
#include "binloc/replay/offline_pipeline.h"
#include "recording.h"

using namespace binloc;
using binloc::testing::kemar;

namespace {

const Eigen::Vector2d kSource(1.2, 1.6);  // 2 m at 53 deg in the world

const binloc::testing::Recording& turning() {
  static const auto rec =
      binloc::testing::renderRecording(kSource, binloc::testing::turningHead(deg2rad(30.0)), 3.0, 21);
  return rec;
}

std::vector<EstimateRow> runAtOnce(const binloc::testing::Recording& rec) {
  OfflinePipeline pipeline(kemar(), PipelineParams{});
  for (size_t i = 0; i < rec.trajectory.size(); ++i) pipeline.addPose(rec.trajectory.time(i), rec.trajectory.pose(i));
  pipeline.addAudio(rec.audio.samples.data(), rec.audio.frames());
  std::vector<EstimateRow> rows;
  pipeline.process(&rows);
  return rows;
}

}  // namespace

TEST(OfflinePipeline, LocalisesASourceInTheWorldWhileTheHeadTurns) {
  const auto rows = runAtOnce(turning());
  const size_t windows = turning().audio.frames() / 2205;
  ASSERT_EQ(rows.size(), windows);
  for (size_t k = 0; k < rows.size(); ++k) EXPECT_NEAR(rows[k].t, (k + 0.5) * 0.05, 1e-12);
  EXPECT_TRUE(rows.front().initialised);  // the source is on from the start
  const EstimateRow& last = rows.back();
  ASSERT_TRUE(last.initialised);
  // The head turned by 90 deg: front/back resolved; the azimuth in the world is right and the
  // head-frame estimate maps onto the world one through the head pose.
  const Pose2 pose = turning().trajectory.at(last.t);
  EXPECT_LT(std::abs(angleDiff(std::atan2(last.world.y(), last.world.x()), std::atan2(kSource.y(), kSource.x()))),
            deg2rad(2.0));
  EXPECT_LT((pose.transform(last.head.mean) - last.world).norm(), 1e-12);
  EXPECT_NEAR(last.entropy, entropy(last.head.cov), 1e-12);
  EXPECT_GE(last.hypotheses, 1);
}

TEST(OfflinePipeline, StreamingInChunksEqualsAllAtOnce) {
  const auto& rec = turning();
  const auto reference = runAtOnce(rec);
  OfflinePipeline pipeline(kemar(), PipelineParams{});
  std::mt19937 rng(5);
  std::uniform_int_distribution<size_t> chunk(1, 3000);
  std::vector<EstimateRow> rows;
  size_t frame = 0, pose = 0;
  while (frame < rec.audio.frames()) {
    // Poses arrive a little after the audio they cover, as tf does.
    while (pose < rec.trajectory.size() && rec.trajectory.time(pose) <= frame / rec.audio.sample_rate - 0.03) {
      pipeline.addPose(rec.trajectory.time(pose), rec.trajectory.pose(pose));
      ++pose;
    }
    const size_t n = std::min(chunk(rng), rec.audio.frames() - frame);
    pipeline.addAudio(rec.audio.samples.data() + 2 * frame, n);
    frame += n;
    pipeline.process(&rows);
  }
  EXPECT_LT(rows.size(), reference.size());  // the last windows wait for their poses
  EXPECT_GT(pipeline.pendingWindows(), 0u);
  for (; pose < rec.trajectory.size(); ++pose) pipeline.addPose(rec.trajectory.time(pose), rec.trajectory.pose(pose));
  pipeline.process(&rows);
  EXPECT_EQ(pipeline.pendingWindows(), 0u);
  ASSERT_EQ(rows.size(), reference.size());
  for (size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k].t, reference[k].t);
    EXPECT_EQ(rows[k].initialised, reference[k].initialised);
    EXPECT_EQ(rows[k].head.mean, reference[k].head.mean) << k;
    EXPECT_EQ(rows[k].head.cov, reference[k].head.cov) << k;
  }
}

TEST(OfflinePipeline, SilenceIsPredictOnlyAndRowsStayEmptyBeforeTheSource) {
  auto rec = turning();
  const size_t silent = 10 * 2205;  // the first 10 windows digitally silent
  std::fill(rec.audio.samples.begin(), rec.audio.samples.begin() + 2 * silent, 0.0f);
  const auto rows = runAtOnce(rec);
  for (size_t k = 0; k < 10; ++k) {
    EXPECT_FALSE(rows[k].active);
    EXPECT_FALSE(rows[k].initialised);
  }
  EXPECT_TRUE(rows[10].initialised);
  std::ostringstream line;
  writeEstimateRow(line, rows[0]);
  EXPECT_EQ(line.str(), "0.025,,,,,,,,,\n");
}

TEST(OfflinePipeline, EstimateCsvRowsFollowTheHeader) {
  EXPECT_STREQ(kEstimateCsvHeader, "t,x_head,y_head,cov_xx,cov_xy,cov_yy,entropy,hypotheses,x_world,y_world");
  EstimateRow row;
  row.t = 1.25;
  row.initialised = true;
  row.head.mean << 1.5, -0.5;
  row.head.cov << 0.04, 0.01, 0.01, 0.09;
  row.entropy = 0.3;
  row.hypotheses = 3;
  row.world << 2.0, 4.0;
  std::ostringstream line;
  writeEstimateRow(line, row);
  EXPECT_EQ(line.str(), "1.25,1.5,-0.5,0.04,0.01,0.09,0.3,3,2,4\n");
}
