#!/usr/bin/env python3
"""Motor control's stop conditions in closed loop (test/planner_watchdog_sim.test).

The test drives the robot with setpoints 3 m ahead of its start and relays the fused pose
(tf map -> base_link as map -> test/base_link, fusion/pose as test/pose), then in turn stops
the setpoints, stops the pose relay, relays a too-uncertain covariance and presses the
bumper. After each, cmd_vel must be zero within the timeout plus `reaction` and the true
robot must stand still; when the cause is gone (the bumper also released and reset) it must
drive again.
"""
import math
import threading
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PoseWithCovarianceStamped, TransformStamped, Twist
from nav_msgs.msg import Odometry
from planner_quadtree.msg import Setpoint
from std_msgs.msg import Bool
from std_srvs.srv import Empty, Trigger


class Watchdog(unittest.TestCase):
    def setUp(self):
        rospy.init_node('planner_watchdog_check')
        self.settle = rospy.get_param('~settle', 3.0)
        self.setpoint_timeout = rospy.get_param('~setpoint_timeout')
        self.pose_timeout = rospy.get_param('~pose_timeout')
        self.reaction = rospy.get_param('~reaction')
        self.lock = threading.Lock()
        self.cmd = []    # (t, v, w)
        self.truth = []  # (t, speed)
        self.send_setpoints = False
        self.relay_pose = True
        self.inflate = False
        self.target = None
        self.tf_buffer = tf2_ros.Buffer(rospy.Duration(10.0))
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        self.tf_out = tf2_ros.TransformBroadcaster()
        self.setpoint_pub = rospy.Publisher('planner/setpoint', Setpoint, queue_size=5)
        self.pose_pub = rospy.Publisher('test/pose', PoseWithCovarianceStamped, queue_size=5)
        self.bumper_pub = rospy.Publisher('bumper', Bool, queue_size=5, latch=True)
        rospy.Subscriber('cmd_vel', Twist, self.on_cmd, queue_size=200)
        rospy.Subscriber('sim/ground_truth', Odometry, self.on_truth, queue_size=200)
        rospy.Subscriber('fusion/pose', PoseWithCovarianceStamped, self.on_pose, queue_size=20)

    def on_cmd(self, msg):
        with self.lock:
            self.cmd.append((rospy.Time.now().to_sec(), msg.linear.x, msg.angular.z))

    def on_truth(self, msg):
        v = msg.twist.twist.linear
        with self.lock:
            self.truth.append((msg.header.stamp.to_sec(), math.hypot(v.x, v.y)))

    def on_pose(self, msg):
        if not self.relay_pose:
            return
        if self.inflate:
            c = list(msg.pose.covariance)
            c[0] = c[7] = 1.0  # 1 m standard deviation: more than max_position_std
            msg.pose.covariance = c
        self.pose_pub.publish(msg)

    def relay_tf(self, _event):
        try:
            t = self.tf_buffer.lookup_transform('map', 'base_link', rospy.Time(0))
        except tf2_ros.TransformException:
            return
        if self.target is None:
            yaw = 2.0 * math.atan2(t.transform.rotation.z, t.transform.rotation.w)
            self.target = (t.transform.translation.x + 3.0 * math.cos(yaw),
                           t.transform.translation.y + 3.0 * math.sin(yaw), yaw)
        if self.relay_pose:
            out = TransformStamped()
            out.header = t.header
            out.child_frame_id = 'test/base_link'
            out.transform = t.transform
            self.tf_out.sendTransform(out)
        if self.send_setpoints and self.target is not None:
            sp = Setpoint()
            sp.header.stamp = rospy.Time.now()
            sp.header.frame_id = 'map'
            sp.pose.x, sp.pose.y, sp.pose.theta = self.target
            sp.speed_limit = 0.1
            sp.mode = 'test'
            self.setpoint_pub.publish(sp)

    def wait_sim(self, seconds):
        end = rospy.Time.now().to_sec() + seconds
        while rospy.Time.now().to_sec() < end and not rospy.is_shutdown():
            rospy.sleep(0.02)

    def assert_driving(self, what):
        self.wait_sim(2.0)
        now = rospy.Time.now().to_sec()
        with self.lock:
            recent = [c for c in self.cmd if c[0] >= now - 0.5]
            speeds = [s for t, s in self.truth if t >= now - 0.5]
        self.assertTrue(recent, 'no cmd_vel (%s)' % what)
        self.assertGreater(max(abs(c[1]) for c in recent), 0.02, 'not driving (%s)' % what)
        self.assertGreater(max(speeds), 0.02, 'the robot does not move (%s)' % what)

    def assert_stops(self, since, timeout, what):
        """cmd_vel zero from since + timeout + reaction on, and the robot stands still."""
        self.wait_sim(timeout + self.reaction + 1.5)
        deadline = since + timeout + self.reaction
        with self.lock:
            after = [c for c in self.cmd if c[0] >= deadline]
            moving = [s for t, s in self.truth if t >= deadline + 1.0 and s > 0.005]
            before = [c for c in self.cmd if since <= c[0] < deadline and c[1] == 0.0]
        self.assertTrue(after, 'no cmd_vel after the stop (%s)' % what)
        self.assertFalse([c for c in after if c[1] != 0.0 or c[2] != 0.0],
                         'cmd_vel not zero %.1f s after %s' % (timeout + self.reaction, what))
        self.assertTrue(before, 'no zero cmd_vel within the timeout (%s)' % what)
        first = before[0][0] - since
        rospy.loginfo('%s: stopped %.2f s after (timeout %.2f s)', what, first, timeout)
        self.assertGreaterEqual(first, timeout - 0.3, 'stopped before the timeout (%s)' % what)
        self.assertFalse(moving, 'the robot still moves after %s' % what)

    def test_stops(self):
        rospy.wait_for_service('sim/unpause', 30.0)
        rospy.wait_for_service('motor_control/reset_bumper', 30.0)
        self.bumper_pub.publish(Bool(data=False))
        timer = rospy.Timer(rospy.Duration(0.1), self.relay_tf)
        rospy.ServiceProxy('sim/unpause', Empty)()
        self.wait_sim(self.settle)
        self.assertIsNotNone(self.target, 'no fused pose in tf')

        self.send_setpoints = True
        self.assert_driving('setpoints')

        self.send_setpoints = False
        self.assert_stops(rospy.Time.now().to_sec(), self.setpoint_timeout, 'the setpoints stopped')
        self.send_setpoints = True
        self.assert_driving('setpoints again')

        self.relay_pose = False
        self.assert_stops(rospy.Time.now().to_sec(), self.pose_timeout, 'the pose stopped')
        self.relay_pose = True
        self.assert_driving('the pose again')

        self.inflate = True
        self.assert_stops(rospy.Time.now().to_sec(), 0.0, 'a too uncertain pose')
        self.inflate = False
        self.assert_driving('a certain pose again')

        self.bumper_pub.publish(Bool(data=True))
        self.assert_stops(rospy.Time.now().to_sec(), 0.0, 'the bumper')
        self.bumper_pub.publish(Bool(data=False))
        self.wait_sim(1.0)
        now = rospy.Time.now().to_sec()
        self.wait_sim(1.0)
        with self.lock:
            self.assertFalse([c for c in self.cmd if c[0] >= now and c[1] != 0.0],
                             'drove after the bumper was released but not reset')
        res = rospy.ServiceProxy('motor_control/reset_bumper', Trigger)()
        self.assertTrue(res.success, res.message)
        self.assert_driving('the bumper reset')
        timer.shutdown()


if __name__ == '__main__':
    rostest.rosrun('fusion_bringup', 'planner_watchdog_sim', Watchdog)
