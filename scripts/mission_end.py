#!/usr/bin/python3
"""Ends a mission started by scripts/mission.sh: waits for its end (sim and hardware:
`--duration` seconds of ROS time after the clock starts; bag: until the player node is gone),
then asks the environment fusion to save the map (fusion_msgs/SaveMap) to `--prefix`
(.pgm, .yaml, .bt, .png) and exits; mission.sh then stops the launch.
Exit status: 0 saved, 1 the save failed, 2 no save service."""
import argparse
import sys
import time

import rosgraph
import rospy
from fusion_msgs.srv import SaveMap


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument('--mode', default='sim')
    parser.add_argument('--duration', type=float, default=30.0)
    parser.add_argument('--prefix', required=True)
    parser.add_argument('--service', default='/environment_fusion/save_map')
    args = parser.parse_args(rospy.myargv()[1:])
    # rospy reads /use_sim_time once, in init_node: wait until the launch has set it (sim and
    # bag missions run on /clock), else the mission would be timed on the wall clock.
    master = rosgraph.Master('/mission_end')
    while True:
        try:
            if master.hasParam('/use_sim_time'):
                break
        except (rosgraph.MasterError, OSError):
            pass  # the master is not up yet
        time.sleep(0.2)
    rospy.init_node('mission_end', anonymous=True, disable_signals=True)

    if args.mode == 'bag':
        seen = False
        while True:
            try:
                master.lookupNode('/player')
                seen = True
            except (rosgraph.MasterError, OSError):
                if seen:
                    break
            time.sleep(0.5)
    else:
        while rospy.get_rostime().is_zero():  # /clock not yet running
            time.sleep(0.1)
        start = rospy.get_rostime().to_sec()
        while rospy.get_rostime().to_sec() < start + args.duration:
            time.sleep(0.1)

    try:
        rospy.wait_for_service(args.service, timeout=20.0)
    except rospy.ROSException:
        print('mission_end: no %s service: the map is not saved' % args.service, file=sys.stderr)
        return 2
    result = rospy.ServiceProxy(args.service, SaveMap)(args.prefix)
    print('mission_end: %s: %s' % ('saved' if result.success else 'save FAILED', result.message))
    for f in result.files:
        print('  ' + f)
    return 0 if result.success else 1


if __name__ == '__main__':
    sys.exit(main())
