#!/usr/bin/python3
"""Drives fusion_nodes/EnvironmentFusion alone with hand-made fusion_msgs/CellEvidence and
checks its outputs and its handling of bad input: beliefs on `environment_fusion/
map_probability` from two sensors' lambda messages, a sensor's reset, the same cells on the
trinary map (`environment_fusion/map`, remapped to `map` by the .test as a user feeding amcl
would) and from ~static_map (nav_msgs/GetMap), updates on `~map_probability_updates` at the
right offsets, `~octomap_binary` and `~octomap_full`, rejected messages (wrong resolution or
frame, arrays of different lengths, NaN) counted in /diagnostics and leaving the map
unchanged, and ~save_map's errors and files."""
import math
import os
import subprocess
import tempfile
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from fusion_msgs.msg import CellEvidence
from fusion_msgs.srv import SaveMap
from map_msgs.msg import OccupancyGridUpdate
from nav_msgs.msg import OccupancyGrid
from nav_msgs.srv import GetMap
from octomap_msgs.msg import Octomap

RES = 0.1


def percent(log_ratio):
    """The map's value for a cell of belief logit = log_ratio (prior 0.5)."""
    return 100.0 / (1.0 + math.exp(-log_ratio))


def near(value, log_ratio):
    return value is not None and abs(value - percent(log_ratio)) <= 1.0


class EnvironmentEvidenceCheck(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('environment_evidence_check')
        cls.maps, cls.updates, cls.octomaps, cls.diagnostics = [], [], [], []
        cls.trinary, cls.full_octomaps = [], []
        cls.subs = [
            rospy.Subscriber('environment_fusion/map_probability', OccupancyGrid,
                             cls.maps.append),
            rospy.Subscriber('environment_fusion/map_probability_updates', OccupancyGridUpdate,
                             cls.updates.append),
            rospy.Subscriber('map', OccupancyGrid, cls.trinary.append),
            rospy.Subscriber('environment_fusion/octomap_binary', Octomap, cls.octomaps.append),
            rospy.Subscriber('environment_fusion/octomap_full', Octomap, cls.full_octomaps.append),
            rospy.Subscriber('/diagnostics', DiagnosticArray, cls.keep_diagnostics),
        ]
        cls.pub = rospy.Publisher('environment/evidence', CellEvidence, queue_size=10)
        rospy.wait_for_service('environment_fusion/save_map', timeout=30.0)
        cls.save = rospy.ServiceProxy('environment_fusion/save_map', SaveMap)
        deadline = time.time() + 20.0
        while time.time() < deadline and cls.pub.get_num_connections() == 0:
            time.sleep(0.05)
        cls.dir = tempfile.mkdtemp(prefix='environment_evidence_')

    @classmethod
    def keep_diagnostics(cls, msg):
        for s in msg.status:
            if s.name.endswith('environment fusion'):
                cls.diagnostics.append({kv.key: kv.value for kv in s.values})

    def send(self, sensor, cells, reset=False, resolution=RES, frame='map', ratios=None):
        m = CellEvidence()
        m.header.stamp = rospy.Time.now()
        m.header.frame_id = frame
        m.sensor = sensor
        m.resolution = resolution
        m.reset = reset
        m.cell_x = [c[0] for c in cells]
        m.cell_y = [c[1] for c in cells]
        m.log_ratio = ratios if ratios is not None else [c[2] for c in cells]
        self.pub.publish(m)

    def wait_map(self, predicate, timeout=5.0, maps=None):
        """The newest map after `predicate(value_of)` holds, value_of(i, j) = the cell's int8."""
        maps = self.maps if maps is None else maps
        deadline = time.time() + timeout
        while time.time() < deadline:
            if maps:
                m = maps[-1]

                def value_of(i, j, m=m):
                    col = int(round((i * RES - m.info.origin.position.x) / RES))
                    row = int(round((j * RES - m.info.origin.position.y) / RES))
                    if not (0 <= col < m.info.width and 0 <= row < m.info.height):
                        return None
                    return m.data[row * m.info.width + col]
                if predicate(value_of):
                    return m, value_of
            time.sleep(0.05)
        self.fail('the map never satisfied the condition')

    def rejected(self):
        return int(self.diagnostics[-1]['rejected evidence messages']) if self.diagnostics else 0

    def test_1_two_sensors_and_a_reset(self):
        # Sensor a: (10, 20) occupied, (11, 20) free, strongly.
        self.send('a', [(10, 20, 3.0), (11, 20, -3.0)])
        m, v = self.wait_map(lambda v: near(v(10, 20), 3.0) and near(v(11, 20), -3.0))
        self.assertEqual(m.header.frame_id, 'map')
        self.assertAlmostEqual(m.info.resolution, RES, places=6)
        # The probability layer never reaches 100 (bounded evidence); the trinary map, as
        # costmap_2d and amcl read it, has the obstacle at 100 and the free cell at 0.
        t, tv = self.wait_map(lambda v: v(10, 20) == 100 and v(11, 20) == 0, maps=self.trinary)
        self.assertEqual(t.header.frame_id, 'map')
        self.assertTrue(set(t.data) <= {-1, 0, 100}, set(t.data))
        got = rospy.ServiceProxy('environment_fusion/static_map', GetMap)().map
        self.assertEqual((got.info.width, got.info.height), (t.info.width, t.info.height))
        self.assertEqual(got.header.frame_id, 'map')
        self.assertEqual(list(got.data), list(t.data))
        # Sensor b contradicts a on (10, 20): logit belief = 3 - 3 = 0.
        self.send('b', [(10, 20, -3.0)])
        self.wait_map(lambda v: v(10, 20) == 50)
        # b resets (no cells): its evidence leaves the map.
        self.send('b', [], reset=True)
        self.wait_map(lambda v: near(v(10, 20), 3.0))
        # A value replaces the sensor's previous one (it does not add).
        self.send('a', [(10, 20, 1.0)])
        self.wait_map(lambda v: near(v(10, 20), 1.0))

    def test_2_updates_cover_the_changed_cells(self):
        self.wait_map(lambda v: v(10, 20) is not None)
        base = self.maps[-1]
        del self.updates[:]
        self.send('a', [(13, 21, 2.0)])
        deadline = time.time() + 5.0
        found = None
        while time.time() < deadline and found is None:
            for u in list(self.updates):
                col = int(round((13 * RES - base.info.origin.position.x) / RES)) - u.x
                row = int(round((21 * RES - base.info.origin.position.y) / RES)) - u.y
                if 0 <= col < u.width and 0 <= row < u.height:
                    found = u.data[row * u.width + col]
            time.sleep(0.05)
        self.assertTrue(near(found, 2.0), found)

    def test_3_bad_evidence_is_rejected_and_counted(self):
        self.send('a', [(30, 30, 2.0)])
        self.wait_map(lambda v: near(v(30, 30), 2.0))
        deadline = time.time() + 5.0
        while time.time() < deadline and not self.diagnostics:
            time.sleep(0.05)
        before = self.rejected()
        self.send('a', [(30, 30, -2.0)], resolution=0.05)        # wrong resolution
        self.send('a', [(30, 30, -2.0)], frame='odom')           # wrong frame
        self.send('a', [(30, 30, 0.0)], ratios=[-2.0, 1.0])      # arrays differ in length
        self.send('a', [(30, 30, 0.0)], ratios=[float('nan')])   # not finite
        self.send('', [(30, 30, -2.0)])                          # no sensor name
        deadline = time.time() + 10.0
        while time.time() < deadline and self.rejected() < before + 5:
            time.sleep(0.1)
        self.assertEqual(self.rejected(), before + 5, self.diagnostics[-1])
        _, v = self.wait_map(lambda v: True)
        self.assertTrue(near(v(30, 30), 2.0), v(30, 30))

    def newest_octomap(self, received, binary):
        deadline = time.time() + 10.0
        while time.time() < deadline and not received:
            time.sleep(0.05)
        self.assertTrue(received, 'no octomap_%s' % ('binary' if binary else 'full'))
        o = received[-1]
        self.assertEqual(o.binary, binary)
        self.assertEqual(o.id, 'OcTree')
        self.assertAlmostEqual(o.resolution, RES, places=6)
        self.assertEqual(o.header.frame_id, 'map')
        return o

    def test_4_octomap(self):
        o = self.newest_octomap(self.octomaps, True)
        self.assertGreater(len(o.data), 0)
        f = self.newest_octomap(self.full_octomaps, False)
        self.assertGreater(len(f.data), len(o.data))  # a float log-odds per voxel, not 2 bits

    def test_5_save_map(self):
        self.assertFalse(self.save('').success)
        bad = self.save('/nonexistent_dir_for_the_test/map')
        self.assertFalse(bad.success)
        self.assertTrue(bad.message)
        prefix = os.path.join(self.dir, 'map')
        ok = self.save(prefix)
        self.assertTrue(ok.success, ok.message)
        self.assertEqual(sorted(ok.files), sorted(prefix + e for e in (
            '.pgm', '.yaml', '_probability.png', '_probability.yaml', '.bt', '.ot', '.png')))
        for f in ok.files:
            self.assertGreater(os.path.getsize(f), 0, f)
        from catkin.find_in_workspaces import find_in_workspaces
        tool = find_in_workspaces(['libexec'], project='fusion_core', path='fusion_core_bt_check',
                                  first_match_only=True)
        self.assertTrue(tool, 'fusion_core_bt_check not built')
        result = subprocess.run([tool[0], prefix + '.bt', prefix + '.yaml'],
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                timeout=60)
        self.assertEqual(result.returncode, 0, result.stdout)


if __name__ == '__main__':
    rostest.rosrun('fusion_bringup', 'environment_evidence_check', EnvironmentEvidenceCheck)
