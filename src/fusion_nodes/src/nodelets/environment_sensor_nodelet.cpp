// Thin ROS adapter of one environment logical sensor's node (thesis 4.5.1 "sensor node", Ch. 5
// nodoBayes): readings (sensor_msgs/Range per transducer, a depth image, a sensor_msgs/LaserScan
// or a horizontal slice of a sensor_msgs/PointCloud2), each waiting in a bounded queue for its
// transforms (environment_reading_queue.h) -> the sensor's LocalMap (fusion_core::environment) ->
// fusion_msgs/CellEvidence with the lambda messages of the changed cells, every publish_period.
// Also its life cycle (fusion_msgs/SensorStatus), a command service (fusion_msgs/SensorCommand) and
// diagnostics with every rejection counted.
#include <diagnostic_updater/diagnostic_updater.h>
#include <fusion_core/environment/environment_map_config.h>
#include <fusion_core/environment/environment_models.h>
#include <fusion_core/environment/local_map.h>
#include <fusion_core/environment/scan_evidence.h>
#include <fusion_core/environment/sonar_evidence.h>
#include <fusion_msgs/CellEvidence.h>
#include <fusion_msgs/FaultState.h>
#include <fusion_msgs/SensorCommand.h>
#include <fusion_msgs/SensorStatus.h>
#include <fusion_msgs/TurretCommand.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/Range.h>
#include <tf2/exceptions.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <pluginlib/class_list_macros.hpp>

#include "fusion_nodes/environment_conversions.h"
#include "fusion_nodes/environment_reading_queue.h"
#include "robot_driver/config/robot_description.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace fusion_nodes {

namespace env = fusion_core::environment;

class EnvironmentSensorNodelet : public nodelet::Nodelet {
 private:
  // Rejections the adapter counts itself (the evidence builders count the rest).
  struct Counts {
    std::uint64_t readings = 0;
    std::uint64_t annulled = 0;
    std::uint64_t link_down = 0;
    std::uint64_t bad_image = 0;
    std::uint64_t beyond_mapping_range = 0;
    std::uint64_t messages = 0;
    std::uint64_t cells_sent = 0;
    std::uint64_t turret_commands = 0;
    std::uint64_t turret_failures = 0;
  };

  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    const std::string node_name = getName();
    sensor_ = pnh.param<std::string>("sensor", node_name.substr(node_name.rfind('/') + 1));
    kind_ = pnh.param<std::string>("kind", "sonar");
    map_frame_ = pnh.param<std::string>("map_frame", "map");
    pose_frame_ = pnh.param<std::string>("pose_frame", "truth/base_link");
    base_frame_ = pnh.param<std::string>("base_frame", "base_link");
    publish_period_ = positive(pnh, "publish_period", 0.5);
    ReadingQueueParams queue;  // its defaults are the parameters' defaults
    queue.max_age_s = positive(pnh, "max_stamp_age", queue.max_age_s);
    queue.tf_wait_s = positive(pnh, "tf_wait", queue.tf_wait_s);
    queue.future_tolerance_s = pnh.param("future_tolerance_s", queue.future_tolerance_s);
    const int max_pending = pnh.param("max_pending", static_cast<int>(queue.capacity));
    if (max_pending < 1) throw std::invalid_argument("~max_pending must be >= 1");
    queue.capacity = static_cast<std::size_t>(max_pending);
    pending_ = std::make_unique<ReadingQueue<Pending>>(queue);  // throws naming a bad value
    silence_timeout_ = positive(pnh, "silence_timeout", 5.0);
    forgetting_interval_ = pnh.param("forgetting_interval", 0.0);
    if (!(forgetting_interval_ >= 0.0) || !std::isfinite(forgetting_interval_)) {
      ROS_ERROR("~forgetting_interval must be finite and >= 0, got %f; using 0",
                forgetting_interval_);
      forgetting_interval_ = 0.0;
    }
    mapping_range_ = pnh.param("mapping_range", 0.0);
    far_echo_is_free_ = pnh.param("far_echo_is_free", true);
    link_ = pnh.param<std::string>("link", sensor_);
    if (kind_ != "sonar" && kind_ != "vision" && kind_ != "laser_scan" && kind_ != "point_cloud") {
      NODELET_FATAL("%s: ~kind must be sonar, vision, laser_scan or point_cloud, got '%s'",
                    sensor_.c_str(), kind_.c_str());
      throw std::invalid_argument(
          "EnvironmentSensor: ~kind must be sonar, vision, laser_scan or point_cloud");
    }
    loadModels(pnh);

    tf_buffer_ = std::make_unique<tf2_ros::Buffer>(ros::Duration(30.0));
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);

    evidence_pub_ = nh.advertise<fusion_msgs::CellEvidence>(
        pnh.param<std::string>("evidence_topic", "environment/evidence"), 10);
    status_pub_ = nh.advertise<fusion_msgs::SensorStatus>(
        pnh.param<std::string>("status_topic", "environment/sensor_status"), 10, true);
    command_srv_ = pnh.advertiseService("command", &EnvironmentSensorNodelet::onCommand, this);
    fault_sub_ = nh.subscribe("sim/faults", 5, &EnvironmentSensorNodelet::onFaults, this);

    if (kind_ == "sonar") {
      std::vector<std::string> topics = rangeTopics(pnh);
      if (topics.empty()) {
        NODELET_WARN("%s: ~range_topics is empty: this sensor will receive nothing",
                     sensor_.c_str());
      }
      for (const auto& topic : topics) {
        range_subs_.push_back(nh.subscribe(topic, 50, &EnvironmentSensorNodelet::onRange, this));
      }
    } else if (kind_ == "vision") {
      rows_ = pnh.param("rows", 5);
      column_step_ = std::max(1, pnh.param("column_step", 4));
      depth_sub_ =
          nh.subscribe(pnh.param<std::string>("depth_topic", "camera/left/depth/image_raw"), 2,
                       &EnvironmentSensorNodelet::onDepth, this);
      info_sub_ =
          nh.subscribe(pnh.param<std::string>("camera_info_topic", "camera/left/camera_info"), 2,
                       &EnvironmentSensorNodelet::onCameraInfo, this);
    } else if (kind_ == "laser_scan") {
      scan_sub_ = nh.subscribe(pnh.param<std::string>("scan_topic", "scan"), 5,
                               &EnvironmentSensorNodelet::onLaserScan, this);
    } else {
      slice_.min_height = pnh.param("slice_min_height_m", 0.1);
      slice_.max_height = pnh.param("slice_max_height_m", 1.0);
      slice_.beams = pnh.param("slice_beams", 360);
      slice_.half_span = pnh.param("slice_half_span_deg", 180.0) * M_PI / 180.0;
      if (!(slice_.min_height <= slice_.max_height) || slice_.beams < 1 ||
          !(slice_.half_span > 0.0 && slice_.half_span <= M_PI)) {
        throw std::invalid_argument(
            "~slice_min_height_m <= ~slice_max_height_m, ~slice_beams >= 1 and "
            "~slice_half_span_deg in (0, 180] are required");
      }
      cloud_sub_ = nh.subscribe(pnh.param<std::string>("cloud_topic", "points"), 2,
                                &EnvironmentSensorNodelet::onPointCloud, this);
    }

    setUpSweeps(nh, pnh);

    diagnostics_ = std::make_unique<diagnostic_updater::Updater>(nh, pnh, getName());
    diagnostics_->setHardwareID("environment_fusion/" + sensor_);
    diagnostics_->add("environment sensor " + sensor_, this, &EnvironmentSensorNodelet::diagnose);
    diagnostics_timer_ = nh.createTimer(ros::Duration(1.0),
                                        [this](const ros::TimerEvent&) { diagnostics_->update(); });
    publish_timer_ = nh.createTimer(ros::Duration(publish_period_),
                                    &EnvironmentSensorNodelet::onPublishTimer, this);
    pending_timer_ = nh.createTimer(ros::Duration(std::min(0.1, queue.tf_wait_s / 4)),
                                    [this](const ros::TimerEvent&) {
                                      std::lock_guard<std::mutex> lock(mutex_);
                                      processPending();
                                    });
    {
      std::lock_guard<std::mutex> lock(mutex_);  // readings may already be arriving
      if (lifecycle_ == fusion_msgs::SensorStatus::LIFECYCLE_CREATED) {
        publishStatus("waiting for the first reading");
      }
    }
    NODELET_INFO(
        "%s: %s sensor, model '%s', forgetting tau0 %.1f s, no echo %s, pose %s -> %s + %s -> "
        "sensor",
        sensor_.c_str(), kind_.c_str(), model_name_.c_str(), local_params_.forgetting.time_constant,
        geometry_config_.no_echo_is_free ? "clears the cone" : "ignored", map_frame_.c_str(),
        pose_frame_.c_str(), base_frame_.c_str());
  }

  // ~range_topics, or with ~range_sensors (belt or turrets) and ~robot_file (robot.yaml) the
  // Range topics of every belt transducer or turret receiver the robot's description lists.
  std::vector<std::string> rangeTopics(ros::NodeHandle& pnh) {
    std::vector<std::string> topics;
    std::string sensors;
    if (!pnh.getParam("range_sensors", sensors)) {
      pnh.getParam("range_topics", topics);
      return topics;
    }
    if (pnh.hasParam("range_topics"))
      throw std::invalid_argument("~range_topics and ~range_sensors exclude each other");
    std::string robot_file;
    if (!pnh.getParam("robot_file", robot_file))
      throw std::invalid_argument("~range_sensors needs ~robot_file (robot.yaml)");
    const auto robot = robot_driver::config::loadRobotDescription(robot_file);
    if (sensors == "belt") return robot.beltTopics();
    if (sensors == "turrets") return robot.turretTopics();
    throw std::invalid_argument("~range_sensors must be belt or turrets, not '" + sensors + "'");
  }

  // The sensor node forwards commands to its physical sensor (thesis 4.5.1): a turret sweeps
  // the angles of ~sweep_deg/<turret name> (from its zero step, back and forth, one step every
  // ~sweep_period s) through the driver's turret command service; the names are robot.yaml's
  // (~robot_file), which gives the turret's index.
  void setUpSweeps(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    XmlRpc::XmlRpcValue sweeps;
    if (!pnh.getParam("sweep_deg", sweeps)) return;
    if (sweeps.getType() != XmlRpc::XmlRpcValue::TypeStruct)
      throw std::invalid_argument("~sweep_deg must map turret names to lists of angles");
    std::string robot_file;
    if (!pnh.getParam("robot_file", robot_file))
      throw std::invalid_argument("~sweep_deg needs ~robot_file (robot.yaml)");
    const auto robot = robot_driver::config::loadRobotDescription(robot_file);
    for (const auto& entry : sweeps) {
      const std::string param = "sweep_deg/" + entry.first;
      const auto& units = robot.turrets.units;
      const auto unit = std::find_if(units.begin(), units.end(),
                                     [&](const auto& u) { return u.name == entry.first; });
      if (unit == units.end())
        throw std::invalid_argument("~" + param + ": " + robot_file + " has no such turret");
      std::vector<double> angles;
      if (!readNumbers(pnh, param, angles) || angles.empty()) continue;
      Sweep sweep;
      sweep.turret = static_cast<std::uint8_t>(unit - units.begin());
      for (double a : angles) {
        if (!std::isfinite(a)) throw std::invalid_argument("~" + param + ": NaN");
        sweep.angles.push_back(a * M_PI / 180.0);
      }
      sweeps_.push_back(sweep);
    }
    if (sweeps_.empty()) return;
    turret_client_ = nh.serviceClient<fusion_msgs::TurretCommand>(
        pnh.param<std::string>("turret_service", "sonar/turret_command"));
    // The driver's service blocks until the board acknowledges (up to its command_timeout):
    // the calls run on a thread of their own, never on the manager's callback threads.
    const double period = positive(pnh, "sweep_period", 0.6);
    sweep_thread_ = std::thread([this, period] {
      ros::Time next = ros::Time::now();
      while (!stop_sweeping_ && ros::ok()) {
        const ros::Time now = ros::Time::now();
        if (now.isZero() || now < next) {  // ROS time: a paused simulation waits here
          std::this_thread::sleep_for(std::chrono::milliseconds(5));
          continue;
        }
        next = now + ros::Duration(period);
        sweepStep();
      }
    });
  }

 public:
  ~EnvironmentSensorNodelet() override {
    stop_sweeping_ = true;
    if (sweep_thread_.joinable()) sweep_thread_.join();
  }

 private:
  void sweepStep() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (lifecycle_ == fusion_msgs::SensorStatus::LIFECYCLE_REMOVED) return;
    }
    for (Sweep& sweep : sweeps_) {
      const int n = static_cast<int>(sweep.angles.size());
      if (n > 1) {  // back and forth: 0 1 .. n-1 n-2 .. 1 0 1 ..
        if (sweep.next + sweep.direction < 0 || sweep.next + sweep.direction >= n) {
          sweep.direction = -sweep.direction;
        }
      } else if (sweep.done) {
        continue;  // a single angle: pointed once
      }
      fusion_msgs::TurretCommand command;
      command.request.turret = sweep.turret;
      command.request.command = fusion_msgs::TurretCommand::Request::COMMAND_POINT_TO;
      command.request.angle = sweep.angles[static_cast<std::size_t>(sweep.next)];
      const bool ok = turret_client_.call(command) && command.response.success;
      std::lock_guard<std::mutex> lock(mutex_);
      ++counts_.turret_commands;
      if (!ok) {
        ++counts_.turret_failures;  // the driver is not up yet, or refused: retried next time
        continue;
      }
      sweep.done = true;
      if (n > 1) sweep.next += sweep.direction;
    }
  }

  // A list of numbers, ints or doubles as YAML writes them (getParam's vector<double> refuses
  // ints). False if unset; throws std::invalid_argument if it is not a list of numbers.
  static bool readNumbers(ros::NodeHandle& pnh, const std::string& name, std::vector<double>& out) {
    XmlRpc::XmlRpcValue value;
    if (!pnh.getParam(name, value)) return false;
    if (value.getType() != XmlRpc::XmlRpcValue::TypeArray) {
      throw std::invalid_argument("~" + name + " must be a list of numbers");
    }
    out.clear();
    for (int i = 0; i < value.size(); ++i) {
      if (value[i].getType() == XmlRpc::XmlRpcValue::TypeInt) {
        out.push_back(static_cast<int>(value[i]));
      } else if (value[i].getType() == XmlRpc::XmlRpcValue::TypeDouble) {
        out.push_back(static_cast<double>(value[i]));
      } else {
        throw std::invalid_argument("~" + name + " must be a list of numbers");
      }
    }
    return true;
  }

  static double positive(ros::NodeHandle& pnh, const std::string& name, double fallback) {
    double value = pnh.param(name, fallback);
    if (!(value > 0.0) || !std::isfinite(value)) {
      ROS_ERROR("~%s must be positive and finite, got %f; using %f", name.c_str(), value, fallback);
      value = fallback;
    }
    return value;
  }

  // The map geometry and evidence parameters (fusion_core config/environment_map.yaml) and the
  // sensor model with its forgetting factor (config/environment_models.yaml).
  void loadModels(ros::NodeHandle& pnh) {
    const std::string map_config = pnh.param<std::string>("map_config", "");
    const std::string models_file = pnh.param<std::string>("models_file", "");
    model_name_ = pnh.param<std::string>("model", kind_ == "sonar" ? "sonar_ring" : "vision");
    try {
      config_ = map_config.empty() ? env::EnvironmentMapConfig::thesisDefaults()
                                   : env::loadEnvironmentMapConfig(map_config);
      if (models_file.empty()) throw std::invalid_argument("~models_file is not set");
      const env::EnvironmentModels models = env::loadEnvironmentModels(models_file);
      settings_ = models.sensor(model_name_);
      // Adapter-level overrides (environment_fusion.yaml documents why they are set).
      env::EvidenceGeometryConfig& geometry = kind_ == "sonar" ? config_.sonar : config_.vision;
      pnh.getParam("no_echo_is_free", geometry.no_echo_is_free);
      double arc = 0.0;
      if (pnh.getParam("arc_thickness", arc)) {
        if (!(arc >= 0.0) || !std::isfinite(arc)) {
          throw std::invalid_argument("~arc_thickness must be >= 0 and finite");
        }
        geometry.arc_thickness = arc;
      }
      // The range evidence's limits for scans (depth, laser, cloud; a Range carries its own).
      pnh.getParam("min_range_m", geometry.min_range);
      pnh.getParam("max_range_m", geometry.max_range);
      if (!(geometry.min_range >= 0.0) || !std::isfinite(geometry.max_range) ||
          !(geometry.max_range > geometry.min_range)) {
        throw std::invalid_argument("~min_range_m / ~max_range_m: need 0 <= min < max, finite");
      }
      geometry_config_ = geometry;
      evidence_params_ = config_.evidenceParams(geometry_config_, settings_);
      std::vector<double> free_reading;
      if (readNumbers(pnh, "free_reading", free_reading)) {
        if (free_reading.size() != 2) {
          throw std::invalid_argument("~free_reading must be [lambda(occupied), lambda(free)]");
        }
        evidence_params_.free = env::Likelihood{free_reading[0], free_reading[1]};
      }
      evidence_params_.validate("~free_reading / ~arc_thickness");
      // The sensor's own forgetting factor and the evidence bound are its model's.
      local_params_ = config_.localParams(models, settings_);
      double tau = 0.0;
      if (pnh.getParam("forgetting_time_constant", tau)) {
        local_params_.forgetting.time_constant = tau > 0.0 ? tau : INFINITY;
      }
      resetLocalMap();
    } catch (const std::exception& e) {
      NODELET_FATAL("%s: cannot load the sensor model: %s", sensor_.c_str(), e.what());
      throw;
    }
  }

  void resetLocalMap() {
    local_map_ = std::make_unique<env::LocalMap>(config_.grid.geometry(), local_params_);
    // As EnvironmentMapConfig::sonarEvidence / visionEvidence, with the overridden parameters.
    // A reading wider or longer than this table extends it (counted: "table extensions"); a
    // laser or a cloud slice starts with every direction.
    const bool all_round = kind_ == "laser_scan" || kind_ == "point_cloud";
    auto lookup = env::ReliabilityLookup::fromModel(
        settings_.model, geometry_config_.max_range + geometry_config_.arc_thickness,
        all_round ? M_PI : 0.5 * geometry_config_.field_of_view);
    if (kind_ == "sonar") {
      sonar_ = std::make_unique<env::SonarEvidence>(evidence_params_, lookup);
      // An echo beyond the mapping range: free space up to it, no arc.
      env::RangeEvidenceParams far = evidence_params_;
      far.no_echo_is_free = true;
      far_sonar_ = std::make_unique<env::SonarEvidence>(far, std::move(lookup));
    } else {
      vision_ = std::make_unique<env::VisionScanEvidence>(evidence_params_, std::move(lookup));
    }
  }

  // -- readings ---------------------------------------------------------------------------
  // A reading waiting for its transforms: fuse(robot, mount) assimilates it with map ->
  // pose_frame (robot) and base_frame -> its frame (mount) at its stamp.
  struct Pending {
    std::string frame;
    ros::Time stamp;
    std::function<void(const tf2::Transform& robot, const tf2::Transform& mount)> fuse;
  };

  // Queues a reading (life cycle, link, age and stamp checks first), then fuses what can be.
  void enqueue(Pending pending) {
    ++counts_.readings;
    last_reading_ = ros::Time::now();
    if (lifecycle_ == fusion_msgs::SensorStatus::LIFECYCLE_REMOVED) return;
    if (!incoming_up_) {
      ++counts_.link_down;
      return;
    }
    const ros::Time now = ros::Time::now();
    const ros::Time stamp = pending.stamp;
    const Admission admission = pending_->push(std::move(pending), stamp.toSec(), now.toSec());
    if (admission != Admission::kQueued) {
      NODELET_WARN_THROTTLE(5.0, "%s: rejected a reading stamped %.3f at %.3f (%s)",
                            sensor_.c_str(), stamp.toSec(), now.toSec(),
                            admission == Admission::kStale ? "stale" : "in the future");
      return;
    }
    processPending();
  }

  void processPending() {
    const std::uint64_t untransformable = pending_->counts().untransformable;
    pending_->process(ros::Time::now().toSec(), [this](const Pending& p) {
      tf2::Transform robot, mount;
      std::string error;
      if (!sensorPose(p.frame, p.stamp, robot, mount, error)) {
        last_tf_error_ = error;
        return false;
      }
      p.fuse(robot, mount);
      return true;
    });
    if (pending_->counts().untransformable != untransformable) {
      NODELET_WARN_THROTTLE(5.0, "%s: no pose for a reading within tf_wait: %s", sensor_.c_str(),
                            last_tf_error_.c_str());
    }
  }

  void onRange(const sensor_msgs::Range::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    enqueue({msg->header.frame_id, msg->header.stamp,
             [this, msg](const tf2::Transform& robot, const tf2::Transform& mount) {
               assimilateRange(*msg, planarPoseOf(robot * mount, tf2::Vector3(1, 0, 0)));
             }});
  }

  void assimilateRange(const sensor_msgs::Range& msg, const PlanarPose& pose) {
    env::RangeReading reading;
    reading.range = msg.range;
    reading.field_of_view = msg.field_of_view;
    reading.min_range = msg.min_range;
    reading.max_range = msg.max_range;
    // Within the mapping range only: a far cone's arc smears over metres. An echo beyond it
    // says the cone is free up to it (far_echo_is_free) or nothing.
    env::SonarEvidence* evidence = sonar_.get();
    // Readings outside the sensor's own limits go to the evidence builder, which rejects them.
    const bool valid = reading.range == std::numeric_limits<double>::infinity() ||
                       (reading.range >= reading.min_range && reading.range <= reading.max_range);
    if (mapping_range_ > 0.0 && reading.max_range > mapping_range_ && valid) {
      if (std::isfinite(reading.range) && reading.range > mapping_range_) {
        ++counts_.beyond_mapping_range;
        if (!far_echo_is_free_) return;
        evidence = far_sonar_.get();
        reading.range = std::numeric_limits<double>::infinity();
      } else if (reading.range == reading.max_range) {
        reading.range = std::numeric_limits<double>::infinity();  // no echo
      }
      reading.max_range = mapping_range_;
    }
    reading.pose = env::SensorPose{pose.x, pose.y, pose.yaw};
    const env::ReadingStatus status = local_map_->assimilate(*evidence, reading);
    noteMeasurement(msg.header.stamp, status == env::ReadingStatus::kAccepted ||
                                          status == env::ReadingStatus::kNoEcho);
  }

  void onCameraInfo(const sensor_msgs::CameraInfo::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    camera_info_ = msg;
  }

  void onDepth(const sensor_msgs::Image::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!camera_info_) {
      ++counts_.readings;
      ++counts_.bad_image;
      return;
    }
    enqueue({msg->header.frame_id, msg->header.stamp,
             [this, msg, info = camera_info_](const tf2::Transform& robot,
                                              const tf2::Transform& mount) {
               PlanarScan scan;
               std::string error;
               const int beams = std::max(2, static_cast<int>(msg->width) / column_step_);
               if (!depthImageToScan(*msg, *info, rows_, beams, scan, error)) {
                 rejectScan("depth image", error);
                 return;
               }
               // The optical axis is z.
               assimilateScan(scan, planarPoseOf(robot * mount, tf2::Vector3(0, 0, 1)),
                              msg->header.stamp);
             }});
  }

  void onLaserScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    enqueue({msg->header.frame_id, msg->header.stamp,
             [this, msg](const tf2::Transform& robot, const tf2::Transform& mount) {
               PlanarScan scan;
               std::string error;
               if (!laserScanToScan(*msg, scan, error)) {
                 rejectScan("laser scan", error);
                 return;
               }
               const tf2::Transform sensor = robot * mount;
               orientScan(sensor, scan);
               assimilateScan(scan, planarPoseOf(sensor, tf2::Vector3(1, 0, 0)), msg->header.stamp);
             }});
  }

  void onPointCloud(const sensor_msgs::PointCloud2::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    enqueue({msg->header.frame_id, msg->header.stamp,
             [this, msg](const tf2::Transform& robot, const tf2::Transform& mount) {
               PlanarScan scan;
               std::string error;
               if (!pointCloudToScan(*msg, mount, slice_, scan, error)) {
                 rejectScan("point cloud", error);
                 return;
               }
               assimilateScan(scan, planarPoseOf(robot * mount, tf2::Vector3(1, 0, 0)),
                              msg->header.stamp);
             }});
  }

  void rejectScan(const char* what, const std::string& error) {
    ++counts_.bad_image;
    NODELET_WARN_THROTTLE(5.0, "%s: rejected a %s: %s", sensor_.c_str(), what, error.c_str());
  }

  // A planar scan through the range-scan evidence: within the sensor's limits (its own, if it
  // states them, within ~min_range_m / ~max_range_m) and the mapping range; a range beyond
  // them is no echo.
  void assimilateScan(PlanarScan& scan, const PlanarPose& pose, const ros::Time& stamp) {
    env::RangeScan range_scan;
    range_scan.pose = env::SensorPose{pose.x, pose.y, pose.yaw};
    range_scan.angle_min = scan.angle_min;
    range_scan.angle_increment = scan.angle_increment;
    range_scan.ranges = scan.ranges.data();
    range_scan.count = scan.ranges.size();
    range_scan.min_range = std::max(geometry_config_.min_range, scan.range_min);
    range_scan.max_range = std::min(geometry_config_.max_range, scan.range_max);
    if (mapping_range_ > 0.0) range_scan.max_range = std::min(mapping_range_, range_scan.max_range);
    for (float& r : scan.ranges) {
      if (r > range_scan.max_range) r = std::numeric_limits<float>::infinity();
    }
    const env::ScanOutcome outcome = local_map_->assimilate(*vision_, range_scan);
    noteMeasurement(stamp, !outcome.rejected);
  }

  void noteMeasurement(const ros::Time& stamp, bool used) {
    if (!used) return;
    ++measurements_;
    if (stamp > last_measurement_) last_measurement_ = stamp;
    if (lifecycle_ == fusion_msgs::SensorStatus::LIFECYCLE_CREATED ||
        lifecycle_ == fusion_msgs::SensorStatus::LIFECYCLE_FAILED) {
      lifecycle_ = fusion_msgs::SensorStatus::LIFECYCLE_ACTIVE;
      publishStatus("measuring");
    }
  }

  // map -> pose_frame (robot) and base_frame -> `frame` (mount) at `stamp`.
  bool sensorPose(const std::string& frame, const ros::Time& stamp, tf2::Transform& robot,
                  tf2::Transform& mount, std::string& error) {
    try {
      tf2::fromMsg(tf_buffer_->lookupTransform(map_frame_, pose_frame_, stamp).transform, robot);
      tf2::fromMsg(tf_buffer_->lookupTransform(base_frame_, frame, stamp).transform, mount);
      return true;
    } catch (const tf2::TransformException& e) {
      error = e.what();
      return false;
    }
  }

  // -- outputs ----------------------------------------------------------------------------
  void onPublishTimer(const ros::TimerEvent& event) {
    std::lock_guard<std::mutex> lock(mutex_);
    // The sensor's own forgetting, for the time since it was last applied (thesis 4.6.1.2); at
    // most every forgetting_interval, as each application re-sends every observed cell (the
    // result does not depend on the interval: LocalMap::forget is exact for any elapsed time).
    if (!event.last_real.isZero() && event.current_real > event.last_real) {
      unforgotten_ += (event.current_real - event.last_real).toSec();
      if (unforgotten_ >= forgetting_interval_) {
        local_map_->forget(unforgotten_);
        unforgotten_ = 0.0;
      }
    }
    if (lifecycle_ == fusion_msgs::SensorStatus::LIFECYCLE_ACTIVE && !last_reading_.isZero() &&
        (ros::Time::now() - last_reading_).toSec() > silence_timeout_) {
      lifecycle_ = fusion_msgs::SensorStatus::LIFECYCLE_FAILED;
      publishStatus("no reading for " + std::to_string(silence_timeout_) + " s");
    }
    if (pending_->counts().total() != status_rejections_) publishStatus(status_message_);
    if (lifecycle_ == fusion_msgs::SensorStatus::LIFECYCLE_ANNULLED ||
        lifecycle_ == fusion_msgs::SensorStatus::LIFECYCLE_REMOVED) {
      return;
    }
    if (!outgoing_up_) {
      ++counts_.link_down;
      return;  // the changes wait in the local map until the link is back
    }
    if (local_map_->changedBox().empty() && !send_reset_) return;
    auto msg = evidenceMessage(last_measurement_.isZero() ? ros::Time::now() : last_measurement_,
                               send_reset_);
    local_map_->takeChanges(patch_);
    counts_.cells_sent += appendPatch(patch_, *msg);
    ++counts_.messages;
    send_reset_ = false;
    evidence_pub_.publish(msg);
  }

  // An evidence message with its header; `reset` drops this sensor's earlier evidence first.
  fusion_msgs::CellEvidencePtr evidenceMessage(const ros::Time& stamp, bool reset) const {
    auto msg = boost::make_shared<fusion_msgs::CellEvidence>();
    msg->header.stamp = stamp;
    msg->header.frame_id = map_frame_;
    msg->sensor = sensor_;
    msg->resolution = local_map_->geometry().resolution();
    msg->reset = reset;
    return msg;
  }

  // The whole local map, as a reset message (after re-enabling: the global map lost it).
  void resendAll() {
    auto msg = evidenceMessage(ros::Time::now(), true);
    const env::CellBox observed = local_map_->observedBox();
    for (std::int32_t y = observed.min.y; !observed.empty() && y <= observed.max.y; ++y) {
      for (std::int32_t x = observed.min.x; x <= observed.max.x; ++x) {
        const float v = local_map_->messageLogRatio({x, y});
        if (std::isnan(v)) continue;
        msg->cell_x.push_back(x);
        msg->cell_y.push_back(y);
        msg->log_ratio.push_back(v);
      }
    }
    local_map_->takeChanges(patch_);  // all sent
    send_reset_ = false;
    ++counts_.messages;
    counts_.cells_sent += msg->cell_x.size();
    evidence_pub_.publish(msg);
  }

  // An empty reset message withdraws this sensor's evidence from the global map.
  void withdraw() {
    auto msg = evidenceMessage(ros::Time::now(), true);
    evidence_pub_.publish(msg);
  }

  bool onCommand(fusion_msgs::SensorCommand::Request& req,
                 fusion_msgs::SensorCommand::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    using Cmd = fusion_msgs::SensorCommand::Request;
    using Status = fusion_msgs::SensorStatus;
    res.success = true;
    if (lifecycle_ == Status::LIFECYCLE_REMOVED) {
      res.success = false;
      res.message = "removed for the rest of the run";
    } else if (req.command == Cmd::ENABLE) {
      const bool was_annulled = lifecycle_ == Status::LIFECYCLE_ANNULLED;
      lifecycle_ = measurements_ > 0 ? Status::LIFECYCLE_ACTIVE : Status::LIFECYCLE_CREATED;
      if (was_annulled) resendAll();
      res.message = "enabled";
    } else if (req.command == Cmd::ANNUL) {
      lifecycle_ = Status::LIFECYCLE_ANNULLED;
      withdraw();
      res.message = "annulled: its evidence is withdrawn, it keeps measuring";
    } else if (req.command == Cmd::RESET) {
      resetLocalMap();
      pending_->clear();
      if (lifecycle_ != Status::LIFECYCLE_ANNULLED) withdraw();
      res.message = "local map cleared";
    } else if (req.command == Cmd::REMOVE) {
      lifecycle_ = Status::LIFECYCLE_REMOVED;
      withdraw();
      for (auto& s : range_subs_) s.shutdown();
      depth_sub_.shutdown();
      scan_sub_.shutdown();
      cloud_sub_.shutdown();
      res.message = "removed";
    } else {
      res.success = false;
      res.message = "unknown command " + std::to_string(req.command);
    }
    res.lifecycle = lifecycle_;
    publishStatus(res.message);
    return true;
  }

  void onFaults(const fusion_msgs::FaultState::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& link : msg->links) {
      if (link.name != link_) continue;
      const bool was_down = !outgoing_up_;
      incoming_up_ = link.incoming_up;
      outgoing_up_ = link.outgoing_up;
      if (was_down != !outgoing_up_) {
        publishStatus(outgoing_up_ ? "link up" : "link down: evidence held back");
      }
    }
  }

  // The status message, with the queue's rejections by reason when there are any (the status
  // is re-published when they change, at most every publish_period).
  void publishStatus(const std::string& message) {
    status_message_ = message;
    const ReadingQueueCounts& q = pending_->counts();
    status_rejections_ = q.total();
    fusion_msgs::SensorStatus s;
    s.header.stamp = ros::Time::now();
    s.sensor = sensor_;
    s.kind = fusion_msgs::SensorStatus::KIND_ENVIRONMENT;
    s.lifecycle = lifecycle_;
    s.period = publish_period_;
    s.last_measurement = last_measurement_;
    s.measurements = static_cast<std::uint32_t>(measurements_);
    s.rejected = static_cast<std::uint32_t>(rejected());
    s.message = message;
    if (q.total() > 0) {
      s.message += "; rejected: stale " + std::to_string(q.stale) + ", future " +
                   std::to_string(q.future) + ", no transform " +
                   std::to_string(q.untransformable) + ", queue full " + std::to_string(q.overflow);
    }
    status_pub_.publish(s);
  }

  const env::EvidenceCounters& evidenceCounters() const {
    static const env::EvidenceCounters kNone;
    if (sonar_) return sonar_->counters();
    if (vision_) return vision_->counters();
    return kNone;
  }

  std::uint64_t rejected() const {
    return evidenceCounters().rejected() + pending_->counts().total() + counts_.bad_image;
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
    std::lock_guard<std::mutex> lock(mutex_);
    using Status = fusion_msgs::SensorStatus;
    if (lifecycle_ == Status::LIFECYCLE_ACTIVE) {
      status.summary(diagnostic_msgs::DiagnosticStatus::OK, "active");
    } else if (lifecycle_ == Status::LIFECYCLE_FAILED) {
      status.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "no readings");
    } else if (lifecycle_ == Status::LIFECYCLE_CREATED) {
      status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no reading fused yet");
    } else {
      status.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                     lifecycle_ == Status::LIFECYCLE_ANNULLED ? "annulled" : "removed");
    }
    const env::EvidenceCounters& c = evidenceCounters();
    status.add("readings received", counts_.readings);
    status.add("readings fused (echo)", c.accepted);
    status.add("readings fused (no echo)", c.no_echo);
    status.add("rejected: NaN range", c.rejected_nan);
    status.add("rejected: negative range", c.rejected_negative);
    status.add("rejected: out of limits (incl. -inf, dead zone)", c.rejected_out_of_limits);
    status.add("rejected: bad geometry (incl. beyond any reliability table)",
               c.rejected_bad_geometry);
    const ReadingQueueCounts& q = pending_->counts();
    status.add("rejected: stale stamp", q.stale);             // older than max_stamp_age
    status.add("rejected: future stamp", q.future);           // beyond future_tolerance_s
    status.add("rejected: no transform", q.untransformable);  // none within tf_wait
    status.add("dropped: reading queue full", q.overflow);    // more than max_pending waited
    status.add("reliability table extensions", c.table_extensions);
    status.add("rejected: bad image or no camera_info", counts_.bad_image);
    status.add("dropped: link down", counts_.link_down);
    status.add(far_echo_is_free_ ? "echo beyond mapping_range (free space only)"
                                 : "ignored: echo beyond mapping_range",
               counts_.beyond_mapping_range);
    status.add("waiting for tf", pending_->size());
    if (!last_tf_error_.empty()) status.add("last transform error", last_tf_error_);
    status.add("cell evidences", c.cells);
    status.add("evidence messages sent", counts_.messages);
    status.add("cells sent", counts_.cells_sent);
    status.add("local map bytes", local_map_->memoryBytes());
    if (!sweeps_.empty()) {
      status.add("turret commands", counts_.turret_commands);
      status.add("turret commands failed", counts_.turret_failures);
    }
  }

  struct Sweep {
    std::uint8_t turret = 0;
    std::vector<double> angles;  // rad from the turret's zero
    int next = 0;
    int direction = 1;
    bool done = false;
  };

  std::mutex mutex_;
  std::vector<Sweep> sweeps_;
  ros::ServiceClient turret_client_;
  std::thread sweep_thread_;
  std::atomic<bool> stop_sweeping_{false};
  std::string sensor_, kind_, model_name_, link_;
  std::string map_frame_, pose_frame_, base_frame_;
  double mapping_range_ = 0.0;
  bool far_echo_is_free_ = true;
  double publish_period_ = 0.5, silence_timeout_ = 5.0;
  double forgetting_interval_ = 0.0, unforgotten_ = 0.0;  // s
  int rows_ = 5, column_step_ = 4;

  env::EnvironmentMapConfig config_;
  env::EvidenceGeometryConfig geometry_config_;
  env::RangeEvidenceParams evidence_params_;
  env::SensorSettings settings_;
  env::LocalMapParams local_params_;
  std::unique_ptr<env::LocalMap> local_map_;
  std::unique_ptr<env::SonarEvidence> sonar_, far_sonar_;
  std::unique_ptr<env::VisionScanEvidence> vision_;
  env::MapPatch patch_;

  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::unique_ptr<ReadingQueue<Pending>> pending_;
  std::string last_tf_error_, status_message_;
  std::uint64_t status_rejections_ = 0;
  CloudSlice slice_;
  sensor_msgs::CameraInfo::ConstPtr camera_info_;

  std::uint8_t lifecycle_ = fusion_msgs::SensorStatus::LIFECYCLE_CREATED;
  bool incoming_up_ = true, outgoing_up_ = true, send_reset_ = true;
  std::uint64_t measurements_ = 0;
  ros::Time last_measurement_, last_reading_;
  Counts counts_;

  ros::Publisher evidence_pub_, status_pub_;
  ros::ServiceServer command_srv_;
  std::vector<ros::Subscriber> range_subs_;
  ros::Subscriber depth_sub_, info_sub_, scan_sub_, cloud_sub_, fault_sub_;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
  ros::Timer diagnostics_timer_, publish_timer_, pending_timer_;
};

}  // namespace fusion_nodes

PLUGINLIB_EXPORT_CLASS(fusion_nodes::EnvironmentSensorNodelet, nodelet::Nodelet)
