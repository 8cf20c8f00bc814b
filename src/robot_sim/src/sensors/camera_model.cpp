#include "robot_sim/sensors/camera_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "robot_sim/grid/grid_line_iterator.h"

namespace robot_sim {
namespace {

struct Colour {
  double r, g, b;
};
constexpr Colour kWall{205, 200, 185};
constexpr Colour kMoving{190, 70, 55};
constexpr Colour kFloor{120, 105, 90};
constexpr Colour kCeiling{235, 235, 240};

struct ColumnHit {
  bool hit = false;
  double depth = 0.0;  // along the optical axis
  double height = 0.0;
  double brightness = 1.0;
  bool moving = false;
};

}  // namespace

void renderCamera(const World& world, const Pose2& pose, const CameraParameters& p,
                  RandomStream& random, CameraFrame& frame, double offset, double extra_noise) {
  const int w = std::max(1, p.width), h = std::max(1, p.height);
  frame.width = w;
  frame.height = h;
  frame.name = p.name;
  frame.fx = frame.fy = (w / 2.0) / std::tan(p.field_of_view / 2.0);
  frame.cx = w / 2.0;
  frame.cy = h / 2.0;
  frame.rgb.assign(static_cast<std::size_t>(w) * h * 3, 0);
  frame.depth.assign(p.depth ? static_cast<std::size_t>(w) * h : 0,
                     std::numeric_limits<float>::quiet_NaN());

  // One luminance noise draw per pixel; a fault's extra noise adds in quadrature.
  const double noise = std::sqrt(p.noise_stddev * p.noise_stddev + extra_noise * extra_noise);
  const Eigen::Vector2d eye = pose.position();
  std::vector<ColumnHit> columns(w);
  for (int u = 0; u < w; ++u) {
    const double off = std::atan((frame.cx - (u + 0.5)) / frame.fx);  // left of centre: +
    const double a = pose.yaw + off;
    const Eigen::Vector2d end = eye + p.max_range * Eigen::Vector2d(std::cos(a), std::sin(a));
    for (GridLineIterator it(world.geometry(), eye, end); !it.isPastEnd(); ++it) {
      if (!world.occupied(*it)) continue;
      ColumnHit& c = columns[u];
      c.hit = true;
      c.depth = std::max(1e-3, it.distance() * std::cos(off));
      c.height = world.heightAt(*it);
      c.moving = world.movingObstacleAt(*it) >= 0;
      bool diffuse = false;
      const double incidence = world.incidence(*it, eye, diffuse);
      const double shade = diffuse ? 0.45 : 0.4 + 0.6 * std::cos(incidence);
      c.brightness = shade / (1.0 + it.distance() / 12.0);
      break;
    }
  }
  for (int u = 0; u < w; ++u) {
    const ColumnHit& c = columns[u];
    const double top = c.hit ? frame.cy - frame.fy * (c.height - p.z) / c.depth : frame.cy;
    const double bottom = c.hit ? frame.cy + frame.fy * p.z / c.depth : frame.cy;
    for (int v = 0; v < h; ++v) {
      const double row = v + 0.5;
      Colour col;
      float depth = std::numeric_limits<float>::quiet_NaN();
      if (c.hit && row >= top && row <= bottom) {
        const Colour base = c.moving ? kMoving : kWall;
        col = {base.r * c.brightness, base.g * c.brightness, base.b * c.brightness};
        depth = static_cast<float>(c.depth);
      } else if (row > bottom || (!c.hit && row > frame.cy)) {
        // Floor: fades with its distance below the horizon.
        const double d = frame.fy * p.z / std::max(1e-6, row - frame.cy);
        const double fade = 1.0 / (1.0 + d / 12.0);
        col = {kFloor.r * fade, kFloor.g * fade, kFloor.b * fade};
        depth = static_cast<float>(d);
      } else {
        col = kCeiling;
      }
      uint8_t* px = &frame.rgb[(static_cast<std::size_t>(v) * w + u) * 3];
      const double channel[3] = {col.r, col.g, col.b};
      const double n = offset + random.gaussian(noise);
      for (int k = 0; k < 3; ++k)
        px[k] = static_cast<uint8_t>(std::clamp(std::lround(channel[k] + n), 0L, 255L));
      if (p.depth) frame.depth[static_cast<std::size_t>(v) * w + u] = depth;
    }
  }
}

}  // namespace robot_sim
