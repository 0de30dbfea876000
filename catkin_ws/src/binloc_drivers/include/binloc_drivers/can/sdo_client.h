// SdoClient: CANopen SDO client as a non-blocking state machine (never waits: the caller feeds
// frames with onFrame() and time with step()). Expedited and segmented upload/download; a
// transfer that gets no answer within `timeout_s` is aborted (0x05040000) and restarted from
// its initiate frame, at most `max_retries` times; a server abort ends it at once with the
// code and its text (aborts are answers, retrying them cannot help).
#pragma once

#include <linux/can.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace binloc_drivers {
namespace canopen {

class SdoClient {
 public:
  struct Options {
    double timeout_s = 0.05;
    int max_retries = 3;
  };
  struct Result {
    bool ok = false;
    uint32_t abort_code = 0;    // 0 when ok; 0x05040000 after the last time-out
    std::string error;          // one line: what, on which object, why
    std::vector<uint8_t> data;  // uploaded bytes
    int attempts = 0;
  };
  using Sender = std::function<bool(const can_frame&)>;

  SdoClient(uint8_t node, Options options, Sender send);

  // Start a transfer; false if one is already running.
  bool upload(uint16_t index, uint8_t sub, double now);
  bool download(uint16_t index, uint8_t sub, std::vector<uint8_t> data, double now);
  // Feed a received frame; true if it was this client's SDO response.
  bool onFrame(const can_frame& f, double now);
  void step(double now);  // time-outs and retries
  void cancel();          // back to idle without a result (bus lost)

  bool busy() const { return state_ != State::kIdle && state_ != State::kDone; }
  bool done() const { return state_ == State::kDone; }
  const Result& result() const { return result_; }
  void clearResult() {
    if (state_ == State::kDone) state_ = State::kIdle;
  }

  uint64_t retries() const { return retries_; }
  uint64_t timeouts() const { return timeouts_; }
  uint64_t aborts() const { return aborts_; }

 private:
  enum class State { kIdle, kUploadInitiate, kUploadSegment, kDownloadInitiate, kDownloadSegment, kDone };
  void begin(double now);
  void sendSegmentRequest(double now);
  void sendDownloadSegment(double now);
  void finish(bool ok, uint32_t abort_code, const std::string& why);
  void abortTransfer(uint32_t code, const std::string& why);
  std::string what() const;

  uint8_t node_;
  Options options_;
  Sender send_;
  State state_ = State::kIdle;
  bool is_upload_ = false;
  uint16_t index_ = 0;
  uint8_t sub_ = 0;
  std::vector<uint8_t> buffer_;  // download data, or upload data received so far
  size_t offset_ = 0;            // download: bytes sent
  uint32_t expected_size_ = 0;   // upload: size indicated by the server (0 = unknown)
  bool toggle_ = false;
  double deadline_ = 0.0;
  int attempts_ = 0;
  Result result_;
  uint64_t retries_ = 0, timeouts_ = 0, aborts_ = 0;
};

}  // namespace canopen
}  // namespace binloc_drivers
