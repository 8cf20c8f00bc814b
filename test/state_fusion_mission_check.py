#!/usr/bin/python3
"""The thesis's robot through the real driver over ptys (test/state_fusion_mission.test): a
5-minute looped mission of the lab with the thesis's Case 2 experiments as simulator faults,
and bad data injected at run time.

Checks, against sim/ground_truth:
  - the fused pose (fusion/pose) stays within ~position_bound / ~heading_bound_deg with every
    sensor, within the ~outage_* bounds while the beacons are silent (exp. 1) and for
    ~recovery s after, and is back within the first bound after that;
  - consistency: the 3-dof NEES of the fused pose (x, y, yaw against the published
    covariance) is within its two-sided 95 % bounds for at least ~nees_fraction of the poses
    (chi-square, 3 dof: 0.216 and 9.35);
  - exp. 1: the beacon node reports NO_SENSOR while silent, the fused covariance grows, and
    shrinks again when the beacons are back;
  - exp. 2 (the beacon node loses its incoming link): that node reports ISOLATED and counts the
    dropped data; the others keep receiving its contributions, so the fused pose keeps the
    all-sensor bound;
  - a sensor removed and re-added at run time (the compass node: REMOVE, then ENABLE): it
    sends nothing while removed and rejoins with an estimate within the bound;
  - bad data: a peer contribution republished unchanged (duplicate), one stamped in the
    future and one from the past, and a compass reading stamped in the future and one out
    of order are each refused and counted by reason.
The simulator starts paused; this node unpauses it once the nodes are up.
"""
import copy
import math
import unittest

import rospy
import rostest
from truth_track import TruthTrack, wrap, yaw_of
from fusion_msgs.msg import InformationContribution, NodeEstimate, SensorStatus
from fusion_msgs.srv import GetAccounting, SensorCommand, SensorCommandRequest
from geometry_msgs.msg import PoseWithCovarianceStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Imu
from std_srvs.srv import Empty

CHI2_3_LOW, CHI2_3_HIGH = 0.216, 9.348  # 2.5 % and 97.5 % points, 3 dof




def nees(e, c):
    """e^T P^-1 e for the (x, y, yaw) block of a 6x6 pose covariance."""
    idx = (0, 1, 5)
    P = [[c[6 * i + j] for j in idx] for i in idx]
    a, b, cc = P[0]
    d, e_, f = P[1]
    g, h, k = P[2]
    det = a * (e_ * k - f * h) - b * (d * k - f * g) + cc * (d * h - e_ * g)
    if not det > 0.0:
        return float('inf')
    inv = [[(e_ * k - f * h) / det, (cc * h - b * k) / det, (b * f - cc * e_) / det],
           [(f * g - d * k) / det, (a * k - cc * g) / det, (cc * d - a * f) / det],
           [(d * h - e_ * g) / det, (b * g - a * h) / det, (a * e_ - b * d) / det]]
    return sum(e[i] * inv[i][j] * e[j] for i in range(3) for j in range(3))


class Window:
    def __init__(self, start, end):
        self.start, self.end = start, end

    def __contains__(self, t):
        return self.start <= t < self.end


class ThesisRobotMission(unittest.TestCase):
    def setUp(self):
        p = rospy.get_param
        self.duration = p('~duration', 300.0)
        self.settle = p('~settle', 15.0)
        self.position_bound = p('~position_bound')
        self.heading_bound = math.radians(p('~heading_bound_deg'))
        self.outage_position_bound = p('~outage_position_bound')
        self.outage_heading_bound = math.radians(p('~outage_heading_bound_deg'))
        self.recovery = p('~recovery', 5.0)
        self.nees_fraction = p('~nees_fraction', 0.9)
        self.outage = Window(p('~outage_start'), p('~outage_end'))      # exp. 1
        self.link_cut = Window(p('~link_cut_start'), p('~link_cut_end'))  # exp. 2
        self.remove = Window(p('~remove_at'), p('~rejoin_at'))
        self.inject_at = p('~inject_at')
        self.nodes = rospy.get_param('~nodes', ['compass', 'beacons'])
        # The peer whose contributions are republished as bad data, and its receivers.
        self.inject_sender = p('~inject_sender', 'beacons')
        self.receivers = p('~receivers', ['compass'])

        self.track = TruthTrack()
        self.poses = []
        self.contributions = {}  # sender -> [stamp]
        self.statuses = {}       # node -> [(stamp, status)]
        self.estimates = {}      # node -> [NodeEstimate]
        self.last_contribution = None
        self.last_imu = None
        rospy.Subscriber('sim/ground_truth', Odometry, self.track.on_truth, queue_size=500)
        rospy.Subscriber('fusion/pose', PoseWithCovarianceStamped, self.poses.append,
                         queue_size=500)
        rospy.Subscriber('fusion/contributions', InformationContribution, self.on_contribution,
                         queue_size=1000)
        rospy.Subscriber('fusion/estimates', NodeEstimate, self.on_estimate, queue_size=1000)
        rospy.Subscriber('compass/imu', Imu, self.on_imu, queue_size=20)
        self.contribution_pub = rospy.Publisher('fusion/contributions', InformationContribution,
                                                queue_size=10)
        self.imu_pub = rospy.Publisher('compass/imu', Imu, queue_size=10)

    def on_contribution(self, msg):
        self.contributions.setdefault(msg.sender, []).append(msg.header.stamp.to_sec())
        if msg.sender == self.inject_sender:
            self.last_contribution = msg

    def on_estimate(self, msg):
        self.statuses.setdefault(msg.node, []).append((msg.header.stamp.to_sec(), msg.status))
        self.estimates.setdefault(msg.node, []).append(msg)

    def on_imu(self, msg):
        if msg.header.stamp.to_sec() > 0.0:
            self.last_imu = msg

    def wait_until(self, t):
        while rospy.Time.now().to_sec() < t and not rospy.is_shutdown():
            rospy.sleep(0.05)

    def command(self, node, command):
        name = 'fusion/%s/command' % node
        rospy.wait_for_service(name, 10.0)
        res = rospy.ServiceProxy(name, SensorCommand)(SensorCommandRequest(command=command))
        self.assertTrue(res.success, res.message)
        return res

    def accounting(self, node):
        return rospy.ServiceProxy('fusion/%s/accounting' % node, GetAccounting)().accounting

    def peer(self, accounting, sender):
        for p in accounting.peers:
            if p.sender == sender:
                return p
        self.fail('%s has no accounting of %s' % (accounting.node, sender))

    def inject_bad_data(self):
        """Republishes real data unchanged, from the future and from the past."""
        self.assertIsNotNone(self.last_contribution, 'no %s contribution seen' % self.inject_sender)
        self.assertIsNotNone(self.last_imu, 'no compass reading seen')
        before = {n: self.accounting(n) for n in set(self.receivers) | {'compass'}}
        c = copy.deepcopy(self.last_contribution)  # ours come back too: odometry's only
        self.contribution_pub.publish(c)  # a duplicate
        future = copy.deepcopy(c)
        future.header.stamp = rospy.Time.now() + rospy.Duration(5.0)
        future.slot += 100000
        self.contribution_pub.publish(future)
        past = copy.deepcopy(c)
        past.header.stamp -= rospy.Duration(5.0)
        past.slot += 200000
        self.contribution_pub.publish(past)
        real = copy.deepcopy(self.last_imu)  # before our own messages come back
        imu = copy.deepcopy(real)
        imu.header.stamp = rospy.Time.now() + rospy.Duration(5.0)
        self.imu_pub.publish(imu)   # compass reading from the future
        imu = copy.deepcopy(real)
        imu.header.stamp -= rospy.Duration(2.0)
        self.imu_pub.publish(imu)   # out of order
        rospy.sleep(1.0)
        return before

    def check_bad_data(self, before):
        for node in self.receivers:
            a0, a1 = before[node], self.accounting(node)
            p0, p1 = self.peer(a0, self.inject_sender), self.peer(a1, self.inject_sender)
            self.assertGreaterEqual(p1.duplicate - p0.duplicate, 1, '%s: duplicate' % node)
            self.assertGreaterEqual(p1.future - p0.future, 1, '%s: future' % node)
            self.assertGreaterEqual(p1.obsolete - p0.obsolete, 1, '%s: from the past' % node)
        a0, a1 = before['compass'], self.accounting('compass')
        self.assertGreaterEqual(a1.future - a0.future, 1, 'compass reading from the future')
        self.assertGreaterEqual(a1.out_of_order - a0.out_of_order, 1,
                                'compass reading out of order: %s -> %s' % (a0, a1))

    def test_mission(self):
        for node in self.nodes:
            rospy.wait_for_service('fusion/%s/accounting' % node, 60.0)
        rospy.wait_for_service('sim/unpause', 30.0)
        rospy.ServiceProxy('sim/unpause', Empty)()

        self.wait_until(self.inject_at)
        before = self.inject_bad_data()
        self.check_bad_data(before)

        self.wait_until(self.remove.start)
        res = self.command('compass', SensorCommandRequest.REMOVE)
        self.assertEqual(res.lifecycle, SensorStatus.LIFECYCLE_REMOVED)
        self.wait_until(self.remove.end)
        self.command('compass', SensorCommandRequest.ENABLE)
        self.wait_until(self.duration)
        end = rospy.Time.now().to_sec()
        for node in self.nodes:
            a = self.accounting(node)
            rospy.loginfo('%s: %d readings, %d validated, %d internally rejected, %d late, %d '
                          'obsolete; peers: %s', node, a.readings, a.validated,
                          a.internal_rejected, a.late, a.obsolete,
                          ', '.join('%s %d/%d validated' % (p.sender, p.validated, p.received)
                                    for p in a.peers))
        self.check_pose(end)
        self.check_outage()
        self.check_link_cut()
        self.check_rejoin(end)

    def check_pose(self, end):
        disturbed = [Window(self.outage.start, self.outage.end + self.recovery)]
        groups = {'all': [], 'outage': []}
        inside = 0
        for p in self.poses:
            t = p.header.stamp.to_sec()
            truth = self.track.at(t)
            if t < self.settle or t > end or truth is None:
                continue
            q = p.pose.pose
            e = (q.position.x - truth[0], q.position.y - truth[1],
                 wrap(yaw_of(q.orientation) - truth[2]))
            n = nees(e, p.pose.covariance)
            inside += CHI2_3_LOW <= n <= CHI2_3_HIGH
            key = 'outage' if any(t in w for w in disturbed) else 'all'
            groups[key].append((math.hypot(e[0], e[1]), abs(e[2]), n))
        # The worst error in each 20 s of the mission, to see when a bound is broken.
        windows = {}
        for p in self.poses:
            t = p.header.stamp.to_sec()
            truth = self.track.at(t)
            if truth is not None and self.settle <= t <= end:
                q = p.pose.pose.position
                k = int(t // 20.0)
                windows[k] = max(windows.get(k, 0.0), math.hypot(q.x - truth[0], q.y - truth[1]))
        rospy.loginfo('worst position error per 20 s: %s',
                      ', '.join('%d s: %.2f m' % (20 * k, e) for k, e in sorted(windows.items())))
        for node, estimates in sorted(self.estimates.items()):
            per = {}
            for m in estimates:
                t = m.header.stamp.to_sec()
                truth = self.track.at(t)
                if truth is not None and self.settle <= t <= end:
                    q = m.pose.pose.position
                    k = int(t // 20.0)
                    per[k] = max(per.get(k, 0.0), math.hypot(q.x - truth[0], q.y - truth[1]))
            rospy.loginfo('node %s, worst position error per 20 s: %s', node,
                          ', '.join('%.2f' % e for _, e in sorted(per.items())))
        total = len(groups['all']) + len(groups['outage'])
        self.assertGreater(total, 10.0 * (end - self.settle), 'too few fused poses')
        for key, xy_bound, yaw_bound in (
                ('all', self.position_bound, self.heading_bound),
                ('outage', self.outage_position_bound, self.outage_heading_bound)):
            g = groups[key]
            self.assertTrue(g, key)
            worst_xy, worst_yaw = max(x[0] for x in g), max(x[1] for x in g)
            rospy.loginfo('%s: %d poses, position RMS %.3f m, max %.3f m; heading max %.2f deg; '
                          'mean NEES %.2f', key, len(g),
                          math.sqrt(sum(x[0] ** 2 for x in g) / len(g)), worst_xy,
                          math.degrees(worst_yaw), sum(min(x[2], 1e3) for x in g) / len(g))
            self.assertLess(worst_xy, xy_bound, '%s: position error %.3f m' % (key, worst_xy))
            self.assertLess(worst_yaw, yaw_bound,
                            '%s: heading error %.2f deg' % (key, math.degrees(worst_yaw)))
        rospy.loginfo('NEES within its 95 %% bounds for %.1f %% of %d poses',
                      100.0 * inside / total, total)
        self.assertGreaterEqual(inside / total, self.nees_fraction, 'NEES out of its bounds')

    def covariance_det(self, t0, t1):
        dets = []
        for p in self.poses:
            if t0 <= p.header.stamp.to_sec() < t1:
                c = p.pose.covariance
                dets.append(c[0] * c[7] - c[1] * c[6])
        self.assertTrue(dets)
        return sorted(dets)[len(dets) // 2]

    def check_outage(self):
        """Exp. 1: the beacons fall silent; the others dead-reckon, the covariance grows."""
        s, e = self.outage.start, self.outage.end
        statuses = [st for t, st in self.statuses['beacons'] if s + 6.0 < t < e]
        self.assertIn(NodeEstimate.STATUS_NO_SENSOR, statuses)
        sent = [t for t in self.contributions.get('beacons', []) if s + 0.5 < t < e]
        self.assertEqual(sent, [], 'beacon contributions while silent')
        before = self.covariance_det(s - 10.0, s)
        late = self.covariance_det(e - 5.0, e)
        after = self.covariance_det(e + self.recovery, e + self.recovery + 10.0)
        rospy.loginfo('exp. 1: position covariance det before %.3g, end of outage %.3g, after %.3g',
                      before, late, after)
        self.assertGreater(late, 2.0 * before, 'the covariance did not grow without beacons')
        self.assertLess(after, 0.5 * late, 'the covariance did not shrink with the beacons back')

    def check_link_cut(self):
        """Exp. 2: the beacon node hears nobody; the others still hear it."""
        s, e = self.link_cut.start, self.link_cut.end
        statuses = [st for t, st in self.statuses['beacons'] if s + 3.0 < t < e]
        self.assertIn(NodeEstimate.STATUS_ISOLATED, statuses)
        sent = [t for t in self.contributions.get('beacons', []) if s < t < e]
        self.assertGreater(len(sent), 0, 'the isolated beacon node stopped sending')

    def check_rejoin(self, end):
        s, e = self.remove.start, self.remove.end
        sent = [t for t in self.contributions.get('compass', []) if s + 0.5 < t < e]
        self.assertEqual(sent, [], 'compass contributions while removed')
        self.assertTrue(any(t > e for t in self.contributions.get('compass', [])),
                        'the compass sent nothing after rejoining')
        late = [m for m in self.estimates['compass'] if e + 10.0 < m.header.stamp.to_sec() < end]
        self.assertTrue(late, 'no compass estimate after rejoining')
        worst = 0.0
        for m in late:
            truth = self.track.at(m.header.stamp.to_sec())
            if truth is not None:
                q = m.pose.pose.position
                worst = max(worst, math.hypot(q.x - truth[0], q.y - truth[1]))
        rospy.loginfo('compass node 10 s after rejoining: position error max %.3f m', worst)
        self.assertLess(worst, self.position_bound, 'the rejoined node did not reconverge')


if __name__ == '__main__':
    rospy.init_node('state_fusion_mission_check')
    rostest.rosrun('fusion_bringup', 'state_fusion_mission_check', ThesisRobotMission)
