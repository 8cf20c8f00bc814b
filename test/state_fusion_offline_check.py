#!/usr/bin/env python3
"""The offline tool on a bag recorded from the simulator (test/state_fusion_offline.test).

Records odometry/wheel, imu/data, gps/fix, tf_static and the truth (sim/ground_truth) with
`rosbag record` for `duration` simulated seconds, runs fusion_state_offline twice on the bag
with ROS_MASTER_URI pointing nowhere (the tool needs no master), and checks: the two CSVs and
output bags are byte-identical; the CSV has the selector's rate; the fused track's RMS error
against the truth and the final error are within their bounds.
"""

import bisect
import math
import os
import signal
import subprocess
import tempfile
import time
import unittest

import rosbag
import rospy
import rostest
from nav_msgs.msg import Odometry
from std_srvs.srv import Empty

TOPICS = ['/odometry/wheel', '/imu/data', '/gps/fix', '/tf_static', '/sim/ground_truth']


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


class OfflineOnARecordedBag(unittest.TestCase):
    def setUp(self):
        self.duration = rospy.get_param('~duration')
        self.dir = tempfile.mkdtemp(prefix='fusion_offline_rostest_')
        self.bag = os.path.join(self.dir, 'recorded.bag')
        self.truth_count = 0
        rospy.Subscriber('sim/ground_truth', Odometry, self.on_truth, queue_size=100)

    def on_truth(self, _msg):
        self.truth_count += 1

    def record(self):
        # Its own process group: the SIGINT reaches the recorder under the rosbag script.
        recorder = subprocess.Popen(['rosbag', 'record', '--quiet', '-O', self.bag] + TOPICS,
                                    start_new_session=True)
        time.sleep(3.0)  # subscribed before the clock runs (the simulator is paused)
        rospy.wait_for_service('sim/unpause', 30.0)
        rospy.ServiceProxy('sim/unpause', Empty)()
        start = None
        deadline = time.time() + 60.0
        while time.time() < deadline and not rospy.is_shutdown():
            now = rospy.Time.now().to_sec()
            if start is None and now > 0.0:
                start = now
            if start is not None and now - start >= self.duration:
                break
            time.sleep(0.05)
        os.killpg(recorder.pid, signal.SIGINT)
        recorder.wait(30.0)
        # The recorder renames <bag>.active when it has closed the bag.
        deadline = time.time() + 30.0
        while not os.path.exists(self.bag) and time.time() < deadline:
            time.sleep(0.1)
        self.assertTrue(os.path.exists(self.bag), 'rosbag record wrote no bag')

    def run_offline(self, name):
        out = os.path.join(self.dir, name)
        env = dict(os.environ, ROS_MASTER_URI='http://localhost:1')
        cmd = ['rosrun', 'fusion_nodes', 'fusion_state_offline', '--quiet',
               '--config', rospy.get_param('~config'),
               '--filter-config', rospy.get_param('~filter_config'),
               '--selector-config', rospy.get_param('~selector_config'),
               '--start-pose-file', rospy.get_param('~start_pose_file'),
               '--input', self.bag, '--output-bag', out + '.bag', '--output-csv', out + '.csv']
        result = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=60)
        self.assertEqual(result.returncode, 0, result.stderr)
        rospy.loginfo('offline: %s', result.stderr.strip())
        with open(out + '.csv', 'rb') as f:
            csv = f.read()
        with open(out + '.bag', 'rb') as f:
            bag = f.read()
        return csv, bag

    def test_offline_twice_identical_and_close_to_the_truth(self):
        self.record()
        csv_a, bag_a = self.run_offline('a')
        csv_b, bag_b = self.run_offline('b')
        self.assertEqual(csv_a, csv_b, 'two offline runs gave different CSVs')
        self.assertEqual(bag_a, bag_b, 'two offline runs gave different bags')

        truth_t, truth = [], []
        with rosbag.Bag(self.bag) as bag:
            for _, msg, _ in bag.read_messages(topics=['/sim/ground_truth']):
                truth_t.append(msg.header.stamp.to_sec())
                p = msg.pose.pose
                truth.append((p.position.x, p.position.y, yaw_of(p.orientation)))
        self.assertGreater(len(truth), 100, 'no truth in the bag')
        rows = [line.split(',') for line in csv_a.decode().splitlines()[1:]]
        # 20 Hz over the recording, less the start before the first estimates.
        self.assertGreater(len(rows), 0.8 * 20.0 * (self.duration - 2.0), 'too few outputs')
        errors = []
        for r in rows:
            t, x, y = float(r[0]), float(r[1]), float(r[2])
            i = bisect.bisect_left(truth_t, t)
            best = min((j for j in (i - 1, i) if 0 <= j < len(truth_t)),
                       key=lambda j: abs(truth_t[j] - t))
            if abs(truth_t[best] - t) < 0.06:
                errors.append(math.hypot(x - truth[best][0], y - truth[best][1]))
        self.assertGreater(len(errors), 0.8 * len(rows), 'outputs not matched with the truth')
        rms = math.sqrt(sum(e * e for e in errors) / len(errors))
        rospy.loginfo('offline track: RMS %.3f m, final %.3f m over %d poses', rms, errors[-1],
                      len(errors))
        print('offline track: RMS %.3f m, final %.3f m over %d poses' % (rms, errors[-1],
                                                                          len(errors)))
        self.assertLess(rms, rospy.get_param('~track_bound'))
        self.assertLess(errors[-1], rospy.get_param('~final_bound'))


if __name__ == '__main__':
    rospy.init_node('state_fusion_offline_check')
    rostest.rosrun('fusion_bringup', 'state_fusion_offline', OfflineOnARecordedBag)
