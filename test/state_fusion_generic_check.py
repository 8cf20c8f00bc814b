#!/usr/bin/python3
"""The state fusion of a robot that is not the thesis's (test/state_fusion_generic*.test): the
simulator's wheel odometry twist, IMU (mounted rolled 180 deg and turned 90 deg) and, with
~gnss, GNSS fixes, fused by launch/state_fusion_generic.launch with YAML configuration only.

The fused pose (fusion/pose) is compared with the truth (sim/ground_truth) over the mission
and with odometry alone: the same twist dead-reckoned from the true start pose. Checks:
  - the track error (RMS of the position error) and the final position error are below
    ~track_bound and ~final_bound (m);
  - both are smaller than odometry alone's (the IMU corrects the heading, GNSS the position);
  - the position error is within 3 sigma of the published covariance for ~consistency of the
    poses.
The simulator starts paused; this node unpauses it once the nodes are up.
"""
import bisect
import math
import unittest

import rospy
import rostest
from truth_track import TruthTrack
from geometry_msgs.msg import PoseWithCovarianceStamped
from nav_msgs.msg import Odometry
from std_srvs.srv import Empty



class GenericRobotFusion(unittest.TestCase):
    def setUp(self):
        self.duration = rospy.get_param('~duration', 60.0)
        self.track_bound = rospy.get_param('~track_bound')
        self.final_bound = rospy.get_param('~final_bound')
        self.consistency = rospy.get_param('~consistency', 0.9)
        self.nodes = rospy.get_param('~nodes')
        self.track = TruthTrack()
        self.poses = []
        self.odometry = []  # (t, v, omega)
        rospy.Subscriber('sim/ground_truth', Odometry, self.track.on_truth, queue_size=500)
        rospy.Subscriber('fusion/pose', PoseWithCovarianceStamped, self.poses.append,
                         queue_size=500)
        rospy.Subscriber('odometry/wheel', Odometry, self.on_odometry, queue_size=500)

    def on_odometry(self, msg):
        self.odometry.append((msg.header.stamp.to_sec(), msg.twist.twist.linear.x,
                              msg.twist.twist.angular.z))

    def dead_reckoned(self, start_t, start, end_t):
        """Odometry alone: the twist integrated (midpoint) from the true pose at start_t."""
        x, y, th = start
        track = []
        last = None
        for t, v, w in sorted(self.odometry):
            if t <= start_t or t > end_t:
                continue
            if last is not None:
                dt = t - last[0]
                v_mid, w_mid = 0.5 * (v + last[1]), 0.5 * (w + last[2])
                x += v_mid * dt * math.cos(th + 0.5 * w_mid * dt)
                y += v_mid * dt * math.sin(th + 0.5 * w_mid * dt)
                th += w_mid * dt
            last = (t, v, w)
            track.append((t, x, y))
        return track

    def errors(self, track):
        out = []
        for t, x, y in track:
            truth = self.track.at(t)
            if truth is not None:
                out.append((t, math.hypot(x - truth[0], y - truth[1])))
        return out

    def test_fused_pose_beats_odometry_alone(self):
        for node in self.nodes:
            rospy.wait_for_service('fusion/%s/accounting' % node, 60.0)
        rospy.wait_for_service('sim/unpause', 30.0)
        rospy.ServiceProxy('sim/unpause', Empty)()
        while rospy.Time.now().to_sec() < self.duration and not rospy.is_shutdown():
            rospy.sleep(0.1)
        end = rospy.Time.now().to_sec()

        poses = [p for p in self.poses if p.header.stamp.to_sec() <= end]
        self.assertGreater(len(poses), 100, 'too few fused poses')
        fused = [(p.header.stamp.to_sec(), p.pose.pose.position.x, p.pose.pose.position.y)
                 for p in poses]
        fused_errors = self.errors(fused)
        self.assertGreater(len(fused_errors), 100, 'fused poses not matched with the truth')
        start_t = fused_errors[0][0]
        i = bisect.bisect_left(self.track.t, start_t)
        odometry_errors = self.errors(self.dead_reckoned(self.track.t[i], self.track.poses[i], end))
        self.assertGreater(len(odometry_errors), 100, 'no odometry to compare with')

        def rms(errors):
            return math.sqrt(sum(e * e for _, e in errors) / len(errors))

        fused_track, fused_final = rms(fused_errors), fused_errors[-1][1]
        odo_track, odo_final = rms(odometry_errors), odometry_errors[-1][1]
        rospy.loginfo('track error RMS: fused %.3f m, odometry alone %.3f m; final: fused '
                      '%.3f m, odometry alone %.3f m', fused_track, odo_track, fused_final,
                      odo_final)
        self.assertLess(fused_track, self.track_bound)
        self.assertLess(fused_final, self.final_bound)
        self.assertLess(fused_track, odo_track, 'the fusion is no better than odometry alone')
        self.assertLess(fused_final, odo_final, 'the fusion is no better than odometry alone')

        inside = 0
        for p in poses:
            truth = self.track.at(p.header.stamp.to_sec())
            if truth is None:
                continue
            c = p.pose.covariance
            sigma = math.sqrt(max(c[0], c[7], 1e-12))
            e = math.hypot(p.pose.pose.position.x - truth[0], p.pose.pose.position.y - truth[1])
            inside += e < 3.0 * sigma
        self.assertGreaterEqual(inside / len(poses), self.consistency,
                                'errors beyond 3 sigma of the published covariance')


if __name__ == '__main__':
    rospy.init_node('state_fusion_generic_check')
    rostest.rosrun('fusion_bringup', 'state_fusion_generic_check', GenericRobotFusion)
