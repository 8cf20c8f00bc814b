#!/usr/bin/python3
"""The state fusion on the simulated robot (test/state_fusion_sim.test): the fused pose
(fusion/pose, from the best-estimate selector) against the simulator's ground truth
(sim/ground_truth) over a short mission run faster than real time, with one sensor annulled
and restored at run time through its node's command service.

Checks:
  - the selector publishes at (nearly) its rate;
  - after ~settle s, with every sensor fused, the position error stays below ~position_bound
    (m) and the heading error below ~heading_bound_deg; while the sensor is annulled and for
    ~recovery s after it is restored, below ~annulled_position_bound and
    ~annulled_heading_bound_deg (the others dead-reckon); it reconverges after;
  - the errors are consistent with the published covariance: the position error is below 3
    sigma for at least 95 % of the poses;
  - while annulled, the sensor's node sends no contribution and reports STATUS_NO_SENSOR;
    after restoring, it sends again;
  - the per-pair accounting (~accounting of a node) counts every peer, with validated data;
  - the map -> odom transform makes map -> base_link the fused pose;
  - set pose (the selector's ~set_pose, forwarded on initialpose): 0.4 m off the truth with a
    0.5 m sigma, the fused pose jumps there, then the beacons bring it back within
    ~position_bound in ~set_pose_recovery s (with ~set_pose_at > 0).
The simulator starts paused; this node unpauses it once the nodes are up.
"""
import math
import unittest

import rospy
import rostest
from truth_track import TruthTrack, wrap, yaw_of
import tf2_ros
from fusion_msgs.msg import InformationContribution, NodeEstimate, SensorStatus
from fusion_msgs.srv import GetAccounting, SensorCommand, SensorCommandRequest
from geometry_msgs.msg import PoseWithCovarianceStamped
from nav_msgs.msg import Odometry
from std_srvs.srv import Empty




class StateFusionOnTheSimulator(unittest.TestCase):
    def setUp(self):
        self.duration = rospy.get_param('~duration', 60.0)
        self.settle = rospy.get_param('~settle', 5.0)
        self.position_bound = rospy.get_param('~position_bound', 0.3)
        self.heading_bound = math.radians(rospy.get_param('~heading_bound_deg', 6.0))
        self.sensor = rospy.get_param('~annulled_sensor', 'beacons')
        self.annul_at = rospy.get_param('~annul_at', 25.0)
        self.restore_at = rospy.get_param('~restore_at', 40.0)
        self.rate = rospy.get_param('~selector_rate', 20.0)
        self.recovery = rospy.get_param('~recovery', 3.0)
        self.annulled_position_bound = rospy.get_param('~annulled_position_bound', 0.6)
        self.annulled_heading_bound = math.radians(
            rospy.get_param('~annulled_heading_bound_deg', 10.0))
        self.nodes = rospy.get_param('~nodes', ['compass', 'beacons'])
        self.set_pose_at = rospy.get_param('~set_pose_at', 0.0)
        self.set_pose_recovery = rospy.get_param('~set_pose_recovery', 6.0)

        self.track = TruthTrack()
        self.poses = []
        self.contributions = {}  # sender -> list of receive times (sim)
        self.statuses = {}       # node -> list of (time, status)
        rospy.Subscriber('sim/ground_truth', Odometry, self.track.on_truth, queue_size=200)
        rospy.Subscriber('fusion/pose', PoseWithCovarianceStamped, self.poses.append,
                         queue_size=200)
        rospy.Subscriber('fusion/contributions', InformationContribution, self.on_contribution,
                         queue_size=500)
        rospy.Subscriber('fusion/estimates', NodeEstimate, self.on_estimate, queue_size=500)
        self.tf_buffer = tf2_ros.Buffer(rospy.Duration(30.0))
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)

    def on_contribution(self, msg):
        self.contributions.setdefault(msg.sender, []).append(msg.header.stamp.to_sec())

    def on_estimate(self, msg):
        self.statuses.setdefault(msg.node, []).append((msg.header.stamp.to_sec(), msg.status))

    def command(self, command):
        name = 'fusion/%s/command' % self.sensor
        rospy.wait_for_service(name, 10.0)
        res = rospy.ServiceProxy(name, SensorCommand)(SensorCommandRequest(command=command))
        self.assertTrue(res.success, res.message)
        return res

    def test_fused_pose_follows_the_truth_with_a_sensor_annulled_and_restored(self):
        for node in self.nodes:
            rospy.wait_for_service('fusion/%s/accounting' % node, 60.0)
        rospy.wait_for_service('sim/unpause', 30.0)
        rospy.ServiceProxy('sim/unpause', Empty)()

        while rospy.Time.now().to_sec() < self.annul_at and not rospy.is_shutdown():
            rospy.sleep(0.1)
        res = self.command(SensorCommandRequest.ANNUL)
        self.assertEqual(res.lifecycle, SensorStatus.LIFECYCLE_ANNULLED)
        annulled = rospy.Time.now().to_sec()
        while rospy.Time.now().to_sec() < self.restore_at and not rospy.is_shutdown():
            rospy.sleep(0.1)
        self.command(SensorCommandRequest.ENABLE)
        restored = rospy.Time.now().to_sec()
        while rospy.Time.now().to_sec() < self.duration and not rospy.is_shutdown():
            rospy.sleep(0.1)
        end = rospy.Time.now().to_sec()

        # map -> base_link through the published map -> odom and the odometry's odom -> base_link.
        tf_pose = None
        try:
            t = self.tf_buffer.lookup_transform('map', 'base_link', rospy.Time(0), rospy.Duration(2.0))
            tf_pose = (t.transform.translation.x, t.transform.translation.y,
                       yaw_of(t.transform.rotation), t.header.stamp.to_sec())
        except Exception as e:  # noqa: BLE001, reported below
            rospy.logerr('no map -> base_link: %s', e)

        accounting = rospy.ServiceProxy('fusion/compass/accounting', GetAccounting)().accounting
        if self.set_pose_at > 0.0:
            self.check_set_pose()
        poses = [p for p in self.poses if p.header.stamp.to_sec() <= end]

        # The selector's rate.
        stamps = sorted(p.header.stamp.to_sec() for p in poses)
        self.assertGreater(len(stamps), 0, 'no fused pose published')
        achieved = len(stamps) / (stamps[-1] - stamps[0])
        self.assertGreater(achieved, 0.8 * self.rate, 'selector rate %.1f Hz' % achieved)

        # The error against the truth, with every sensor and with one annulled.
        errors = {True: [], False: []}  # all sensors fused -> [(position, heading, sigma)]
        for p in poses:
            t = p.header.stamp.to_sec()
            truth = self.track.at(t)
            if t < self.settle or truth is None:
                continue
            q = p.pose.pose
            exy = math.hypot(q.position.x - truth[0], q.position.y - truth[1])
            eyaw = abs(wrap(yaw_of(q.orientation) - truth[2]))
            sigma = math.sqrt(p.pose.covariance[0] + p.pose.covariance[7])
            all_fused = not (annulled <= t <= restored + self.recovery)
            errors[all_fused].append((exy, eyaw, sigma))
        n = len(errors[True]) + len(errors[False])
        self.assertGreater(n, 0.5 * self.rate * (end - self.settle), 'too few poses matched the truth')
        for all_fused, xy_bound, yaw_bound in (
                (True, self.position_bound, self.heading_bound),
                (False, self.annulled_position_bound, self.annulled_heading_bound)):
            e = errors[all_fused]
            self.assertGreater(len(e), 0)
            worst_xy = max(x[0] for x in e)
            worst_yaw = max(x[1] for x in e)
            label = 'all sensors' if all_fused else '%s annulled' % self.sensor
            rospy.loginfo('%s: %d poses, position RMS %.3f m, max %.3f m; heading max %.2f deg',
                          label, len(e), math.sqrt(sum(x[0] ** 2 for x in e) / len(e)), worst_xy,
                          math.degrees(worst_yaw))
            self.assertLess(worst_xy, xy_bound, '%s: position error %.3f m' % (label, worst_xy))
            self.assertLess(worst_yaw, yaw_bound,
                            '%s: heading error %.2f deg' % (label, math.degrees(worst_yaw)))
        within = [x for e in errors.values() for x in e if x[0] < 3.0 * x[2]]
        self.assertGreaterEqual(len(within), 0.95 * n,
                                'position error beyond 3 sigma for %d of %d poses' % (n - len(within), n))

        # The annulled sensor: silent while annulled, its node on its peers only; back after.
        sent = self.contributions.get(self.sensor, [])
        self.assertTrue(any(t < annulled for t in sent), 'no contribution before annulling')
        during = [t for t in sent if annulled + 0.5 < t < restored]
        self.assertEqual(during, [], 'contributions while annulled')
        self.assertTrue(any(t > restored for t in sent), 'no contribution after restoring')
        statuses = [s for t, s in self.statuses.get(self.sensor, []) if annulled + 0.5 < t < restored]
        self.assertIn(NodeEstimate.STATUS_NO_SENSOR, statuses)

        # The per-pair accounting of one receiver.
        senders = {p.sender: p for p in accounting.peers}
        for node in self.nodes:
            if node == 'compass':
                continue
            self.assertIn(node, senders)
            self.assertGreater(senders[node].validated, 0, node)
            self.assertEqual(senders[node].wrong_layout, 0)
        self.assertGreater(accounting.validated, 0)

        # tf agrees with the fused pose (REP-105 map -> odom -> base_link).
        self.assertIsNotNone(tf_pose, 'no map -> base_link transform')
        truth = self.track.at(tf_pose[3])
        if truth is not None:
            self.assertLess(math.hypot(tf_pose[0] - truth[0], tf_pose[1] - truth[1]),
                            self.position_bound)

    def check_set_pose(self):
        from fusion_msgs.srv import SetPose, SetPoseRequest
        while rospy.Time.now().to_sec() < self.set_pose_at and not rospy.is_shutdown():
            rospy.sleep(0.1)
        truth = self.track.poses[-1]
        request = SetPoseRequest()
        request.pose.header.frame_id = 'map'
        request.pose.header.stamp = rospy.Time.now()
        request.pose.pose.pose.position.x = truth[0] + 0.4
        request.pose.pose.pose.position.y = truth[1]
        request.pose.pose.pose.orientation.z = math.sin(truth[2] / 2.0)
        request.pose.pose.pose.orientation.w = math.cos(truth[2] / 2.0)
        for i in (0, 7):
            request.pose.pose.covariance[i] = 0.25
        request.pose.pose.covariance[35] = 0.01
        for i in (14, 21, 28):
            request.pose.pose.covariance[i] = 1.0
        set_at = rospy.Time.now().to_sec()
        res = rospy.ServiceProxy('fusion/best_estimate_selector/set_pose', SetPose)(request)
        self.assertTrue(res.success, res.message)
        rospy.sleep(0.3)
        after = [p for p in self.poses if set_at < p.header.stamp.to_sec() < set_at + 0.3]
        self.assertTrue(after, 'no fused pose after set pose')
        jumped = [p for p in after if abs(p.pose.pose.position.x - (truth[0] + 0.4)) < 0.1]
        self.assertTrue(jumped, 'the fused pose did not move to the pose set')
        while rospy.Time.now().to_sec() < set_at + self.set_pose_recovery and not rospy.is_shutdown():
            rospy.sleep(0.1)
        # The newest pose the truth has caught up with (poses are predicted to the present).
        last = [p for p in self.poses if p.header.stamp.to_sec() <= self.track.t[-1]][-1]
        truth = self.track.at(last.header.stamp.to_sec())
        self.assertIsNotNone(truth)
        error = math.hypot(last.pose.pose.position.x - truth[0], last.pose.pose.position.y - truth[1])
        rospy.loginfo('set pose: %.3f m off the truth %.1f s after', error, self.set_pose_recovery)
        self.assertLess(error, self.position_bound, 'no reconvergence after set pose')


if __name__ == '__main__':
    rospy.init_node('state_fusion_check')
    rostest.rosrun('fusion_bringup', 'state_fusion_sim', StateFusionOnTheSimulator)
