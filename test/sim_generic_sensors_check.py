#!/usr/bin/python3
"""Checks the simulator's generic-robot sensors against the ground truth
(test/sim_generic_sensors.test; parameters from ~sim_config, robot_sim's sim.yaml):
  - imu/data in imu_link at its rate; its angular velocity rotated back into base_link through
    the static transform base_link -> imu_link, less the configured bias, is the true yaw rate
    of sim/ground_truth (the two readings between truth samples 20 ms apart against the yaw
    turned between them): mean error within 4 standard errors, RMS within 20 % of the
    configured sigma (density x sqrt(rate), over two readings / sqrt(2)), the covariance that
    sigma squared, linear acceleration "not given" (REP-145), and the base's yaw from the
    orientation within 5 sigma of the truth 5 ms before, once the drift is taken off;
  - gps/fix in gps_link at its rate with a diagonal known ENU covariance; each fix, mapped
    back to the map frame about the datum, against the antenna's true position (the lever arm
    from the static transform base_link -> gps_link): mean per axis within 4 standard errors,
    RMS within 20 % of sigma, no fix beyond 5 sigma;
  - odometry/wheel carries its twist (linear.x, angular.z) and a twist covariance.
The fix is mapped back with the exact WGS-84 geodetic -> ECEF -> ENU formulas written here
(python3-geographiclib is not a dependency), independent of the simulator's GeographicLib.
The simulator starts paused; this node
unpauses it once it is subscribed.
"""
import bisect
import math
import time
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
import yaml
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Imu, NavSatFix
from std_srvs.srv import Empty

WGS84_A = 6378137.0
WGS84_F = 1 / 298.257223563
WGS84_E2 = WGS84_F * (2 - WGS84_F)


def ecef(lat_deg, lon_deg, alt):
    lat, lon = math.radians(lat_deg), math.radians(lon_deg)
    n = WGS84_A / math.sqrt(1 - WGS84_E2 * math.sin(lat) ** 2)
    return np.array([(n + alt) * math.cos(lat) * math.cos(lon),
                     (n + alt) * math.cos(lat) * math.sin(lon),
                     (n * (1 - WGS84_E2) + alt) * math.sin(lat)])


def enu(datum, lat_deg, lon_deg, alt):
    lat0, lon0 = math.radians(datum['latitude']), math.radians(datum['longitude'])
    d = ecef(lat_deg, lon_deg, alt) - ecef(datum['latitude'], datum['longitude'],
                                           datum['altitude'])
    sl, cl, sp, cp = math.sin(lon0), math.cos(lon0), math.sin(lat0), math.cos(lat0)
    return np.array([-sl * d[0] + cl * d[1],
                     -sp * cl * d[0] - sp * sl * d[1] + cp * d[2],
                     cp * cl * d[0] + cp * sl * d[1] + sp * d[2]])


def rotation(q):
    """The rotation matrix of a geometry_msgs quaternion."""
    x, y, z, w = q.x, q.y, q.z, q.w
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def yaw_of(q):
    return math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))


class GenericSensorsCheck(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('sim_generic_sensors_check')
        with open(rospy.get_param('~sim_config')) as f:
            config = yaml.safe_load(f)
        cls.imu_config, cls.gnss_config = config['imu'], config['gnss']
        cls.duration = rospy.get_param('~duration', 40.0)
        cls.imu, cls.fixes, cls.truth, cls.odometry = [], [], [], []
        subs = [rospy.Subscriber('imu/data', Imu, cls.imu.append, queue_size=1000),
                rospy.Subscriber('gps/fix', NavSatFix, cls.fixes.append, queue_size=100),
                rospy.Subscriber('sim/ground_truth', Odometry, cls.truth.append,
                                 queue_size=1000),
                rospy.Subscriber('odometry/wheel', Odometry, cls.odometry.append,
                                 queue_size=500)]
        cls.tf = tf2_ros.Buffer()
        cls.listener = tf2_ros.TransformListener(cls.tf)
        deadline = time.time() + 20.0
        while time.time() < deadline and not all(s.get_num_connections() > 0 for s in subs):
            time.sleep(0.05)
        rospy.wait_for_service('sim/unpause', timeout=20)
        rospy.ServiceProxy('sim/unpause', Empty)()
        deadline = time.time() + 40.0
        while time.time() < deadline and rospy.get_time() < cls.duration:
            time.sleep(0.05)
        time.sleep(0.3)  # the last messages in the queues
        for s in subs:
            s.unregister()
        cls.truth_stamps = [m.header.stamp.to_sec() for m in cls.truth]

    def mount(self, child):
        t = self.tf.lookup_transform('base_link', child, rospy.Time(0), rospy.Duration(5.0))
        p = t.transform.translation
        return np.array([p.x, p.y, p.z]), rotation(t.transform.rotation)

    def truth_at(self, stamp, before, tolerance):
        """The truth sample `before` s earlier than stamp (within tolerance), or None."""
        i = bisect.bisect_left(self.truth_stamps, stamp - before - tolerance)
        if i < len(self.truth) and abs(self.truth_stamps[i] - (stamp - before)) <= tolerance:
            return self.truth[i]
        return None

    def test_imu_yaw_rate_through_the_mount(self):
        c = self.imu_config
        rate = c['rate']
        self.assertGreater(len(self.imu), 0.95 * rate * self.duration)
        _, r_base_imu = self.mount(c['frame'])
        sigma = math.radians(c['gyro_noise_density_deg']) * math.sqrt(rate)
        bias = np.radians(np.array(c['gyro_bias_deg'], dtype=float))
        yaw_rate = {}  # ms of the stamp -> the reading's yaw rate in base_link
        yaw_errors = []
        truth_yaw = {round(t * 1000): yaw_of(m.pose.pose.orientation)
                     for t, m in zip(self.truth_stamps, self.truth)}
        for m in self.imu:
            self.assertEqual(m.header.frame_id, c['frame'])
            self.assertAlmostEqual(m.angular_velocity_covariance[0], sigma ** 2, delta=1e-12)
            self.assertAlmostEqual(m.angular_velocity_covariance[8], sigma ** 2, delta=1e-12)
            self.assertEqual(m.linear_acceleration_covariance[0], -1.0)
            t = m.header.stamp.to_sec()
            w = np.array([m.angular_velocity.x, m.angular_velocity.y, m.angular_velocity.z])
            yaw_rate[round(t * 1000)] = (r_base_imu @ (w - bias))[2]
            # The base's yaw: the reading's orientation (world -> imu) times imu -> base,
            # against the truth 5 ms before (the robot turns at most 1.5 rad/s: 7.5 mrad).
            truth = truth_yaw.get(round(t * 1000) - 5)
            if truth is not None:
                r_world_base = rotation(m.orientation) @ r_base_imu.T
                error = math.atan2(r_world_base[1, 0], r_world_base[0, 0]) - truth
                error = math.atan2(math.sin(error), math.cos(error))
                yaw_errors.append(error - math.radians(c['yaw_drift_rate_deg']) * t)
        # The yaw rate is constant within each 10 ms physics step, and the readings are in the
        # middle of one; the truth comes on steps' edges, where its velocity may be either
        # step's, but its pose is exact. So the two readings between truth samples k and k + 1
        # average to the yaw turned between them over their 20 ms: sigma / sqrt(2).
        errors, turning = [], 0
        for (t0, m0), (t1, m1) in zip(zip(self.truth_stamps, self.truth),
                                      zip(self.truth_stamps[1:], self.truth[1:])):
            ms = round(t0 * 1000)
            a, b = yaw_rate.get(ms + 5), yaw_rate.get(ms + 15)
            if a is None or b is None or round(t1 * 1000) != ms + 20:
                continue
            turned = yaw_of(m1.pose.pose.orientation) - yaw_of(m0.pose.pose.orientation)
            turned = math.atan2(math.sin(turned), math.cos(turned))
            errors.append((a + b) / 2 - turned / (t1 - t0))
            turning += abs(m0.twist.twist.angular.z) > 0.2
        n = len(errors)
        self.assertGreater(n, 0.45 * rate * self.duration)  # every 20 ms, less the edges
        self.assertGreater(turning, 100, 'the route should turn the robot')
        errors = np.array(errors)
        sigma_pair = sigma / math.sqrt(2)
        self.assertLess(abs(errors.mean()), 4 * sigma_pair / math.sqrt(n))
        self.assertAlmostEqual(math.sqrt((errors ** 2).mean()), sigma_pair, delta=0.2 * sigma_pair)
        self.assertGreater(len(yaw_errors), 0.45 * rate * self.duration)
        yaw_sigma = math.radians(c['yaw_stddev_deg'])
        self.assertLess(np.abs(np.array(yaw_errors)).max(), 5 * yaw_sigma + 0.0075)

    def test_gnss_fix_is_the_antenna_in_the_map(self):
        c = self.gnss_config
        self.assertGreater(len(self.fixes), 0.95 * c['rate'] * self.duration)
        lever, r_base_gps = self.mount(c['frame'])
        np.testing.assert_allclose(lever, c['position'], atol=1e-9)
        np.testing.assert_allclose(r_base_gps, np.eye(3), atol=1e-9)
        sigma = np.array([c['horizontal_stddev'], c['horizontal_stddev'], c['vertical_stddev']])
        errors = []
        for m in self.fixes:
            self.assertEqual(m.header.frame_id, c['frame'])
            self.assertEqual(m.status.status, m.status.STATUS_FIX)
            self.assertEqual(m.position_covariance_type, m.COVARIANCE_TYPE_DIAGONAL_KNOWN)
            np.testing.assert_allclose(np.array(m.position_covariance).reshape(3, 3),
                                       np.diag(sigma ** 2), atol=1e-12)
            truth = self.truth_at(m.header.stamp.to_sec(), 0.0, 1e-4)
            if truth is None:
                continue
            p = truth.pose.pose.position
            yaw = yaw_of(truth.pose.pose.orientation)
            antenna = np.array([p.x + math.cos(yaw) * lever[0] - math.sin(yaw) * lever[1],
                                p.y + math.sin(yaw) * lever[0] + math.cos(yaw) * lever[1],
                                lever[2]])
            errors.append(enu(c['datum'], m.latitude, m.longitude, m.altitude) - antenna)
        errors = np.array(errors)
        n = len(errors)
        self.assertGreater(n, 0.9 * c['rate'] * self.duration)  # 0.1 + 0.2 k is on the truth
        for k in range(3):
            self.assertLess(abs(errors[:, k].mean()), 4 * sigma[k] / math.sqrt(n))
            self.assertAlmostEqual(math.sqrt((errors[:, k] ** 2).mean()), sigma[k],
                                   delta=0.2 * sigma[k])
            self.assertLess(np.abs(errors[:, k]).max(), 5 * sigma[k])

    def test_wheel_odometry_has_a_twist(self):
        self.assertGreater(len(self.odometry), 0)
        moving = [m for m in self.odometry if abs(m.twist.twist.linear.x) > 0.1]
        self.assertGreater(len(moving), 0, 'the route should drive the robot')
        for m in self.odometry:
            self.assertGreater(m.twist.covariance[0], 0.0)
            self.assertGreater(m.twist.covariance[35], 0.0)
        turning = [m for m in self.odometry if abs(m.twist.twist.angular.z) > 0.2]
        self.assertGreater(len(turning), 0)


if __name__ == '__main__':
    rostest.rosrun('fusion_bringup', 'sim_generic_sensors', GenericSensorsCheck)
