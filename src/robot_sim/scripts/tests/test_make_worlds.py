"""The shipped worlds are what scripts/make_worlds.py draws: regenerate and compare."""
import filecmp
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, '..', 'make_worlds.py')
WORLDS = os.path.join(HERE, '..', '..', 'worlds')


def test_shipped_maps_are_up_to_date(tmp_path):
    subprocess.run([sys.executable, SCRIPT, '--out', str(tmp_path)], check=True)
    names = sorted(os.listdir(tmp_path))
    assert names == ['corridor', 'hall', 'lab']
    for world in names:
        for f in ('map.pgm', 'map.yaml', 'prior.pgm', 'prior.yaml'):
            assert filecmp.cmp(tmp_path / world / f, os.path.join(WORLDS, world, f), shallow=False), \
                '%s/%s is stale: run src/robot_sim/scripts/make_worlds.py' % (world, f)


def test_prior_maps_lack_the_unmapped_obstacles(tmp_path):
    subprocess.run([sys.executable, SCRIPT, '--out', str(tmp_path)], check=True)
    for world in ('corridor', 'hall', 'lab'):
        truth = (tmp_path / world / 'map.pgm').read_bytes()
        prior = (tmp_path / world / 'prior.pgm').read_bytes()
        occupied_truth = truth.count(b'\x00')
        occupied_prior = prior.count(b'\x00')
        assert occupied_prior < occupied_truth, world
