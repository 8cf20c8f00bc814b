#!/usr/bin/python3
"""Checks the environment fusion's judgement of each sensor on /diagnostics (status
"<node>: sensor <name>", ERROR = contradicts the rest of the network) while the simulator runs
a fault schedule with the windows ~fault_windows ([[start, end], ...], s): ~faulty is judged
(OK) before the first window and never ERROR then, is ERROR within ~flag_within s of each
window's start and OK again within ~clear_within s of its end (before the next one starts);
~healthy is never ERROR. Times are ROS
(simulated) time; the check unpauses the simulator and runs until ~duration.
It also checks the planner's rolling local map (environment_fusion/local_map): ~local_cells
square at the map's resolution, centred on the robot's true position (sim/ground_truth),
with walls (100) and free cells (0) in it."""
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from nav_msgs.msg import OccupancyGrid, Odometry
from std_srvs.srv import Empty


class EnvironmentJudgementCheck(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('environment_judgement_check')
        defaults = {'fault_windows': [[20.0, 30.0]], 'flag_within': 8.0, 'clear_within': 10.0,
                    'duration': 36.0,
                    'faulty': 'sonar_belt', 'healthy': 'turrets', 'settle': 3.0,
                    'wall_limit': 60.0, 'local_cells': 25}
        for name, default in defaults.items():
            setattr(cls, name, rospy.get_param('~' + name, default))
        cls.levels = {cls.faulty: [], cls.healthy: []}  # (sim time, level, message)
        cls.truth, cls.local_maps = [], []  # (stamp, x, y); OccupancyGrid
        subs = [rospy.Subscriber('/diagnostics', DiagnosticArray, cls.keep),
                rospy.Subscriber('sim/ground_truth', Odometry, cls.keep_truth, queue_size=100),
                rospy.Subscriber('environment_fusion/local_map', OccupancyGrid,
                                 cls.keep_local_map)]
        rospy.wait_for_service('sim/unpause', timeout=60.0)
        time.sleep(cls.settle)  # the sensor nodes subscribe before the first reading
        wall0 = time.time()
        rospy.ServiceProxy('sim/unpause', Empty)()
        deadline = time.time() + cls.wall_limit
        while rospy.get_rostime().to_sec() < cls.duration and time.time() < deadline:
            time.sleep(0.05)
        cls.wall = time.time() - wall0
        cls.sim_end = rospy.get_rostime().to_sec()
        for sub in subs:
            sub.unregister()
        for name, record in cls.levels.items():
            rospy.loginfo('judgement of %s: %s', name, ', '.join('%.1f s %s (%s)' % r for r in record))
        rospy.loginfo('ran to %.1f s of simulated time in %.1f s', cls.sim_end, cls.wall)

    @classmethod
    def keep(cls, msg):
        now = rospy.get_rostime().to_sec()
        for s in msg.status:
            for name, record in cls.levels.items():
                if s.name.endswith(': sensor ' + name):
                    record.append((now, s.level, s.message))

    @classmethod
    def keep_truth(cls, msg):
        cls.truth.append((msg.header.stamp.to_sec(), msg.pose.pose.position.x,
                          msg.pose.pose.position.y))

    @classmethod
    def keep_local_map(cls, msg):
        cls.local_maps.append(msg)

    def test_local_map_is_centred_on_the_robot(self):
        self.assertGreater(len(self.local_maps), 20)
        occupied = free = compared = 0
        for grid in self.local_maps:
            info = grid.info
            self.assertEqual((info.width, info.height), (self.local_cells, self.local_cells))
            self.assertEqual(grid.header.frame_id, 'map')
            # The true position at the map's stamp (the pose it was centred on).
            stamp = grid.header.stamp.to_sec()
            t, x, y = min(self.truth, key=lambda r: abs(r[0] - stamp))
            if abs(t - stamp) > 0.02:
                continue
            compared += 1
            centre_x = info.origin.position.x + 0.5 * info.width * info.resolution
            centre_y = info.origin.position.y + 0.5 * info.height * info.resolution
            # The window's centre is the centre of the robot's cell.
            self.assertLessEqual(abs(centre_x - x), 0.5 * info.resolution + 0.02)
            self.assertLessEqual(abs(centre_y - y), 0.5 * info.resolution + 0.02)
            occupied += sum(1 for v in grid.data if v == 100)
            free += sum(1 for v in grid.data if v == 0)
        self.assertGreater(compared, 20)
        self.assertGreater(occupied, 0)
        self.assertGreater(free, 0)

    def test_ran(self):
        self.assertGreaterEqual(self.sim_end, self.duration - 0.5)

    def test_faulty_sensor_agreed_before_its_fault(self):
        first = self.fault_windows[0][0]
        before = [r for r in self.levels[self.faulty] if r[0] < first]
        self.assertTrue(any(level == DiagnosticStatus.OK for _, level, _ in before),
                        'never judged agreeing before the fault: %s' % before[-5:])
        self.assertFalse([r for r in before if r[1] == DiagnosticStatus.ERROR])

    def test_faulty_sensor_flagged_within_the_stated_time(self):
        for start, _ in self.fault_windows:
            flagged = [t for t, level, _ in self.levels[self.faulty]
                       if t >= start and level == DiagnosticStatus.ERROR]
            self.assertTrue(flagged, 'never flagged after %.1f s' % start)
            self.assertLessEqual(flagged[0] - start, self.flag_within, 'fault at %.1f s' % start)

    def test_faulty_sensor_cleared_after_each_fault(self):
        for i, (_, end) in enumerate(self.fault_windows):
            if end >= self.sim_end:
                continue  # the run ends during this fault
            limit = end + self.clear_within
            if i + 1 < len(self.fault_windows):
                limit = min(limit, self.fault_windows[i + 1][0])
            cleared = [t for t, level, _ in self.levels[self.faulty]
                       if end <= t <= limit and level == DiagnosticStatus.OK]
            self.assertTrue(cleared, 'still flagged %.1f s after the fault ended at %.1f s'
                            % (limit - end, end))

    def test_healthy_sensor_never_flagged(self):
        self.assertTrue(self.levels[self.healthy])
        self.assertFalse([r for r in self.levels[self.healthy]
                          if r[1] == DiagnosticStatus.ERROR])


if __name__ == '__main__':
    rostest.rosrun('fusion_bringup', 'environment_judgement_check', EnvironmentJudgementCheck)
