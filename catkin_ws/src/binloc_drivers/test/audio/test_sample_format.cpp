#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <vector>

#include "binloc_drivers/audio/sample_format.h"

using namespace binloc_drivers::audio;

TEST(SampleFormat, ParsesAlsaNamesOnly) {
  SampleFormat f{};
  EXPECT_TRUE(parseFormat("S16_LE", &f));
  EXPECT_EQ(f, SampleFormat::kS16LE);
  EXPECT_TRUE(parseFormat("FLOAT_LE", &f));
  EXPECT_EQ(f, SampleFormat::kFloatLE);
  EXPECT_FALSE(parseFormat("s16_le", &f));
  EXPECT_FALSE(parseFormat("S24_3LE", &f));
  EXPECT_EQ(std::string(formatName(SampleFormat::kS32LE)), "S32_LE");
  EXPECT_TRUE(formatFromCode(3, &f));
  EXPECT_EQ(f, SampleFormat::kFloatLE);
  EXPECT_FALSE(formatFromCode(0, &f));
  EXPECT_FALSE(formatFromCode(4, &f));
}

TEST(SampleFormat, S16IsExactAndMapsChannels) {
  // Two frames of three device channels; publish channels 2 and 0.
  const int16_t in[] = {-32768, 1, 32767, 16384, -1, -16384};
  float out[4];
  convertToFloat(SampleFormat::kS16LE, in, 2, 3, {2, 0}, out);
  EXPECT_EQ(out[0], 32767.0f / 32768.0f);
  EXPECT_EQ(out[1], -1.0f);
  EXPECT_EQ(out[2], -0.5f);
  EXPECT_EQ(out[3], 0.5f);
}

TEST(SampleFormat, S32RoundsOnceToFloat) {
  const int32_t in[] = {std::numeric_limits<int32_t>::min(), std::numeric_limits<int32_t>::max(), 1 << 30, 123456789};
  float out[4];
  convertToFloat(SampleFormat::kS32LE, in, 4, 1, {0}, out);
  EXPECT_EQ(out[0], -1.0f);
  EXPECT_EQ(out[1], 1.0f);  // (2^31 - 1) / 2^31 rounds up to 1 in float32
  EXPECT_EQ(out[2], 0.5f);
  EXPECT_EQ(out[3], static_cast<float>(123456789.0 / 2147483648.0));
}

TEST(SampleFormat, FloatIsCopiedBitForBit) {
  const float in[] = {0.1f, -1.5f, std::numeric_limits<float>::denorm_min(), -0.0f};
  float out[4];
  convertToFloat(SampleFormat::kFloatLE, in, 2, 2, {0, 1}, out);
  EXPECT_EQ(0, memcmp(in, out, sizeof in));
}

TEST(SampleFormat, FromFloatRoundsClipsAndRoundTrips) {
  const float in[] = {0.5f, -1.0f, 1.0f, 1.5f, -2.0f, 1.0f / 65536.0f, 3.0f / 65536.0f};
  int16_t s16[7];
  EXPECT_EQ(convertFromFloat(SampleFormat::kS16LE, in, 7, s16), 3u);  // 1.0 is just over the top
  EXPECT_EQ(s16[0], 16384);
  EXPECT_EQ(s16[1], -32768);
  EXPECT_EQ(s16[2], 32767);
  EXPECT_EQ(s16[3], 32767);
  EXPECT_EQ(s16[4], -32768);
  EXPECT_EQ(s16[5], 0);  // half a step rounds to even
  EXPECT_EQ(s16[6], 2);
  int32_t s32[2];
  EXPECT_EQ(convertFromFloat(SampleFormat::kS32LE, in, 2, s32), 0u);
  EXPECT_EQ(s32[0], 1 << 30);
  EXPECT_EQ(s32[1], std::numeric_limits<int32_t>::min());
  // Every int16 survives int16 -> float -> int16.
  std::vector<int16_t> all(65536);
  for (int i = 0; i < 65536; ++i) all[i] = static_cast<int16_t>(i - 32768);
  std::vector<float> f(65536);
  convertToFloat(SampleFormat::kS16LE, all.data(), 65536, 1, {0}, f.data());
  std::vector<int16_t> back(65536);
  EXPECT_EQ(convertFromFloat(SampleFormat::kS16LE, f.data(), 65536, back.data()), 0u);
  EXPECT_EQ(back, all);
}
