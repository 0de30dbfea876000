#include <binloc_drivers/can/error_frames.h>
#include <linux/can/error.h>

#include <cstring>

namespace binloc_drivers {
namespace can {

std::string describeErrorFrame(const can_frame& f) {
  const canid_t cls = f.can_id & CAN_ERR_MASK;
  std::string s;
  auto add = [&](const char* what) {
    if (!s.empty()) s += "; ";
    s += what;
  };
  if (cls & CAN_ERR_BUSOFF) add("bus-off");
  if (cls & CAN_ERR_RESTARTED) add("controller restarted");
  if (cls & CAN_ERR_TX_TIMEOUT) add("tx timeout");
  if (cls & CAN_ERR_LOSTARB) add("lost arbitration");
  if (cls & CAN_ERR_ACK) add("no ACK on transmission (no other node on the bus?)");
  if (cls & CAN_ERR_CRTL) {
    const uint8_t c = f.data[1];
    if (c & CAN_ERR_CRTL_RX_OVERFLOW) add("controller: rx overflow");
    if (c & CAN_ERR_CRTL_TX_OVERFLOW) add("controller: tx overflow");
    if (c & CAN_ERR_CRTL_RX_WARNING) add("controller: rx error warning");
    if (c & CAN_ERR_CRTL_TX_WARNING) add("controller: tx error warning");
    if (c & CAN_ERR_CRTL_RX_PASSIVE) add("controller: rx error passive");
    if (c & CAN_ERR_CRTL_TX_PASSIVE) add("controller: tx error passive");
    if (c & CAN_ERR_CRTL_ACTIVE) add("controller: back to error active");
    if (c == 0) add("controller problem");
  }
  if (cls & CAN_ERR_PROT) add("protocol violation");
  if (cls & CAN_ERR_TRX) add("transceiver problem");
  if (cls & CAN_ERR_BUSERROR) add("bus error");
  return s.empty() ? "error frame without class" : s;
}

bool makeErrorFrame(const std::string& name, can_frame* f) {
  std::memset(f, 0, sizeof(*f));
  f->can_dlc = CAN_ERR_DLC;
  canid_t cls = 0;
  if (name == "warning") {
    cls = CAN_ERR_CRTL;
    f->data[1] = CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING;
  } else if (name == "passive") {
    cls = CAN_ERR_CRTL;
    f->data[1] = CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE;
  } else if (name == "active") {
    cls = CAN_ERR_CRTL;
    f->data[1] = CAN_ERR_CRTL_ACTIVE;
  } else if (name == "busoff") {
    cls = CAN_ERR_BUSOFF;
  } else if (name == "restarted") {
    cls = CAN_ERR_RESTARTED;
  } else if (name == "ack") {
    cls = CAN_ERR_ACK;  // as some drivers report a missing ACK: this class alone
  } else if (name == "protocol") {
    cls = CAN_ERR_PROT | CAN_ERR_BUSERROR;  // a bus error, as the kernel's drivers report it
    f->data[2] = CAN_ERR_PROT_STUFF;
    f->data[3] = CAN_ERR_PROT_LOC_SOF;
  } else if (name == "tx-timeout") {
    cls = CAN_ERR_TX_TIMEOUT;
  } else {
    return false;
  }
  f->can_id = CAN_ERR_FLAG | cls;
  return true;
}

}  // namespace can
}  // namespace binloc_drivers
