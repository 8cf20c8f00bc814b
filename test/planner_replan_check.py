#!/usr/bin/env python3
"""The planner's reactions to map changes (test/planner_replan_sim.test).

1. Stop: driving east along y = 1.6, a 0.3 x 0.8 m block appears 0.1 m ahead of the robot's
   front (inside the stopping distance). The robot must stop (cmd_vel zero, the true robot
   still) with its front, in the planner's pose, not past the block; then the planner
   replans and the goal is reached around the block.
2. Global replan: a wall across the room at x = 7.0-7.2 m with gaps A (y 1.0-2.4) and B
   (y 5.0-6.4); the goal beyond it is planned through A. While the robot is still more than
   the local window away from the wall, gap A is closed: the planner must replan globally
   (/diagnostics) with a path through gap B.
3. Crossing obstacle: driving west along the line, a 0.3 m box comes in from the north,
   stands on the path 1 m ahead of the robot's front until the robot is past it, and leaves
   to the north. The robot
   drives straight before it, goes around it (more than 0.3 m off the line, its centre
   farther from the box than the half size less the navigator's deviation margin), and
   straight again to the goal.
"""
import math
import threading
import unittest

import actionlib
import rospy
import rostest
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Twist
from map_msgs.msg import OccupancyGridUpdate
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import OccupancyGrid, Odometry, Path
from std_srvs.srv import Empty


def goal_at(x, y):
    g = MoveBaseGoal()
    g.target_pose.header.frame_id = 'map'
    g.target_pose.header.stamp = rospy.Time.now()
    g.target_pose.pose.position.x = x
    g.target_pose.pose.position.y = y
    g.target_pose.pose.orientation.w = 1.0
    return g


class Replan(unittest.TestCase):
    def setUp(self):
        rospy.init_node('planner_replan_check')
        self.settle = rospy.get_param('~settle', 3.0)
        self.half = rospy.get_param('~robot_half_size')
        self.stop_distance = rospy.get_param('~stop_distance')
        self.deviation_margin = rospy.get_param('~deviation_margin')
        self.lock = threading.Lock()
        self.cmd = []
        self.truth = []
        self.status = None
        self.plan = None
        self.tf_buffer = tf2_ros.Buffer(rospy.Duration(10.0))
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        self.update_pub = rospy.Publisher('test/map_updates', OccupancyGridUpdate, queue_size=10)
        rospy.Subscriber('cmd_vel', Twist, self.on_cmd, queue_size=200)
        rospy.Subscriber('sim/ground_truth', Odometry, self.on_truth, queue_size=200)
        rospy.Subscriber('/diagnostics', DiagnosticArray, self.on_diagnostics, queue_size=500)
        rospy.Subscriber('planner/global_plan', Path, self.on_plan, queue_size=5)

    def on_cmd(self, msg):
        with self.lock:
            self.cmd.append((rospy.Time.now().to_sec(), msg.linear.x))

    def on_truth(self, msg):
        v = msg.twist.twist.linear
        with self.lock:
            self.truth.append((msg.header.stamp.to_sec(), math.hypot(v.x, v.y)))

    def on_diagnostics(self, msg):
        for s in msg.status:
            if s.name.endswith('quadtree planner'):
                self.status = {kv.key: kv.value for kv in s.values}

    def on_plan(self, msg):
        self.plan = [(p.pose.position.x, p.pose.position.y) for p in msg.poses]

    def pose(self):
        t = self.tf_buffer.lookup_transform('map', 'base_link', rospy.Time(0), rospy.Duration(1.0))
        return t.transform.translation.x, t.transform.translation.y

    def wait_sim(self, seconds):
        end = rospy.Time.now().to_sec() + seconds
        while rospy.Time.now().to_sec() < end and not rospy.is_shutdown():
            rospy.sleep(0.02)

    def block(self, x0, y0, x1, y1, value=100):
        """Cells of the a-priori map's geometry over [x0, x1) x [y0, y1) set to value."""
        info = self.map_info
        r = info.resolution
        cx0 = int(round((x0 - info.origin.position.x) / r))
        cy0 = int(round((y0 - info.origin.position.y) / r))
        cx1 = int(round((x1 - info.origin.position.x) / r))
        cy1 = int(round((y1 - info.origin.position.y) / r))
        u = OccupancyGridUpdate()
        u.header.stamp = rospy.Time.now()
        u.header.frame_id = 'map'
        u.x, u.y, u.width, u.height = cx0, cy0, cx1 - cx0, cy1 - cy0
        u.data = [value] * (u.width * u.height)
        self.update_pub.publish(u)

    def replans(self):
        return int(self.status['global replans']) if self.status else 0

    def test_stop_and_replans(self):
        self.map_info = rospy.wait_for_message('prior_map', OccupancyGrid, 30.0).info
        rospy.wait_for_service('sim/unpause', 30.0)
        client = actionlib.SimpleActionClient('move_base', MoveBaseAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(30.0)), 'no move_base server')
        rospy.ServiceProxy('sim/unpause', Empty)()
        self.wait_sim(self.settle)
        while self.update_pub.get_num_connections() == 0 and not rospy.is_shutdown():
            rospy.sleep(0.05)

        # 1. A block appears inside the stopping distance.
        client.send_goal(goal_at(4.5, 1.6))
        x, y = self.pose()
        while x < 2.0 and not rospy.is_shutdown():
            self.wait_sim(0.1)
            x, y = self.pose()
        front = x + self.half
        bx0 = front + 0.1  # < stop_distance ahead
        self.assertLess(bx0 - front, self.stop_distance)
        stop_block = (bx0, y - 0.4, bx0 + 0.3, y + 0.4)
        self.block(*stop_block)
        appeared = rospy.Time.now().to_sec()
        furthest = x
        while rospy.Time.now().to_sec() < appeared + 1.5:
            furthest = max(furthest, self.pose()[0])
            self.wait_sim(0.05)
        with self.lock:
            late = [c for c in self.cmd if c[0] >= appeared + 0.8]
            moving = [s for t, s in self.truth if appeared + 1.2 <= t and s > 0.01]
        rospy.loginfo('block %.2f m ahead of the front; the front went %.3f m further',
                      bx0 - front, furthest - x)
        self.assertTrue(late and all(c[1] == 0.0 for c in late[:3]),
                        'cmd_vel not zero after the block appeared')
        self.assertFalse(moving, 'the robot did not stop before the block')
        self.assertLess(furthest + self.half, bx0, 'the robot drove into the block')
        # It goes around it after the blocked replan.
        self.assertTrue(client.wait_for_result(rospy.Duration(80.0)), 'goal not reached')
        self.assertEqual(client.get_state(), GoalStatus.SUCCEEDED, client.get_goal_status_text())

        # 2. Global replan when the corridor in use is closed.
        self.block(7.0, 0.0, 7.2, 1.0)
        self.block(7.0, 2.4, 7.2, 5.0)
        self.block(7.0, 6.4, 7.2, 8.0)
        self.wait_sim(1.0)
        client.send_goal(goal_at(8.0, 1.7))
        self.wait_sim(1.0)
        self.assertIsNotNone(self.plan)
        self.assertTrue(all(p[1] < 5.0 for p in self.plan), 'not planned through gap A')
        before = self.replans()
        x, _ = self.pose()
        self.assertLess(x + 1.25 + 0.5, 7.0, 'the wall is inside the local window already')
        self.block(7.0, 1.0, 7.2, 2.4)  # close gap A
        # /diagnostics is busy (every node's status): wait for the planner's next ones.
        end = rospy.Time.now().to_sec() + 5.0
        while self.replans() <= before and rospy.Time.now().to_sec() < end:
            self.wait_sim(0.2)
        self.assertGreater(self.replans(), before, 'no global replan: %s' % self.status)
        self.assertTrue(any(5.0 <= p[1] <= 6.4 and 6.5 < p[0] < 7.7 for p in self.plan),
                        'the new path does not go through gap B: %s' % self.plan)
        self.assertEqual(client.get_state(), GoalStatus.ACTIVE, client.get_goal_status_text())
        client.cancel_goal()
        self.assertTrue(client.wait_for_result(rospy.Duration(10.0)))

        # 3. An obstacle crosses the path: straight, then around it, then straight again.
        self.block(7.0, 0.0, 7.2, 8.0, value=0)  # the wall and the first block are gone
        self.block(*stop_block, value=0)
        self.wait_sim(1.0)
        x0, y0 = self.pose()
        goal = (x0 - 3.5, y0)  # west, along the bench
        client.send_goal(goal_at(*goal))
        track = []
        while not rospy.is_shutdown():
            self.wait_sim(0.1)
            track.append(self.pose())
            if track[-1][0] < x0 - 0.2:
                break
        self.assertLess(max(abs(y - y0) for x, y in track), 0.1, 'not straight before')
        before = int(self.status['local replans']) + self.replans()
        # It comes in from the north, stands on the path 1 m ahead of the robot's front until
        # the robot is past it, and leaves to the north.
        bx = track[-1][0] - self.half - 1.0
        box = [None]

        def move_box(by):
            if box[0]:
                self.block(*box[0], value=0)
            box[0] = (bx - 0.15, by - 0.15, bx + 0.15, by + 0.15) if by is not None else None
            if box[0]:
                self.block(*box[0])
            self.wait_sim(0.1)
            track.append(self.pose())

        for k in range(9):
            move_box(y0 + 1.6 - 0.2 * k)
        still = box[0]
        deadline = rospy.Time.now().to_sec() + 40.0
        while track[-1][0] > bx - 0.6 and rospy.Time.now().to_sec() < deadline:
            self.wait_sim(0.1)
            track.append(self.pose())
        for k in range(1, 9):
            move_box(y0 + 0.2 * k)
        move_box(None)
        deadline = rospy.Time.now().to_sec() + 60.0
        while client.get_state() in (GoalStatus.PENDING, GoalStatus.ACTIVE) and \
                rospy.Time.now().to_sec() < deadline:
            self.wait_sim(0.1)
            track.append(self.pose())
        self.assertTrue(client.wait_for_result(rospy.Duration(1.0)), 'goal not reached')
        self.assertEqual(client.get_state(), GoalStatus.SUCCEEDED, client.get_goal_status_text())
        after = int(self.status['local replans']) + self.replans()
        self.assertGreater(after, before, 'no replan around the crossing obstacle')
        clearance = min(math.hypot(max(still[0] - x, 0.0, x - still[2]),
                                   max(still[1] - y, 0.0, y - still[3])) for x, y in track)
        deviation = max(abs(y - y0) for x, y in track)
        rospy.loginfo('crossing obstacle: deviation %.2f m, clearance %.2f m', deviation, clearance)
        self.assertGreater(deviation, 0.3, 'the robot did not go around the obstacle')
        # The path keeps the half size from it (footprint visibility); the navigator lets the
        # robot deviate by up to deviation_margin before it corrects.
        self.assertGreater(clearance, self.half - self.deviation_margin,
                           'the robot came too close to it')
        x, y = self.pose()
        self.assertLess(math.hypot(x - goal[0], y - goal[1]), 0.2)
        # Straight again once past it: the last 0.8 m to the goal is a straight line.
        tail = [p for p in track
                if p[0] < bx - 0.6 and math.hypot(p[0] - goal[0], p[1] - goal[1]) < 0.9]
        self.assertGreater(len(tail), 5, 'no track after the obstacle')
        (ax, ay), (ex, ey) = tail[0], tail[-1]
        chord = math.hypot(ex - ax, ey - ay)
        off = max(abs((ex - ax) * (y - ay) - (ey - ay) * (x - ax)) / chord for x, y in tail)
        rospy.loginfo('after the obstacle: %.2f m of track, %.3f m off its chord', chord, off)
        self.assertLess(off, 0.05, 'not straight again after the obstacle')


if __name__ == '__main__':
    rostest.rosrun('fusion_bringup', 'planner_replan_sim', Replan)
