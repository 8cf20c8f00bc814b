#!/usr/bin/python3
"""Round trip through the best-estimate selector nodelet loaded in a nodelet manager."""
import math
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from fusion_msgs.msg import NodeEstimate
from geometry_msgs.msg import PoseWithCovarianceStamped


def make_estimate(node, stamp, x, variance):
    e = NodeEstimate()
    e.header.stamp = stamp
    e.header.frame_id = 'map'
    e.node = node
    e.status = NodeEstimate.STATUS_OK
    e.pose.pose.position.x = x
    e.pose.pose.orientation.w = 1.0
    for i in (0, 7, 35):
        e.pose.covariance[i] = variance
    return e


class SelectorRoundTrip(unittest.TestCase):
    def setUp(self):
        self.poses = []
        self.best = []
        self.rejected = None
        rospy.Subscriber('pose', PoseWithCovarianceStamped, self.poses.append)
        rospy.Subscriber('best_estimate', NodeEstimate, self.best.append)
        rospy.Subscriber('/diagnostics', DiagnosticArray, self.on_diagnostics)
        self.pub = rospy.Publisher('estimates', NodeEstimate, queue_size=10)
        deadline = rospy.Time.now() + rospy.Duration(20)
        while self.pub.get_num_connections() == 0 and rospy.Time.now() < deadline:
            rospy.sleep(0.05)
        self.assertGreater(self.pub.get_num_connections(), 0, 'selector never subscribed')

    def on_diagnostics(self, msg):
        for status in msg.status:
            for kv in status.values:
                if kv.key == 'rejected estimates':
                    self.rejected = int(kv.value)

    def wait_for(self, predicate, timeout=10.0):
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        while not predicate() and rospy.Time.now() < deadline:
            rospy.sleep(0.05)
        return predicate()

    def test_most_precise_estimate_is_published_and_bad_input_is_counted(self):
        now = rospy.Time.now()
        self.pub.publish(make_estimate('compass', now, 1.0, 0.5))
        self.pub.publish(make_estimate('beacons', now, 2.0, 0.1))
        self.assertTrue(self.wait_for(lambda: any(b.node == 'beacons' for b in self.best)),
                        'beacons estimate was never selected')
        # The pose travels on its own topic: it may arrive after the best estimate.
        def selected():
            return [p for p in self.poses if abs(p.pose.pose.position.x - 2.0) < 1e-9]
        self.assertTrue(self.wait_for(selected), 'pose of the selected estimate not published')
        beacons_pose = selected()
        self.assertAlmostEqual(beacons_pose[-1].pose.covariance[0], 0.1)
        self.assertEqual(beacons_pose[-1].header.frame_id, 'map')

        # A NaN estimate with a tiny covariance must not be selected, only counted.
        bad = make_estimate('odometry', now, float('nan'), 1e-6)
        self.pub.publish(bad)
        self.assertTrue(self.wait_for(lambda: self.rejected == 1),
                        'rejection not reported on /diagnostics (got %r)' % self.rejected)
        self.assertFalse(any(math.isnan(p.pose.pose.position.x) for p in self.poses))


if __name__ == '__main__':
    rospy.init_node('selector_roundtrip_test')
    rostest.rosrun('fusion_bringup', 'selector_roundtrip', SelectorRoundTrip)
