#!/usr/bin/python3
"""Checks the fused environment map (fusion_nodes/EnvironmentFusion) against the simulator's
true world, after the robot has driven the world's scripted route:
  - walls: at least ~min_wall_fraction of the wall cells the robot saw are occupied;
  - free space: at most ~max_free_occupied_fraction of the free cells it saw are occupied;
  - moving obstacles: the cells they covered, seen free after they left, are not occupied at
    the end (at most ~max_trail_occupied_fraction);
  - the same three on the trinary map (`environment_fusion/map`) read the way costmap_2d's
    static layer and amcl read it: only 100 is an obstacle (lethal / occupied), -1 unknown,
    everything else free; and the probability layer's confident cells (>= 65 %, <= 35 %) are
    100 / 0 there (map_server's trinary thresholds: occupied above 0.64, free below 0.36);
  - the robot path holds at most ~path_max_poses poses (the node's bound), the newest last;
  - ~save_map writes .pgm, .yaml, _probability.png + .yaml (the beliefs, map_server scale mode),
    .bt, .ot and .png, and the .bt loads with the OctoMap library and matches the grid
    (checked by fusion_core_bt_check, ~bt_check).
The probability layer is `environment_fusion/map_probability` (a cell is occupied at
>= ~occupied_value percent).
The simulator starts paused; this node unpauses it once the fusion is up.

Other layouts reuse the check with parameters: ~annul_sensor (the sensor node whose annul /
enable is checked; '' skips it), ~check_path_bound and ~check_trails (false skips those),
~min_walls_seen and ~min_free_seen (how much the route must have seen).

"Seen" (the definition of the check, on the true map, at every ~pose_period of the true
route) follows what a sonar can learn: rays from the robot's centre every ~ray_step_deg (all
round, or with ~sensor_bearings_deg only within ~sensor_half_cone_deg of those bearings from
the robot's heading: a robot whose sonars do not cover every direction), up to ~seen_range (the sensors' mapping_range: beyond it a cone's arc is too wide to map). A ray
whose first occupied cell lies within range and can return an echo -- a corner or post
(diffuse), or a plane within ~critical_angle_deg of its normal (the simulator's own rule and
parameters, sim.yaml) -- sees that wall cell, and sees free the cells it crosses before it,
from the robot's edge (~robot_radius: the transducers cannot see under the robot). A ray
without an echo (nothing within range, or a plane seen too obliquely) sees nothing: a sonar
learns no free space from silence. Moving obstacles do not stop the rays (they are counted
apart). A wall counts as found if a fused cell within ~wall_tolerance of it is occupied (range
noise and the cell size move it by up to a cell); free cells nearer than ~free_margin to a
true obstacle or ever under a moving obstacle are left out of the free statistic (the cone's
arc smears a wall by design).
"""
import math
import os
import subprocess
import tempfile
import time
import unittest

import numpy as np
import rospy
import rostest
import yaml
from fusion_msgs.msg import SensorStatus
from fusion_msgs.srv import SaveMap, SensorCommand, SensorCommandRequest
from nav_msgs.msg import OccupancyGrid, Odometry, Path
from nav_msgs.srv import GetMap
from std_srvs.srv import Empty
from visualization_msgs.msg import MarkerArray


def grid_array(msg):
    return np.array(msg.data, dtype=np.int16).reshape(msg.info.height, msg.info.width)


class Grid:
    """Index arithmetic of an OccupancyGrid (no rotation: the stack's maps have none)."""

    def __init__(self, msg):
        self.res = msg.info.resolution
        self.ox = msg.info.origin.position.x
        self.oy = msg.info.origin.position.y
        self.w = msg.info.width
        self.h = msg.info.height
        self.data = grid_array(msg)

    def index(self, x, y):
        return (np.floor((np.asarray(y) - self.oy) / self.res).astype(int),
                np.floor((np.asarray(x) - self.ox) / self.res).astype(int))

    def centre(self, row, col):
        return self.ox + (col + 0.5) * self.res, self.oy + (row + 0.5) * self.res


def surface_normals(occupied, window, corner_ratio):
    """The simulator's SurfaceMap: normal angle of each boundary cell (NaN: diffuse)."""
    h, w = occupied.shape
    normals = np.full(occupied.shape, np.nan)
    padded = np.pad(occupied, window + 1)
    rows, cols = np.nonzero(occupied)
    offsets = [(dy, dx) for dy in range(-window, window + 1) for dx in range(-window, window + 1)]
    for r, c in zip(rows, cols):
        pr, pc = r + window + 1, c + window + 1
        if (padded[pr + 1, pc] and padded[pr - 1, pc] and padded[pr, pc + 1]
                and padded[pr, pc - 1]):
            continue  # interior: reflects nothing
        pts = np.array([(dx, dy) for dy, dx in offsets if padded[pr + dy, pc + dx]], float)
        cov = np.cov((pts - pts.mean(axis=0)).T, bias=True) * len(pts)
        evals, evecs = np.linalg.eigh(cov)
        if evals[1] <= 0 or evals[0] > corner_ratio * evals[1]:
            continue
        normals[r, c] = math.atan2(evecs[1, 0], evecs[0, 0])
    return normals


class EnvironmentMapCheck(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('environment_map_check')
        p = lambda name, default: rospy.get_param('~' + name, default)
        cls.duration = p('duration', 75.0)
        cls.seen_range = p('seen_range', 3.0)
        cls.ray_step = math.radians(p('ray_step_deg', 0.5))
        cls.pose_period = p('pose_period', 0.5)
        cls.occupied_value = p('occupied_value', 64)
        cls.wall_tolerance = p('wall_tolerance', 0.1)
        cls.free_margin = p('free_margin', 0.2)
        cls.robot_radius = p('robot_radius', 0.33)
        cls.bearings = [math.radians(b) for b in p('sensor_bearings_deg', [])]
        cls.half_cone = math.radians(p('sensor_half_cone_deg', 0.0))
        cls.trail_delay = p('trail_delay', 2.0)
        cls.bt_check = p('bt_check', '') or cls.find_tool('fusion_core', 'fusion_core_bt_check')
        cls.output_dir = p('output_dir', '') or tempfile.mkdtemp(prefix='environment_map_')
        sim = yaml.safe_load(open(p('sim_config', ''))) if p('sim_config', '') else {}
        sonar = sim.get('sonar', {})
        cls.critical_angle = math.radians(p('critical_angle_deg',
                                            sonar.get('critical_angle_deg', 20.0)))
        cls.surface_window = sonar.get('surface_window_cells', 2)
        cls.corner_ratio = sonar.get('corner_eigen_ratio', 0.4)

        cls.msgs = {'truth': [], 'obstacles': [], 'world': None, 'map': None, 'trinary': None,
                    'path': None}

        def keep_truth(m):
            q = m.pose.pose.orientation
            cls.msgs['truth'].append((m.header.stamp.to_sec(), m.pose.pose.position.x,
                                      m.pose.pose.position.y, 2 * math.atan2(q.z, q.w)))

        def keep_obstacles(m):
            for k in m.markers:
                if k.ns == 'moving_obstacles':
                    q = k.pose.orientation
                    cls.msgs['obstacles'].append((
                        k.header.stamp.to_sec(), k.id, k.type, k.pose.position.x,
                        k.pose.position.y, 2 * math.atan2(q.z, q.w), k.scale.x, k.scale.y))

        subs = [
            rospy.Subscriber('sim/ground_truth', Odometry, keep_truth, queue_size=100),
            rospy.Subscriber('sim/obstacles', MarkerArray, keep_obstacles, queue_size=20),
            rospy.Subscriber('sim/world_map', OccupancyGrid,
                             lambda m: cls.msgs.__setitem__('world', m)),
            rospy.Subscriber('environment_fusion/map_probability', OccupancyGrid,
                             lambda m: cls.msgs.__setitem__('map', m)),
            rospy.Subscriber('environment_fusion/map', OccupancyGrid,
                             lambda m: cls.msgs.__setitem__('trinary', m)),
            rospy.Subscriber('environment_fusion/robot_path', Path,
                             lambda m: cls.msgs.__setitem__('path', m)),
        ]
        save_service = p('save_service', 'environment_fusion/save_map')
        rospy.wait_for_service(save_service, timeout=60.0)
        cls.save = rospy.ServiceProxy(save_service, SaveMap)
        deadline = time.time() + 60.0
        while time.time() < deadline and not all(s.get_num_connections() > 0 for s in subs):
            time.sleep(0.1)
        # The sensor nodes subscribe to the driver's topics before their first reading.
        time.sleep(p('settle', 2.0))
        rospy.wait_for_service('sim/unpause', timeout=30.0)
        wall0 = time.time()
        rospy.ServiceProxy('sim/unpause', Empty)()
        deadline = time.time() + p('wall_limit', 150.0)
        while rospy.get_rostime().to_sec() < cls.duration and time.time() < deadline:
            time.sleep(0.05)
        cls.sim_end = rospy.get_rostime().to_sec()
        cls.wall = time.time() - wall0
        # Pause so that the map saved is the map checked.
        try:
            rospy.ServiceProxy('sim/pause', Empty)()
        except rospy.ServiceException:
            pass
        time.sleep(p('drain', 1.0))
        cls.prefix = os.path.join(cls.output_dir, 'map')
        cls.saved = cls.save(cls.prefix)
        time.sleep(0.5)
        for s in subs:
            s.unregister()
        cls.analyse()

    @classmethod
    def analyse(cls):
        if cls.msgs['world'] is None or cls.msgs['map'] is None or not cls.msgs['truth']:
            cls.stats = None
            return
        world = Grid(cls.msgs['world'])
        fused = Grid(cls.msgs['map'])
        occupied = world.data > 50
        normals = surface_normals(occupied, cls.surface_window, cls.corner_ratio)

        # Fused-grid bookkeeping, keyed by fused (row, col).
        seen_wall = set()          # true-map cells (row, col)
        seen_free = {}             # fused cell -> last time seen free
        if cls.bearings:  # relative to the robot's heading
            offsets = np.arange(-cls.half_cone, cls.half_cone + 1e-9, cls.ray_step)
            relative = np.concatenate([b + offsets for b in cls.bearings])
        else:
            relative = np.arange(0.0, 2 * math.pi, cls.ray_step)
        steps = np.arange(0.0, cls.seen_range, world.res / 2)
        # The transducers are on the robot's edge: cells under it are never seen.
        start = int(np.searchsorted(steps, cls.robot_radius))
        next_t = -1e9
        for t, x, y, yaw in sorted(cls.msgs['truth']):
            if t < next_t:
                continue
            next_t = t + cls.pose_period
            angles = relative + (yaw if cls.bearings else 0.0)
            dirs = np.stack([np.cos(angles), np.sin(angles)], axis=1)
            px = x + dirs[:, 0:1] * steps[None, :]
            py = y + dirs[:, 1:2] * steps[None, :]
            r, c = world.index(px, py)
            inside = (r >= 0) & (r < world.h) & (c >= 0) & (c < world.w)
            hit = np.zeros_like(inside)
            hit[inside] = occupied[r[inside], c[inside]]
            has_hit = hit.any(axis=1)
            first = np.where(has_hit, hit.argmax(axis=1), steps.size)
            for k in range(angles.size):
                if not has_hit[k]:
                    continue  # no echo within range: a sonar learns nothing along this ray
                n = first[k]
                wr, wc = int(r[k, n]), int(c[k, n])
                normal = normals[wr, wc]
                if not np.isnan(normal):
                    cx, cy = world.centre(wr, wc)
                    vx, vy = x - cx, y - cy
                    cosine = abs(math.cos(normal) * vx + math.sin(normal) * vy) / \
                        max(1e-9, math.hypot(vx, vy))
                    if math.acos(min(1.0, cosine)) > cls.critical_angle:
                        continue  # specular: no echo, nothing learnt
                seen_wall.add((wr, wc))
                m0 = start
                if n > m0:
                    fr, fc = fused.index(px[k, m0:n], py[k, m0:n])
                    for cell in zip(fr.tolist(), fc.tolist()):
                        seen_free[cell] = t

        cls.stats = cls.score(fused, fused.data >= cls.occupied_value, seen_wall, seen_free,
                              world, occupied)
        trinary = cls.msgs['trinary']
        cls.trinary_stats = None
        if trinary is not None and (trinary.info.width, trinary.info.height,
                                    trinary.info.origin.position.x,
                                    trinary.info.origin.position.y) == (fused.w, fused.h,
                                                                        fused.ox, fused.oy):
            # costmap_2d's static layer (trinary_costmap, lethal_cost_threshold 100) and amcl:
            # 100 is an obstacle, -1 unknown, any other value free.
            cls.trinary_stats = cls.score(Grid(trinary), Grid(trinary).data == 100, seen_wall,
                                          seen_free, world, occupied, draw=False)
        rospy.loginfo('environment map check: %s, %.1f s simulated in %.1f s wall', cls.stats,
                      cls.sim_end, cls.wall)
        rospy.loginfo('environment map check, trinary map: %s', cls.trinary_stats)

    @classmethod
    def score(cls, fused, fused_occ, seen_wall, seen_free, world, occupied, draw=True):
        """Walls found, free and trail cells occupied, with `fused_occ` the occupied cells."""
        def fused_occupied_near(x, y, radius):
            r0, c0 = fused.index(x - radius, y - radius)
            r1, c1 = fused.index(x + radius, y + radius)
            r0, c0 = max(r0, 0), max(c0, 0)
            r1, c1 = min(r1, fused.h - 1), min(c1, fused.w - 1)
            if r0 > r1 or c0 > c1:
                return False
            return bool(fused_occ[r0:r1 + 1, c0:c1 + 1].any())

        found_cells = [(r, c) for r, c in seen_wall
                       if fused_occupied_near(*world.centre(r, c), cls.wall_tolerance)]
        found = len(found_cells)

        def fused_max_near(x, y, radius):
            r0, c0 = fused.index(x - radius, y - radius)
            r1, c1 = fused.index(x + radius, y + radius)
            block = fused.data[max(r0, 0):max(0, r1 + 1), max(c0, 0):max(0, c1 + 1)]
            return int(block.max()) if block.size else -1

        missed = [fused_max_near(*world.centre(r, c), cls.wall_tolerance)
                  for r, c in seen_wall if (r, c) not in set(found_cells)]
        missed_quantiles = np.percentile(missed, [10, 50, 90]).tolist() if missed else []

        # Distance to the nearest true obstacle, on the true grid (a square window suffices).
        margin = int(math.ceil(cls.free_margin / world.res))
        near_wall = np.zeros_like(occupied)
        rows, cols = np.nonzero(occupied)
        for dr in range(-margin, margin + 1):
            for dc in range(-margin, margin + 1):
                rr, cc = rows + dr, cols + dc
                ok = (rr >= 0) & (rr < world.h) & (cc >= 0) & (cc < world.w)
                near_wall[rr[ok], cc[ok]] = True

        # Cells under a moving obstacle, with the last time each was covered.
        covered = {}
        finals = {}
        for t, oid, kind, ox, oy, yaw, sx, sy in sorted(cls.msgs['obstacles']):
            finals[oid] = (ox, oy, max(sx, sy) / 2)
            half = max(sx, sy) / 2 + cls.free_margin
            for cell in cls.cells_in_disc(fused, ox, oy, half):
                covered[cell] = t

        free_seen = free_bad = 0
        trail_seen = trail_bad = 0
        trail_bad_cells = []
        free_bad_cells = []
        for (fr, fc), t_seen in seen_free.items():
            if not (0 <= fr < fused.h and 0 <= fc < fused.w):
                continue
            cx, cy = fused.centre(fr, fc)
            wr, wc = world.index(cx, cy)
            if not (0 <= wr < world.h and 0 <= wc < world.w) or near_wall[wr, wc] or \
                    occupied[wr, wc]:
                continue
            if (fr, fc) in covered:
                # Where a moving obstacle was: a trail cell if seen free after it left and not
                # under (or beside) where the obstacle stands at the end.
                if t_seen < covered[(fr, fc)] + cls.trail_delay:
                    continue
                if any(math.hypot(cx - ox, cy - oy) < rad + 2 * cls.free_margin
                       for ox, oy, rad in finals.values()):
                    continue
                trail_seen += 1
                if fused_occ[fr, fc]:
                    trail_bad += 1
                    trail_bad_cells.append((round(cx, 2), round(cy, 2)))
                continue
            free_seen += 1
            if fused_occ[fr, fc]:
                free_bad += 1
                free_bad_cells.append((round(cx, 2), round(cy, 2)))
        debug_image = rospy.get_param('~debug_image', '')
        if debug_image and draw:
            np.savez(debug_image + '.npz', fused=fused.data, fused_origin=(fused.ox, fused.oy),
                     world=world.data, truth=np.array(sorted(cls.msgs['truth'])))
            cls.draw(debug_image, world, fused, occupied, seen_wall, set(found_cells),
                     free_bad_cells, trail_bad_cells)
        return {
            'walls_seen': len(seen_wall), 'walls_found': found,
            'free_seen': free_seen, 'free_occupied': free_bad,
            'trail_seen': trail_seen, 'trail_occupied': trail_bad,
            'trail_occupied_cells': trail_bad_cells[:20],
            'free_occupied_cells': free_bad_cells[:20],
            'missed_wall_value_p10_p50_p90': missed_quantiles,
        }

    @staticmethod
    def draw(path, world, fused, occupied, seen_wall, found, free_bad, trail_bad):
        """A picture for tuning (~debug_image): the fused belief in grey on the true map's
        grid, true walls dark blue, seen walls green (found) or red (missed), occupied free
        cells magenta, occupied trail cells orange; 4 pixels per true cell, north up."""
        import cv2
        img = np.zeros((world.h, world.w, 3), np.uint8)
        rows, cols = np.mgrid[0:world.h, 0:world.w]
        xs, ys = world.centre(rows, cols)
        fr, fc = fused.index(xs, ys)
        inside = (fr >= 0) & (fr < fused.h) & (fc >= 0) & (fc < fused.w)
        value = np.full(rows.shape, -1)
        value[inside] = fused.data[fr[inside], fc[inside]]
        grey = np.where(value < 0, 128, 255 - value * 255 // 100).astype(np.uint8)
        img[..., 0] = img[..., 1] = img[..., 2] = grey
        img[occupied] = (120, 40, 40)
        for r, c in seen_wall:
            img[r, c] = (0, 200, 0) if (r, c) in found else (0, 0, 255)
        for cells, colour in ((free_bad, (255, 0, 255)), (trail_bad, (0, 140, 255))):
            for x, y in cells:
                r, c = world.index(x, y)
                img[max(0, r - 1):r + 2, max(0, c - 1):c + 2] = colour
        img = cv2.resize(img[::-1], (world.w * 4, world.h * 4), interpolation=cv2.INTER_NEAREST)
        cv2.imwrite(path, img)

    @staticmethod
    def find_tool(package, name):
        from catkin.find_in_workspaces import find_in_workspaces
        found = find_in_workspaces(['libexec'], project=package, path=name, first_match_only=True)
        return found[0] if found else ''

    @staticmethod
    def cells_in_disc(grid, x, y, radius):
        r0, c0 = grid.index(x - radius, y - radius)
        r1, c1 = grid.index(x + radius, y + radius)
        for r in range(int(r0), int(r1) + 1):
            for c in range(int(c0), int(c1) + 1):
                cx, cy = grid.centre(r, c)
                if math.hypot(cx - x, cy - y) <= radius:
                    yield (r, c)

    # -- checks ---------------------------------------------------------------------------
    def test_00_ran(self):
        self.assertGreaterEqual(self.sim_end, self.duration - 1.0,
                                'the simulation reached %.1f s only' % self.sim_end)
        self.assertIsNotNone(self.msgs['world'], 'no sim/world_map')
        self.assertIsNotNone(self.msgs['map'], 'no fused map on "map"')
        self.assertTrue(self.msgs['truth'], 'no ground truth')
        self.assertEqual(self.msgs['map'].header.frame_id, 'map')

    def test_01_trinary_map_and_get_map(self):
        """The default map (map_server's trinary mode) agrees with the probability layer, and
        ~static_map (nav_msgs/GetMap) returns it."""
        t = self.msgs['trinary']
        self.assertIsNotNone(t, 'no trinary map on environment_fusion/map')
        self.assertEqual(t.header.frame_id, 'map')
        self.assertIsNotNone(self.trinary_stats, 'the trinary map and the probability layer differ '
                             'in geometry')
        trinary, probability = grid_array(t), grid_array(self.msgs['map'])
        self.assertTrue(set(np.unique(trinary).tolist()) <= {-1, 0, 100})
        self.assertTrue(np.all(trinary[probability >= 65] == 100))
        self.assertTrue(np.all(trinary[(probability >= 0) & (probability <= 35)] == 0))
        self.assertTrue(np.all(trinary[probability < 0] == -1))
        self.assertGreater(int((trinary == 100).sum()), 100)
        got = rospy.ServiceProxy('environment_fusion/static_map', GetMap)().map
        self.assertEqual((got.info.width, got.info.height), (t.info.width, t.info.height))
        self.assertTrue(np.array_equal(grid_array(got), trinary))

    def test_trinary_map_read_as_costmap_and_amcl_shows_the_walls(self):
        """costmap_2d's static layer and amcl take only 100 as an obstacle: on the published
        map the walls are found and free space and trails are free as on the beliefs."""
        s = self.trinary_stats
        self.assertIsNotNone(s)
        self.assertGreater(s['walls_seen'], rospy.get_param('~min_walls_seen', 100), s)
        self.assertGreaterEqual(s['walls_found'] / s['walls_seen'],
                                rospy.get_param('~min_wall_fraction', 0.9), s)
        self.assertGreater(s['free_seen'], rospy.get_param('~min_free_seen', 500), s)
        self.assertLessEqual(s['free_occupied'] / s['free_seen'],
                             rospy.get_param('~max_free_occupied_fraction', 0.02), s)
        if not rospy.get_param('~check_trails', True):
            return
        self.assertGreater(s['trail_seen'], rospy.get_param('~min_trail_cells', 20), s)
        self.assertLessEqual(s['trail_occupied'] / s['trail_seen'],
                             rospy.get_param('~max_trail_occupied_fraction', 0.02), s)

    def test_robot_path_is_bounded(self):
        if not rospy.get_param('~check_path_bound', True):
            return
        path = self.msgs['path']
        self.assertIsNotNone(path, 'no environment_fusion/robot_path')
        bound = rospy.get_param('~path_max_poses', 2000)
        self.assertLessEqual(len(path.poses), bound)
        self.assertGreater(len(path.poses), 0.8 * bound)  # the route overflowed it
        stamps = [p.header.stamp.to_sec() for p in path.poses]
        self.assertEqual(stamps, sorted(stamps))
        # The oldest poses went: the newest is near the end of the route.
        self.assertGreater(stamps[-1], self.sim_end - 5.0)

    def test_walls_seen_are_occupied(self):
        self.assertIsNotNone(self.stats)
        s = self.stats
        self.assertGreater(s['walls_seen'], rospy.get_param('~min_walls_seen', 100), s)
        fraction = s['walls_found'] / s['walls_seen']
        self.assertGreaterEqual(fraction, rospy.get_param('~min_wall_fraction', 0.9), s)

    def test_free_seen_is_not_occupied(self):
        self.assertIsNotNone(self.stats)
        s = self.stats
        self.assertGreater(s['free_seen'], rospy.get_param('~min_free_seen', 500), s)
        fraction = s['free_occupied'] / s['free_seen']
        self.assertLessEqual(fraction, rospy.get_param('~max_free_occupied_fraction', 0.02), s)

    def test_moving_obstacle_leaves_no_trail(self):
        if not rospy.get_param('~check_trails', True):
            return
        self.assertIsNotNone(self.stats)
        s = self.stats
        self.assertGreater(s['trail_seen'], rospy.get_param('~min_trail_cells', 20), s)
        fraction = s['trail_occupied'] / s['trail_seen']
        self.assertLessEqual(fraction, rospy.get_param('~max_trail_occupied_fraction', 0.02), s)

    def save_and_get_map(self, name):
        """Saves the map (which republishes it, latched) and returns the published grid."""
        got = []
        sub = rospy.Subscriber('environment_fusion/map_probability', OccupancyGrid,
                               got.append)
        deadline = time.time() + 5.0
        while time.time() < deadline and not got:  # the latched one first
            time.sleep(0.05)
        seen = len(got)
        result = self.save(os.path.join(self.output_dir, name))
        self.assertTrue(result.success, result.message)
        deadline = time.time() + 5.0
        while time.time() < deadline and len(got) <= seen:  # then the one this save published
            time.sleep(0.05)
        sub.unregister()
        self.assertGreater(len(got), seen, 'no map published by the save')
        return grid_array(got[-1])

    def test_annul_withdraws_and_enable_restores(self):
        """Commands to a logical sensor (the clock is paused: no new readings): annulling the
        turrets (~annul_sensor) withdraws their evidence from the global map, enabling them sends their local
        map again and restores the very same map."""
        sensor = rospy.get_param('~annul_sensor', 'environment_turrets')
        if not sensor:
            return
        command = rospy.ServiceProxy(sensor + '/command', SensorCommand)
        # Readings fused since the last evidence message are still in the local map: annul and
        # enable once so that the global map holds all of it.
        self.assertTrue(command(command=SensorCommandRequest.ANNUL).success)
        self.assertTrue(command(command=SensorCommandRequest.ENABLE).success)
        time.sleep(0.5)
        before = self.save_and_get_map('before_annul')
        annul = command(command=SensorCommandRequest.ANNUL)
        self.assertTrue(annul.success, annul.message)
        self.assertEqual(annul.lifecycle, SensorStatus.LIFECYCLE_ANNULLED)
        time.sleep(0.5)  # the withdrawal reaches the fusion node
        annulled = self.save_and_get_map('annulled')
        occupied = lambda grid: int((grid >= self.occupied_value).sum())
        self.assertLess(occupied(annulled), occupied(before))
        enable = command(command=SensorCommandRequest.ENABLE)
        self.assertTrue(enable.success, enable.message)
        self.assertEqual(enable.lifecycle, SensorStatus.LIFECYCLE_ACTIVE)
        time.sleep(0.5)
        restored = self.save_and_get_map('restored')
        self.assertEqual(restored.shape, before.shape)
        self.assertTrue(np.array_equal(restored, before),
                        '%d cells differ' % int((restored != before).sum()))
        self.assertFalse(command(command=99).success)

    def test_saved_files_and_octomap(self):
        self.assertTrue(self.saved.success, self.saved.message)
        for ext in ('.pgm', '.yaml', '_probability.png', '_probability.yaml', '.bt', '.ot',
                    '.png'):
            path = self.prefix + ext
            self.assertIn(path, self.saved.files)
            self.assertTrue(os.path.isfile(path) and os.path.getsize(path) > 0, path)
        info = yaml.safe_load(open(self.prefix + '.yaml'))
        self.assertAlmostEqual(info['resolution'], self.msgs['map'].info.resolution, places=6)
        # The scale-mode PNG keeps the beliefs: grey 255 (1 - percent / 100), unknown
        # transparent; image row 0 is the map's top row.
        import cv2
        scale = yaml.safe_load(open(self.prefix + '_probability.yaml'))
        self.assertEqual(scale['mode'], 'scale')
        image = cv2.imread(self.prefix + '_probability.png', cv2.IMREAD_UNCHANGED)[::-1]
        probability = grid_array(self.msgs['map'])
        self.assertEqual(image.shape, probability.shape + (4,))
        known = probability >= 0
        self.assertTrue(np.array_equal(image[..., 3] == 255, known))
        percent = (255 - image[..., 0].astype(float)) / 2.55
        self.assertLessEqual(float(np.abs(percent - probability)[known].max()), 0.2)
        self.assertTrue(self.bt_check, '~bt_check (the fusion_core_bt_check tool) is not set')
        result = subprocess.run([self.bt_check, self.prefix + '.bt', self.prefix + '.yaml'],
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                timeout=60)
        self.assertEqual(result.returncode, 0, result.stdout)


if __name__ == '__main__':
    rostest.rosrun('fusion_bringup', 'environment_map_check', EnvironmentMapCheck)
