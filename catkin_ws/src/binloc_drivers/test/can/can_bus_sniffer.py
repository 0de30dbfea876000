"""A listening node on the simulated CAN bus (a Unix SOCK_SEQPACKET socket, one 16-byte
struct can_frame per packet), for rostests that check what is on the bus: a thread reads every
frame and keeps it with its arrival time."""
import socket
import struct
import threading
import time


class BusSniffer(object):
    def __init__(self, path, timeout=10.0):
        self.frames = []  # (time.time(), can_id, bytes)
        self._lock = threading.Lock()
        self._sock = socket.socket(socket.AF_UNIX, socket.SOCK_SEQPACKET)
        end = time.time() + timeout
        while True:
            try:
                self._sock.connect(path)
                break
            except OSError:
                if time.time() > end:
                    raise
                time.sleep(0.1)
        threading.Thread(target=self._run, daemon=True).start()

    def _run(self):
        while True:
            packet = self._sock.recv(16)
            if len(packet) != 16:
                return
            can_id, dlc = struct.unpack_from('<IB', packet)
            with self._lock:
                self.frames.append((time.time(), can_id, packet[8:8 + dlc]))

    def since(self, t0, can_id=None):
        """Frames that arrived after t0 (with this COB-ID if given), oldest first."""
        with self._lock:
            return [f for f in self.frames if f[0] >= t0 and (can_id is None or f[1] == can_id)]
