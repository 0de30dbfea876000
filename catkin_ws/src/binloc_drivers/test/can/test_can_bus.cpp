// The bus layer: URL handling, the SocketCAN back end's failure here, the simulated bus
// (fan-out to every other node in order, filters, error frames and the bus state machine,
// bus-off with restart, restart policy, disconnect, drop, delay) and the candump trace format
// (checked against can-utils' own parser, log2long, when it is installed).
#include <binloc_drivers/can/can_bus.h>
#include <binloc_drivers/can/candump_trace.h>
#include <binloc_drivers/can/error_frames.h>
#include <binloc_drivers/can/sim_can_bus.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <thread>

#include "sim_bus_fixture.h"

using namespace binloc_drivers::can;
using binloc_drivers::test::dataFrame;
using binloc_drivers::test::uniqueSocketPath;
using Clock = std::chrono::steady_clock;

namespace {

class SimBusTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = uniqueSocketPath("bus");
    bus_.reset(new SimCanBus(path_, 7));
    bus_->start();
  }
  std::unique_ptr<CanBus> client(const BusOptions& o = {}) { return CanBus::open("sim:" + path_, o); }
  // Waits until the bus has handled `written` frames in total since the start of the test.
  void settle(uint64_t written) { ASSERT_TRUE(bus_->waitIdle(written, std::chrono::seconds(2))); }
  // The bus counts a client only once its connection is accepted.
  void waitClients(int n) {
    for (int i = 0; i < 200 && bus_->stats().clients < n; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    ASSERT_EQ(bus_->stats().clients, n);
  }
  std::string path_;
  std::unique_ptr<SimCanBus> bus_;
};

}  // namespace

TEST(CanBusUrl, RejectsBadUrlsWithAReason) {
  std::string why;
  EXPECT_FALSE(isValidBusUrl("can0", &why));
  EXPECT_NE(why.find("socketcan:<iface> or sim:<socket path>"), std::string::npos);
  EXPECT_FALSE(isValidBusUrl("sim:", &why));
  EXPECT_FALSE(isValidBusUrl("sim:/" + std::string(200, 'x'), &why));
  EXPECT_FALSE(isValidBusUrl("socketcan:", &why));
  EXPECT_TRUE(isValidBusUrl("socketcan:can0"));
  EXPECT_TRUE(isValidBusUrl("sim:/tmp/binloc_can.sock"));
  EXPECT_THROW(CanBus::open("tcp://x"), CanBusError);
}

TEST(CanBusUrl, SocketCanFailsWithAClearMessageWhereItCannotOpen) {
  // This machine's kernel has no AF_CAN; a machine that has it but no can0 says so instead.
  try {
    CanBus::open("socketcan:can0");
    GTEST_SKIP() << "socketcan:can0 exists here";
  } catch (const CanBusError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("socketcan:can0: ", 0), 0u) << m;
    const bool no_af_can =
        m.find("AF_CAN not supported by this kernel: load the can/can-raw modules or use sim:/path") !=
        std::string::npos;
    const bool no_iface = m.find("no CAN interface can0") != std::string::npos;
    EXPECT_TRUE(no_af_can || no_iface) << m;
  }
}

TEST(CanBusUrl, SimWithoutServerSaysHowToStartIt) {
  const std::string path = uniqueSocketPath("absent");
  try {
    CanBus::open("sim:" + path);
    FAIL() << "connected to a bus that does not exist";
  } catch (const CanBusError& e) {
    EXPECT_NE(std::string(e.what()).find("binloc_can_bus --socket " + path), std::string::npos) << e.what();
  }
}

TEST_F(SimBusTest, DeliversToEveryOtherNodeInOrder) {
  auto a = client(), b = client(), c = client();
  waitClients(3);
  for (int i = 0; i < 150; ++i) {
    ASSERT_TRUE(a->write(dataFrame(0x181, {static_cast<uint8_t>(i), static_cast<uint8_t>(i >> 8)})));
    if (i % 10 == 0) {
      ASSERT_TRUE(b->write(dataFrame(0x281, {static_cast<uint8_t>(i)})));
    }
  }
  settle(165);
  // b and c see a's frames in a's order; c sees b's frames too; nobody hears itself.
  can_frame f;
  int next = 0;
  while (b->read(&f, 0) == ReadStatus::kFrame) {
    ASSERT_EQ(f.can_id, 0x181u);
    EXPECT_EQ(f.data[0] | (f.data[1] << 8), next++);
  }
  EXPECT_EQ(next, 150);
  int from_a = 0, from_b = 0;
  while (c->read(&f, 0) == ReadStatus::kFrame) {
    if (f.can_id == 0x181) {
      EXPECT_EQ(f.data[0] | (f.data[1] << 8), from_a++);
    } else if (f.can_id == 0x281) {
      EXPECT_EQ(f.data[0], 10 * from_b++);
    }
  }
  EXPECT_EQ(from_a, 150);
  EXPECT_EQ(from_b, 15);
  int to_a = 0;
  while (a->read(&f, 0) == ReadStatus::kFrame) ++to_a;
  EXPECT_EQ(to_a, 15);  // only b's frames
}

TEST_F(SimBusTest, ReadTimesOutAfterTheRequestedTime) {
  auto a = client();
  can_frame f;
  const auto t0 = Clock::now();
  EXPECT_EQ(a->read(&f, 60), ReadStatus::kTimeout);
  const double waited = std::chrono::duration<double>(Clock::now() - t0).count();
  EXPECT_GE(waited, 0.055);
  EXPECT_LT(waited, 0.5);
}

TEST_F(SimBusTest, FiltersSelectFramesLikeTheKernel) {
  BusOptions o;
  o.filters.push_back(CanFilter{0x181, CAN_SFF_MASK});
  o.filters.push_back(CanFilter{0x700, 0x780});  // every heartbeat
  auto rx = client(o), tx = client();
  waitClients(2);
  for (canid_t id : {0x181u, 0x182u, 0x701u, 0x77Fu, 0x281u}) ASSERT_TRUE(tx->write(dataFrame(id, {1})));
  settle(5);
  can_frame f;
  std::vector<canid_t> got;
  while (rx->read(&f, 0) == ReadStatus::kFrame) got.push_back(f.can_id);
  EXPECT_EQ(got, (std::vector<canid_t>{0x181u, 0x701u, 0x77Fu}));
  EXPECT_EQ(rx->counters().rx_filtered, 2u);
}

TEST_F(SimBusTest, ErrorFramesDriveTheBusStateAndObeyTheMask) {
  BusOptions no_crtl;
  no_crtl.error_mask = kDefaultErrorMask & ~CAN_ERR_CRTL;
  auto a = client(), masked = client(no_crtl);
  waitClients(2);
  can_frame e, f;
  ASSERT_TRUE(makeErrorFrame("warning", &e));
  EXPECT_EQ(bus_->injectErrorFrame("all", e), 2);
  EXPECT_EQ(a->read(&f, 500), ReadStatus::kErrorFrame);
  EXPECT_EQ(a->state(), BusState::kWarning);
  EXPECT_NE(a->lastError().find("warning"), std::string::npos);
  makeErrorFrame("passive", &e);
  bus_->injectErrorFrame("all", e);
  EXPECT_EQ(a->read(&f, 500), ReadStatus::kErrorFrame);
  EXPECT_EQ(a->state(), BusState::kPassive);
  makeErrorFrame("active", &e);
  bus_->injectErrorFrame("all", e);
  EXPECT_EQ(a->read(&f, 500), ReadStatus::kErrorFrame);
  EXPECT_EQ(a->state(), BusState::kActive);
  EXPECT_EQ(a->counters().error_frames, 3u);
  // The masked client never sees controller errors: no frame, state unchanged.
  EXPECT_EQ(masked->read(&f, 50), ReadStatus::kTimeout);
  EXPECT_EQ(masked->state(), BusState::kActive);
  EXPECT_EQ(masked->counters().error_frames, 0u);
}

TEST_F(SimBusTest, BusOffCutsANodeThenTheControllerRestarts) {
  auto master = client(), drive = client();
  ASSERT_TRUE(drive->write(dataFrame(0x705, {0x05})));  // heartbeat: the bus learns node 5
  settle(1);
  can_frame f;
  ASSERT_EQ(master->read(&f, 500), ReadStatus::kFrame);
  EXPECT_EQ(bus_->busOff("master", std::chrono::milliseconds(150)), 1);
  ASSERT_EQ(master->read(&f, 500), ReadStatus::kErrorFrame);
  EXPECT_EQ(master->state(), BusState::kBusOff);
  EXPECT_FALSE(master->write(dataFrame(0x080, {})));
  EXPECT_NE(master->lastError().find("bus-off"), std::string::npos);
  ASSERT_TRUE(drive->write(dataFrame(0x705, {0x05})));  // not heard by a bus-off node
  settle(2);
  // The restart frame arrives after the bus-off time and nothing in between.
  const auto t0 = Clock::now();
  ASSERT_EQ(master->read(&f, 1000), ReadStatus::kErrorFrame);
  EXPECT_GE(std::chrono::duration<double>(Clock::now() - t0).count(), 0.1);
  EXPECT_TRUE(f.can_id & CAN_ERR_RESTARTED);
  EXPECT_EQ(master->state(), BusState::kActive);
  EXPECT_EQ(master->counters().bus_off, 1u);
  EXPECT_EQ(master->counters().restarts, 1u);
  EXPECT_TRUE(master->write(dataFrame(0x080, {})));
  settle(3);
  EXPECT_EQ(drive->read(&f, 500), ReadStatus::kFrame);
  EXPECT_EQ(f.can_id, 0x080u);
}

TEST_F(SimBusTest, ABusOffWithoutRestartStaysOffAndNamesTheRestartCommandUntilTheControllerRestarts) {
  // As on a kernel without restart-ms: reopening the socket would restart nothing, so the bus
  // is reported off until CAN_ERR_RESTARTED, and the operator is told how to restart it.
  BusOptions o;
  o.restart_timeout_ms = 80;
  auto a = client(o);
  waitClients(1);
  bus_->busOff("all", std::chrono::milliseconds(0));
  can_frame f;
  ASSERT_EQ(a->read(&f, 500), ReadStatus::kErrorFrame);
  ASSERT_EQ(a->state(), BusState::kBusOff);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(a->read(&f, 50), ReadStatus::kTimeout);
  EXPECT_EQ(a->state(), BusState::kBusOff);  // still off: no reopen, no pretended restart
  EXPECT_EQ(a->counters().reopens, 0u);
  EXPECT_FALSE(a->write(dataFrame(0x080, {})));
  EXPECT_NE(a->lastError().find("bus-off for more than 80 ms and the controller has not restarted: restart it on the "
                                "simulated bus"),
            std::string::npos)
      << a->lastError();
  std::string reply;
  ASSERT_TRUE(bus_->execute("restart all", &reply)) << reply;
  ASSERT_EQ(a->read(&f, 500), ReadStatus::kErrorFrame);
  EXPECT_TRUE(f.can_id & CAN_ERR_RESTARTED);
  EXPECT_EQ(a->state(), BusState::kActive);
  EXPECT_EQ(a->counters().restarts, 1u);
}

TEST_F(SimBusTest, BusErrorFloodsStayOutOfTheDefaultMaskAsOnAKernel) {
  // The frames drivers send for bus errors (PROT | BUSERROR) and for some missing ACKs (ACK
  // alone): the kernel delivers a frame when any of its classes is in the mask.
  can_frame bus_error, ack;
  ASSERT_TRUE(makeErrorFrame("protocol", &bus_error));
  ASSERT_TRUE(makeErrorFrame("ack", &ack));
  EXPECT_EQ(bus_error.can_id & CAN_ERR_MASK, static_cast<canid_t>(CAN_ERR_PROT | CAN_ERR_BUSERROR));
  EXPECT_EQ(ack.can_id & CAN_ERR_MASK, static_cast<canid_t>(CAN_ERR_ACK));
  BusOptions wants_protocol;
  wants_protocol.error_mask = CAN_ERR_PROT;
  auto a = client(), b = client(wants_protocol);
  waitClients(2);
  can_frame e, f;
  makeErrorFrame("warning", &e);
  bus_->injectErrorFrame("all", e);
  ASSERT_EQ(a->read(&f, 500), ReadStatus::kErrorFrame);
  const std::string warning = a->lastError();
  for (int i = 0; i < 20; ++i) {
    bus_->injectErrorFrame("all", bus_error);
    bus_->injectErrorFrame("all", ack);
  }
  EXPECT_EQ(a->read(&f, 100), ReadStatus::kTimeout);
  EXPECT_EQ(a->counters().error_frames, 1u);  // the warning only
  EXPECT_EQ(a->lastError(), warning);         // not overwritten by the flood
  EXPECT_EQ(a->state(), BusState::kWarning);
  // A mask with PROT gets every bus error (its class is in the mask), not the ACK-only ones.
  int delivered = 0;
  while (b->read(&f, 100) == ReadStatus::kErrorFrame) ++delivered;
  EXPECT_EQ(delivered, 20);
}

TEST_F(SimBusTest, DisconnectClosesANodeWhichCanReopen) {
  auto master = client(), drive = client();
  ASSERT_TRUE(drive->write(dataFrame(0x703, {0x7F})));
  settle(1);
  EXPECT_EQ(bus_->disconnect("3"), 1);
  can_frame f;
  EXPECT_EQ(drive->read(&f, 500), ReadStatus::kClosed);
  EXPECT_EQ(drive->state(), BusState::kClosed);
  EXPECT_FALSE(drive->write(dataFrame(0x703, {0x7F})));
  EXPECT_TRUE(drive->reopen());
  waitClients(2);
  EXPECT_TRUE(drive->write(dataFrame(0x703, {0x7F})));
  settle(2);
  EXPECT_EQ(master->read(&f, 0), ReadStatus::kFrame);  // the first heartbeat
  EXPECT_EQ(master->read(&f, 0), ReadStatus::kFrame);  // the one after the reconnection
}

// Sends 1000 numbered frames from one client through `bus` and returns the numbers another
// client received, reading as it goes so that no receive buffer overflows.
static std::vector<int> sendThrough(SimCanBus& bus, CanBus& tx, CanBus& rx) {
  std::vector<int> kept;
  can_frame f;
  auto drain = [&] {
    while (rx.read(&f, 0) == ReadStatus::kFrame) kept.push_back(f.data[0] | (f.data[1] << 8));
  };
  for (int i = 0; i < 1000; ++i) {
    EXPECT_TRUE(tx.write(dataFrame(0x181, {static_cast<uint8_t>(i), static_cast<uint8_t>(i >> 8)})));
    if (i % 50 == 49) {
      EXPECT_TRUE(bus.waitIdle(static_cast<uint64_t>(i + 1), std::chrono::seconds(2)));
      drain();
    }
  }
  drain();
  return kept;
}

TEST_F(SimBusTest, DropIsRandomButReproducible) {
  std::string reply;
  ASSERT_TRUE(bus_->execute("drop 0.3", &reply)) << reply;
  auto a = client(), b = client();
  waitClients(2);
  const std::vector<int> kept = sendThrough(*bus_, *a, *b);
  // Binomial(1000, 0.7): mean 700, sd 14.5; 5 sd either side.
  EXPECT_NEAR(static_cast<double>(kept.size()), 700.0, 73.0);
  EXPECT_EQ(bus_->stats().dropped + kept.size(), 1000u);
  EXPECT_EQ(bus_->stats().overruns, 0u);
  EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end()));
  // The same seed drops the same frames.
  SimCanBus again(uniqueSocketPath("drop2"), 7);
  again.setDropRate(0.3);
  again.start();
  auto a2 = CanBus::open("sim:" + again.path()), b2 = CanBus::open("sim:" + again.path());
  for (int i = 0; i < 200 && again.stats().clients < 2; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  EXPECT_EQ(sendThrough(again, *a2, *b2), kept);
}

TEST_F(SimBusTest, DelayHoldsFramesAndKeepsTheirOrder) {
  std::string reply;
  ASSERT_TRUE(bus_->execute("delay 80", &reply)) << reply;
  auto a = client(), b = client();
  waitClients(2);
  const auto t0 = Clock::now();
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(a->write(dataFrame(0x181, {static_cast<uint8_t>(i)})));
  can_frame f;
  ASSERT_EQ(b->read(&f, 1000), ReadStatus::kFrame);
  EXPECT_GE(std::chrono::duration<double>(Clock::now() - t0).count(), 0.075);
  EXPECT_EQ(f.data[0], 0);
  for (int i = 1; i < 5; ++i) {
    ASSERT_EQ(b->read(&f, 1000), ReadStatus::kFrame);
    EXPECT_EQ(f.data[0], i);
  }
}

TEST_F(SimBusTest, CommandsAreValidated) {
  std::string reply;
  EXPECT_FALSE(bus_->execute("drop 2", &reply));
  EXPECT_FALSE(bus_->execute("busoff -1", &reply));
  EXPECT_FALSE(bus_->execute("error sparks", &reply));
  EXPECT_FALSE(bus_->execute("disconnect 300", &reply));
  EXPECT_NE(reply.find("bad target"), std::string::npos);
  EXPECT_FALSE(bus_->execute("explode", &reply));
  EXPECT_TRUE(bus_->execute("status", &reply));
  EXPECT_EQ(reply.rfind("clients 0", 0), 0u) << reply;
}

TEST(SimBusSocket, ReplacesAStaleSocketAndRefusesALiveOne) {
  const std::string path = uniqueSocketPath("stale");
  {  // leave a stale socket file behind, as a killed bus would
    const int fd = ::socket(AF_UNIX, SOCK_SEQPACKET, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::strncpy(addr.sun_path, path.c_str(), sizeof(addr.sun_path) - 1);
    ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)), 0);
    ::close(fd);
  }
  SimCanBus first(path);
  EXPECT_NO_THROW(first.start());
  SimCanBus second(path);
  try {
    second.start();
    FAIL() << "two buses on one path";
  } catch (const CanBusError& e) {
    EXPECT_NE(std::string(e.what()).find("already serving"), std::string::npos);
  }
  first.stop();
  EXPECT_NE(::access(path.c_str(), F_OK), 0);  // the socket file is removed
}

TEST(Candump, FormatsLikeCandumpL) {
  EXPECT_EQ(formatCandumpLine(dataFrame(0x123, {0xDE, 0xAD, 0xBE, 0xEF}), 1436509052.249713, "can0"),
            "(1436509052.249713) can0 123#DEADBEEF");
  can_frame eff = dataFrame(0x12345678 | CAN_EFF_FLAG, {1, 2});
  EXPECT_EQ(formatCandumpLine(eff, 1.5, "can0"), "(0000000001.500000) can0 12345678#0102");
  can_frame rtr = dataFrame(0x123 | CAN_RTR_FLAG, {});
  EXPECT_EQ(formatCandumpLine(rtr, 2.0, "can0"), "(0000000002.000000) can0 123#R");
  can_frame err;
  makeErrorFrame("busoff", &err);
  EXPECT_EQ(formatCandumpLine(err, 3.0, "simcan"), "(0000000003.000000) simcan 20000040#0000000000000000");
  EXPECT_EQ(formatCandumpLine(dataFrame(0x080, {}), 4.0, "can0"), "(0000000004.000000) can0 080#");
}

TEST(Candump, ParsesWhatItFormats) {
  for (const can_frame& f : {dataFrame(0x7FF, {1, 2, 3, 4, 5, 6, 7, 8}), dataFrame(0x1ABCDEF | CAN_EFF_FLAG, {9}),
                             dataFrame(0x321 | CAN_RTR_FLAG, {}), dataFrame(0x000, {0x82, 0x01})}) {
    can_frame g;
    double t;
    std::string iface;
    ASSERT_TRUE(parseCandumpLine(formatCandumpLine(f, 12.25, "can0"), &g, &t, &iface));
    EXPECT_EQ(g.can_id, f.can_id);
    EXPECT_EQ(g.can_dlc, f.can_dlc);
    EXPECT_EQ(std::memcmp(g.data, f.data, f.can_dlc), 0);
    EXPECT_DOUBLE_EQ(t, 12.25);
    EXPECT_EQ(iface, "can0");
  }
  EXPECT_FALSE(parseCandumpLine("can0 123#00", nullptr, nullptr, nullptr));
  EXPECT_FALSE(parseCandumpLine("(1.0) can0 1234#00", nullptr, nullptr, nullptr));
  EXPECT_FALSE(parseCandumpLine("(1.0) can0 123#0", nullptr, nullptr, nullptr));
}

TEST_F(SimBusTest, TraceIsReadByCanUtils) {
  const std::string trace = path_ + ".log";
  BusOptions o;
  o.trace_path = trace;
  {
    auto a = client(o), b = client();
    waitClients(2);
    ASSERT_TRUE(a->write(dataFrame(0x601, {0x40, 0x00, 0x10, 0x00, 0, 0, 0, 0})));
    ASSERT_TRUE(b->write(dataFrame(0x581, {0x43, 0x00, 0x10, 0x00, 0x92, 0x01, 0x02, 0x00})));
    can_frame f;
    ASSERT_EQ(a->read(&f, 500), ReadStatus::kFrame);
  }
  std::ifstream in(trace);
  std::string l1, l2;
  ASSERT_TRUE(std::getline(in, l1) && std::getline(in, l2));
  can_frame f;
  ASSERT_TRUE(parseCandumpLine(l1, &f, nullptr, nullptr));
  EXPECT_EQ(f.can_id, 0x601u);
  ASSERT_TRUE(parseCandumpLine(l2, &f, nullptr, nullptr));
  EXPECT_EQ(f.can_id, 0x581u);
  if (::access("/usr/bin/log2long", X_OK) == 0) {
    std::FILE* p = ::popen(("/usr/bin/log2long < " + trace).c_str(), "r");
    ASSERT_NE(p, nullptr);
    char buf[512];
    std::string out;
    while (std::fgets(buf, sizeof(buf), p)) out += buf;
    ::pclose(p);
    EXPECT_NE(out.find("581   [8]  43 00 10 00 92 01 02 00"), std::string::npos) << out;
  }
  ::unlink(trace.c_str());
}

TEST(SimBusSecurity, TheSocketIsOwnerOnlyWhateverTheUmaskSoAnotherUserCannotJoinTheBus) {
  const std::string path = uniqueSocketPath("owner");
  const mode_t umask_before = ::umask(0);  // the most permissive: the bus alone must restrict it
  SimCanBus bus(path);
  bus.start();
  ::umask(umask_before);
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_TRUE(S_ISSOCK(st.st_mode));
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  EXPECT_EQ(st.st_uid, ::getuid());
  // Another user (nobody) is refused by the kernel: connect() needs write permission on the
  // file. Only root can switch users, so the child runs only where the test runs as root.
  if (::geteuid() != 0) GTEST_SKIP() << "not root: cannot try another user";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(2);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::strncpy(addr.sun_path, path.c_str(), sizeof(addr.sun_path) - 1);
    const int fd = ::socket(AF_UNIX, SOCK_SEQPACKET, 0);
    const int rc = ::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr));
    ::_exit(rc != 0 && errno == EACCES ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "exit 1: nobody connected (or failed otherwise), 2: could not become nobody";
  // The owner still connects.
  std::unique_ptr<CanBus> mine = CanBus::open("sim:" + path);
  for (int i = 0; i < 200 && bus.stats().clients < 1; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  EXPECT_EQ(bus.stats().clients, 1);
}
