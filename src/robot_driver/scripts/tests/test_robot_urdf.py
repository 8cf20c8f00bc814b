"""robot_urdf.py: the URDF of any layout robot.yaml describes."""

import math
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, '..', 'robot_urdf.py')
THESIS = os.path.join(HERE, '..', '..', 'config', 'robot.yaml')
RING8 = os.path.join(HERE, '..', '..', '..', 'robot_sim', 'config', 'robots', 'ring8.yaml')

sys.path.insert(0, os.path.join(HERE, '..'))
import robot_urdf  # noqa: E402


def load(path):
    with open(path) as f:
        return yaml.safe_load(f)


def urdf(description, prefix=''):
    return ET.fromstring(robot_urdf.urdf_text(description, prefix).split('\n', 1)[1])


def links(robot):
    return {link.get('name') for link in robot.findall('link')}


def joints(robot):
    return {j.get('name'): j for j in robot.findall('joint')}


def tree_is_rooted_at(robot, root):
    """Every link but the root is the child of exactly one joint whose parent is a link."""
    names = links(robot)
    children = [j.find('child').get('link') for j in robot.findall('joint')]
    parents = [j.find('parent').get('link') for j in robot.findall('joint')]
    return (sorted(children) == sorted(names - {root}) and set(parents) <= names)


def test_thesis_robot_has_every_sensor_of_robot_yaml():
    d = load(THESIS)
    robot = urdf(d)
    assert tree_is_rooted_at(robot, 'base_link')
    names = links(robot)
    for t in d['sonar_belt']['transducers']:
        assert 'sonar_' + t['name'] in names
    for u in d['turrets']['units']:
        for rx in u['receivers']:
            assert f"{u['name']}_{rx['name']}" in names
    for b in d['beacon_receivers']['units']:
        assert b['name'] in names
    assert {'compass_link', 'camera_left_optical_frame', 'camera_right_link'} <= names
    # base, 2 wheels, compass, 12 belt, 2 turrets + 6 receivers, 2 beacons, 2 x 2 camera frames
    assert len(names) == 1 + 2 + 1 + 12 + 8 + 2 + 4
    j = joints(robot)
    assert j['turret_rear_joint'].get('type') == 'revolute'
    assert j['left_wheel_joint'].get('type') == 'continuous'
    assert sum(1 for v in j.values() if v.get('type') == 'fixed') == len(names) - 1 - 4


def test_placement_follows_robot_yaml():
    robot = urdf(load(THESIS))
    j = joints(robot)
    origin = j['sonar_belt_03_joint'].find('origin')
    assert [float(v) for v in origin.get('xyz').split()] == [0.31, 0.31, 0.4]
    assert float(origin.get('rpy').split()[2]) == pytest.approx(math.radians(45))
    rear = j['turret_rear_joint']
    assert float(rear.find('origin').get('rpy').split()[2]) == pytest.approx(math.pi)
    assert rear.find('axis').get('xyz') == '0 0 1'
    # 3 degree steps: positions 0 .. 357 degrees.
    assert float(rear.find('limit').get('upper')) == pytest.approx(math.radians(357))
    rx = j['turret_front_rx_right_joint']
    assert rx.find('parent').get('link') == 'turret_front_link'
    assert [float(v) for v in rx.find('origin').get('xyz').split()] == [0, -0.06, 0]
    right = j['right_wheel_joint'].find('origin').get('xyz').split()
    assert [float(v) for v in right] == [0, -0.25, 0.1]


def test_second_layout_has_eight_transducers_and_nothing_else():
    robot = urdf(load(RING8))
    assert tree_is_rooted_at(robot, 'base_link')
    names = links(robot)
    assert {f'sonar_ring_{i}' for i in range(8)} <= names
    assert len(names) == 1 + 2 + 1 + 8
    assert not any(j.get('type') == 'revolute' for j in robot.findall('joint'))
    compass = joints(robot)['compass_link_joint'].find('origin')
    assert float(compass.get('rpy').split()[2]) == pytest.approx(math.pi / 2)


def test_prefix_names_every_link_and_joint():
    robot = urdf(load(THESIS), 'robot2/')
    assert all(n.startswith('robot2/') for n in links(robot))
    assert all(n.startswith('robot2/') for n in joints(robot))
    for j in robot.findall('joint'):
        assert j.find('parent').get('link').startswith('robot2/')


@pytest.mark.parametrize('edit, key', [
    (lambda d: d['wheels'].pop('radius'), 'wheels.radius is missing'),
    (lambda d: d['sonar_belt']['transducers'][2].update(yaw_deg='north'),
     'sonar_belt.transducers[2].yaw_deg must be a finite number'),
    (lambda d: d['turrets']['units'][0].update(receivers=[]),
     'turrets.units[0].receivers must list 1 to 8 entries'),
    (lambda d: d['beacon_receivers']['units'][1].update(name='beacon_rx_left'),
     "repeats the link name 'beacon_rx_left'"),
    (lambda d: d['footprint'].update(mass=-1), 'footprint.mass must be a positive number'),
])
def test_errors_name_the_key(edit, key):
    d = load(THESIS)
    edit(d)
    with pytest.raises(robot_urdf.DescriptionError, match=key.replace('[', r'\[').replace(']', r'\]')):
        robot_urdf.urdf_text(d)


def test_command_line(tmp_path):
    out = tmp_path / 'robot.urdf'
    subprocess.run([sys.executable, SCRIPT, THESIS, '--prefix=r1/', '--output', str(out)],
                   check=True)
    assert ET.parse(out).getroot().find('link').get('name') == 'r1/base_link'
    bad = tmp_path / 'bad.yaml'
    bad.write_text('base_frame: base_link\n')
    result = subprocess.run([sys.executable, SCRIPT, str(bad)], capture_output=True, text=True)
    assert result.returncode == 1
    assert 'footprint is missing' in result.stderr
