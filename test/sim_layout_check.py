#!/usr/bin/python3
"""Checks that the running robot is the layout its robot.yaml describes (test/sim_ring8.test):
  - one sensor_msgs/Range topic per belt transducer and turret receiver of ~robot_file, and
    no other, each message in that sensor's frame (with ~frame_prefix);
  - every belt transducer reports;
  - tf (robot_state_publisher with the URDF of the same file) resolves every sensor frame
    the description defines from the base frame, at the readings' stamps;
  - the driver's joint_states name the description's joints.
The simulator starts paused; this node unpauses it once every topic has a publisher.
"""
import math
import time
import unittest

import rospy
import rostest
import tf2_ros
import yaml
from sensor_msgs.msg import JointState, Range
from std_srvs.srv import Empty


class LayoutCheck(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('sim_layout_check')
        with open(rospy.get_param('~robot_file')) as f:
            cls.robot = yaml.safe_load(f)
        cls.prefix = rospy.get_param('~frame_prefix', '')
        duration = rospy.get_param('~duration', 10.0)
        p = cls.prefix
        cls.base = p + cls.robot['base_frame']
        cls.expected = {}  # Range topic -> frame
        for t in cls.robot['sonar_belt']['transducers']:
            cls.expected['sonar/' + t['name']] = p + 'sonar_' + t['name']
        for u in cls.robot.get('turrets', {}).get('units', []):
            for rx in u['receivers']:
                cls.expected[f"sonar/{u['name']}/{rx['name']}"] = f"{p}{u['name']}_{rx['name']}"
        cls.sensor_frames = list(cls.expected.values()) + [p + cls.robot['compass']['frame']]
        cls.sensor_frames += [p + b['name']
                              for b in cls.robot.get('beacon_receivers', {}).get('units', [])]

        cls.tf = tf2_ros.Buffer(cache_time=rospy.Duration(60))
        cls.listener = tf2_ros.TransformListener(cls.tf)
        cls.ranges = {topic: [] for topic in cls.expected}
        cls.joints = set()
        subs = [rospy.Subscriber(topic, Range, lambda m, t=topic: cls.ranges[t].append(m))
                for topic in cls.expected]
        subs.append(rospy.Subscriber('joint_states', JointState,
                                     lambda m: cls.joints.update(m.name)))
        deadline = time.time() + 60.0
        while time.time() < deadline and not all(s.get_num_connections() > 0 for s in subs):
            time.sleep(0.1)
        rospy.wait_for_service('sim/unpause', timeout=30)
        rospy.ServiceProxy('sim/unpause', Empty)()
        start = rospy.get_time()
        deadline = time.time() + 60.0
        while time.time() < deadline and rospy.get_time() - start < duration:
            time.sleep(0.1)
        # The driver's Range topics; sim/measured/ is the simulator's record of each reading
        # (its ground truth of measurement instants), not a sensor of the robot.
        cls.published = {name for name, kind in rospy.get_published_topics()
                         if kind == 'sensor_msgs/Range' and not name.startswith('/sim/measured/')}

    def test_range_topics_are_the_layouts(self):
        self.assertEqual(self.published, {'/' + t for t in self.expected})

    def test_every_sensor_reports_in_its_frame(self):
        for topic, frame in self.expected.items():
            msgs = self.ranges[topic]
            self.assertTrue(msgs, topic + ': no readings')
            self.assertEqual({m.header.frame_id for m in msgs}, {frame}, topic)

    def test_tf_resolves_every_sensor_frame(self):
        for frame in self.sensor_frames:
            self.assertTrue(self.tf.can_transform(self.base, frame, rospy.Time(0),
                                                  rospy.Duration(5.0)), frame)
        # At the readings' own stamps too: the sensor frames are static.
        for topic, msgs in self.ranges.items():
            m = msgs[-1]
            t = self.tf.lookup_transform(self.base, m.header.frame_id, m.header.stamp,
                                         rospy.Duration(5.0))
            self.assertTrue(math.isfinite(t.transform.translation.x), topic)

    def test_joints_are_the_descriptions(self):
        p = self.prefix
        wheels = {p + self.robot['wheels']['left_joint'], p + self.robot['wheels']['right_joint']}
        turrets = {p + u['name'] + '_joint'
                   for u in self.robot.get('turrets', {}).get('units', [])}
        self.assertEqual(self.joints, wheels | turrets)


if __name__ == '__main__':
    rostest.rosrun('fusion_bringup', 'sim_layout_check', LayoutCheck)
