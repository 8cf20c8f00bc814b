#include "sim_topics.h"

#include <fusion_msgs/FaultState.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>
#include <visualization_msgs/MarkerArray.h>

#include <cstring>

#include "ros_helpers.h"

namespace robot_sim {

using ros_helpers::stamp;

namespace {

nav_msgs::OccupancyGrid occupancyMessage(const OccupancyGrid& grid) {
  nav_msgs::OccupancyGrid m;
  m.header.frame_id = "map";
  const GridGeometry& g = grid.geometry();
  m.info.resolution = static_cast<float>(g.resolution());
  m.info.width = static_cast<uint32_t>(g.width());
  m.info.height = static_cast<uint32_t>(g.height());
  m.info.origin.position.x = g.origin().x();
  m.info.origin.position.y = g.origin().y();
  m.info.origin.orientation.w = 1.0;
  m.data.resize(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    const CellState s = grid.cells()[i];
    m.data[i] = s == CellState::kOccupied ? 100 : s == CellState::kFree ? 0 : -1;
  }
  return m;
}

geometry_msgs::Quaternion quaternionMessage(const Eigen::Quaterniond& q) {
  geometry_msgs::Quaternion m;
  m.x = q.x();
  m.y = q.y();
  m.z = q.z();
  m.w = q.w();
  return m;
}

geometry_msgs::TransformStamped mountTransform(const std::string& parent, const std::string& child,
                                               const Eigen::Vector3d& position,
                                               const Eigen::Quaterniond& rotation, ros::Time t) {
  geometry_msgs::TransformStamped m;
  m.header.stamp = t;
  m.header.frame_id = parent;
  m.child_frame_id = child;
  m.transform.translation.x = position.x();
  m.transform.translation.y = position.y();
  m.transform.translation.z = position.z();
  m.transform.rotation = quaternionMessage(rotation);
  return m;
}

}  // namespace

SimTopics::SimTopics(ros::NodeHandle& nh, const Simulator& simulator)
    : simulator_(simulator), base_frame_(simulator.robot().baseFrame()) {
  truth_ = nh.advertise<nav_msgs::Odometry>("sim/ground_truth", 50);
  world_map_ = nh.advertise<nav_msgs::OccupancyGrid>("sim/world_map", 1, true);
  prior_map_ = nh.advertise<nav_msgs::OccupancyGrid>("prior_map", 1, true);
  obstacles_ = nh.advertise<visualization_msgs::MarkerArray>("sim/obstacles", 5);
  faults_ = nh.advertise<fusion_msgs::FaultState>("sim/faults", 10, true);
  const RobotDescription& robot = simulator.robot();
  for (const auto& c : simulator.config().cameras) {
    const std::string ns = "camera/" + c.name;
    CameraTopics t;
    t.image = nh.advertise<sensor_msgs::Image>(ns + "/image_raw", 2);
    t.info = nh.advertise<sensor_msgs::CameraInfo>(ns + "/camera_info", 2);
    if (c.depth) t.depth = nh.advertise<sensor_msgs::Image>(ns + "/depth/image_raw", 2);
    // sim.yaml's cameras are robot.yaml's (loadSimConfig checks the names).
    for (std::size_t i = 0; i < robot.cameras.size(); ++i)
      if (robot.cameras[i].name == c.name) t.frame = robot.cameraOpticalFrame(i);
    cameras_[c.name] = t;
  }
  if (simulator.imu()) {
    imu_ = nh.advertise<sensor_msgs::Imu>("imu/data", 200);
    imu_frame_ = robot.frame_prefix + simulator.imu()->parameters().frame;
  }
  if (simulator.gnss()) {
    gnss_ = nh.advertise<sensor_msgs::NavSatFix>("gps/fix", 20);
    gnss_frame_ = robot.frame_prefix + simulator.gnss()->parameters().frame;
  }
  publishMounts();
  publishMaps();
}

void SimTopics::publishMounts() {
  std::vector<geometry_msgs::TransformStamped> mounts;
  const ros::Time t = stamp(simulator_.time());
  if (const ImuModel* imu = simulator_.imu())
    mounts.push_back(
        mountTransform(base_frame_, imu_frame_, imu->parameters().position, imu->mount(), t));
  if (const GnssModel* gnss = simulator_.gnss())
    mounts.push_back(mountTransform(base_frame_, gnss_frame_, gnss->parameters().position,
                                    Eigen::Quaterniond::Identity(), t));
  if (!mounts.empty()) static_tf_.sendTransform(mounts);
}

void SimTopics::onImu(const ImuReading& r) {
  sensor_msgs::Imu m;
  m.header.stamp = stamp(r.stamp);
  m.header.frame_id = imu_frame_;
  m.orientation = quaternionMessage(r.orientation);
  const double rp = r.roll_pitch_stddev * r.roll_pitch_stddev;
  const double g = r.gyro_stddev * r.gyro_stddev;
  m.orientation_covariance = {rp, 0, 0, 0, rp, 0, 0, 0, r.yaw_stddev * r.yaw_stddev};
  m.angular_velocity.x = r.angular_velocity.x();
  m.angular_velocity.y = r.angular_velocity.y();
  m.angular_velocity.z = r.angular_velocity.z();
  m.angular_velocity_covariance = {g, 0, 0, 0, g, 0, 0, 0, g};
  m.linear_acceleration_covariance[0] = -1;  // REP-145: no accelerometer
  imu_.publish(m);
}

void SimTopics::onGnss(const GnssReading& r) {
  sensor_msgs::NavSatFix m;
  m.header.stamp = stamp(r.stamp);
  m.header.frame_id = gnss_frame_;
  m.status.status = sensor_msgs::NavSatStatus::STATUS_FIX;
  m.status.service = sensor_msgs::NavSatStatus::SERVICE_GPS;
  m.latitude = r.position.latitude;
  m.longitude = r.position.longitude;
  m.altitude = r.position.altitude;
  const double h = r.horizontal_stddev * r.horizontal_stddev;
  m.position_covariance = {h, 0, 0, 0, h, 0, 0, 0, r.vertical_stddev * r.vertical_stddev};
  m.position_covariance_type = sensor_msgs::NavSatFix::COVARIANCE_TYPE_DIAGONAL_KNOWN;
  gnss_.publish(m);
}

void SimTopics::publishMaps() {
  nav_msgs::OccupancyGrid world = occupancyMessage(simulator_.description().truth);
  nav_msgs::OccupancyGrid prior = occupancyMessage(simulator_.description().prior);
  world.header.stamp = prior.header.stamp = stamp(simulator_.time());
  world_map_.publish(world);
  prior_map_.publish(prior);
}

void SimTopics::onTruth(const TruthSample& s) {
  nav_msgs::Odometry m;
  m.header.stamp = stamp(s.stamp);
  m.header.frame_id = "map";
  m.child_frame_id = "truth/" + base_frame_;
  m.pose.pose.position.x = s.pose.x;
  m.pose.pose.position.y = s.pose.y;
  m.pose.pose.orientation = ros_helpers::yawQuaternion(s.pose.yaw);
  m.twist.twist.linear.x = s.linear;
  m.twist.twist.angular.z = s.angular;
  truth_.publish(m);
  tf_.sendTransform(ros_helpers::planarTransform("map", m.child_frame_id, s.pose.x, s.pose.y, 0.0,
                                                 s.pose.yaw, m.header.stamp));
  if (s.stamp - last_markers_ >= 0.1) {  // 10 Hz is plenty for rviz
    last_markers_ = s.stamp;
    publishObstacles(s);
  }
}

void SimTopics::publishObstacles(const TruthSample& s) {
  visualization_msgs::MarkerArray array;
  const auto& obstacles = simulator_.world().obstacles();
  for (std::size_t i = 0; i < obstacles.size() && i < s.obstacles.size(); ++i) {
    const MovingObstacleSpec& spec = obstacles[i].spec();
    visualization_msgs::Marker m;
    m.header.stamp = stamp(s.stamp);
    m.header.frame_id = "map";
    m.ns = "moving_obstacles";
    m.id = static_cast<int>(i);
    const bool circle = spec.shape == MovingObstacleSpec::Shape::kCircle;
    m.type = circle ? visualization_msgs::Marker::CYLINDER : visualization_msgs::Marker::CUBE;
    m.pose.position.x = s.obstacles[i].x;
    m.pose.position.y = s.obstacles[i].y;
    m.pose.position.z = spec.height / 2;
    m.pose.orientation = ros_helpers::yawQuaternion(s.obstacles[i].yaw);
    m.scale.x = circle ? 2 * spec.radius : spec.length;
    m.scale.y = circle ? 2 * spec.radius : spec.width;
    m.scale.z = spec.height;
    m.color.r = 0.8f;
    m.color.g = 0.3f;
    m.color.b = 0.2f;
    m.color.a = 0.9f;
    m.text = spec.name;
    array.markers.push_back(m);
  }
  const auto& emitters = simulator_.beacons().emitters();
  for (std::size_t i = 0; i < emitters.size(); ++i) {
    visualization_msgs::Marker m;
    m.header.stamp = stamp(s.stamp);
    m.header.frame_id = "map";
    m.ns = "beacon_emitters";
    m.id = static_cast<int>(i);
    m.type = visualization_msgs::Marker::SPHERE;
    m.pose.position.x = emitters[i].position.x();
    m.pose.position.y = emitters[i].position.y();
    m.pose.position.z = emitters[i].position.z();
    m.pose.orientation.w = 1.0;
    m.scale.x = m.scale.y = m.scale.z = 0.2;
    m.color.g = 0.8f;
    m.color.b = 0.9f;
    m.color.a = 1.0f;
    m.text = emitters[i].name;
    array.markers.push_back(m);
  }
  obstacles_.publish(array);
}

void SimTopics::onCamera(const CameraFrame& f) {
  const auto it = cameras_.find(f.name);
  if (it == cameras_.end()) return;
  const ros::Time t = stamp(f.stamp);
  sensor_msgs::Image image;
  image.header.stamp = t;
  image.header.frame_id = it->second.frame;
  image.width = static_cast<uint32_t>(f.width);
  image.height = static_cast<uint32_t>(f.height);
  image.encoding = "rgb8";
  image.step = image.width * 3;
  image.data = f.rgb;
  it->second.image.publish(image);

  sensor_msgs::CameraInfo info;
  info.header = image.header;
  info.width = image.width;
  info.height = image.height;
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);
  info.K = {f.fx, 0, f.cx, 0, f.fy, f.cy, 0, 0, 1};
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {f.fx, 0, f.cx, 0, 0, f.fy, f.cy, 0, 0, 0, 1, 0};
  it->second.info.publish(info);

  if (!f.depth.empty() && it->second.depth) {
    sensor_msgs::Image depth;
    depth.header = image.header;
    depth.width = image.width;
    depth.height = image.height;
    depth.encoding = "32FC1";
    depth.step = image.width * 4;
    depth.data.resize(f.depth.size() * 4);
    std::memcpy(depth.data.data(), f.depth.data(), depth.data.size());
    it->second.depth.publish(depth);
  }
}

void SimTopics::onFaults(const FaultState& state) {
  fusion_msgs::FaultState m;
  m.header.stamp = stamp(state.stamp);
  for (const auto& f : state.active) {
    fusion_msgs::SensorFault sf;
    sf.sensor = f.sensor;
    sf.type = toString(f.type);
    sf.value = f.value;
    sf.direction = f.type == FaultType::kLinkCut ? toString(f.direction) : "";
    sf.start = stamp(f.start);
    sf.end = stamp(f.end);
    m.active.push_back(sf);
  }
  for (const auto& l : state.links) {
    fusion_msgs::LinkState ls;
    ls.name = l.name;
    ls.incoming_up = l.incoming_up;
    ls.outgoing_up = l.outgoing_up;
    m.links.push_back(ls);
  }
  faults_.publish(m);
}

}  // namespace robot_sim
