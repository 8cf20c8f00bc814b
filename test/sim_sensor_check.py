#!/usr/bin/python3
"""Runs the simulator (with the driver over ptys, or in direct mode) for a stretch of
simulated time and checks, from the driver's topics and the ground truth:
  - every sensor's rate against robot.yaml (and the camera's against sim.yaml);
  - the published compass yaw (after the driver's deviation correction, the variation and
    the conversion to REP-103) against the lagged true heading, and against the true yaw at
    rest;
  - the noise of beacons, dynamos and sonar against sim.yaml / robot.yaml;
  - the sonar belt's ranges against the true map: each echo comes from a surface the beam
    can see (rays cast in the true map, test/sim_sensor_check.py's own geometry);
  - that the encoders follow the true motion;
  - that each scheduled fault (test/sim_sensor_faults.yaml) happens when scheduled;
  - the real-time factor.
The simulator starts paused; this node unpauses it once every topic has a publisher.

~stamp_tolerance (s): how far a message's stamp may be from its measurement time. Direct
mode stamps exactly (0); through the driver, stamps are within 20 ms of it
(test/sim_stamps_rtf*.test). Noise is then measured only on readings whose true value does not change by more than
a third of the noise within that tolerance, fault windows are shrunk by it, and message counts
over a window may be off by the messages of that much time at each end.
"""
import bisect
import math
import os
import time
import unittest

import rospy
import rostest
import yaml
from fusion_msgs.msg import BeaconRange, CompassHeading, FaultState, WheelTicks
from nav_msgs.msg import Odometry
from sensor_msgs.msg import CameraInfo, JointState, Range
from std_srvs.srv import Empty


def load(path):
    with open(path) as f:
        return yaml.safe_load(f)


def wrap180(deg):
    return (deg + 180.0) % 360.0 - 180.0


def mean_std(values):
    n = len(values)
    m = sum(values) / n
    return m, math.sqrt(sum((v - m) ** 2 for v in values) / max(1, n - 1))


def segment_distance(px, py, ax, ay, bx, by):
    dx, dy = bx - ax, by - ay
    n = dx * dx + dy * dy
    u = 0.0 if n == 0 else max(0.0, min(1.0, ((px - ax) * dx + (py - ay) * dy) / n))
    return math.hypot(px - ax - u * dx, py - ay - u * dy)


class OccupancyMap:
    """The true world's map_server files, read here (not with the simulator's loader), and
    rays cast in it cell by cell."""

    def __init__(self, yaml_path):
        meta = load(yaml_path)
        image = meta['image']
        if not image.startswith('/'):
            image = os.path.join(os.path.dirname(yaml_path), image)
        with open(image, 'rb') as f:
            data = f.read()
        fields, pos = [], 0
        while len(fields) < 4:  # magic, width, height, maxval; '#' comments between
            while data[pos:pos + 1].isspace():
                pos += 1
            if data[pos:pos + 1] == b'#':
                pos = data.index(b'\n', pos)
                continue
            end = pos
            while not data[end:end + 1].isspace():
                end += 1
            fields.append(data[pos:end])
            pos = end
        assert fields[0] == b'P5', 'expected a binary PGM'
        self.width, self.height, maxval = int(fields[1]), int(fields[2]), int(fields[3])
        pixels = data[pos + 1:pos + 1 + self.width * self.height]
        self.resolution = float(meta['resolution'])
        self.origin = meta['origin'][:2]
        threshold = float(meta['occupied_thresh'])
        negate = int(meta.get('negate', 0))
        self.occupied = set()
        for row in range(self.height):
            for col in range(self.width):
                v = pixels[row * self.width + col] * 255.0 / maxval
                occ = v / 255.0 if negate else (255.0 - v) / 255.0
                if occ > threshold:
                    self.occupied.add((col, self.height - 1 - row))

    def first_hit(self, x, y, angle, reach):
        """Distance along the ray to the first occupied cell's boundary (Amanatides & Woo)."""
        res = self.resolution
        gx, gy = (x - self.origin[0]) / res, (y - self.origin[1]) / res
        cx, cy = int(math.floor(gx)), int(math.floor(gy))
        dx, dy = math.cos(angle), math.sin(angle)
        sx, sy = (1 if dx > 0 else -1), (1 if dy > 0 else -1)
        tx = ((cx + (sx > 0)) - gx) / dx * res if dx != 0 else math.inf
        ty = ((cy + (sy > 0)) - gy) / dy * res if dy != 0 else math.inf
        ddx = res / abs(dx) if dx != 0 else math.inf
        ddy = res / abs(dy) if dy != 0 else math.inf
        t = 0.0
        while t <= reach:
            if (cx, cy) in self.occupied:
                return t
            if tx < ty:
                t, tx, cx = tx, tx + ddx, cx + sx
            else:
                t, ty, cy = ty, ty + ddy, cy + sy
        return None

    def fan(self, pose, field_of_view, reach, step_deg=0.25):
        """(off-axis angle, first-hit distance) of rays every step_deg over twice the field of
        view."""
        x, y, yaw = pose
        n = int(field_of_view / math.radians(step_deg))
        hits = []
        for k in range(-n, n + 1):
            d = self.first_hit(x, y, yaw + k * math.radians(step_deg), reach)
            if d is not None:
                hits.append((abs(k) * math.radians(step_deg), d))
        return hits


class DeviationTable:
    """The driver's deviation table (magnetic = sensor + deviation(sensor)), and its inverse."""

    def __init__(self, points):
        self.points = sorted((float(h), float(d)) for h, d in points)

    def deviation(self, sensor):
        p = self.points
        if not p:
            return 0.0
        if len(p) == 1:
            return p[0][1]
        h = sensor % 360.0
        i = bisect.bisect_right([q[0] for q in p], h)
        a, b = p[i - 1], p[i % len(p)]
        span = (b[0] - a[0]) % 360.0 or 360.0
        return a[1] + (b[1] - a[1]) * ((h - a[0]) % 360.0) / span

    def sensor_from_magnetic(self, magnetic):
        s = magnetic
        for _ in range(50):  # the deviation varies slowly: a fixed point converges
            s = (magnetic - self.deviation(s)) % 360.0
        return s


class SimSensorCheck(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.duration = rospy.get_param('~duration', 60.0)
        cls.min_rtf = rospy.get_param('~min_real_time_factor', 10.0)
        cls.robot = load(rospy.get_param('~robot_description_file'))
        sim_config = rospy.get_param('~sim_config')
        cls.sim = load(sim_config)
        calibration = cls.sim['compass'].get('calibration_file')
        if calibration:
            if not calibration.startswith('/'):
                calibration = sim_config.rsplit('/', 1)[0] + '/' + calibration
            cls.deviation = load(calibration).get('deviation_table') or []
        else:
            cls.deviation = []
        world_dir = rospy.get_param('~world_dir')
        cls.world = load(world_dir + '/world.yaml')
        cls.true_map = OccupancyMap(world_dir + '/' + cls.world.get('map', 'map.yaml'))
        cls.emitters = load(world_dir + '/beacons.yaml')['emitters']
        cls.faults = load(rospy.get_param('~faults'))['faults']
        cls.cameras = rospy.get_param('~cameras', True)
        cls.tolerance = rospy.get_param('~stamp_tolerance', 0.0)

        cls.data = {}
        subs = []

        def keep(name, extract):
            cls.data[name] = []
            return lambda m: cls.data[name].append(extract(m))

        stamp = lambda m: m.header.stamp.to_sec()
        subs.append(rospy.Subscriber('sim/ground_truth', Odometry, keep('truth', lambda m: (
            stamp(m), m.pose.pose.position.x, m.pose.pose.position.y,
            2 * math.atan2(m.pose.pose.orientation.z, m.pose.pose.orientation.w),
            m.twist.twist.linear.x, m.twist.twist.angular.z, m.header.frame_id, m.child_frame_id))))
        subs.append(rospy.Subscriber('wheels/ticks', WheelTicks, keep('ticks', lambda m: (
            stamp(m), m.left, m.right))))
        # joint_states carries the wheels' and the turrets' joints in separate messages.
        wheel_joint = cls.robot['wheels']['left_joint']
        keep_wheels = keep('joints', lambda m: (stamp(m), m.velocity[0], m.velocity[1]))
        subs.append(rospy.Subscriber('joint_states', JointState, lambda m: (
            keep_wheels(m) if m.name and m.name[0] == wheel_joint else None)))
        subs.append(rospy.Subscriber('compass/heading', CompassHeading, keep('compass', lambda m: (
            stamp(m), m.sensor_heading_deg, m.true_heading_deg, m.yaw))))
        subs.append(rospy.Subscriber('beacons/ranges', BeaconRange, keep('beacons', lambda m: (
            stamp(m), m.receiver, m.emitter, m.range))))
        subs.append(rospy.Subscriber('sim/faults', FaultState, keep('faults', lambda m: (
            stamp(m), {l.name: (l.incoming_up, l.outgoing_up) for l in m.links},
            [(f.sensor, f.type) for f in m.active]))))
        cls.belt_names = [t['name'] for t in cls.robot['sonar_belt']['transducers']]
        for name in cls.belt_names:
            subs.append(rospy.Subscriber('sonar/' + name, Range, keep(name, lambda m: (
                stamp(m), m.range))))
        for unit in cls.robot['turrets']['units']:
            for rx in unit['receivers']:
                key = unit['name'] + '/' + rx['name']
                subs.append(rospy.Subscriber('sonar/' + key, Range, keep(key, lambda m: (
                    stamp(m), m.range))))
        if cls.cameras:
            subs.append(rospy.Subscriber('camera/left/camera_info', CameraInfo,
                                         keep('camera', stamp)))

        # Start only when every topic is connected: nothing is missed at the start.
        deadline = time.time() + 60.0
        while time.time() < deadline and not all(s.get_num_connections() > 0 for s in subs):
            time.sleep(0.1)
        cls.unconnected = [s.name for s in subs if s.get_num_connections() == 0]
        rospy.wait_for_service('sim/unpause', timeout=30.0)
        time.sleep(0.5)
        wall0, sim0 = time.time(), rospy.get_rostime().to_sec()
        rospy.ServiceProxy('sim/unpause', Empty)()
        cls.progress = []
        deadline = time.time() + 5.0 * cls.duration / cls.min_rtf + 30.0
        while rospy.get_rostime().to_sec() < cls.duration + 1.0 and time.time() < deadline:
            cls.progress.append((time.time(), rospy.get_rostime().to_sec()))
            time.sleep(0.02)
        cls.progress.append((time.time(), rospy.get_rostime().to_sec()))
        cls.start = (wall0, sim0)
        for s in subs:
            s.unregister()
        cls.truth = sorted(cls.data['truth'])
        cls.truth_t = [s[0] for s in cls.truth]

    # -- helpers ------------------------------------------------------------------------
    def within(self, series, t0, t1):
        return [s for s in series if t0 <= s[0] < t1]

    def fault_windows(self, sensors, kinds=('silent', 'stuck', 'bias', 'noisy')):
        return [(f['start'], f['end']) for f in self.faults
                if f['sensor'] in sensors and f['type'] in kinds]

    def clean(self, series, windows):
        return [s for s in series if not any(a <= s[0] < b for a, b in windows)]

    def pose_at(self, t):
        i = bisect.bisect_left(self.truth_t, t)
        if i <= 0 or i >= len(self.truth):
            return None
        a, b = self.truth[i - 1], self.truth[i]
        u = (t - a[0]) / (b[0] - a[0])
        yaw = a[3] + u * wrap180(math.degrees(b[3] - a[3])) * math.pi / 180.0
        return a[1] + u * (b[1] - a[1]), a[2] + u * (b[2] - a[2]), yaw

    def at_rest(self, t, margin=None):
        """True when the robot has not moved for `margin` s around t."""
        margin = max(0.5, self.tolerance + 0.1) if margin is None else margin
        i0 = bisect.bisect_left(self.truth_t, t - margin)
        i1 = bisect.bisect_right(self.truth_t, t + margin)
        window = self.truth[i0:i1]
        return len(window) > 2 and all(abs(s[4]) < 1e-6 and abs(s[5]) < 1e-6 for s in window)

    def check_noise(self, name, values, sigma, unit, bias_margin=0.0):
        """Mean and standard deviation of residuals against the configured sigma, within what
        the sample size allows: the standard deviation's standard error is sigma/sqrt(2(n-1))."""
        n = len(values)
        self.assertGreaterEqual(n, 15, '%s: only %d residuals' % (name, n))
        m, s = mean_std(values)
        rospy.loginfo('%s residual %.4f +- %.4f %s over %d (configured sigma %.4f)', name, m, s,
                      unit, n, sigma)
        self.assertLess(abs(m), 4 * sigma / math.sqrt(n) + bias_margin, '%s: mean %.4f' % (name, m))
        self.assertAlmostEqual(s, sigma, delta=max(0.2, 2.5 / math.sqrt(2 * (n - 1))) * sigma,
                               msg='%s: standard deviation %.4f' % (name, s))

    def check_rate(self, name, stamps, rate, t0, t1, windows=()):
        stamps = sorted(s for s in stamps if t0 <= s < t1
                        and not any(a - 1.0 / rate <= s < b for a, b in windows))
        span = (t1 - t0) - sum(min(b, t1) - max(a, t0) + 1.0 / rate for a, b in windows
                                if b > t0 and a < t1)
        expected = span * rate
        # Stamps off by up to the tolerance move messages across each edge of the window.
        slack = max(2.0, 0.03 * expected) + 2 * (1 + len(windows)) * self.tolerance * rate
        self.assertGreater(len(stamps), 2, '%s: no messages' % name)
        self.assertLess(abs(len(stamps) - expected), slack,
                        '%s: %d messages in %.1f s, expected %.1f at %.3f Hz'
                        % (name, len(stamps), span, expected, rate))
        gaps = sorted(b - a for a, b in zip(stamps, stamps[1:]))
        self.assertAlmostEqual(gaps[len(gaps) // 2], 1.0 / rate, delta=0.02 / rate,
                               msg='%s: median period %.4f s' % (name, gaps[len(gaps) // 2]))

    # -- tests --------------------------------------------------------------------------
    def test_0_everything_connected_and_truth_in_its_own_frame(self):
        self.assertEqual(self.unconnected, [])
        self.assertGreater(len(self.truth), 100)
        self.assertEqual(self.truth[0][6], 'map')
        self.assertEqual(self.truth[0][7], 'truth/base_link')

    def test_real_time_factor(self):
        (w0, s0), (w1, s1) = self.progress[0], self.progress[-1]
        self.assertGreaterEqual(s1, self.duration, 'the simulation did not reach %.0f s (%.1f)'
                                % (self.duration, s1))
        rtf = (s1 - s0) / (w1 - w0)
        rospy.loginfo('real-time factor %.1f over %.1f simulated s', rtf, s1 - s0)
        # The speed target is the optimised build's; under AddressSanitizer and UBSan (scripts/
        # test.sh --sanitize sets FUSION_SANITIZER_PRELOAD) a Debug build runs several times slower.
        sanitized = bool(os.environ.get('FUSION_SANITIZER_PRELOAD'))
        minimum = rospy.get_param('~sanitized_min_real_time_factor', 1.5) if sanitized \
            else self.min_rtf
        self.assertGreaterEqual(rtf, minimum)

    def test_sensor_rates(self):
        t0, t1 = 1.0, self.duration
        r = self.robot
        self.check_rate('wheels/ticks', [s[0] for s in self.data['ticks']],
                        r['encoders']['read_rate'], t0, t1)
        self.check_rate('compass/heading', [s[0] for s in self.data['compass']],
                        r['compass']['rate'], t0, t1, self.fault_windows(['compass'], ['silent']))
        for name in self.belt_names:
            self.check_rate('sonar/' + name, [s[0] for s in self.data[name]],
                            r['sonar_belt']['rate'], t0, t1)
        for unit in r['turrets']['units']:
            for rx in unit['receivers']:
                key = unit['name'] + '/' + rx['name']
                self.check_rate('sonar/' + key, [s[0] for s in self.data[key]],
                                r['turrets']['rate'], t0, t1)
        # Beacon ranges come in cycles; an occluded emitter gives none, so count the cycles.
        cycles = sorted(set(round(s[0], 3) for s in self.data['beacons']))
        self.check_rate('beacons/ranges cycles', cycles, r['beacon_receivers']['rate'], t0, t1)
        if self.cameras:
            self.check_rate('camera/left', self.data['camera'],
                            self.sim['cameras']['units'][0]['rate'], t0, t1)

    def test_compass_noise_and_lag(self):
        table = DeviationTable(self.deviation)
        variation = self.world.get('magnetic', {}).get('variation_deg', 0.0)
        zones = self.world.get('magnetic', {}).get('disturbances', [])
        tau = self.robot['compass']['time_constant']

        def sensed(x, y, yaw):
            true = (90.0 - math.degrees(yaw)) % 360.0
            s = table.sensor_from_magnetic((true - variation) % 360.0)
            for z in zones:
                d = math.hypot(x - z['x'], y - z['y'])
                if d < z['radius']:
                    s += z['peak_deg'] * 0.5 * (1 + math.cos(math.pi * d / z['radius']))
            return s % 360.0

        # The first-order lag of eq. 3.81 run over the true headings.
        lagged = []
        state = sensed(*self.truth[0][1:4])
        for a, b in zip(self.truth, self.truth[1:]):
            gain = 1.0 - math.exp(-(b[0] - a[0]) / tau)
            state = (state + gain * wrap180(sensed(*b[1:4]) - state)) % 360.0
            lagged.append((b[0], state))
        lag_t = [s[0] for s in lagged]
        sigma = self.sim['compass']['noise_stddev_deg']

        def expected(t):
            i = bisect.bisect_left(lag_t, t)
            return lagged[i][1] if 0 < i < len(lagged) else None

        def published_yaw_deg(sensor):
            # What the driver publishes for a sensor heading: the deviation table corrects it to
            # magnetic, the variation to true north, and REP-103 turns a clockwise heading from
            # north into a counter-clockwise yaw from east.
            true = sensor + table.deviation(sensor) + variation
            return wrap180(90.0 - true)

        residuals = []
        for t, _, _, yaw in self.clean(self.data['compass'], self.fault_windows(['compass'])):
            e, lo, hi = expected(t), expected(t - self.tolerance), expected(t + self.tolerance)
            if None in (e, lo, hi) or max(abs(wrap180(lo - e)), abs(wrap180(hi - e))) > sigma / 3:
                continue  # the heading changes too fast for the stamp's accuracy
            residuals.append(wrap180(math.degrees(yaw) - published_yaw_deg(e)))
        self.check_noise('compass yaw', residuals, sigma, 'deg', bias_margin=0.15)

    def test_compass_yaw_at_rest_is_the_true_yaw(self):
        """Where no disturbance zone reaches and the lag has settled (or the robot has not moved
        since the start), the published yaw is the true yaw plus noise: deviation, variation and
        the REP-103 conversion undo exactly what the simulated compass senses."""
        zones = self.world.get('magnetic', {}).get('disturbances', [])
        tau = self.robot['compass']['time_constant']
        sigma = self.sim['compass']['noise_stddev_deg']
        moving = [s[0] for s in self.truth if abs(s[4]) > 1e-6 or abs(s[5]) > 1e-6]
        errors = []
        for t, _, _, yaw in self.clean(self.data['compass'], self.fault_windows(['compass'])):
            pose = self.pose_at(t)
            if pose is None or not self.at_rest(t):
                continue
            last_move = max([m for m in moving if m <= t + self.tolerance], default=None)
            if last_move is not None and t - last_move < 5 * tau:
                continue  # the lag has not settled
            if any(math.hypot(pose[0] - z['x'], pose[1] - z['y']) < z['radius'] for z in zones):
                continue
            errors.append(wrap180(math.degrees(yaw - pose[2])))
        self.assertGreaterEqual(len(errors), 8, 'only %d compass readings at rest' % len(errors))
        m, s = mean_std(errors)
        rospy.loginfo('compass yaw at rest - true yaw: %.3f +- %.3f deg over %d', m, s,
                      len(errors))
        # A wrong variation sign alone would be off by twice the variation (5 degrees here).
        self.assertLess(abs(m), 4 * sigma / math.sqrt(len(errors)) + 0.15)
        self.assertLess(s, 2 * sigma)

    def true_range(self, t, rx, em):
        pose = self.pose_at(t)
        if pose is None:
            return None
        x, y, yaw = pose
        u = self.robot['beacon_receivers']['units'][rx]
        px = x + math.cos(yaw) * u['x'] - math.sin(yaw) * u['y']
        py = y + math.sin(yaw) * u['x'] + math.cos(yaw) * u['y']
        e = self.emitters[em]
        return math.sqrt((e['x'] - px) ** 2 + (e['y'] - py) ** 2 + (e['z'] - u['z']) ** 2)

    def beacon_residuals(self):
        """(stamp, receiver, range - true range) of the readings whose true range does not
        change by more than a third of the noise within the stamp tolerance."""
        sigma = self.robot['beacon_receivers']['range_stddev']
        out = []
        for t, rx, em, rng in self.data['beacons']:
            ranges = [self.true_range(u, rx, em) for u in (t, t - self.tolerance, t + self.tolerance)]
            if None in ranges or max(abs(r - ranges[0]) for r in ranges) > sigma / 3:
                continue
            out.append((t, rx, rng - ranges[0]))
        return out

    def test_beacon_noise(self):
        names = ['beacons'] + [u['name'] for u in self.robot['beacon_receivers']['units']]
        residuals = [r for _, _, r in self.clean(self.beacon_residuals(), self.fault_windows(names))]
        self.check_noise('beacon', residuals, self.robot['beacon_receivers']['range_stddev'], 'm',
                         bias_margin=0.002)

    def test_dynamo_noise_at_rest(self):
        radius = self.robot['wheels']['radius']
        speeds = []
        for t, left, right in self.clean(self.data['joints'], self.fault_windows(
                ['wheels', 'dynamos'])):
            if self.at_rest(t):
                speeds += [left * radius, right * radius]
        self.assertGreater(len(speeds), 100)
        self.check_noise('dynamo at rest', speeds, self.sim['wheel_board']['dynamo_stddev'], 'm/s')

    def test_sonar_noise_at_rest(self):
        sonar = self.sim['sonar']
        base, per_m = sonar['range_stddev'], sonar['range_stddev_per_metre']
        z = []
        for name in self.belt_names:
            windows = self.fault_windows(['sonar', 'sonar_belt', 'sonar_' + name])
            readings = [(t, r) for t, r in self.clean(self.data[name], windows)
                        if math.isfinite(r) and self.at_rest(t)]
            # Group the readings by stationary stretch, compare each with the stretch's median.
            stretches = []
            for t, r in readings:
                if stretches and t - stretches[-1][-1][0] < 1.5:
                    stretches[-1].append((t, r))
                else:
                    stretches.append([(t, r)])
            for stretch in stretches:
                values = sorted(r for _, r in stretch)
                if len(values) < 5:
                    continue
                med = values[len(values) // 2]
                sigma = base + per_m * med
                scores = [(r - med) / sigma for r in values]
                inliers = [v for v in scores if abs(v) < 5]
                if len(inliers) >= 0.7 * len(scores):  # else it watched something move
                    z += inliers
        self.assertGreater(len(z), 100)
        # Against each stretch's median: the mean is not tested (a median is not the truth).
        m, s = mean_std(z)
        rospy.loginfo('sonar at rest: normalised residual %.3f +- %.3f over %d readings',
                      m, s, len(z))
        self.assertAlmostEqual(s, 1.0, delta=max(0.2, 2.5 / math.sqrt(2 * (len(z) - 1))))

    def belt_pose(self, index, t):
        pose = self.pose_at(t)
        if pose is None:
            return None
        x, y, yaw = pose
        u = self.robot['sonar_belt']['transducers'][index]
        return (x + math.cos(yaw) * u['x'] - math.sin(yaw) * u['y'],
                y + math.sin(yaw) * u['x'] + math.cos(yaw) * u['y'],
                yaw + math.radians(u['yaw_deg']))

    def near_moving_obstacle(self, px, py, reach):
        """True when a moving obstacle's path (any time) comes within reach of (px, py)."""
        for o in self.world.get('moving_obstacles', []):
            size = o.get('radius', 0.5 * math.hypot(o.get('length', 0.0), o.get('width', 0.0)))
            path = o['path'] if len(o['path']) > 1 else o['path'] * 2
            for (ax, ay), (bx, by) in zip(path, path[1:] + ([path[0]] if o.get('mode') == 'loop'
                                                           else [])):
                if segment_distance(px, py, ax, ay, bx, by) < reach + size:
                    return True
        return False

    def test_sonar_belt_against_the_true_geometry(self):
        """Every finite belt range, taken at rest away from moving obstacles, is the distance
        to a surface the beam reaches: a ray cast in the true map within the beam (out to twice
        the nominal half-angle, where the echo model's weakest echoes may come from) first hits
        an occupied cell at that distance, within 4 standard deviations of the range noise.
        Only the configured spurious echoes may fall elsewhere. The ranges that come from the
        nearest surface inside the nominal cone (most of them) are unbiased: the range is the
        distance to the surface, not to a cell centre. A -Inf (too close) reading needs a surface
        within the dead zone."""
        sonar = self.sim['sonar']
        belt = self.robot['sonar_belt']
        base, per_m = sonar['range_stddev'], sonar['range_stddev_per_metre']
        min_range = sonar.get('dead_zone', belt['min_range'])
        max_range, fan = belt['max_range'], belt['field_of_view']
        surfaces = {}
        checked, consistent, nearest_residuals, too_close = 0, 0, [], []
        for i, name in enumerate(self.belt_names):
            windows = self.fault_windows(['sonar', 'sonar_belt', 'sonar_' + name])
            for t, r in self.clean(self.data[name], windows):
                if math.isinf(r) and r > 0 or not self.at_rest(t):
                    continue
                pose = self.belt_pose(i, t)
                if pose is None or self.near_moving_obstacle(pose[0], pose[1], max_range + 0.3):
                    continue
                key = tuple(round(v, 4) for v in pose)
                if key not in surfaces:
                    surfaces[key] = self.true_map.fan(pose, fan, max_range + 0.3)
                hits = [d for _, d in surfaces[key]]
                if math.isinf(r):
                    too_close.append(min(hits, default=math.inf) < min_range + 0.05)
                    continue
                checked += 1
                tolerance = 4 * (base + per_m * r) + 0.01
                if abs(min(hits, key=lambda d: abs(d - r), default=math.inf) - r) <= tolerance:
                    consistent += 1
                first = min((d for a, d in surfaces[key] if a <= fan / 2), default=math.inf)
                if abs(r - first) <= tolerance:
                    nearest_residuals.append(r - first)
        rospy.loginfo('sonar belt vs true map: %d of %d ranges on a visible surface, %d too close',
                      consistent, checked, len(too_close))
        self.assertGreater(checked, 100)
        self.assertTrue(all(too_close), 'a too-close reading with no surface in the dead zone')
        allowed = 2 * sonar['spurious_probability'] + 0.02
        self.assertGreaterEqual(consistent, (1.0 - allowed) * checked,
                                '%d of %d belt ranges match no surface' % (checked - consistent,
                                                                            checked))
        self.assertGreater(len(nearest_residuals), 0.5 * checked)
        m, sd = mean_std(nearest_residuals)
        rospy.loginfo('sonar belt: %d ranges from the nearest surface in the cone, %.4f +- %.4f m',
                      len(nearest_residuals), m, sd)
        self.assertLess(abs(m), 0.015, 'belt ranges biased by %.3f m' % m)

    def test_encoders_follow_the_motion(self):
        ticks = self.data['ticks']
        r = self.robot
        cpm = (r['encoders']['counts_per_revolution'] * r['encoders']['gear_ratio']
               / (2 * math.pi * r['wheels']['radius']))
        counted = ((ticks[-1][1] - ticks[0][1]) + (ticks[-1][2] - ticks[0][2])) / 2 / cpm
        path = 0.0
        for a, b in zip(self.truth, self.truth[1:]):
            if ticks[0][0] <= a[0] and b[0] <= ticks[-1][0]:
                path += math.hypot(b[1] - a[1], b[2] - a[2])
        rospy.loginfo('encoders: %.3f m counted, %.3f m travelled', counted, path)
        self.assertGreater(path, 3.0, 'the robot hardly moved')
        self.assertAlmostEqual(counted, path, delta=0.03 * path)

    def test_faults_happen_as_scheduled(self):
        tol = self.tolerance  # readings stamped this near a boundary may belong to either side
        for f in self.faults:
            a, b = f['start'], f['end']
            if f['type'] == 'silent' and f['sensor'] == 'compass':
                stamps = [s[0] for s in self.data['compass']]
                self.assertFalse([s for s in stamps if a + tol <= s < b - tol],
                                 'compass spoke while silent')
                self.assertTrue([s for s in stamps if a - 5 <= s < a - tol], 'no compass before')
                self.assertTrue([s for s in stamps if b + tol <= s < b + 5], 'no compass after')
            elif f['type'] == 'bias' and f['sensor'] == 'beacon_rx_left':
                res = self.beacon_residuals()
                during = [r for t, rx, r in res if rx == 0 and a + tol <= t < b - tol]
                other = [r for t, rx, r in res if rx == 1 and a + tol <= t < b - tol]
                self.assertGreater(len(during), 3)
                self.assertAlmostEqual(mean_std(during)[0], f['value'], delta=0.03)
                self.assertAlmostEqual(mean_std(other)[0], 0.0, delta=0.03)
            elif f['type'] == 'stuck' and f['sensor'].startswith('sonar_'):
                name = f['sensor'][len('sonar_'):]
                series = sorted(self.data[name])
                during = [r for t, r in series if a + tol <= t < b - tol]
                before = [r for t, r in series if t < a]
                self.assertGreater(len(during), 5)
                self.assertTrue(all(r == during[0] for r in during),
                                '%s not stuck: %r' % (name, during))
                self.assertIn(during[0], before[-3:], 'not a value from before the fault')
            elif f['type'] == 'link_cut':
                states = sorted(self.data['faults'], key=lambda s: s[0])

                def link(t):
                    last = [s for s in states if s[0] <= t]
                    return last[-1][1][f['sensor']] if last else None

                incoming = f.get('direction', 'both') != 'outgoing'
                outgoing = f.get('direction', 'both') != 'incoming'
                self.assertEqual(link(a - 0.01), (True, True))
                self.assertEqual(link(a), (not incoming, not outgoing))
                self.assertEqual(link((a + b) / 2), (not incoming, not outgoing))
                self.assertEqual(link(b), (True, True))
                changes = [s[0] for s in states]
                self.assertIn(a, changes)
                self.assertIn(b, changes)


if __name__ == '__main__':
    rospy.init_node('sim_sensor_check')
    rostest.rosrun('fusion_bringup', 'sim_sensor_check', SimSensorCheck)
