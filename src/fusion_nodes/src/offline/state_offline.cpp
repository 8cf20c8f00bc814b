#include "state_offline.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/buffer.h>
#include <yaml-cpp/yaml.h>

#include <boost/make_shared.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <unordered_map>

#include "../state_node/state_fusion_core.h"
#include "../state_node/state_node_params.h"
#include "fusion_nodes/state/param_source.h"
#include "fusion_nodes/state/selector_output.h"

namespace fusion_nodes {
namespace {

using Clock = std::chrono::steady_clock;

// A node's inputs: a dispatch table the bag reader feeds.
class BagInputs : public SensorInputs {
 public:
  explicit BagInputs(std::string fusion_ns) : ns_(std::move(fusion_ns)) {}
  std::string resolve(const std::string& topic) const override { return robotTopic(ns_, topic); }
  void add(TopicInput input) override { inputs.push_back(std::move(input)); }
  std::vector<TopicInput> inputs;

 private:
  std::string ns_;
};

struct OfflineNode {
  std::string name;
  BagInputs inputs;
  std::unique_ptr<StateFusionCore> core;
  double period = 0.05;
  std::uint64_t ticks = 0;  // cycles run; the next at t0 + (ticks + 1) * period
};

YAML::Node loadYaml(const std::string& file, const char* what) {
  try {
    return YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(std::string(what) + " '" + file + "': " + e.what());
  }
}

class OfflineFusion {
 public:
  explicit OfflineFusion(const OfflineOptions& o) : options_(o), tf_(ros::Duration(1e6)) {
    if (o.filter_config.empty()) throw std::runtime_error("--filter-config is required");
    YAML::Node root = YAML::Clone(loadYaml(o.config, "node configuration"));
    if (!root.IsMap()) throw std::runtime_error(o.config + ": not a map of nodes");
    std::vector<std::string> names = o.nodes;
    if (names.empty()) {
      for (const std::string& k : YamlParamSource::keys(root)) {
        if (YamlParamSource::lookup(root[k], "sensor/type").IsDefined()) names.push_back(k);
      }
    }
    if (names.empty()) throw std::runtime_error(o.config + ": no node (a block with sensor/type)");
    for (const auto& s : o.settings) {
      try {
        YamlParamSource::set(root, s.first, YAML::Load(s.second));
      } catch (const std::exception& e) {
        throw std::runtime_error("--set " + s.first + "=" + s.second + ": " + e.what());
      }
    }
    for (const std::string& name : names) {
      YAML::Node block = root[name];
      if (!block.IsMap()) throw std::runtime_error(o.config + ": no node '" + name + "'");
      // What state_fusion.launch sets for every node.
      YamlParamSource::set(block, "filter_config", YAML::Node(o.filter_config));
      if (o.initial_pose) {
        YAML::Node pose(YAML::NodeType::Sequence);
        for (int i = 0; i < 3; ++i) pose.push_back((*o.initial_pose)(i));
        YamlParamSource::set(block, "initial_pose", pose);
      } else if (!o.start_pose_file.empty()) {
        YamlParamSource::set(block, "start_pose_file", YAML::Node(o.start_pose_file));
      }
      addNode(name, YamlParamSource(block, o.fusion_namespace + "/" + name));
    }
    YAML::Node selector(YAML::NodeType::Map);
    if (!o.selector_config.empty())
      selector = loadYaml(o.selector_config, "selector configuration");
    const SelectorParams sp = readSelectorParams(
        YamlParamSource(selector, o.fusion_namespace + "/best_estimate_selector"));
    selector_ = std::make_unique<SelectorOutput>(sp);
    selector_period_ = 1.0 / sp.rate;
  }

  OfflineStats run() {
    const auto wall_start = Clock::now();
    rosbag::Bag in;
    try {
      in.open(options_.input, rosbag::bagmode::Read);
    } catch (const rosbag::BagException& e) {
      throw std::runtime_error("input bag '" + options_.input + "': " + e.what());
    }
    if (!options_.output_bag.empty()) {
      try {
        out_bag_.open(options_.output_bag, rosbag::bagmode::Write);
      } catch (const rosbag::BagException& e) {
        throw std::runtime_error("output bag '" + options_.output_bag + "': " + e.what());
      }
    }
    if (!options_.output_csv.empty()) {
      csv_.open(options_.output_csv);
      if (!csv_) throw std::runtime_error("cannot write '" + options_.output_csv + "'");
      csv_ << "t,x,y,yaw,var_x,var_y,var_yaw,node\n";
    }
    std::vector<std::string> topics{"/tf", "/tf_static"};
    for (const auto& entry : dispatch_) topics.push_back(entry.first);
    rosbag::View view(in, rosbag::TopicQuery(topics));
    t0_ = view.getBeginTime().toSec();
    const double t_end = view.getEndTime().toSec();
    std::vector<std::uint8_t> buffer;
    auto last_print = wall_start;
    std::uint64_t last_count = 0;
    for (const rosbag::MessageInstance& m : view) {
      const double t = m.getTime().toSec();
      advanceTo(t);
      now_ = t;
      ++stats_.messages;
      const std::string& topic = m.getTopic();
      if (topic == "/tf" || topic == "/tf_static") {
        addTransforms(m, topic == "/tf_static");
      } else {
        const auto it = dispatch_.find(topic);
        if (it != dispatch_.end()) handle(m, it->second, &buffer);
      }
      if (options_.progress && (stats_.messages & 1023) == 0) {
        const auto wall = Clock::now();
        const double dt = std::chrono::duration<double>(wall - last_print).count();
        if (dt >= 0.25) {
          progress(t, t_end, (stats_.messages - last_count) / dt);
          last_print = wall;
          last_count = stats_.messages;
        }
      }
    }
    advanceTo(t_end);
    stats_.bag_seconds = t_end - t0_;
    stats_.wall_seconds = std::chrono::duration<double>(Clock::now() - wall_start).count();
    if (options_.progress) {
      progress(t_end, t_end, stats_.messages / std::max(stats_.wall_seconds, 1e-9));
      std::fputc('\n', stderr);
    }
    for (const auto& n : nodes_) stats_.contributions += n->core->counts().sent;
    if (out_bag_.isOpen()) out_bag_.close();
    return stats_;
  }

 private:
  void addNode(const std::string& name, const YamlParamSource& params) {
    auto node = std::unique_ptr<OfflineNode>(
        new OfflineNode{name, BagInputs(options_.fusion_namespace), nullptr});
    StateFusionCore::Environment env;
    env.inputs = &node->inputs;
    env.tf = &tf_;
    env.clock = [this] { return now_; };
    const std::size_t index = nodes_.size();
    env.send = [this, index](const fusion_msgs::InformationContribution& msg) {
      pending_.emplace_back(index, msg);
    };
    node->core = std::make_unique<StateFusionCore>(name, readStateNodeParams(params, name), params,
                                                   std::move(env));
    node->period = node->core->params().cycle_period;
    for (TopicInput& in : node->inputs.inputs) dispatch_[in.topic].push_back(&in);
    nodes_.push_back(std::move(node));
  }

  // The nodes' cycles and the selector's ticks up to t (inclusive), in time order.
  void advanceTo(double t) {
    for (;;) {
      OfflineNode* due = nullptr;
      double cycle_at = std::numeric_limits<double>::infinity();
      for (const auto& n : nodes_) {
        const double c = t0_ + static_cast<double>(n->ticks + 1) * n->period;
        if (c < cycle_at) {  // ties: the first node
          cycle_at = c;
          due = n.get();
        }
      }
      const double tick_at = selector_tick(selector_ticks_ + 1);
      if (std::min(cycle_at, tick_at) > t) return;
      if (cycle_at <= tick_at) {
        now_ = cycle_at;
        cycle(*due);
      } else {
        now_ = tick_at;
        ++selector_ticks_;
        output();
      }
    }
  }

  double selector_tick(std::uint64_t k) const {
    return t0_ + static_cast<double>(k) * selector_period_;
  }

  void cycle(OfflineNode& n) {
    ++n.ticks;
    ++stats_.cycles;
    const auto estimate = n.core->cycle();
    if (!estimate) return;
    auto msg = boost::make_shared<fusion_msgs::NodeEstimate>(*estimate);
    if (out_bag_.isOpen())
      out_bag_.write(options_.fusion_namespace + "/estimates", ros::Time(now_), *msg);
    ++stats_.estimates;
    selector_->offer(msg);
  }

  void output() {
    const auto out = selector_->next();
    if (!out) return;
    ++stats_.outputs;
    const ros::Time at(now_);
    if (out_bag_.isOpen()) {
      out_bag_.write(options_.fusion_namespace + "/pose", at, out->pose);
      out_bag_.write(options_.fusion_namespace + "/odometry", at, out->odometry);
    }
    if (csv_.is_open()) {
      const auto& c = out->pose.pose.covariance;
      char line[256];
      std::snprintf(line, sizeof line, "%.6f,%.6f,%.6f,%.6f,%.9g,%.9g,%.9g,",
                    out->pose.header.stamp.toSec(), out->mean.x(), out->mean.y(), out->mean.z(),
                    c[0], c[7], c[35]);
      csv_ << line << out->best->node << '\n';
    }
  }

  void addTransforms(const rosbag::MessageInstance& m, bool is_static) {
    const auto tf = m.instantiate<tf2_msgs::TFMessage>();
    if (!tf) return;
    ++stats_.tf_messages;
    for (const auto& t : tf->transforms) {
      try {
        tf_.setTransform(t, "bag", is_static);
      } catch (const std::exception&) {
        // tf2 logs and counts nothing for a bad transform: it is not used.
      }
    }
  }

  void handle(const rosbag::MessageInstance& m, const std::vector<TopicInput*>& inputs,
              std::vector<std::uint8_t>* buffer) {
    buffer->resize(m.size());
    ros::serialization::OStream out(buffer->data(), static_cast<std::uint32_t>(buffer->size()));
    m.write(out);
    for (TopicInput* in : inputs) {
      if (m.getMD5Sum() != in->md5sum) {
        if (stats_.type_mismatches++ == 0) {
          std::fprintf(stderr,
                       "fusion_state_offline: topic %s is %s in the bag, a node expects %s\n",
                       m.getTopic().c_str(), m.getDataType().c_str(), in->datatype.c_str());
        }
        continue;
      }
      ros::serialization::IStream stream(buffer->data(),
                                         static_cast<std::uint32_t>(buffer->size()));
      ++stats_.sensor_messages;
      in->handle_serialized(stream);
      deliverContributions();
    }
  }

  // Every pending contribution to every other node, in node order.
  void deliverContributions() {
    while (!pending_.empty()) {
      const auto [sender, msg] = std::move(pending_.front());
      pending_.pop_front();
      for (std::size_t i = 0; i < nodes_.size(); ++i) {
        if (i != sender) nodes_[i]->core->receive(msg);
      }
    }
  }

  void progress(double t, double t_end, double rate) const {
    const double span = t_end - t0_;
    const double f = span > 0.0 ? std::min(1.0, std::max(0.0, (t - t0_) / span)) : 1.0;
    const int width = 40;
    const int done = static_cast<int>(f * width);
    std::fprintf(stderr, "\r[%.*s%*s] %5.1f %%  %8.0f msg/s", done,
                 "########################################", width - done, "", 100.0 * f, rate);
    std::fflush(stderr);
  }

  OfflineOptions options_;
  tf2_ros::Buffer tf_;
  std::vector<std::unique_ptr<OfflineNode>> nodes_;
  std::unordered_map<std::string, std::vector<TopicInput*>> dispatch_;
  std::deque<std::pair<std::size_t, fusion_msgs::InformationContribution>> pending_;
  std::unique_ptr<SelectorOutput> selector_;
  double selector_period_ = 0.05;
  std::uint64_t selector_ticks_ = 0;
  double t0_ = 0.0, now_ = 0.0;
  rosbag::Bag out_bag_;
  std::ofstream csv_;
  OfflineStats stats_;
};

}  // namespace

OfflineStats runOfflineFusion(const OfflineOptions& options) {
  OfflineFusion fusion(options);
  return fusion.run();
}

}  // namespace fusion_nodes
