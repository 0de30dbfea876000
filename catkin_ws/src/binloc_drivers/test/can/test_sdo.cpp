// SDO client against the SDO server over an in-process link whose time is simulated: transfers
// (expedited, segmented, both directions), the drive's aborts decoded to text, time-outs with
// the exact number of retries, toggle errors, and the PDO-mapping rules of the object
// dictionary behind the server.
#include <binloc_drivers/can/canopen_frames.h>
#include <binloc_drivers/can/object_dictionary.h>
#include <binloc_drivers/can/sdo_client.h>
#include <binloc_drivers/can/sdo_server.h>
#include <binloc_drivers/can/sim_drive.h>
#include <gtest/gtest.h>

#include <deque>
#include <functional>

using namespace binloc_drivers::canopen;

namespace {

// A link from client to server and back; `lose` decides which request frames vanish.
class Link {
 public:
  Link()
      : server_(3, od_), client_(3, SdoClient::Options{0.05, 2}, [this](const can_frame& f) {
          to_server_.push_back(f);
          return true;
        }) {
    od_.add(0x1000, 0, 4, Access::kConst, false, 0x00020192);
    od_.add(0x1017, 0, 2, Access::kReadWrite, false, 0);
    od_.add(0x6041, 0, 2, Access::kReadOnly, true, 0x0250);
    od_.add(0x6060, 0, 1, Access::kReadWrite, true, 0, true);
    od_.add(0x2001, 0, 4, Access::kWriteOnly, false, 0);
    od_.addString(0x1008, 0, Access::kConst, "binloc simulated CiA 402 neck drive");
    od_.addString(0x2000, 0, Access::kReadWrite, "");
  }
  // Runs until the transfer ends or `limit` seconds of simulated time pass; returns the time.
  double run(double limit = 2.0) {
    while (client_.busy() && now_ < limit) {
      while (!to_server_.empty()) {
        can_frame req = to_server_.front();
        to_server_.pop_front();
        ++requests_;
        if (lose && lose(req)) continue;
        can_frame resp;
        if (server_.onRequest(req, &resp)) {
          if (corrupt) corrupt(resp);
          client_.onFrame(resp, now_);
        }
      }
      now_ += 0.001;
      client_.step(now_);
    }
    return now_;
  }
  ObjectDictionary od_;
  SdoServer server_;
  SdoClient client_;
  std::deque<can_frame> to_server_;
  std::function<bool(const can_frame&)> lose;
  std::function<void(can_frame&)> corrupt;
  double now_ = 0.0;
  int requests_ = 0;
};

std::vector<uint8_t> le(uint32_t v, int n) {
  std::vector<uint8_t> d(static_cast<size_t>(n));
  putLe(d.data(), v, n);
  return d;
}

}  // namespace

TEST(Sdo, ExpeditedReadAndWrite) {
  Link l;
  ASSERT_TRUE(l.client_.upload(0x1000, 0, 0.0));
  l.run();
  ASSERT_TRUE(l.client_.done());
  ASSERT_TRUE(l.client_.result().ok) << l.client_.result().error;
  EXPECT_EQ(l.client_.result().data, le(0x00020192, 4));
  l.client_.clearResult();
  ASSERT_TRUE(l.client_.download(0x1017, 0, le(250, 2), l.now_));
  l.run();
  ASSERT_TRUE(l.client_.result().ok) << l.client_.result().error;
  EXPECT_EQ(l.od_.get(0x1017, 0), 250);
  l.client_.clearResult();
  ASSERT_TRUE(l.client_.download(0x6060, 0, le(static_cast<uint8_t>(-1), 1), l.now_));
  l.run();
  EXPECT_EQ(l.od_.get(0x6060, 0), -1);  // signed 8-bit
}

TEST(Sdo, SegmentedUploadOfAString) {
  Link l;
  ASSERT_TRUE(l.client_.upload(0x1008, 0, 0.0));
  l.run();
  ASSERT_TRUE(l.client_.result().ok) << l.client_.result().error;
  const std::vector<uint8_t>& d = l.client_.result().data;
  EXPECT_EQ(std::string(d.begin(), d.end()), "binloc simulated CiA 402 neck drive");
  // 35 bytes: initiate + ceil(35 / 7) = 5 segment requests.
  EXPECT_EQ(l.requests_, 6);
}

TEST(Sdo, SegmentedDownloadExactMultipleOfSeven) {
  Link l;
  const std::string text = "neck joint 14b";  // 14 bytes: two full segments, the last one flagged
  ASSERT_TRUE(l.client_.download(0x2000, 0, std::vector<uint8_t>(text.begin(), text.end()), 0.0));
  l.run();
  ASSERT_TRUE(l.client_.result().ok) << l.client_.result().error;
  EXPECT_EQ(l.od_.getString(0x2000, 0), text);
  EXPECT_EQ(l.requests_, 3);
}

TEST(Sdo, AbortsAreDecodedAndNotRetried) {
  struct Case {
    bool read;
    uint16_t index;
    uint8_t sub;
    std::vector<uint8_t> data;
    uint32_t code;
    const char* text;
  };
  const Case cases[] = {
      {true, 0x6099, 0, {}, 0x06020000, "object does not exist"},
      {true, 0x1000, 5, {}, 0x06090011, "sub-index does not exist"},
      {false, 0x6041, 0, le(6, 2), 0x06010002, "attempt to write a read only object"},
      {true, 0x2001, 0, {}, 0x06010001, "attempt to read a write only object"},
      {false, 0x1017, 0, le(1, 4), 0x06070012, "length of service parameter too high"},
      {false, 0x1017, 0, le(1, 1), 0x06070013, "length of service parameter too low"},
  };
  for (const Case& c : cases) {
    Link l;
    c.read ? l.client_.upload(c.index, c.sub, 0.0) : l.client_.download(c.index, c.sub, c.data, 0.0);
    l.run();
    const SdoClient::Result& r = l.client_.result();
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.abort_code, c.code);
    EXPECT_NE(r.error.find(c.text), std::string::npos) << r.error;
    EXPECT_EQ(r.attempts, 1);
    EXPECT_EQ(l.client_.retries(), 0u);
  }
}

TEST(Sdo, TimeoutRetriesABoundedNumberOfTimes) {
  Link l;
  l.lose = [](const can_frame& f) { return sdo::commandSpecifier(f) != sdo::kCsAbort; };  // server deaf
  ASSERT_TRUE(l.client_.upload(0x1000, 0, 0.0));
  const double t = l.run();
  const SdoClient::Result& r = l.client_.result();
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.abort_code, sdo::kAbortTimeout);
  EXPECT_EQ(r.attempts, 3);  // first try + max_retries (2)
  EXPECT_EQ(l.client_.retries(), 2u);
  EXPECT_EQ(l.client_.timeouts(), 3u);
  EXPECT_NEAR(t, 3 * 0.05, 0.005);
  EXPECT_NE(r.error.find("read 0x1000:00 on node 3: no answer after 3 attempts of 50 ms"), std::string::npos)
      << r.error;
}

TEST(Sdo, ALostFrameIsRecoveredByARetry) {
  Link l;
  int n = 0;
  l.lose = [&](const can_frame& f) { return sdo::commandSpecifier(f) == sdo::kCcsUploadSegment && ++n == 2; };
  ASSERT_TRUE(l.client_.upload(0x1008, 0, 0.0));
  l.run();
  ASSERT_TRUE(l.client_.result().ok) << l.client_.result().error;
  const std::vector<uint8_t>& d = l.client_.result().data;
  EXPECT_EQ(std::string(d.begin(), d.end()), "binloc simulated CiA 402 neck drive");
  EXPECT_EQ(l.client_.result().attempts, 2);
}

TEST(Sdo, ToggleErrorAbortsTheTransfer) {
  Link l;
  l.corrupt = [](can_frame& f) {
    if (sdo::commandSpecifier(f) == sdo::kScsUploadSegment) f.data[0] ^= 0x10;  // flip the toggle
  };
  ASSERT_TRUE(l.client_.upload(0x1008, 0, 0.0));
  l.run();
  EXPECT_FALSE(l.client_.result().ok);
  EXPECT_EQ(l.client_.result().abort_code, sdo::kAbortToggle);
}

TEST(Sdo, AnEndlessSegmentedDownloadIsCutOff) {
  // A peer that keeps sending segments without the last-segment bit: the server aborts.
  ObjectDictionary od;
  od.addString(0x2000, 0, Access::kReadWrite, "");
  SdoServer server(3, od);
  can_frame resp;
  ASSERT_TRUE(server.onRequest(sdo::initiate(0x603, sdo::kCcsInitiateDownload << 5, 0x2000, 0, nullptr), &resp));
  bool toggle = false;
  int segments = 0;
  for (; segments < 2000; ++segments) {
    const uint8_t seven[7] = {'x', 'x', 'x', 'x', 'x', 'x', 'x'};
    ASSERT_TRUE(server.onRequest(sdo::segment(0x603, static_cast<uint8_t>(toggle << 4), seven), &resp));
    if (sdo::commandSpecifier(resp) == sdo::kCsAbort) break;
    toggle = !toggle;
  }
  EXPECT_EQ(sdo::abortCode(resp), sdo::kAbortOutOfMemory);
  EXPECT_EQ(segments, static_cast<int>(sdo::kMaxSegmentedBytes / 7));
}

TEST(Sdo, OnlyOneTransferAtATime) {
  Link l;
  ASSERT_TRUE(l.client_.upload(0x1000, 0, 0.0));
  EXPECT_FALSE(l.client_.upload(0x1017, 0, 0.0));
  EXPECT_FALSE(l.client_.download(0x1017, 0, {}, 0.0));
}

// The simulated drive's object dictionary enforces CiA 301's PDO re-mapping procedure.
TEST(SdoPdoMapping, TheDriveEnforcesTheRemappingOrder) {
  SimDriveConfig c;
  c.node_id = 4;
  SimDrive drive(c);
  ObjectDictionary& od = drive.objects();
  // Mapping a valid PDO (TPDO1 is valid at power-on) is refused; invalidate it first.
  EXPECT_EQ(od.sdoWrite(0x1A00, 0, le(0, 1)), sdo::kAbortDeviceState);
  ASSERT_EQ(od.sdoWrite(0x1800, 1, le(0x184 | kPdoCobInvalid, 4)), 0u);
  // Entries only while sub 0 is 0.
  EXPECT_EQ(od.sdoWrite(0x1A00, 1, le(0x60640020, 4)), sdo::kAbortDeviceState);
  ASSERT_EQ(od.sdoWrite(0x1A00, 0, le(0, 1)), 0u);
  EXPECT_EQ(od.sdoWrite(0x1A00, 1, le(0x10000020, 4)), sdo::kAbortNotMappable);  // 0x1000 not mappable
  EXPECT_EQ(od.sdoWrite(0x1A00, 1, le(0x60640010, 4)), sdo::kAbortNotMappable);  // wrong length
  ASSERT_EQ(od.sdoWrite(0x1A00, 1, le(0x60640020, 4)), 0u);
  ASSERT_EQ(od.sdoWrite(0x1A00, 2, le(0x606C0020, 4)), 0u);
  ASSERT_EQ(od.sdoWrite(0x1A00, 3, le(0x60410010, 4)), 0u);
  EXPECT_EQ(od.sdoWrite(0x1A00, 0, le(3, 1)), sdo::kAbortPdoLength);  // 80 bits > 64
  EXPECT_EQ(od.sdoWrite(0x1A00, 0, le(2, 1)), 0u);
  EXPECT_EQ(od.sdoWrite(0x1800, 2, le(241, 1)), sdo::kAbortValueRange);
  EXPECT_EQ(od.sdoWrite(0x6060, 0, le(7, 1)), sdo::kAbortValueRange);  // interpolated position: not offered
}
