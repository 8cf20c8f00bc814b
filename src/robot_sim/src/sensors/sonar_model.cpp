#include "robot_sim/sensors/sonar_model.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "fusion_core/environment/cone_iterator.h"
#include "robot_sim/grid/angular_shadow.h"

namespace robot_sim {
namespace {

constexpr double kNearestRange = 0.05;  // m: the amplitude law is not used nearer than this

// A convex polygon of at most 4 + 2 vertices (a square clipped by two half-planes).
struct Polygon {
  std::array<Eigen::Vector2d, 8> v;
  int n = 0;
};

// Keeps the part of `in` where a * p.x() + b * p.y() >= 0 (Sutherland-Hodgman, one edge).
Polygon clip(const Polygon& in, double a, double b) {
  Polygon out;
  for (int i = 0; i < in.n; ++i) {
    const Eigen::Vector2d& p = in.v[i];
    const Eigen::Vector2d& q = in.v[(i + 1) % in.n];
    const double fp = a * p.x() + b * p.y(), fq = a * q.x() + b * q.y();
    if (fp >= 0.0) out.v[out.n++] = p;
    if ((fp >= 0.0) != (fq >= 0.0)) out.v[out.n++] = p + (q - p) * (fp / (fp - fq));
  }
  return out;
}

// Nearest point of a segment to the origin.
Eigen::Vector2d nearestOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp(-a.dot(d) / len2, 0.0, 1.0) : 0.0;
  return a + t * d;
}

}  // namespace

double echoAmplitude(const SonarParameters& p, double range, double off_axis, bool diffuse) {
  const double r = std::max(range, kNearestRange);
  const double beam = p.half_angle > 0.0 ? off_axis / p.half_angle : 0.0;
  return p.echo_snr_1m_db - p.spreading_db_per_decade * std::log10(r) -
         p.absorption_db_per_m * 2.0 * (r - 1.0) - p.beam_edge_loss_db * beam * beam -
         (diffuse ? p.diffuse_loss_db : 0.0);
}

double detectionProbability(const SonarParameters& p, double amplitude_db) {
  if (!(p.amplitude_fluctuation_db > 0.0)) return amplitude_db > 0.0 ? 1.0 : 0.0;
  return 0.5 * std::erfc(-amplitude_db / (p.amplitude_fluctuation_db * std::sqrt(2.0)));
}

double beamWalkHalfAngle(const SonarParameters& p) {
  const double widest = std::min(2.0 * p.half_angle, degToRad(80.0));
  if (!(p.beam_edge_loss_db > 0.0)) return std::min(p.half_angle, widest);
  const double strongest =
      echoAmplitude(p, kNearestRange, 0.0, false) + 3.0 * p.amplitude_fluctuation_db;
  const double angle = p.half_angle * std::sqrt(std::max(0.0, strongest) / p.beam_edge_loss_db);
  return std::clamp(angle, std::min(p.half_angle, widest), widest);
}

std::vector<BeamCell> beamCells(const GridGeometry& g, const Pose2& pose, double half_angle,
                                double max_range,
                                const std::function<bool(const CellIndex&)>& keep) {
  std::vector<BeamCell> cells;
  if (!(half_angle > 0.0) || !(max_range > 0.0) || !pose.position().allFinite() ||
      !std::isfinite(pose.yaw))
    return cells;
  half_angle = std::min(half_angle, degToRad(80.0));  // a convex wedge: two half-planes
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  const double sh = std::sin(half_angle), ch = std::cos(half_angle);
  // Every square that meets the sector has its centre within half a diagonal of it, so inside
  // the cone whose edges are moved out by that much: the same half-angle, its apex moved back.
  const double half_diagonal = g.resolution() * std::sqrt(0.5);
  const double back = half_diagonal / sh;
  const fusion_core::environment::SensorPose widened{pose.x - back * c, pose.y - back * s,
                                                     pose.yaw};
  const double h = g.resolution() / 2;
  for (fusion_core::environment::ConeIterator it(g.cells(), widened, half_angle,
                                                 max_range + back + half_diagonal);
       !it.isPastEnd(); ++it) {
    const CellIndex cell = it->index;
    if (!keep(cell)) continue;
    const Eigen::Vector2d centre = g.centre(cell) - pose.position();
    BeamCell b;
    b.cell = cell;
    if (std::abs(centre.x()) <= h && std::abs(centre.y()) <= h) {  // the transducer is inside
      b.range = 0.0;
      b.point = pose.position();
      b.low = -half_angle;
      b.high = half_angle;
      cells.push_back(b);
      continue;
    }
    // The square in the beam's frame (u along the axis, v to the left), counter-clockwise.
    Polygon square;
    square.n = 4;
    const double corners[4][2] = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
    for (int k = 0; k < 4; ++k) {
      const double x = centre.x() + corners[k][0], y = centre.y() + corners[k][1];
      square.v[k] = {x * c + y * s, -x * s + y * c};
    }
    const Polygon inside = clip(clip(square, sh, -ch), sh, ch);  // v <= u tan, v >= -u tan
    if (inside.n < 3) continue;
    Eigen::Vector2d nearest = inside.v[0];
    b.low = half_angle;
    b.high = -half_angle;
    for (int k = 0; k < inside.n; ++k) {
      const Eigen::Vector2d q = nearestOnSegment(inside.v[k], inside.v[(k + 1) % inside.n]);
      if (q.squaredNorm() < nearest.squaredNorm()) nearest = q;
      if (inside.v[k].squaredNorm() > 1e-18) {
        const double a = std::atan2(inside.v[k].y(), inside.v[k].x());
        b.low = std::min(b.low, a);
        b.high = std::max(b.high, a);
      }
    }
    b.range = nearest.norm();
    if (b.range > max_range) continue;
    b.off_axis = std::atan2(nearest.y(), nearest.x());
    b.point = pose.position() +
              Eigen::Vector2d(nearest.x() * c - nearest.y() * s, nearest.x() * s + nearest.y() * c);
    b.low = std::max(b.low, -half_angle);
    b.high = std::min(b.high, half_angle);
    cells.push_back(b);
  }
  // The iterator's row order, then a stable sort: deterministic for equal ranges.
  std::stable_sort(cells.begin(), cells.end(),
                   [](const BeamCell& a, const BeamCell& b) { return a.range < b.range; });
  return cells;
}

Echo traceEcho(const World& world, const Pose2& pose, const SonarParameters& p,
               double fluctuation_db) {
  Echo echo;
  const double walk = beamWalkHalfAngle(p);
  const std::vector<BeamCell> cells =
      beamCells(world.geometry(), pose, walk, p.max_range,
                [&world](const CellIndex& c) { return world.occupied(c); });
  AngularShadow shadow(-walk, walk);
  for (const BeamCell& b : cells) {
    if (shadow.covers(b.low, b.high)) continue;  // hidden behind nearer cells
    shadow.add(b.low, b.high);
    bool diffuse = false;
    const double incidence = world.incidence(b.cell, pose.position(), diffuse);
    // A transducer against an obstacle (inside its cell) hears it whatever its orientation.
    if (diffuse || incidence <= p.critical_angle || b.range == 0.0) {
      const double amplitude = echoAmplitude(p, b.range, b.off_axis, diffuse) + fluctuation_db;
      if (amplitude > 0.0) {  // else too weak: the pulse goes on to farther surfaces
        echo.found = true;
        echo.too_close = b.range < p.min_range;
        echo.range = b.range;
        echo.point = b.point;
        echo.incidence = incidence;
        echo.off_axis = b.off_axis;
        echo.amplitude_db = amplitude;
        return echo;
      }
    }
    if (shadow.full()) break;
  }
  return echo;
}

Echo firePulse(const World& world, const Pose2& pose, const SonarParameters& p,
               RandomStream& random) {
  const double fluctuation = random.gaussian(p.amplitude_fluctuation_db);
  return traceEcho(world, pose, p, fluctuation);
}

SonarMeasurement measureSonar(const Echo& echo, double path_range, const SonarParameters& p,
                              RandomStream& random) {
  SonarMeasurement m;
  // Draw every random number in a fixed order, so that one reading's outcome never shifts
  // the noise of the next.
  const bool spurious = random.bernoulli(p.spurious_probability);
  const double spurious_range = random.uniform(p.min_range, p.max_range);
  const bool missed = random.bernoulli(p.miss_probability);
  const double noise = random.gaussian();
  double range = path_range + noise * (p.range_stddev + p.range_stddev_per_metre * path_range);
  // An echo that arrives while the receiver is blanked is detected when the blanking ends,
  // before any false echo could be: "too close", whatever the noise.
  if (echo.found && (echo.too_close || (!missed && range < p.min_range))) {
    m.echo = true;
    m.too_close = true;
    return m;
  }
  const bool real = echo.found && !missed && range <= p.max_range;
  // The receiver reports the first echo above its threshold: a false one may come first.
  if (spurious && (!real || spurious_range < range)) {
    range = spurious_range;
  } else if (!real) {
    return m;
  }
  m.echo = true;
  m.range = range;
  return m;
}

}  // namespace robot_sim
