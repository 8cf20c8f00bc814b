#pragma once
// /diagnostics for the planner's shells: one status per node, key-value pairs.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/ros.h>

#include <string>

namespace planner_quadtree {
namespace ros_adapter {

inline void addValue(diagnostic_msgs::DiagnosticStatus& s, const std::string& key,
                     const std::string& value) {
  diagnostic_msgs::KeyValue kv;
  kv.key = key;
  kv.value = value;
  s.values.push_back(kv);
}

inline void publishStatus(const ros::Publisher& pub, diagnostic_msgs::DiagnosticStatus s) {
  diagnostic_msgs::DiagnosticArray array;
  array.header.stamp = ros::Time::now();
  s.hardware_id = "none";
  array.status.push_back(std::move(s));
  pub.publish(array);
}

}  // namespace ros_adapter
}  // namespace planner_quadtree
