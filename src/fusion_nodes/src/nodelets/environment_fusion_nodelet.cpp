// Thin ROS adapter of the environment fusion node (thesis 4.5.1 "fusion node", Ch. 5
// fusionbayes): the GlobalMap of fusion_core::environment. It takes the lambda messages of any
// environment sensor (fusion_msgs/CellEvidence; sensors join and leave at run time), the
// a-priori map (the latched prior_map topic or a map_server file) and forgets the prior. In its
// private namespace (not `map`, which is map_server's and SLAM's) it publishes the map in
// map_server's trinary/scale mode (~map, nav_msgs/OccupancyGrid, latched; also by
// nav_msgs/GetMap ~static_map) and the belief in percent (~map_probability), their changed cells
// (~map_updates, ~map_probability_updates), OctoMaps (~octomap_binary, ~octomap_full), the
// robot's bounded path, the planner's rolling local map around the robot (~local_map, thesis
// Ch. 6: 2.5 x 2.5 m), and saves the map on request (fusion_msgs/SaveMap). It judges each
// sensor against the rest of the network (fusion_core SensorAgreement) and publishes one
// diagnostic status per sensor on /diagnostics.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <fusion_core/environment/environment_map_config.h>
#include <fusion_core/environment/global_map.h>
#include <fusion_core/environment/map_server_io.h>
#include <fusion_core/environment/octomap_output.h>
#include <fusion_core/environment/rolling_window.h>
#include <fusion_core/environment/sensor_agreement.h>
#include <fusion_msgs/CellEvidence.h>
#include <fusion_msgs/SaveMap.h>
#include <map_msgs/OccupancyGridUpdate.h>
#include <nav_msgs/GetMap.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <nodelet/nodelet.h>
#include <octomap/OcTree.h>
#include <octomap_msgs/Octomap.h>
#include <ros/ros.h>
#include <tf2/exceptions.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <pluginlib/class_list_macros.hpp>

#include "fusion_nodes/environment_conversions.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace fusion_nodes {

namespace env = fusion_core::environment;

class EnvironmentFusionNodelet : public nodelet::Nodelet {
 private:
  struct SensorRecord {
    ros::Time last_message;  // ROS time of arrival
    ros::Time last_stamp;    // newest measurement stamp
    std::uint64_t messages = 0;
    std::uint64_t cells = 0;
    std::uint64_t resets = 0;
    bool dropped = false;
  };

  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    frame_id_ = pnh.param<std::string>("frame_id", "map");
    const std::string map_config = pnh.param<std::string>("map_config", "");
    const std::string models_file = pnh.param<std::string>("models_file", "");
    try {
      config_ = map_config.empty() ? env::EnvironmentMapConfig::thesisDefaults()
                                   : env::loadEnvironmentMapConfig(map_config);
      if (models_file.empty()) throw std::invalid_argument("~models_file is not set");
      const env::EnvironmentModels models = env::loadEnvironmentModels(models_file);
      global_params_ = config_.globalParams(models);
      map_ = std::make_unique<env::GlobalMap>(config_.grid.geometry(), global_params_);
    } catch (const std::exception& e) {
      NODELET_FATAL("environment fusion: cannot load %s / %s: %s", map_config.c_str(),
                    models_file.c_str(), e.what());
      throw;
    }
    map_period_ = pnh.param("map_period", 2.0);
    update_period_ = pnh.param("update_period", 0.5);
    octomap_period_ = pnh.param("octomap_period", 5.0);
    prior_forgetting_period_ = pnh.param("prior_forgetting_period", 1.0);
    sensor_timeout_ = pnh.param("sensor_timeout", 10.0);
    drop_silent_sensors_ = pnh.param("drop_silent_sensors", false);
    path_frame_ = pnh.param<std::string>("path_frame", "truth/base_link");
    const double path_period = pnh.param("path_period", 0.5);
    const double local_map_period = pnh.param("local_map_period", 0.5);
    env::RollingWindowParams window;
    window.size_m = pnh.param("local_map_size", window.size_m);
    try {
      local_window_ = std::make_unique<env::RollingWindow>(map_->geometry(), window);
    } catch (const std::exception& e) {
      NODELET_FATAL("environment fusion: ~local_map_size: %s", e.what());
      throw;
    }
    path_max_poses_ = pnh.param("path_max_poses", 2000);
    env::SensorAgreementParams agreement;
    agreement.confident_log_ratio =
        pnh.param("agreement_confident_log_ratio", agreement.confident_log_ratio);
    agreement.time_constant_s = pnh.param("agreement_time_constant_s", agreement.time_constant_s);
    agreement.min_message_change =
        pnh.param("agreement_min_message_change", agreement.min_message_change);
    agreement.min_cells = pnh.param("agreement_min_cells", agreement.min_cells);
    agreement.contradiction_threshold =
        pnh.param("agreement_contradiction_threshold", agreement.contradiction_threshold);
    try {
      agreement_ = std::make_unique<env::SensorAgreement>(agreement);
    } catch (const std::exception& e) {
      NODELET_FATAL("environment fusion: ~agreement_*: %s", e.what());
      throw;
    }
    if (path_max_poses_ < 1) {
      NODELET_FATAL("environment fusion: ~path_max_poses must be >= 1, got %d", path_max_poses_);
      throw std::invalid_argument("~path_max_poses must be >= 1");
    }

    for (Layer* layer : {&map_layer_, &probability_layer_}) {
      layer->map_pub = pnh.advertise<nav_msgs::OccupancyGrid>(layer->topic, 1, true);
      layer->update_pub =
          pnh.advertise<map_msgs::OccupancyGridUpdate>(layer->topic + "_updates", 10);
    }
    octomap_pub_ = pnh.advertise<octomap_msgs::Octomap>("octomap_binary", 1, true);
    octomap_full_pub_ = pnh.advertise<octomap_msgs::Octomap>("octomap_full", 1, true);
    path_pub_ = pnh.advertise<nav_msgs::Path>("robot_path", 1, true);
    map_layer_.mode = config_.export_mode;
    evidence_sub_ = nh.subscribe(pnh.param<std::string>("evidence_topic", "environment/evidence"),
                                 100, &EnvironmentFusionNodelet::onEvidence, this);
    save_srv_ = pnh.advertiseService("save_map", &EnvironmentFusionNodelet::onSaveMap, this);
    get_map_srv_ = pnh.advertiseService("static_map", &EnvironmentFusionNodelet::onGetMap, this);

    const std::string prior_file = pnh.param<std::string>("prior_file", "");
    if (!prior_file.empty()) {
      try {
        const env::OccupancyRaster prior = env::readMapServerMap(prior_file);
        std::lock_guard<std::mutex> lock(mutex_);
        prior_cells_ = map_->setPrior(prior, config_.prior_map);
        prior_source_ = prior_file;
      } catch (const std::exception& e) {
        NODELET_ERROR("environment fusion: a-priori map %s not read: %s", prior_file.c_str(),
                      e.what());
      }
    } else {
      const std::string topic = pnh.param<std::string>("prior_topic", "prior_map");
      if (!topic.empty()) {
        prior_sub_ = nh.subscribe(topic, 1, &EnvironmentFusionNodelet::onPrior, this);
      }
    }

    if (update_period_ > 0.0) {
      update_timer_ = nh.createTimer(ros::Duration(update_period_),
                                     [this](const ros::TimerEvent&) { publishUpdate(); });
    }
    if (map_period_ > 0.0) {
      map_timer_ = nh.createTimer(ros::Duration(map_period_),
                                  [this](const ros::TimerEvent&) { publishMap(); });
    }
    if (octomap_period_ > 0.0) {
      octomap_timer_ = nh.createTimer(ros::Duration(octomap_period_),
                                      [this](const ros::TimerEvent&) { publishOctomap(); });
    }
    if (prior_forgetting_period_ > 0.0) {
      forgetting_timer_ = nh.createTimer(ros::Duration(prior_forgetting_period_),
                                         &EnvironmentFusionNodelet::onForgetting, this);
    }
    if ((path_period > 0.0 || local_map_period > 0.0) && !path_frame_.empty()) {
      tf_buffer_ = std::make_unique<tf2_ros::Buffer>(ros::Duration(10.0));
      tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
    }
    if (path_period > 0.0 && tf_buffer_) {
      path_.header.frame_id = frame_id_;
      path_timer_ = nh.createTimer(ros::Duration(path_period),
                                   [this](const ros::TimerEvent&) { samplePath(); });
    }
    if (local_map_period > 0.0 && tf_buffer_) {
      local_map_pub_ = pnh.advertise<nav_msgs::OccupancyGrid>("local_map", 1);
      local_map_timer_ = nh.createTimer(ros::Duration(local_map_period),
                                        [this](const ros::TimerEvent&) { publishLocalMap(); });
    }

    diagnostics_ = std::make_unique<diagnostic_updater::Updater>(nh, pnh, getName());
    diagnostics_->setHardwareID("environment_fusion");
    diagnostics_->add("environment fusion", this, &EnvironmentFusionNodelet::diagnose);
    sensor_diagnostics_pub_ = nh.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
    diagnostics_timer_ = nh.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) {
      checkSilentSensors();
      diagnostics_->update();
      publishSensorJudgements();
    });
    NODELET_INFO("environment fusion: %.2f m cells, map in '%s'", map_->geometry().resolution(),
                 frame_id_.c_str());
  }

  // -- inputs -----------------------------------------------------------------------------
  void onEvidence(const fusion_msgs::CellEvidence::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    const double resolution = map_->geometry().resolution();
    std::string error;
    if (msg->sensor.empty()) {
      error = "no sensor name";
    } else if (std::fabs(msg->resolution - resolution) > 1e-9 * resolution) {
      error = "resolution " + std::to_string(msg->resolution) + " m, the map's is " +
              std::to_string(resolution);
    } else if (!msg->header.frame_id.empty() && msg->header.frame_id != frame_id_) {
      error = "frame '" + msg->header.frame_id + "', the map's is '" + frame_id_ + "'";
    } else if (!toPatch(*msg, patch_, error)) {
      // error set
    }
    if (!error.empty()) {
      ++rejected_messages_;
      NODELET_WARN_THROTTLE(5.0, "environment fusion: rejected evidence from '%s': %s",
                            msg->sensor.c_str(), error.c_str());
      return;
    }
    SensorRecord& record = sensors_[msg->sensor];
    if (!map_->hasSensor(msg->sensor)) {
      map_->addSensor(msg->sensor);
      NODELET_INFO("environment fusion: sensor '%s' joined", msg->sensor.c_str());
    } else if (msg->reset) {
      map_->removeSensor(msg->sensor);
      map_->addSensor(msg->sensor);
      agreement_->forget(msg->sensor);
      ++record.resets;
    }
    record.dropped = false;
    record.last_message = ros::Time::now();
    if (msg->header.stamp > record.last_stamp) record.last_stamp = msg->header.stamp;
    ++record.messages;
    record.cells += msg->cell_x.size();
    // Judged before the patch replaces the sensor's previous messages.
    if (!patch_.empty()) agreement_->assess(msg->sensor, patch_, *map_, ros::Time::now().toSec());
    if (!patch_.empty() && !map_->applyPatch(msg->sensor, patch_)) {
      ++rejected_messages_;
      NODELET_WARN_THROTTLE(5.0, "environment fusion: the map refused a patch of '%s'",
                            msg->sensor.c_str());
    }
  }

  void onPrior(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
    env::OccupancyRaster raster;
    raster.resolution = msg->info.resolution;
    raster.origin_x = msg->info.origin.position.x;
    raster.origin_y = msg->info.origin.position.y;
    raster.width = static_cast<std::int32_t>(msg->info.width);
    raster.height = static_cast<std::int32_t>(msg->info.height);
    raster.data.assign(msg->data.begin(), msg->data.end());
    const auto& q = msg->info.origin.orientation;
    if (std::fabs(q.x) + std::fabs(q.y) + std::fabs(q.z) > 1e-6 ||
        raster.data.size() != static_cast<std::size_t>(raster.width) * raster.height ||
        !(raster.resolution > 0.0)) {
      NODELET_ERROR(
          "environment fusion: a-priori map ignored (rotated origin, bad size or "
          "resolution)");
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    try {
      prior_cells_ = map_->setPrior(raster, config_.prior_map);
      prior_source_ = "topic " + prior_sub_.getTopic();
      NODELET_INFO("environment fusion: a-priori map from %s: %zu cells", prior_source_.c_str(),
                   prior_cells_);
    } catch (const std::exception& e) {
      NODELET_ERROR("environment fusion: a-priori map rejected: %s", e.what());
    }
  }

  // Forgetting of the a-priori information (thesis 4.6.1.1), for the elapsed ROS time.
  void onForgetting(const ros::TimerEvent& event) {
    if (event.last_real.isZero() || !(event.current_real > event.last_real)) return;
    std::lock_guard<std::mutex> lock(mutex_);
    map_->forgetPrior((event.current_real - event.last_real).toSec());
  }

  void checkSilentSensors() {
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::Time now = ros::Time::now();
    for (auto& [name, record] : sensors_) {
      if (record.dropped || !drop_silent_sensors_) continue;
      if ((now - record.last_message).toSec() > sensor_timeout_ && map_->hasSensor(name)) {
        map_->removeSensor(name);
        record.dropped = true;
        NODELET_WARN(
            "environment fusion: sensor '%s' silent for %.1f s: its evidence is "
            "withdrawn",
            name.c_str(), sensor_timeout_);
      }
    }
  }

  // -- outputs ----------------------------------------------------------------------------
  // Whole map (latched); the reference of the following updates.
  void publishMap() {
    std::lock_guard<std::mutex> lock(mutex_);
    publishMapLocked();
  }

  void publishMapLocked() {
    if (map_->bounds().empty()) return;
    const ros::Time now = ros::Time::now();
    for (Layer* layer : {&map_layer_, &probability_layer_}) {
      map_->exportOccupancy(map_->bounds(), part_, layer->mode);
      auto grid = boost::make_shared<nav_msgs::OccupancyGrid>();
      toOccupancyGrid(part_, frame_id_, now, *grid);
      // Only its geometry is kept: a published message is never modified (intra-process
      // subscribers share it).
      last_full_ = boost::make_shared<nav_msgs::OccupancyGrid>();
      last_full_->header = grid->header;
      last_full_->info = grid->info;
      last_full_first_cell_ = part_.first_cell;
      layer->map_pub.publish(grid);
    }
    ++maps_published_;
  }

  void publishUpdate() {
    std::lock_guard<std::mutex> lock(mutex_);
    const env::MapChanges changes = map_->takeChanges();
    if (changes.box.empty() && !changes.resized) return;
    if (changes.resized || !last_full_) {
      publishMapLocked();
      return;
    }
    const ros::Time now = ros::Time::now();
    for (Layer* layer : {&map_layer_, &probability_layer_}) {
      map_->exportOccupancy(changes.box, part_, layer->mode);
      map_msgs::OccupancyGridUpdate update;
      if (!toOccupancyGridUpdate(part_, *last_full_, last_full_first_cell_, update)) {
        publishMapLocked();
        return;
      }
      update.header.stamp = now;
      layer->update_pub.publish(update);
    }
    ++updates_published_;
  }

  // nav_msgs/GetMap, as map_server's static_map: the whole map as on ~map, now.
  bool onGetMap(nav_msgs::GetMap::Request&, nav_msgs::GetMap::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    map_->exportOccupancy(map_->bounds(), part_, map_layer_.mode);
    toOccupancyGrid(part_, frame_id_, ros::Time::now(), res.map);
    return true;  // an empty map (nothing fused yet) is a map of 0 x 0 cells
  }

  void publishOctomap() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (map_->knownBox().empty()) return;
    std::unique_ptr<octomap::OcTree> tree = env::buildOcTree(*map_, config_.octomap);
    if (!tree) return;
    const ros::Time now = ros::Time::now();
    octomap_msgs::Octomap msg;
    toOctomapMsg(env::binaryPayload(*tree), frame_id_, now, msg);
    octomap_pub_.publish(msg);
    toOctomapMsg(env::fullPayload(*tree), frame_id_, now, msg);
    octomap_full_pub_.publish(msg);
  }

  // The robot's pose (path_frame_ in frame_id_); false while the pose source is not up (yet).
  bool robotPose(geometry_msgs::TransformStamped& t) const {
    try {
      t = tf_buffer_->lookupTransform(frame_id_, path_frame_, ros::Time(0));
      return true;
    } catch (const tf2::TransformException&) {
      return false;
    }
  }

  // The planner's local map: the trinary/scale layer (~map's mode) in a fixed window centred on
  // the robot, in the map frame, its origin moving with the robot.
  void publishLocalMap() {
    geometry_msgs::TransformStamped t;
    if (!robotPose(t)) return;
    auto grid = boost::make_shared<nav_msgs::OccupancyGrid>();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!local_window_->exportAround(*map_, t.transform.translation.x, t.transform.translation.y,
                                       map_layer_.mode, local_part_)) {
        return;
      }
      toOccupancyGrid(local_part_, frame_id_, t.header.stamp, *grid);
    }
    local_map_pub_.publish(grid);
  }

  void samplePath() {
    geometry_msgs::TransformStamped t;
    if (!robotPose(t)) return;
    if (!path_.poses.empty()) {
      const auto& last = path_.poses.back().pose.position;
      if (std::hypot(last.x - t.transform.translation.x, last.y - t.transform.translation.y) <
          0.02) {
        return;
      }
    }
    geometry_msgs::PoseStamped p;
    p.header = t.header;
    p.pose.position.x = t.transform.translation.x;
    p.pose.position.y = t.transform.translation.y;
    p.pose.position.z = t.transform.translation.z;
    p.pose.orientation = t.transform.rotation;
    // Bounded: the oldest poses go (in chunks, so that erasing is rare).
    if (path_.poses.size() >= static_cast<std::size_t>(path_max_poses_)) {
      const std::size_t drop =
          std::max<std::size_t>(1, static_cast<std::size_t>(path_max_poses_) / 10);
      path_.poses.erase(path_.poses.begin(),
                        path_.poses.begin() + std::min(drop, path_.poses.size()));
    }
    path_.poses.push_back(p);
    path_.header.stamp = t.header.stamp;
    path_pub_.publish(path_);
  }

  // <prefix>.yaml + .pgm (map_server trinary), <prefix>_probability.yaml + .png (map_server scale
  // mode: the beliefs), .bt (OctoMap, maximum likelihood), .ot (OctoMap with the beliefs), .png
  // (the belief, grey levels, for viewing).
  bool onSaveMap(fusion_msgs::SaveMap::Request& req, fusion_msgs::SaveMap::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    res.success = false;
    if (req.path_prefix.empty()) {
      res.message = "empty path_prefix";
      return true;
    }
    if (map_->bounds().empty()) {
      res.message = "the map is empty: nothing fused yet";
      return true;
    }
    const std::string& prefix = req.path_prefix;
    const env::OccupancyRaster raster =
        map_->exportOccupancy(map_->bounds(), env::OccupancyExportMode::kProbability);
    try {
      // The trinary export: the PGM is exactly what ~map's trinary mode shows.
      env::writeMapServerMap(
          map_->exportOccupancy(map_->bounds(), env::OccupancyExportMode::kTrinary),
          prefix + ".yaml");
      res.files.push_back(prefix + ".pgm");
      res.files.push_back(prefix + ".yaml");
      env::MapServerInterpretation scale;
      scale.mode = env::MapServerMode::kScale;
      scale.occupied_thresh = global_params_.occupied_threshold;
      scale.free_thresh = global_params_.free_threshold;
      env::writeMapServerScaleMap(raster, prefix + "_probability.yaml", scale);
      res.files.push_back(prefix + "_probability.png");
      res.files.push_back(prefix + "_probability.yaml");
    } catch (const std::exception& e) {
      res.message = std::string("map_server files: ") + e.what();
      return true;
    }
    std::unique_ptr<octomap::OcTree> tree = env::buildOcTree(*map_, config_.octomap);
    if (!tree || !env::writeBinaryTree(*tree, prefix + ".bt")) {
      res.message = "cannot write " + prefix + ".bt";
      return true;
    }
    res.files.push_back(prefix + ".bt");
    if (!env::writeFullTree(*tree, prefix + ".ot")) {
      res.message = "cannot write " + prefix + ".ot";
      return true;
    }
    res.files.push_back(prefix + ".ot");
    if (!writePng(raster, prefix + ".png")) {
      res.message = "cannot write " + prefix + ".png";
      return true;
    }
    res.files.push_back(prefix + ".png");
    publishMapLocked();  // the latched map is the saved one
    res.success = true;
    res.message =
        "saved " + std::to_string(raster.width) + " x " + std::to_string(raster.height) + " cells";
    NODELET_INFO("environment fusion: %s to %s.*", res.message.c_str(), prefix.c_str());
    return true;
  }

  // Belief as grey (black = occupied, white = free), unknown cells in blue-grey; the top row
  // of the image is the highest y, as in the PGM.
  static bool writePng(const env::OccupancyRaster& raster, const std::string& path) {
    if (raster.width <= 0 || raster.height <= 0) return false;
    cv::Mat image(raster.height, raster.width, CV_8UC3);
    for (std::int32_t row = 0; row < raster.height; ++row) {
      for (std::int32_t col = 0; col < raster.width; ++col) {
        const std::int8_t v = raster.at(col, row);
        cv::Vec3b& px = image.at<cv::Vec3b>(raster.height - 1 - row, col);
        if (v < 0 || v > 100) {
          px = cv::Vec3b(180, 160, 150);  // BGR
        } else {
          const auto grey = static_cast<std::uint8_t>(std::lround(255.0 * (100 - v) / 100.0));
          px = cv::Vec3b(grey, grey, grey);
        }
      }
    }
    try {
      return cv::imwrite(path, image);
    } catch (const cv::Exception&) {
      return false;
    }
  }

  // One status per sensor: the network's judgement of it (OK agrees, ERROR contradicts the rest
  // of the network, WARN not judged yet: alone, or only new ground seen).
  void publishSensorJudgements() {
    diagnostic_msgs::DiagnosticArray array;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const double now = ros::Time::now().toSec();
      for (const env::SensorJudgement& j : agreement_->judgements(now)) {
        diagnostic_updater::DiagnosticStatusWrapper status;
        status.name = getName() + ": sensor " + j.sensor;
        status.hardware_id = j.sensor;
        const double miss = 100.0 * j.missShare(), false_alarm = 100.0 * j.falseAlarmShare();
        if (j.verdict == env::SensorVerdict::kUnjudged) {
          status.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                         "not judged: too few cells also known to the rest of the network");
        } else {
          const bool contradicts = j.verdict == env::SensorVerdict::kContradicts;
          status.summaryf(contradicts ? diagnostic_msgs::DiagnosticStatus::ERROR
                                      : diagnostic_msgs::DiagnosticStatus::OK,
                          "%s the network: misses %.0f %% of its obstacles, false alarms on "
                          "%.0f %% of its free cells",
                          contradicts ? "contradicts" : "agrees with", miss, false_alarm);
        }
        status.add("verdict", env::toString(j.verdict));
        status.add("miss share", j.missShare());
        status.add("false alarm share", j.falseAlarmShare());
        status.add("occupied cells compared (decayed)", j.occupiedCompared());
        status.add("free cells compared (decayed)", j.freeCompared());
        status.add("compared cells (total)", j.compared_total);
        array.status.push_back(status);
      }
    }
    if (array.status.empty()) return;
    array.header.stamp = ros::Time::now();
    sensor_diagnostics_pub_.publish(array);
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::Time now = ros::Time::now();
    int silent = 0;
    for (const auto& [name, record] : sensors_) {
      const double age = (now - record.last_message).toSec();
      if (age > sensor_timeout_) ++silent;
      status.add("sensor " + name,
                 std::to_string(record.messages) + " messages, " + std::to_string(record.cells) +
                     " cells, " + std::to_string(record.resets) + " resets, last " +
                     std::to_string(age) + " s ago" +
                     (record.dropped ? " (withdrawn)" : (age > sensor_timeout_ ? " (STALE)" : "")));
    }
    if (sensors_.empty()) {
      status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no sensor evidence yet");
    } else if (silent > 0) {
      status.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                     std::to_string(silent) + " sensor(s) silent");
    } else {
      status.summary(diagnostic_msgs::DiagnosticStatus::OK,
                     std::to_string(sensors_.size()) + " sensor(s)");
    }
    const env::CellBox& b = map_->bounds();
    status.add("stored cells", b.cellCount());
    status.add("known cells box", std::to_string(map_->knownBox().width()) + " x " +
                                      std::to_string(map_->knownBox().height()));
    status.add("memory bytes", map_->memoryBytes());
    status.add("a-priori map", prior_source_.empty() ? std::string("none") : prior_source_);
    status.add("a-priori cells", prior_cells_);
    status.add("rejected evidence messages", rejected_messages_);
    status.add("maps published", maps_published_);
    status.add("updates published", updates_published_);
  }

  // One published int8 layer of the map: ~<topic> (whole, latched) and ~<topic>_updates.
  struct Layer {
    std::string topic;
    env::OccupancyExportMode mode;
    ros::Publisher map_pub, update_pub;
  };

  std::mutex mutex_;
  std::string frame_id_, path_frame_, prior_source_;
  double map_period_ = 2.0, update_period_ = 0.5, octomap_period_ = 5.0;
  double prior_forgetting_period_ = 1.0, sensor_timeout_ = 10.0;
  bool drop_silent_sensors_ = false;
  int path_max_poses_ = 2000;
  Layer map_layer_{"map", env::OccupancyExportMode::kTrinary, {}, {}};
  Layer probability_layer_{"map_probability", env::OccupancyExportMode::kProbability, {}, {}};
  env::EnvironmentMapConfig config_;
  env::GlobalMapParams global_params_;
  std::unique_ptr<env::GlobalMap> map_;
  std::unique_ptr<env::SensorAgreement> agreement_;
  std::unique_ptr<env::RollingWindow> local_window_;
  env::OccupancyRaster local_part_;
  env::MapPatch patch_;
  env::OccupancyRaster part_;
  std::map<std::string, SensorRecord> sensors_;
  std::size_t prior_cells_ = 0;
  std::uint64_t rejected_messages_ = 0, maps_published_ = 0, updates_published_ = 0;
  nav_msgs::OccupancyGrid::Ptr last_full_;
  env::CellIndex last_full_first_cell_;
  nav_msgs::Path path_;

  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Publisher octomap_pub_, octomap_full_pub_, path_pub_, sensor_diagnostics_pub_,
      local_map_pub_;
  ros::Subscriber evidence_sub_, prior_sub_;
  ros::ServiceServer save_srv_, get_map_srv_;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
  ros::Timer update_timer_, map_timer_, octomap_timer_, forgetting_timer_, path_timer_,
      local_map_timer_, diagnostics_timer_;
};

}  // namespace fusion_nodes

PLUGINLIB_EXPORT_CLASS(fusion_nodes::EnvironmentFusionNodelet, nodelet::Nodelet)
