#!/usr/bin/env python3
"""Closed-loop check of the quadtree planner on the simulator (test/planner_sim.test).

Through the MoveBase action: a NaN goal, a goal inside the lab's column and one outside the
map are aborted with the reason in the result text; a goal behind the box that the a-priori
map lacks is reached (ground truth within goal_bound) while the robot's true footprint never
touches the box and the planner reports a replan on /diagnostics; a goal that is cancelled
is preempted and the robot stands still after it.
"""
import math
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Twist
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import Odometry
from std_srvs.srv import Empty


def goal_at(x, y, frame='map'):
    g = MoveBaseGoal()
    g.target_pose.header.frame_id = frame
    g.target_pose.header.stamp = rospy.Time.now()
    g.target_pose.pose.position.x = x
    g.target_pose.pose.position.y = y
    g.target_pose.pose.orientation.w = 1.0
    return g


def box_distance(box, x, y):
    """Distance from (x, y) to the rectangle [x0, y0, x1, y1] (0 inside)."""
    dx = max(box[0] - x, 0.0, x - box[2])
    dy = max(box[1] - y, 0.0, y - box[3])
    return math.hypot(dx, dy)


class PlannerSim(unittest.TestCase):
    def setUp(self):
        rospy.init_node('planner_sim_check')
        self.settle = rospy.get_param('~settle', 3.0)
        self.goal = (rospy.get_param('~goal_x'), rospy.get_param('~goal_y'))
        self.box = rospy.get_param('~unmapped_box')
        self.half = rospy.get_param('~robot_half_size')
        self.goal_timeout = rospy.get_param('~goal_timeout', 150.0)
        self.goal_bound = rospy.get_param('~goal_bound', 0.3)
        self.truth = []  # (t, x, y, speed)
        self.planner_status = None
        self.cmd_vel = []
        rospy.Subscriber('sim/ground_truth', Odometry, self.on_truth, queue_size=200)
        rospy.Subscriber('/diagnostics', DiagnosticArray, self.on_diagnostics, queue_size=500)
        rospy.Subscriber('cmd_vel', Twist, self.on_cmd_vel, queue_size=200)

    def on_truth(self, msg):
        p = msg.pose.pose.position
        v = msg.twist.twist.linear
        self.truth.append((msg.header.stamp.to_sec(), p.x, p.y, math.hypot(v.x, v.y)))

    def on_cmd_vel(self, msg):
        self.cmd_vel.append((rospy.Time.now().to_sec(), msg.linear.x, msg.angular.z))

    def on_diagnostics(self, msg):
        for s in msg.status:
            if s.name.endswith('quadtree planner'):
                self.planner_status = {kv.key: kv.value for kv in s.values}

    def wait_sim(self, seconds):
        end = rospy.Time.now().to_sec() + seconds
        while rospy.Time.now().to_sec() < end and not rospy.is_shutdown():
            rospy.sleep(0.05)

    def send(self, client, goal, timeout):
        client.send_goal(goal)
        self.assertTrue(client.wait_for_result(rospy.Duration(timeout)), 'no result in time')
        return client.get_state(), client.get_goal_status_text()

    def test_goals_through_the_move_base_action(self):
        rospy.wait_for_service('sim/unpause', 30.0)
        client = actionlib.SimpleActionClient('move_base', MoveBaseAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(30.0)), 'no move_base server')
        rospy.ServiceProxy('sim/unpause', Empty)()
        self.wait_sim(self.settle)  # the fused pose and the first map

        # Bad goals: aborted with the reason, the planner keeps running.
        state, text = self.send(client, goal_at(float('nan'), 2.0), 10.0)
        self.assertEqual(state, GoalStatus.ABORTED, text)
        self.assertIn('NaN', text)
        state, text = self.send(client, goal_at(6.0, 4.0), 10.0)  # the column
        self.assertEqual(state, GoalStatus.ABORTED, text)
        self.assertIn('goal inside an obstacle', text)
        state, text = self.send(client, goal_at(30.0, 2.0), 10.0)
        self.assertEqual(state, GoalStatus.ABORTED, text)
        self.assertIn('goal outside the map', text)
        state, text = self.send(client, goal_at(1.0, 1.0, 'no_such_frame'), 10.0)
        self.assertEqual(state, GoalStatus.ABORTED, text)
        self.assertIn('cannot transform', text)

        # The goal behind the unmapped box: the straight line there would hit it.
        if self.truth:
            _, sx, sy, _ = self.truth[-1]
            line = min(box_distance(self.box, sx + k / 100.0 * (self.goal[0] - sx),
                                    sy + k / 100.0 * (self.goal[1] - sy)) for k in range(101))
            self.assertLess(line, self.half, 'the box is not in the way of the goal')
        start = rospy.Time.now().to_sec()
        feedback = []
        client.send_goal(goal_at(*self.goal), feedback_cb=feedback.append)
        self.assertTrue(client.wait_for_result(rospy.Duration(self.goal_timeout)),
                        'goal not reached in %.0f s' % self.goal_timeout)
        self.assertEqual(client.get_state(), GoalStatus.SUCCEEDED, client.get_goal_status_text())
        end = rospy.Time.now().to_sec()
        rospy.loginfo('goal reached after %.1f s (sim)', end - start)
        self.assertGreater(len(feedback), 5, 'no feedback while driving')
        t, x, y, _ = self.truth[-1]
        err = math.hypot(x - self.goal[0], y - self.goal[1])
        self.assertLess(err, self.goal_bound, 'true position %.2f m from the goal' % err)
        driven = [s for s in self.truth if start <= s[0] <= end]
        clearance = min(box_distance(self.box, s[1], s[2]) for s in driven)
        rospy.loginfo('closest approach of the robot centre to the unmapped box: %.2f m', clearance)
        self.assertGreater(clearance, self.half, 'the robot touched the unmapped box')
        # Without the box the straight line to the goal would do: it was seen and avoided.
        self.assertIsNotNone(self.planner_status, 'no planner diagnostics')
        replans = int(self.planner_status['local replans']) + int(self.planner_status['global replans'])
        self.assertGreater(replans, 0, 'no replan around the unmapped box: %s' % self.planner_status)

        # Cancel: preempted, and the robot stands still.
        client.send_goal(goal_at(1.5, 2.0))
        self.wait_sim(4.0)
        client.cancel_goal()
        self.assertTrue(client.wait_for_result(rospy.Duration(10.0)))
        self.assertEqual(client.get_state(), GoalStatus.PREEMPTED, client.get_goal_status_text())
        self.wait_sim(2.0)
        cancelled = rospy.Time.now().to_sec()
        self.wait_sim(2.0)
        moving = [s for s in self.truth if s[0] >= cancelled and s[3] > 0.01]
        self.assertFalse(moving, 'the robot still moves after the cancel')


if __name__ == '__main__':
    rostest.rosrun('fusion_bringup', 'planner_sim', PlannerSim)
