#!/usr/bin/python3
"""Checks that every reading the driver publishes is stamped with its measurement instant.

The simulator (pty mode) records every reading it hands to the board emulators on
sim/measured/<topic>: the driver's own topics and message types, stamped with the simulated
instant the reading was taken. This node pairs each driver message with its record, stream by
stream: in order (a pty is a FIFO, the driver keeps the boards' order) and by content (counts,
ranges, headings, speeds as the device's encoding rounds them), skipping a few records the
driver rejected or lost. A stamp off by a whole period therefore pairs with the right record
and fails; it cannot pass by pairing with a neighbour.

~duration: simulated seconds to record; ~max_error: the bound (s) on |stamp - measurement
instant|; ~min_real_time_factor: the run must also be this much faster than the wall.
"""
import math
import threading
import time
import unittest

import rospy
import rostest
import yaml
from fusion_msgs.msg import BeaconRange, CompassHeading, OdometryIncrement, WheelTicks
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Imu, JointState, Range
from std_srvs.srv import Empty

MAX_SKIP = 3  # records the driver may drop between two of its messages (rejections, losses)
# Streams of the encoder board whose content repeats at rest (counts, zero increments): they
# are told apart by the dynamo speeds of the same sample (joint_states, same stamp).
WITH_DYNAMOS = ('wheels/ticks',)


def stamp(m):
    return m.header.stamp.to_sec()


def yaw(q):
    return 2.0 * math.atan2(q.z, q.w)


def near_angle(a, b, tol):
    return abs((a - b + math.pi) % (2 * math.pi) - math.pi) <= tol


def same_range(limits):
    """Ranges as the board encodes them (mm) and the driver classifies them (REP-117)."""
    lo, hi = limits

    def match(driver, truth):
        if math.isinf(driver):
            # +Inf: no echo (or beyond max_range); -Inf: an echo inside the dead zone.
            return (math.isinf(truth) and truth > 0) or (
                driver < 0 and truth < lo) or (driver > 0 and truth > hi)
        return not math.isinf(truth) and abs(driver - truth) <= 0.0011
    return match


class SimStampsCheck(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.duration = rospy.get_param('~duration', 20.0)
        cls.max_error = rospy.get_param('~max_error', 0.02)
        cls.min_rtf = rospy.get_param('~min_real_time_factor', 0.0)
        robot = yaml.safe_load(open(rospy.get_param('~robot_description_file')))
        radius = robot['wheels']['radius']
        wheel_joints = {robot['wheels']['left_joint'], robot['wheels']['right_joint']}
        belt = robot['sonar_belt']
        turrets = robot['turrets']

        # stream name -> (topic, type, content of a message, do a driver and a record match)
        streams = {
            'wheels/ticks': (WheelTicks, lambda m: (m.left_raw, m.right_raw),
                             lambda a, b: a == b),
            # The dynamos: mm/s on the wire.
            # joint_states also carries the turrets' angles: only the wheels' messages count.
            'joint_states': (JointState,
                             lambda m: tuple(m.velocity) if set(m.name) == wheel_joints else None,
                                    lambda a, b: all(abs(x - y) * radius <= 0.0006
                                                     for x, y in zip(a, b))),
            # NMEA prints tenths of a degree.
            'compass/heading': (CompassHeading, lambda m: m.sensor_heading_deg,
                                lambda a, b: abs((a - b + 180.0) % 360.0 - 180.0) <= 0.051),
            'compass/imu': (Imu, lambda m: yaw(m.orientation),
                            lambda a, b: near_angle(a, b, math.radians(0.08))),
            'beacons/ranges': (BeaconRange, lambda m: (m.receiver, m.emitter, m.range),
                               lambda a, b: a[:2] == b[:2] and abs(a[2] - b[2]) <= 0.0011),
        }
        belt_match = same_range((belt['min_range'], belt['max_range']))
        for t in belt['transducers']:
            streams['sonar/' + t['name']] = (Range, lambda m: m.range, belt_match)
        turret_match = same_range((turrets['min_range'], turrets['max_range']))
        for unit in turrets['units']:
            for rx in unit['receivers']:
                streams['sonar/%s/%s' % (unit['name'], rx['name'])] = (
                    Range, lambda m: m.range, turret_match)
        cls.streams = streams
        # The odometry comes from the same samples as the ticks (the driver's topics only, to
        # keep this node's load down at a factor of 20): its stamps must be ticks' stamps.
        derived = {'odometry/increment': (OdometryIncrement, lambda m: m.start.to_sec()),
                   'odometry/wheel': (Odometry, lambda m: None)}
        cls.derived = derived

        cls.lock = threading.Lock()
        cls.data = {}
        subs = []
        for name, (kind, extra) in derived.items():
            cls.data[('driver', name)] = []

            def keep_derived(m, key=('driver', name), extra=extra):
                with cls.lock:
                    cls.data[key].append((stamp(m), extra(m)))
            subs.append(rospy.Subscriber(name, kind, keep_derived, queue_size=1000))
        for name, (kind, content, _) in streams.items():
            for side, topic in (('driver', name), ('truth', 'sim/measured/' + name)):
                cls.data[(side, name)] = []

                def keep(m, key=(side, name), content=content):
                    c = content(m)
                    if c is None:
                        return
                    with cls.lock:
                        cls.data[key].append((stamp(m), c))
                subs.append(rospy.Subscriber(topic, kind, keep, queue_size=1000))

        # Start once every topic is connected and the driver had time to open the ptys.
        deadline = time.time() + 60.0
        while time.time() < deadline and not all(s.get_num_connections() > 0 for s in subs):
            time.sleep(0.1)
        cls.unconnected = [s.name for s in subs if s.get_num_connections() == 0]
        rospy.wait_for_service('sim/unpause', timeout=30.0)
        time.sleep(1.0)
        rospy.ServiceProxy('sim/unpause', Empty)()
        wall0 = time.time()
        deadline = wall0 + 3.0 * cls.duration + 30.0
        while rospy.get_rostime().to_sec() < cls.duration and time.time() < deadline:
            time.sleep(0.01)
        cls.real_time_factor = rospy.get_rostime().to_sec() / max(1e-3, time.time() - wall0)
        time.sleep(0.5)  # the last readings' bytes and records
        for s in subs:
            s.unregister()

    def pair(self, name):
        """(driver stamp - record stamp) and record stamp per paired driver message, the
        unpaired count, the message and record counts."""
        match = self.streams[name][2]
        with self.lock:
            driver = list(self.data[('driver', name)])
            truth = list(self.data[('truth', name)])
        if name in WITH_DYNAMOS:
            same = self.streams['joint_states'][2]
            with self.lock:
                speeds = {side: dict(self.data[(side, 'joint_states')])
                          for side in ('driver', 'truth')}
            driver = [(t, (c, speeds['driver'].get(t))) for t, c in driver]
            truth = [(t, (c, speeds['truth'].get(t))) for t, c in truth]
            plain = match
            match = lambda a, b: (plain(a[0], b[0]) and a[1] is not None
                                  and b[1] is not None and same(a[1], b[1]))
        errors, stamps, unpaired, j = [], [], 0, 0
        for t, content in driver:
            if j >= len(truth):
                break  # the record stopped first
            for k in range(j, min(j + MAX_SKIP + 1, len(truth))):
                if match(content, truth[k][1]):
                    errors.append(t - truth[k][0])
                    stamps.append(truth[k][0])
                    j = k + 1
                    break
            else:
                unpaired += 1
        return errors, stamps, unpaired, len(driver), len(truth)

    def test_all_topics_connected(self):
        self.assertEqual(self.unconnected, [])

    def test_every_stamp_is_the_measurement_instant(self):
        failures = []
        for name in sorted(self.streams):
            errors, paired_stamps, unpaired, n_driver, n_truth = self.pair(name)
            worst = max((abs(e) for e in errors), default=float('nan'))
            rospy.loginfo('%-28s %4d messages, %4d records, %4d paired, worst |error| %.4f s',
                          name, n_driver, n_truth, len(errors), worst)
            if n_truth < 5 or len(errors) < 0.8 * n_truth - 10:
                failures.append('%s: %d of %d readings paired' % (name, len(errors), n_truth))
            if unpaired > max(2, 0.02 * n_driver):
                failures.append('%s: %d messages match no record' % (name, unpaired))
            if not worst <= self.max_error:
                failures.append('%s: stamp off by %.4f s (mean %.4f; %d beyond %.3f s: %s)' % (
                    name, worst, sum(errors) / max(1, len(errors)),
                    sum(abs(e) > self.max_error for e in errors), self.max_error,
                    ' '.join('%+.3f@%.2f' % (e, t) for e, t in zip(errors, paired_stamps)
                             if abs(e) > self.max_error)[:300]))
        self.assertEqual(failures, [])

    def test_odometry_is_stamped_like_its_samples(self):
        """odometry/wheel and odometry/increment (stamp and start) carry the stamps of the
        wheel samples they come from, which the pairing above checks."""
        with self.lock:
            ticks = [t for t, _ in self.data[('driver', 'wheels/ticks')]]
            odometry = {name: list(self.data[('driver', name)]) for name in self.derived}
        known = set(ticks)
        last = max(ticks, default=0.0)
        for name, entries in odometry.items():
            entries = [e for e in entries if e[0] <= last]  # ticks stop first
            self.assertGreater(len(entries), 0.8 * len(ticks), name)
            foreign = [t for t, _ in entries if t not in known]
            self.assertEqual(foreign, [], '%s: stamps of no wheel sample' % name)
        starts = [s for _, s in odometry['odometry/increment']]
        self.assertEqual([s for s in starts if s not in known], [],
                         'odometry/increment: start of no wheel sample')

    def test_real_time_factor(self):
        rospy.loginfo('real-time factor %.1f', self.real_time_factor)
        self.assertGreaterEqual(self.real_time_factor, self.min_rtf)


if __name__ == '__main__':
    rospy.init_node('sim_stamps_check')
    rostest.rosrun('fusion_bringup', 'sim_stamps_check', SimStampsCheck)
