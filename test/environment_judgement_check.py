#!/usr/bin/python3
"""Checks the environment fusion's judgement of each sensor on /diagnostics (status
"<node>: sensor <name>", ERROR = contradicts the rest of the network) while the simulator runs
a fault schedule: ~faulty is judged (OK) before ~fault_start and never ERROR then, and is ERROR
within ~flag_within s of simulated time after it; ~healthy is never ERROR. Times are ROS
(simulated) time; the check unpauses the simulator and runs until ~duration."""
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from std_srvs.srv import Empty


class EnvironmentJudgementCheck(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('environment_judgement_check')
        defaults = {'fault_start': 20.0, 'flag_within': 10.0, 'duration': 36.0,
                    'faulty': 'sonar_belt', 'healthy': 'turrets', 'settle': 3.0,
                    'wall_limit': 60.0}
        for name, default in defaults.items():
            setattr(cls, name, rospy.get_param('~' + name, default))
        cls.levels = {cls.faulty: [], cls.healthy: []}  # (sim time, level, message)
        sub = rospy.Subscriber('/diagnostics', DiagnosticArray, cls.keep)
        rospy.wait_for_service('sim/unpause', timeout=60.0)
        time.sleep(cls.settle)  # the sensor nodes subscribe before the first reading
        wall0 = time.time()
        rospy.ServiceProxy('sim/unpause', Empty)()
        deadline = time.time() + cls.wall_limit
        while rospy.get_rostime().to_sec() < cls.duration and time.time() < deadline:
            time.sleep(0.05)
        cls.wall = time.time() - wall0
        cls.sim_end = rospy.get_rostime().to_sec()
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

    def test_ran(self):
        self.assertGreaterEqual(self.sim_end, self.duration - 0.5)

    def test_faulty_sensor_agreed_before_its_fault(self):
        before = [r for r in self.levels[self.faulty] if r[0] < self.fault_start]
        self.assertTrue(any(level == DiagnosticStatus.OK for _, level, _ in before),
                        'never judged agreeing before the fault: %s' % before[-5:])
        self.assertFalse([r for r in before if r[1] == DiagnosticStatus.ERROR])

    def test_faulty_sensor_flagged_within_the_stated_time(self):
        flagged = [t for t, level, _ in self.levels[self.faulty]
                   if t >= self.fault_start and level == DiagnosticStatus.ERROR]
        self.assertTrue(flagged, 'never flagged: %s' % self.levels[self.faulty][-5:])
        self.assertLessEqual(flagged[0] - self.fault_start, self.flag_within)

    def test_healthy_sensor_never_flagged(self):
        self.assertTrue(self.levels[self.healthy])
        self.assertFalse([r for r in self.levels[self.healthy]
                          if r[1] == DiagnosticStatus.ERROR])


if __name__ == '__main__':
    rostest.rosrun('fusion_bringup', 'environment_judgement_check', EnvironmentJudgementCheck)
