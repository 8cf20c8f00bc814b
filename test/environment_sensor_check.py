#!/usr/bin/python3
"""Drives one fusion_nodes/EnvironmentSensor (a sonar logical sensor with one transducer,
`probe`) with hand-made sensor_msgs/Range readings, its pose from two static transforms
(map -> truth/base_link, the ground truth, and base_link -> probe_link, the mounting), and
checks: an echo gives fusion_msgs/CellEvidence with occupied cells at the echo and free
ones before it, in the map frame; NaN, -Inf (dead zone), out-of-limits, stale, future and
untransformable readings are rejected and counted by reason in /diagnostics (the queue's in
the status too), without blocking the readings behind them; +Inf (no echo) is
no evidence; the command service (RESET, ANNUL, ENABLE, REMOVE) and its status messages.
Two more sensors on the same mounting, on their own evidence topic: a sensor_msgs/LaserScan
(`lidar`) and a sensor_msgs/PointCloud2 slice (`cloud`) give occupied cells where their
ranges end and free ones before."""
import math
import time
import unittest

import rospy
import rostest
import tf2_ros
from diagnostic_msgs.msg import DiagnosticArray
from fusion_msgs.msg import CellEvidence, SensorStatus
from fusion_msgs.srv import SensorCommand, SensorCommandRequest
from geometry_msgs.msg import TransformStamped
from sensor_msgs import point_cloud2
from sensor_msgs.msg import LaserScan, PointCloud2, Range
from std_msgs.msg import Header

# Where the static transforms put the transducer: at (2.05, 3.05) in map, looking along +x.
SENSOR_X, SENSOR_Y = 2.05, 3.05


class EnvironmentSensorCheck(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('environment_sensor_check')
        cls.tf = tf2_ros.StaticTransformBroadcaster()
        transforms = []
        for parent, child, x, y in (('map', 'truth/base_link', 1.0, SENSOR_Y),
                                    ('base_link', 'probe_link', SENSOR_X - 1.0, 0.0)):
            t = TransformStamped()
            t.header.stamp = rospy.Time.now()
            t.header.frame_id = parent
            t.child_frame_id = child
            t.transform.translation.x = x
            t.transform.translation.y = y
            t.transform.rotation.w = 1.0
            transforms.append(t)
        cls.tf.sendTransform(transforms)
        cls.evidence, cls.status, cls.diagnostics = [], [], []
        cls.subs = [
            rospy.Subscriber('environment/evidence', CellEvidence, cls.evidence.append),
            rospy.Subscriber('environment/sensor_status', SensorStatus, cls.status.append),
            rospy.Subscriber('/diagnostics', DiagnosticArray, cls.keep_diagnostics),
            rospy.Subscriber('environment/scan_evidence', CellEvidence, cls.keep_scan_evidence),
        ]
        cls.scan_evidence = {}
        cls.scan_pub = rospy.Publisher('probe/scan', LaserScan, queue_size=5)
        cls.cloud_pub = rospy.Publisher('probe/points', PointCloud2, queue_size=5)
        cls.pub = rospy.Publisher('probe/range', Range, queue_size=20)
        rospy.wait_for_service('environment_probe/command', timeout=30.0)
        cls.command = rospy.ServiceProxy('environment_probe/command', SensorCommand)
        deadline = time.time() + 20.0
        while time.time() < deadline and cls.pub.get_num_connections() == 0:
            time.sleep(0.05)
        time.sleep(1.0)  # the static transforms reach the node's buffer

    @classmethod
    def keep_scan_evidence(cls, msg):
        cls.scan_evidence.setdefault(msg.sensor, []).append(msg)

    @classmethod
    def keep_diagnostics(cls, msg):
        for s in msg.status:
            if s.name.endswith('environment sensor probe'):
                cls.diagnostics.append({kv.key: kv.value for kv in s.values})

    def reading(self, value, frame='probe_link', age=0.0, fov_deg=25.0, max_range=5.0):
        r = Range()
        r.header.stamp = rospy.Time.now() - rospy.Duration(age)
        r.header.frame_id = frame
        r.radiation_type = Range.ULTRASOUND
        r.field_of_view = math.radians(fov_deg)
        r.min_range = 0.3
        r.max_range = max_range
        r.range = value
        self.pub.publish(r)

    def counter(self, key):
        return int(self.diagnostics[-1][key]) if self.diagnostics else 0

    def wait_counter(self, key, value, timeout=5.0):
        deadline = time.time() + timeout
        while time.time() < deadline and self.counter(key) < value:
            time.sleep(0.05)
        self.assertEqual(self.counter(key), value, self.diagnostics[-1] if self.diagnostics else {})

    def cells(self, message):
        return [((x + 0.5) * message.resolution, (y + 0.5) * message.resolution, l)
                for x, y, l in zip(message.cell_x, message.cell_y, message.log_ratio)]

    def test_1_echo_gives_an_arc_and_free_space(self):
        del self.evidence[:]
        for _ in range(3):
            self.reading(1.5)
            time.sleep(0.1)
        deadline = time.time() + 5.0
        while time.time() < deadline and not any(m.cell_x for m in self.evidence):
            time.sleep(0.05)
        msgs = [m for m in self.evidence if m.cell_x]
        self.assertTrue(msgs, 'no evidence for an echo')
        m = msgs[-1]
        self.assertEqual(m.sensor, 'probe')
        self.assertEqual(m.header.frame_id, 'map')
        self.assertAlmostEqual(m.resolution, 0.1, places=6)
        occupied = [c for c in self.cells(m) if c[2] > 0]
        free = [c for c in self.cells(m) if c[2] < 0]
        self.assertTrue(occupied and free)
        for x, y, _ in occupied:  # on the arc, 1.5 m ahead (arc 0.2 m, cell centres)
            self.assertLess(abs(math.hypot(x - SENSOR_X, y - SENSOR_Y) - 1.5), 0.2, (x, y))
            self.assertGreater(x, SENSOR_X)
        for x, y, _ in free:  # before it, in the cone
            self.assertLess(math.hypot(x - SENSOR_X, y - SENSOR_Y), 1.5)
            self.assertLessEqual(abs(math.atan2(y - SENSOR_Y, x - SENSOR_X)),
                                 math.radians(12.5) + 0.1)
        self.wait_counter('readings fused (echo)', 3)
        self.assertTrue(any(s.lifecycle == SensorStatus.LIFECYCLE_ACTIVE for s in self.status))

    def test_2_bad_readings_are_counted_by_reason(self):
        self.reading(float('nan'))
        self.reading(float('-inf'))      # inside the dead zone
        self.reading(7.0)                # beyond max_range
        self.reading(-1.0)
        self.reading(1.0, age=10.0)      # older than max_stamp_age
        self.reading(1.0, frame='no_such_frame')
        self.wait_counter('rejected: NaN range', 1)
        self.wait_counter('rejected: out of limits (incl. -inf, dead zone)', 2)
        self.wait_counter('rejected: negative range', 1)
        self.wait_counter('rejected: stale stamp', 1)
        self.wait_counter('rejected: no transform', 1)  # after tf_wait
        self.assertEqual(self.counter('readings fused (echo)'), 3)

    def test_2b_future_and_untransformable_readings_do_not_block(self):
        """A reading stamped beyond future_tolerance_s is rejected at once (it used to wait
        forever and block the sensor); one whose transform never comes waits tf_wait at most;
        the readings behind both are fused meanwhile. Each reason is in /diagnostics and in
        the sensor's status."""
        fused = self.counter('readings fused (echo)')
        future = self.counter('rejected: future stamp')
        untransformable = self.counter('rejected: no transform')
        self.reading(1.0, age=-10.0)                  # 10 s ahead
        self.reading(1.0, frame='no_such_frame')
        self.reading(1.2)
        self.reading(1.4)
        self.wait_counter('readings fused (echo)', fused + 2, timeout=2.0)
        self.wait_counter('rejected: future stamp', future + 1)
        self.wait_counter('rejected: no transform', untransformable + 1)
        self.assertEqual(self.counter('readings fused (echo)'), fused + 2)
        self.assertEqual(self.counter('waiting for tf'), 0)
        deadline = time.time() + 3.0
        while time.time() < deadline and not any('future %d' % (future + 1) in s.message
                                                 for s in self.status):
            time.sleep(0.05)
        self.assertTrue(any('future %d' % (future + 1) in s.message for s in self.status),
                        [s.message for s in self.status[-3:]])

    def test_2c_a_wider_longer_range_extends_the_model_table(self):
        """A Range with a 40 degree cone and 8 m max_range (the map configuration's table covers
        25 degrees, 5 m): fused, and the table extended once, not clamped."""
        fused = self.counter('readings fused (echo)')
        self.assertEqual(self.counter('reliability table extensions'), 0)
        self.reading(2.0, fov_deg=40.0, max_range=8.0)
        self.wait_counter('readings fused (echo)', fused + 1)
        self.wait_counter('reliability table extensions', 1)
        self.reading(2.5, fov_deg=40.0, max_range=8.0)  # covered now
        self.wait_counter('readings fused (echo)', fused + 2)
        self.assertEqual(self.counter('reliability table extensions'), 1)

    def test_3_no_echo_is_no_evidence(self):
        time.sleep(0.5)
        del self.evidence[:]
        self.reading(float('inf'))
        self.wait_counter('readings fused (no echo)', 1)
        time.sleep(0.5)
        self.assertFalse(any(m.cell_x for m in self.evidence))

    def test_4_commands(self):
        del self.evidence[:]
        r = self.command(command=SensorCommandRequest.ANNUL)
        self.assertTrue(r.success)
        self.assertEqual(r.lifecycle, SensorStatus.LIFECYCLE_ANNULLED)
        time.sleep(0.3)
        self.assertTrue(self.evidence and self.evidence[-1].reset and not self.evidence[-1].cell_x)
        # Annulled: it keeps measuring but sends nothing.
        del self.evidence[:]
        self.reading(2.0)
        time.sleep(0.6)
        self.assertFalse(self.evidence)
        # Enabled: its whole local map goes again, as a reset message.
        r = self.command(command=SensorCommandRequest.ENABLE)
        self.assertEqual(r.lifecycle, SensorStatus.LIFECYCLE_ACTIVE)
        time.sleep(0.3)
        self.assertTrue(self.evidence and self.evidence[-1].reset)
        self.assertGreater(len(self.evidence[-1].cell_x), 10)
        # Reset: the local map is empty, the global map is told.
        del self.evidence[:]
        self.assertTrue(self.command(command=SensorCommandRequest.RESET).success)
        time.sleep(0.3)
        self.assertTrue(self.evidence and self.evidence[-1].reset and not self.evidence[-1].cell_x)
        self.assertFalse(self.command(command=42).success)
        r = self.command(command=SensorCommandRequest.REMOVE)
        self.assertEqual(r.lifecycle, SensorStatus.LIFECYCLE_REMOVED)
        self.assertFalse(self.command(command=SensorCommandRequest.ENABLE).success)
        time.sleep(0.3)
        self.assertEqual(self.status[-1].lifecycle, SensorStatus.LIFECYCLE_REMOVED)

    def scan_cells(self, sensor, publish):
        """Publishes until `sensor` sends cells; its occupied and free cells (map x, y)."""
        deadline = time.time() + 10.0
        while time.time() < deadline and not any(m.cell_x for m in
                                                 self.scan_evidence.get(sensor, [])):
            publish()
            time.sleep(0.2)
        msgs = [m for m in self.scan_evidence.get(sensor, []) if m.cell_x]
        self.assertTrue(msgs, 'no evidence from ' + sensor)
        cells = [c for m in msgs for c in self.cells(m)]
        return [c[:2] for c in cells if c[2] > 0], [c[:2] for c in cells if c[2] < 0]

    def test_5_laser_scan_through_the_range_scan_evidence(self):
        """A 90 degree scan, every beam 2 m: occupied cells on the 2 m arc ahead, free before."""
        def publish():
            s = LaserScan()
            s.header.stamp = rospy.Time.now()
            s.header.frame_id = 'probe_link'
            s.angle_min = -math.pi / 4
            s.angle_increment = math.radians(1.0)
            s.range_min = 0.1
            s.range_max = 10.0
            s.ranges = [2.0] * 90
            self.scan_pub.publish(s)
        occupied, free = self.scan_cells('lidar', publish)
        self.assertGreater(len(occupied), 20)
        self.assertGreater(len(free), 100)
        for x, y in occupied:
            self.assertLess(abs(math.hypot(x - SENSOR_X, y - SENSOR_Y) - 2.0), 0.15, (x, y))
            self.assertLessEqual(abs(math.atan2(y - SENSOR_Y, x - SENSOR_X)),
                                 math.pi / 4 + 0.1, (x, y))
        for x, y in free:
            self.assertLess(math.hypot(x - SENSOR_X, y - SENSOR_Y), 2.0)
        # Both sides of the fan: the bearings span +-45 degrees about the frame's x axis.
        bearings = [math.atan2(y - SENSOR_Y, x - SENSOR_X) for x, y in occupied]
        self.assertLess(min(bearings), -0.6)
        self.assertGreater(max(bearings), 0.6)

    def test_6_point_cloud_slice_through_the_range_scan_evidence(self):
        """A wall 3 m ahead (y from -1 to 1 m) between heights -1 and 1 m, and points above
        the slice nearer (a ceiling at 1 m ahead, 1.5 m up): the wall is occupied, the
        ceiling's bearings are free up to the wall."""
        wall = [(3.0, 0.05 * i, 0.1 * k) for i in range(-20, 21) for k in range(-10, 11)]
        ceiling = [(1.0, 0.05 * i, 1.5) for i in range(-20, 21)]

        def publish():
            header = Header(stamp=rospy.Time.now(), frame_id='probe_link')
            self.cloud_pub.publish(point_cloud2.create_cloud_xyz32(header, wall + ceiling))
        occupied, free = self.scan_cells('cloud', publish)
        self.assertGreater(len(occupied), 10)
        for x, y in occupied:
            self.assertLess(abs(x - (SENSOR_X + 3.0)), 0.15, (x, y))
            self.assertLess(abs(y - SENSOR_Y), 1.1, (x, y))
        self.assertTrue(any(abs(x - (SENSOR_X + 1.0)) < 0.1 for x, y in free))


if __name__ == '__main__':
    rostest.rosrun('fusion_bringup', 'environment_sensor_check', EnvironmentSensorCheck)
