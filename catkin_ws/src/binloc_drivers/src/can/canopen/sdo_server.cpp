#include <binloc_drivers/can/canopen_frames.h>
#include <binloc_drivers/can/sdo_server.h>

#include <algorithm>
#include <cstring>

namespace binloc_drivers {
namespace canopen {

using namespace sdo;

can_frame SdoServer::abortFrame(uint32_t code) {
  state_ = State::kIdle;
  return abort(kCobSdoTx + node_, index_, sub_, code);
}

bool SdoServer::onRequest(const can_frame& f, can_frame* out) {
  if (f.can_id != kCobSdoRx + node_ || f.can_dlc != 8) return false;
  const canid_t cob = kCobSdoTx + node_;
  const uint8_t b = f.data[0];
  switch (commandSpecifier(f)) {
    case kCsAbort:
      state_ = State::kIdle;
      return false;  // no answer to an abort
    case kCcsInitiateDownload: {
      index_ = index(f);
      sub_ = subindex(f);
      if (b & 0x2) {  // expedited
        const ObjectEntry* e = od_.find(index_, sub_);
        size_t n = (b & 0x1) ? 4 - ((b >> 2) & 0x3) : (e && e->size ? e->size : 4);
        const uint32_t code = od_.sdoWrite(index_, sub_, std::vector<uint8_t>(f.data + 4, f.data + 4 + n));
        if (code) {
          *out = abortFrame(code);
        } else {
          state_ = State::kIdle;
          *out = initiate(cob, kScsInitiateDownload << 5, index_, sub_, nullptr);
        }
        return true;
      }
      if (const uint32_t code = od_.checkWritable(index_, sub_)) {
        *out = abortFrame(code);
        return true;
      }
      state_ = State::kDownloading;
      buffer_.clear();
      toggle_ = false;
      *out = initiate(cob, kScsInitiateDownload << 5, index_, sub_, nullptr);
      return true;
    }
    case kCcsDownloadSegment: {
      if (state_ != State::kDownloading) {
        *out = abortFrame(kAbortCommandSpecifier);
        return true;
      }
      if (((b >> 4) & 1) != toggle_) {
        *out = abortFrame(kAbortToggle);
        return true;
      }
      const size_t n = 7 - ((b >> 1) & 0x7);
      if (buffer_.size() + n > kMaxSegmentedBytes) {
        *out = abortFrame(kAbortOutOfMemory);
        return true;
      }
      buffer_.insert(buffer_.end(), f.data + 1, f.data + 1 + n);
      const uint8_t resp = static_cast<uint8_t>((kScsDownloadSegment << 5) | (toggle_ << 4));
      if (b & 0x1) {
        if (const uint32_t code = od_.sdoWrite(index_, sub_, buffer_)) {
          *out = abortFrame(code);
          return true;
        }
        state_ = State::kIdle;
      }
      toggle_ = !toggle_;
      *out = segment(cob, resp, nullptr);
      return true;
    }
    case kCcsInitiateUpload: {
      index_ = index(f);
      sub_ = subindex(f);
      std::vector<uint8_t> data;
      if (const uint32_t code = od_.sdoRead(index_, sub_, &data)) {
        *out = abortFrame(code);
        return true;
      }
      uint8_t d[4] = {0, 0, 0, 0};
      if (!data.empty() && data.size() <= 4) {
        std::memcpy(d, data.data(), data.size());
        const uint8_t n = static_cast<uint8_t>(4 - data.size());
        state_ = State::kIdle;
        *out = initiate(cob, static_cast<uint8_t>((kScsInitiateUpload << 5) | (n << 2) | 0x3), index_, sub_, d);
        return true;
      }
      putLe(d, data.size(), 4);
      buffer_ = data;
      offset_ = 0;
      toggle_ = false;
      state_ = State::kUploading;
      *out = initiate(cob, static_cast<uint8_t>((kScsInitiateUpload << 5) | 0x1), index_, sub_, d);
      return true;
    }
    case kCcsUploadSegment: {
      if (state_ != State::kUploading) {
        *out = abortFrame(kAbortCommandSpecifier);
        return true;
      }
      if (((b >> 4) & 1) != toggle_) {
        *out = abortFrame(kAbortToggle);
        return true;
      }
      const size_t len = std::min<size_t>(7, buffer_.size() - offset_);
      const bool last = offset_ + len == buffer_.size();
      uint8_t d[7] = {0};
      std::memcpy(d, buffer_.data() + offset_, len);
      offset_ += len;
      *out = segment(
          cob, static_cast<uint8_t>((kScsUploadSegment << 5) | (toggle_ << 4) | ((7 - len) << 1) | (last ? 1 : 0)), d);
      toggle_ = !toggle_;
      if (last) state_ = State::kIdle;
      return true;
    }
    default:
      *out = abortFrame(kAbortCommandSpecifier);
      return true;
  }
}

}  // namespace canopen
}  // namespace binloc_drivers
