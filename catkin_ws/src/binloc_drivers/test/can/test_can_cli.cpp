// The two standalone executables, run as a user would: binloc_can_bus serving a socket and
// taking fault commands on stdin, binloc_can_sim answering NMT and SDO as node 3 on it, and
// their one-line refusals of bad arguments.
#include <binloc_drivers/can/can_bus.h>
#include <binloc_drivers/can/canopen_frames.h>
#include <binloc_drivers/can/sdo_client.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "sim_bus_fixture.h"

using namespace binloc_drivers;

namespace {

// A child process with its stdin on a pipe we hold.
class Child {
 public:
  explicit Child(const std::string& command) {
    int fds[2];
    if (::pipe(fds) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(fds[0], STDIN_FILENO);
      ::close(fds[1]);
      ::execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(fds[0]);
    stdin_ = fds[1];
  }
  ~Child() {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      int status;
      ::waitpid(pid_, &status, 0);
    }
    if (stdin_ >= 0) ::close(stdin_);
  }
  void say(const std::string& line) {
    const std::string l = line + "\n";
    ASSERT_EQ(::write(stdin_, l.data(), l.size()), static_cast<ssize_t>(l.size()));
  }

 private:
  pid_t pid_ = -1;
  int stdin_ = -1;
};

std::unique_ptr<can::CanBus> connect(const std::string& url) {
  for (int i = 0; i < 200; ++i) {
    try {
      return can::CanBus::open(url);
    } catch (const can::CanBusError&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  return nullptr;
}

int exitCode(const std::string& command) {
  const int status = std::system((command + " >/dev/null 2>&1 </dev/null").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST(CanCli, BusAndDriveServeAndObeyStdin) {
  const std::string path = test::uniqueSocketPath("cli");
  Child bus(std::string(BINLOC_CAN_BUS_EXE) + " --socket " + path);
  auto client = connect("sim:" + path);
  ASSERT_TRUE(client);
  Child drive(std::string(BINLOC_CAN_SIM_EXE) + " --socket " + path + " --node-id 3");
  can_frame f;
  // Wait for the drive's power-on boot-up, then reset it and read its device type by SDO.
  bool booted = false;
  for (int i = 0; i < 100 && !booted; ++i) {
    booted = client->read(&f, 20) == can::ReadStatus::kFrame && f.can_id == 0x703 && f.data[0] == 0;
  }
  ASSERT_TRUE(booted);
  ASSERT_TRUE(client->write(canopen::makeNmt(canopen::NmtCommand::kResetCommunication, 3)));
  ASSERT_EQ(client->read(&f, 1000), can::ReadStatus::kFrame);
  EXPECT_EQ(f.can_id, 0x703u);
  canopen::SdoClient sdo(3, canopen::SdoClient::Options{0.2, 2}, [&](const can_frame& x) { return client->write(x); });
  ASSERT_TRUE(sdo.upload(0x1000, 0, 0.0));
  for (int i = 0; i < 100 && sdo.busy(); ++i) {
    if (client->read(&f, 10) == can::ReadStatus::kFrame) sdo.onFrame(f, 0.0);
  }
  ASSERT_TRUE(sdo.done() && sdo.result().ok) << sdo.result().error;
  EXPECT_EQ(canopen::getLe(sdo.result().data.data(), 4), 0x00020192u);
  // A fault command on the bus's stdin reaches this node as an error frame.
  bus.say("error warning master");
  bool warned = false;
  for (int i = 0; i < 100 && !warned; ++i) warned = client->read(&f, 10) == can::ReadStatus::kErrorFrame;
  EXPECT_TRUE(warned);
  EXPECT_EQ(client->state(), can::BusState::kWarning);
}

TEST(CanCli, BadArgumentsAreRefused) {
  EXPECT_EQ(exitCode(std::string(BINLOC_CAN_SIM_EXE) + " --node-id 300"), 2);
  EXPECT_EQ(exitCode(std::string(BINLOC_CAN_SIM_EXE) + " --node-id x"), 2);
  EXPECT_EQ(exitCode(std::string(BINLOC_CAN_BUS_EXE) + " --drop 3"), 2);
  EXPECT_EQ(exitCode(std::string(BINLOC_CAN_BUS_EXE) + " --socket"), 2);
  EXPECT_EQ(exitCode(std::string(BINLOC_CAN_BUS_EXE) + " --socket /nonexistent_dir/x.sock"), 1);
}
