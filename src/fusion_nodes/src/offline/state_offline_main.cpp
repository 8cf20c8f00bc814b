// The state fusion of a bag, offline, with no ROS master (docs/state_nodes.md, "Offline"):
//   rosrun fusion_nodes fusion_state_offline --config NODES.yaml --filter-config FILTER.yaml
//       [--nodes a,b,c] [--start-pose-file world.yaml | --initial-pose x,y,yaw]
//       [--selector-config SELECTOR.yaml] [--set node/key=value ...] [--namespace /fusion]
//       --input in.bag [--output-bag out.bag] [--output-csv out.csv] [--quiet]
#include <ros/time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "state_offline.h"

namespace {

const char* const kUsage =
    "usage: fusion_state_offline --config NODES.yaml --filter-config FILTER.yaml --input IN.bag\n"
    "         [--output-bag OUT.bag] [--output-csv OUT.csv] [--nodes a,b,c]\n"
    "         [--start-pose-file world.yaml | --initial-pose x,y,yaw]\n"
    "         [--selector-config SELECTOR.yaml] [--set node/key=value]... [--namespace /fusion]\n"
    "         [--quiet]\n";

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, sep)) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

double number(const std::string& s, const std::string& option) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(v)) {
    throw std::runtime_error(option + ": '" + s + "' is not a number");
  }
  return v;
}

fusion_nodes::OfflineOptions parse(int argc, char** argv) {
  fusion_nodes::OfflineOptions o;
  o.progress = true;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--config") {
      o.config = value();
    } else if (arg == "--filter-config") {
      o.filter_config = value();
    } else if (arg == "--selector-config") {
      o.selector_config = value();
    } else if (arg == "--nodes") {
      o.nodes = split(value(), ',');
    } else if (arg == "--start-pose-file") {
      o.start_pose_file = value();
    } else if (arg == "--initial-pose") {
      const auto v = split(value(), ',');
      if (v.size() != 3) throw std::runtime_error("--initial-pose must be x,y,yaw");
      o.initial_pose = Eigen::Vector3d(number(v[0], arg), number(v[1], arg), number(v[2], arg));
    } else if (arg == "--set") {
      const std::string kv = value();
      const auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0) throw std::runtime_error("--set must be key=value");
      o.settings.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
    } else if (arg == "--namespace") {
      o.fusion_namespace = value();
    } else if (arg == "--input") {
      o.input = value();
    } else if (arg == "--output-bag") {
      o.output_bag = value();
    } else if (arg == "--output-csv") {
      o.output_csv = value();
    } else if (arg == "--quiet") {
      o.progress = false;
    } else if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    } else {
      throw std::runtime_error("unknown option '" + arg + "'");
    }
  }
  if (o.config.empty() || o.filter_config.empty() || o.input.empty()) {
    throw std::runtime_error("--config, --filter-config and --input are required");
  }
  if (!o.start_pose_file.empty() && o.initial_pose) {
    throw std::runtime_error("give --start-pose-file or --initial-pose, not both");
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const auto options = parse(argc, argv);
    ros::Time::init();  // wall clock for the log throttles; the fusion uses the bag's time
    const auto s = fusion_nodes::runOfflineFusion(options);
    std::fprintf(
        stderr,
        "fusion_state_offline: %llu messages (%llu to the nodes, %llu tf) over %.1f s "
        "of bag time in %.3f s: %.0f messages/s, %.0fx real time; %llu contributions, "
        "%llu estimates, %llu outputs\n",
        static_cast<unsigned long long>(s.messages),
        static_cast<unsigned long long>(s.sensor_messages),
        static_cast<unsigned long long>(s.tf_messages), s.bag_seconds, s.wall_seconds,
        s.messages / std::max(s.wall_seconds, 1e-9), s.bag_seconds / std::max(s.wall_seconds, 1e-9),
        static_cast<unsigned long long>(s.contributions),
        static_cast<unsigned long long>(s.estimates), static_cast<unsigned long long>(s.outputs));
    if (s.type_mismatches > 0) {
      std::fprintf(stderr, "fusion_state_offline: %llu messages of an unexpected type skipped\n",
                   static_cast<unsigned long long>(s.type_mismatches));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fusion_state_offline: %s\n%s", e.what(), kUsage);
    return 1;
  }
  return 0;
}
