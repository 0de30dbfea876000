"""Head trajectories of the scenes, in the world frame (x, y in m, yaw in rad; REP-103).

rotate_then_translate is the motion of binloc's offline scene tests (test/filter/scene_runner.h,
stillTurnSlide): still, then a turn at constant rate, then a slide along the turned interaural
axis (+y of the head frame when `slide_m` > 0), then still. The TRAJ.csv binloc_replay reads is
this trajectory sampled at 50 Hz.
"""
import numpy as np


class Trajectory:
    def __init__(self, start=(0.0, 0.0, 0.0), turn_rad=0.0, t_turn=(1.0, 4.0), slide_m=0.0, t_slide_end=10.0):
        self.x0, self.y0, self.yaw0 = start
        self.turn, self.t_turn, self.slide, self.t_slide_end = turn_rad, t_turn, slide_m, t_slide_end

    def pose(self, t):
        """(x, y, yaw) arrays at times t (s)."""
        t = np.asarray(t, dtype=float)
        t0, t1 = self.t_turn
        a = self.turn * np.clip((t - t0) / (t1 - t0), 0.0, 1.0)
        d = self.slide * np.clip((t - t1) / (self.t_slide_end - t1), 0.0, 1.0)
        heading = self.yaw0 + self.turn  # the slide follows the turned interaural axis
        return self.x0 - np.sin(heading) * d, self.y0 + np.cos(heading) * d, self.yaw0 + a

    def in_head_frame(self, t, point):
        """Point(s) of the world (x, y[, z]) in the head frame at t: (x_h, y_h)."""
        x, y, yaw = self.pose(t)
        dx, dy = point[0] - x, point[1] - y
        c, s = np.cos(yaw), np.sin(yaw)
        return c * dx + s * dy, -s * dx + c * dy

    def to_dict(self):
        return {"start": [self.x0, self.y0, self.yaw0], "turn_rad": self.turn, "t_turn": list(self.t_turn),
                "slide_m": self.slide, "t_slide_end": self.t_slide_end}

    @staticmethod
    def from_dict(d):
        return Trajectory(tuple(d["start"]), d["turn_rad"], tuple(d["t_turn"]), d["slide_m"], d["t_slide_end"])

    def write_csv(self, path, duration, rate=50.0):
        t = np.arange(int(np.ceil(duration * rate)) + 2) / rate
        x, y, yaw = self.pose(t)
        with open(path, "w") as f:
            f.write("t,x,y,yaw\n")
            for row in zip(t, x, y, yaw):
                f.write("%.6f,%.9f,%.9f,%.9f\n" % row)
