"""Shared by the state-fusion checks (test/state_fusion*_check.py): the simulator's ground
truth (sim/ground_truth) as a track that can be looked up by time, and angle helpers."""
import bisect
import math


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def wrap(a):
    return (a + math.pi) % (2.0 * math.pi) - math.pi


class TruthTrack:
    """Subscribe on_truth to sim/ground_truth (nav_msgs/Odometry)."""

    def __init__(self, tolerance=0.06):
        self.t, self.poses = [], []  # stamps (s), (x, y, yaw)
        self.tolerance = tolerance

    def on_truth(self, msg):
        self.t.append(msg.header.stamp.to_sec())
        q = msg.pose.pose
        self.poses.append((q.position.x, q.position.y, yaw_of(q.orientation)))

    def at(self, t):
        """The truth sample nearest t, within the tolerance (s), or None."""
        i = bisect.bisect_left(self.t, t)
        best = None
        for j in (i - 1, i):
            if 0 <= j < len(self.t) and abs(self.t[j] - t) < self.tolerance:
                if best is None or abs(self.t[j] - t) < abs(self.t[best] - t):
                    best = j
        return None if best is None else self.poses[best]
