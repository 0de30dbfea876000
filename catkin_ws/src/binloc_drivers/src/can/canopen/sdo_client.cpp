#include <binloc_drivers/can/canopen_frames.h>
#include <binloc_drivers/can/sdo_client.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace binloc_drivers {
namespace canopen {

using namespace sdo;

SdoClient::SdoClient(uint8_t node, Options options, Sender send)
    : node_(node), options_(options), send_(std::move(send)) {}

std::string SdoClient::what() const {
  char b[64];
  std::snprintf(b, sizeof(b), "%s 0x%04X:%02X on node %u", is_upload_ ? "read" : "write", index_, sub_, node_);
  return b;
}

bool SdoClient::upload(uint16_t index, uint8_t sub, double now) {
  if (busy()) return false;
  is_upload_ = true;
  index_ = index;
  sub_ = sub;
  attempts_ = 0;
  begin(now);
  return true;
}

bool SdoClient::download(uint16_t index, uint8_t sub, std::vector<uint8_t> data, double now) {
  if (busy() || data.empty() || data.size() > kMaxSegmentedBytes) return false;
  is_upload_ = false;
  index_ = index;
  sub_ = sub;
  attempts_ = 0;
  buffer_ = std::move(data);
  begin(now);
  return true;
}

void SdoClient::begin(double now) {
  ++attempts_;
  result_ = Result();
  toggle_ = false;
  offset_ = 0;
  expected_size_ = 0;
  deadline_ = now + options_.timeout_s;
  const canid_t cob = kCobSdoRx + node_;
  if (is_upload_) {
    buffer_.clear();
    state_ = State::kUploadInitiate;
    send_(initiate(cob, kCcsInitiateUpload << 5, index_, sub_, nullptr));
    return;
  }
  state_ = State::kDownloadInitiate;
  uint8_t d[4] = {0, 0, 0, 0};
  if (buffer_.size() <= 4) {  // expedited, size indicated: n = 4 - size
    std::memcpy(d, buffer_.data(), buffer_.size());
    const uint8_t n = static_cast<uint8_t>(4 - buffer_.size());
    send_(initiate(cob, static_cast<uint8_t>((kCcsInitiateDownload << 5) | (n << 2) | 0x3), index_, sub_, d));
  } else {  // segmented, size indicated in bytes 4..7
    putLe(d, buffer_.size(), 4);
    send_(initiate(cob, static_cast<uint8_t>((kCcsInitiateDownload << 5) | 0x1), index_, sub_, d));
  }
}

void SdoClient::sendSegmentRequest(double now) {
  deadline_ = now + options_.timeout_s;
  send_(segment(kCobSdoRx + node_, static_cast<uint8_t>((kCcsUploadSegment << 5) | (toggle_ << 4)), nullptr));
}

void SdoClient::sendDownloadSegment(double now) {
  deadline_ = now + options_.timeout_s;
  const size_t len = std::min<size_t>(7, buffer_.size() - offset_);
  const bool last = offset_ + len == buffer_.size();
  uint8_t d[7] = {0};
  std::memcpy(d, buffer_.data() + offset_, len);
  const uint8_t cmd =
      static_cast<uint8_t>((kCcsDownloadSegment << 5) | (toggle_ << 4) | ((7 - len) << 1) | (last ? 1 : 0));
  offset_ += len;
  send_(segment(kCobSdoRx + node_, cmd, d));
}

void SdoClient::finish(bool ok, uint32_t abort_code, const std::string& why) {
  state_ = State::kDone;
  result_.ok = ok;
  result_.abort_code = abort_code;
  result_.error = why;
  result_.attempts = attempts_;
  if (ok && is_upload_) result_.data = buffer_;
}

void SdoClient::abortTransfer(uint32_t code, const std::string& why) {
  send_(abort(kCobSdoRx + node_, index_, sub_, code));
  ++aborts_;
  finish(false, code, "SDO " + what() + ": " + why + " (client abort " + abortText(code) + ")");
}

bool SdoClient::onFrame(const can_frame& f, double now) {
  if (f.can_id != kCobSdoTx + node_ || f.can_dlc != 8) return false;
  if (!busy()) return true;  // a late answer to a finished transfer: ignore
  const uint8_t cs = commandSpecifier(f);
  if (cs == kCsAbort) {
    ++aborts_;
    finish(false, abortCode(f), "SDO " + what() + " aborted by the drive: " + abortText(abortCode(f)));
    return true;
  }
  const bool same_object = index(f) == index_ && subindex(f) == sub_;
  switch (state_) {
    case State::kUploadInitiate: {
      if (cs != kScsInitiateUpload || !same_object) return true;  // stale or foreign: wait
      const uint8_t b = f.data[0];
      if (b & 0x2) {  // expedited
        const size_t n = (b & 0x1) ? 4 - ((b >> 2) & 0x3) : 4;
        buffer_.assign(f.data + 4, f.data + 4 + n);
        finish(true, 0, "");
      } else {
        expected_size_ = (b & 0x1) ? static_cast<uint32_t>(getLe(f.data + 4, 4)) : 0;
        state_ = State::kUploadSegment;
        sendSegmentRequest(now);
      }
      return true;
    }
    case State::kUploadSegment: {
      if (cs != kScsUploadSegment) return true;
      const uint8_t b = f.data[0];
      if (((b >> 4) & 1) != toggle_) {
        abortTransfer(kAbortToggle, "toggle bit not alternated in upload segment");
        return true;
      }
      const size_t n = 7 - ((b >> 1) & 0x7);
      if (buffer_.size() + n > kMaxSegmentedBytes) {
        abortTransfer(kAbortOutOfMemory, "upload longer than " + std::to_string(kMaxSegmentedBytes) + " bytes");
        return true;
      }
      buffer_.insert(buffer_.end(), f.data + 1, f.data + 1 + n);
      if (b & 0x1) {
        if (expected_size_ != 0 && buffer_.size() != expected_size_) {
          abortTransfer(kAbortTypeLength, "received " + std::to_string(buffer_.size()) + " bytes, server announced " +
                                              std::to_string(expected_size_));
        } else {
          finish(true, 0, "");
        }
      } else {
        toggle_ = !toggle_;
        sendSegmentRequest(now);
      }
      return true;
    }
    case State::kDownloadInitiate: {
      if (cs != kScsInitiateDownload || !same_object) return true;
      if (buffer_.size() <= 4) {
        finish(true, 0, "");
      } else {
        state_ = State::kDownloadSegment;
        sendDownloadSegment(now);
      }
      return true;
    }
    case State::kDownloadSegment: {
      if (cs != kScsDownloadSegment) return true;
      if (((f.data[0] >> 4) & 1) != toggle_) {
        abortTransfer(kAbortToggle, "toggle bit not alternated in download segment response");
        return true;
      }
      if (offset_ == buffer_.size()) {
        finish(true, 0, "");
      } else {
        toggle_ = !toggle_;
        sendDownloadSegment(now);
      }
      return true;
    }
    default:
      return true;
  }
}

void SdoClient::step(double now) {
  if (!busy() || now < deadline_) return;
  ++timeouts_;
  // Tell the server to drop its half of the transfer, then start over (bounded).
  send_(abort(kCobSdoRx + node_, index_, sub_, kAbortTimeout));
  if (attempts_ <= options_.max_retries) {
    ++retries_;
    begin(now);
    return;
  }
  char b[96];
  std::snprintf(b, sizeof(b), "no answer after %d attempts of %.0f ms", attempts_, options_.timeout_s * 1e3);
  finish(false, kAbortTimeout, "SDO " + what() + ": " + b);
}

void SdoClient::cancel() { state_ = State::kIdle; }

}  // namespace canopen
}  // namespace binloc_drivers
