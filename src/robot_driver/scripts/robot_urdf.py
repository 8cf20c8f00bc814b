#!/usr/bin/env python3
"""The robot's URDF from its robot.yaml (Debian has no xacro).

    robot_urdf.py ROBOT_YAML [--prefix PREFIX] [--output FILE]

Prints the URDF of the layout robot.yaml describes (src/robot_driver/config/robot.yaml):
base_link with the footprint's box, the two wheels on continuous joints, the compass, every
belt transducer, every turret on its revolute joint with its receivers, every beacon
receiver and every camera with its REP-103 optical frame. Link and joint names are the
driver's frame ids and joint names (RobotDescription in
include/robot_driver/config/robot_description.h), with PREFIX prepended to each, as the
driver's ~frame_prefix does. robot_state_publisher turns it, and the driver's joint_states,
into tf:

    <param name="robot_description"
           command="$(find robot_driver)/scripts/robot_urdf.py $(arg robot_file)"/>

A missing key or a bad value is an error that names the key (exit status 1).
"""

import argparse
import math
import sys
import xml.etree.ElementTree as ET

import yaml


class DescriptionError(Exception):
    pass


class Node:
    """A mapping of robot.yaml with errors that name the key path ("wheels.radius")."""

    def __init__(self, value, path=''):
        self.value = value
        self.path = path

    def _key(self, key):
        return f'{self.path}.{key}' if self.path else key

    def has(self, key):
        return isinstance(self.value, dict) and key in self.value

    def child(self, key):
        if not self.has(key):
            raise DescriptionError(f'{self._key(key)} is missing')
        return Node(self.value[key], self._key(key))

    def items(self, key, minimum=0, maximum=256):
        node = self.child(key)
        if not isinstance(node.value, list) or not minimum <= len(node.value) <= maximum:
            raise DescriptionError(
                f'{node.path} must list {minimum} to {maximum} entries')
        return [Node(v, f'{node.path}[{i}]') for i, v in enumerate(node.value)]

    def text(self, key):
        v = self.child(key).value
        if not isinstance(v, str) or not v:
            raise DescriptionError(f'{self._key(key)} must be a non-empty string')
        return v

    def number(self, key, positive=False):
        v = self.child(key).value
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise DescriptionError(f'{self._key(key)} must be a finite number')
        if positive and v <= 0:
            raise DescriptionError(f'{self._key(key)} must be a positive number')
        return float(v)


def _fmt(*values):
    return ' '.join(f'{v:.9g}' for v in values)


class UrdfBuilder:
    def __init__(self, name, prefix):
        self.robot = ET.Element('robot', name=name)
        self.prefix = prefix
        self.names = set()

    def _unique(self, kind, name, where):
        if (kind, name) in self.names:
            raise DescriptionError(f'{where}: repeats the {kind} name {name!r}')
        self.names.add((kind, name))

    def link(self, name, where, visual=None):
        name = self.prefix + name
        self._unique('link', name, where)
        link = ET.SubElement(self.robot, 'link', name=name)
        if visual is not None:
            geometry, xyz, rpy = visual
            v = ET.SubElement(link, 'visual')
            ET.SubElement(v, 'origin', xyz=_fmt(*xyz), rpy=_fmt(*rpy))
            g = ET.SubElement(v, 'geometry')
            ET.SubElement(g, geometry[0], **geometry[1])
        return link

    def joint(self, name, kind, parent, child, xyz, rpy, where, axis=None, limit=None):
        name = self.prefix + name
        self._unique('joint', name, where)
        j = ET.SubElement(self.robot, 'joint', name=name, type=kind)
        ET.SubElement(j, 'parent', link=self.prefix + parent)
        ET.SubElement(j, 'child', link=self.prefix + child)
        ET.SubElement(j, 'origin', xyz=_fmt(*xyz), rpy=_fmt(*rpy))
        if axis is not None:
            ET.SubElement(j, 'axis', xyz=_fmt(*axis))
        if limit is not None:
            ET.SubElement(j, 'limit', **{k: _fmt(v) for k, v in limit.items()})
        return j

    def fixed(self, parent, child, xyz, rpy, where, visual=None):
        self.link(child, where, visual)
        self.joint(child + '_joint', 'fixed', parent, child, xyz, rpy, where)


SENSOR_BOX = ('box', {'size': '0.04 0.04 0.04'})


def wheel_link(joint):
    return joint[:-len('_joint')] + '_link' if joint.endswith('_joint') else joint + '_link'


def build_urdf(description, prefix=''):
    """The URDF (an ElementTree element) of a robot.yaml already loaded as a dict."""
    r = Node(description)
    u = UrdfBuilder('robot', prefix)
    base = r.text('base_frame')

    fp = r.child('footprint')
    length, width, height = (fp.number(k, positive=True) for k in ('length', 'width', 'height'))
    mass = fp.number('mass', positive=True)
    link = u.link(base, 'base_frame',
                  (('box', {'size': _fmt(length, width, height)}), (0, 0, height / 2), (0, 0, 0)))
    inertial = ET.SubElement(link, 'inertial')
    ET.SubElement(inertial, 'origin', xyz=_fmt(0, 0, height / 2), rpy='0 0 0')
    ET.SubElement(inertial, 'mass', value=_fmt(mass))
    # A uniform box: enough for a viewer; the thesis gives no inertia.
    ET.SubElement(inertial, 'inertia', ixx=_fmt(mass * (width ** 2 + height ** 2) / 12),
                  iyy=_fmt(mass * (length ** 2 + height ** 2) / 12),
                  izz=_fmt(mass * (length ** 2 + width ** 2) / 12), ixy='0', ixz='0', iyz='0')

    w = r.child('wheels')
    radius, track = w.number('radius', positive=True), w.number('track', positive=True)
    for side, sign in (('left', 1.0), ('right', -1.0)):
        joint = w.text(f'{side}_joint')
        child = wheel_link(joint)
        u.link(child, f'wheels.{side}_joint',
               (('cylinder', {'radius': _fmt(radius), 'length': '0.05'}), (0, 0, 0),
                (-math.pi / 2, 0, 0)))
        u.joint(joint, 'continuous', base, child, (0, sign * track / 2, radius), (0, 0, 0),
                f'wheels.{side}_joint', axis=(0, 1, 0))

    c = r.child('compass')
    u.fixed(base, c.text('frame'), (c.number('x'), c.number('y'), c.number('z')),
            (0, 0, math.radians(c.number('yaw_deg'))), 'compass.frame', (SENSOR_BOX, (0, 0, 0),
                                                                         (0, 0, 0)))

    belt = r.child('sonar_belt')
    z = belt.number('z')
    for t in belt.items('transducers'):
        u.fixed(base, 'sonar_' + t.text('name'), (t.number('x'), t.number('y'), z),
                (0, 0, math.radians(t.number('yaw_deg'))), t.path,
                (('cylinder', {'radius': '0.02', 'length': '0.02'}), (0, 0, 0),
                 (0, math.pi / 2, 0)))

    if r.has('turrets'):
        turrets = r.child('turrets')
        step = math.radians(turrets.number('step_deg', positive=True))
        for t in turrets.items('units'):
            name = t.text('name')
            link = name + '_link'
            u.link(link, t.path, (('cylinder', {'radius': '0.06', 'length': '0.08'}), (0, 0, 0),
                                  (0, 0, 0)))
            # The stepper's positions: 0 .. one step short of a revolution, counter-clockwise
            # from the turret's zero. Effort and velocity are placeholders URDF requires.
            u.joint(name + '_joint', 'revolute', base, link,
                    (t.number('x'), t.number('y'), t.number('z')),
                    (0, 0, math.radians(t.number('zero_yaw_deg'))), t.path, axis=(0, 0, 1),
                    limit={'lower': 0.0, 'upper': 2 * math.pi - step, 'effort': 1.0,
                           'velocity': 10.0})
            for rx in t.items('receivers', 1, 8):
                u.fixed(link, name + '_' + rx.text('name'), (0, rx.number('offset'), 0),
                        (0, 0, 0), rx.path, (SENSOR_BOX, (0, 0, 0), (0, 0, 0)))

    if r.has('beacon_receivers'):
        for b in r.child('beacon_receivers').items('units'):
            u.fixed(base, b.text('name'), (b.number('x'), b.number('y'), b.number('z')),
                    (0, 0, 0), b.path, (SENSOR_BOX, (0, 0, 0), (0, 0, 0)))

    if r.has('cameras'):
        for cam in r.items('cameras'):
            link = 'camera_' + cam.text('name') + '_link'
            u.fixed(base, link, (cam.number('x'), cam.number('y'), cam.number('z')),
                    (0, 0, math.radians(cam.number('yaw_deg'))), cam.path,
                    (SENSOR_BOX, (0, 0, 0), (0, 0, 0)))
            # REP-103 optical frame: z forward, x right, y down.
            u.fixed(link, 'camera_' + cam.text('name') + '_optical_frame', (0, 0, 0),
                    (-math.pi / 2, 0, -math.pi / 2), cam.path)
    return u.robot


def urdf_text(description, prefix=''):
    robot = build_urdf(description, prefix)
    ET.indent(robot)
    return '<?xml version="1.0"?>\n' + ET.tostring(robot, encoding='unicode') + '\n'


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('robot_yaml')
    parser.add_argument('--prefix', default='', help='prepended to every link and joint name')
    parser.add_argument('--output', help='write here instead of standard output')
    args = parser.parse_args(argv)
    try:
        with open(args.robot_yaml) as f:
            description = yaml.safe_load(f)
        text = urdf_text(description, args.prefix)
    except (OSError, yaml.YAMLError, DescriptionError) as e:
        print(f'robot_urdf.py: {args.robot_yaml}: {e}', file=sys.stderr)
        return 1
    if args.output:
        with open(args.output, 'w') as f:
            f.write(text)
    else:
        sys.stdout.write(text)
    return 0


if __name__ == '__main__':
    sys.exit(main())
