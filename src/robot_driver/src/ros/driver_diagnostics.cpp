// One diagnostic status per device, with every rejection by reason.
#include "driver.h"

namespace robot_driver {
namespace ros_adapter {

void Driver::diagnoseLink(diagnostic_updater::DiagnosticStatusWrapper& s,
                          const boards::LinkStats& link) {
  s.add("frames", link.frames);
  s.add("lost frames (sequence gaps)", link.lost_frames);
  s.add("discarded bytes", link.discarded_bytes);
  s.add("board clock offset (s)", link.clock_offset);
  s.add("last frame delay (s)", link.last_delay);
  s.add("board clock resets", link.clock_resets);
  s.add("clock synchronisations (IDENT round trips)", link.time_syncs);
  s.add("rejected IDENT answers (late, stale, unrequested)", link.late_time_syncs);
  s.add("board clock error bound (s)", link.clock_error_bound);
  s.add("stamps before ROS time 0 (published as 0)", link.early_stamps);
  s.add("firmware", link.ident ? std::to_string(link.ident->firmware_major) + "." +
                                     std::to_string(link.ident->firmware_minor)
                               : std::string("unknown"));
}

namespace {

void addCommon(diagnostic_updater::DiagnosticStatusWrapper& s, const transport::SerialTransport& t,
               uint64_t outputs, uint64_t before_clock) {
  const transport::TransportStats ts = t.stats();
  s.add("port", t.settings().device);
  s.add("baud", t.settings().baud);
  s.add("connected", ts.connected);
  s.add("connections", ts.connections);
  s.add("bytes read", ts.bytes_read);
  s.add("bytes written", ts.bytes_written);
  s.add("bytes dropped while disconnected", ts.bytes_dropped);
  s.add("stale bytes discarded after opening", ts.stale_bytes);
  s.add("bytes received before ROS time started", before_clock);
  s.add("published readings", outputs);
  if (!ts.last_error.empty()) s.add("last error", ts.last_error);
}

void addCounts(diagnostic_updater::DiagnosticStatusWrapper& s, const std::string& prefix,
               const diagnostics::EventCounter& c) {
  s.add(prefix, c.total());
  for (const auto& [reason, n] : c.byReason()) s.add(prefix + ": " + reason, n);
}

}  // namespace

// Level: ERROR when disconnected, WARN when stale or when rejections grew since the last
// report, else OK.
static void summarise(diagnostic_updater::DiagnosticStatusWrapper& s,
                      const transport::SerialTransport& t, const ros::Time& last_output,
                      double stale_after, uint64_t rejected, uint64_t* reported) {
  using diagnostic_msgs::DiagnosticStatus;
  const transport::TransportStats ts = t.stats();
  const double silent = last_output.isZero() ? -1.0 : (ros::Time::now() - last_output).toSec();
  if (!ts.connected) {
    s.summary(DiagnosticStatus::ERROR, "not connected: " + ts.last_error);
  } else if (last_output.isZero()) {
    s.summary(DiagnosticStatus::WARN, "connected, no data yet");
  } else if (silent > stale_after) {
    s.summary(DiagnosticStatus::WARN, "no data for " + std::to_string(silent) + " s");
  } else if (rejected > *reported) {
    s.summary(DiagnosticStatus::WARN,
              std::to_string(rejected - *reported) + " rejected since the last report");
  } else {
    s.summary(DiagnosticStatus::OK, "ok");
  }
  *reported = rejected;
}

void Driver::addDiagnostics(
    Device& device, void (Driver::*diagnose)(diagnostic_updater::DiagnosticStatusWrapper&)) {
  if (device.present) {
    diagnostics_->add(device.name, this, diagnose);
    return;
  }
  // A robot without this board: said once per report, so a missing board is never silent.
  diagnostics_->add(device.name,
                    [name = device.name](diagnostic_updater::DiagnosticStatusWrapper& s) {
                      s.summary(diagnostic_msgs::DiagnosticStatus::OK,
                                "not configured (" + name + "/enabled: false)");
                      s.add("configured", false);
                    });
}

void Driver::diagnoseEncoders(diagnostic_updater::DiagnosticStatusWrapper& s) {
  std::lock_guard<std::mutex> lock(encoders_.mutex);
  const boards::LinkStats link = encoder_board_->stats();
  addCommon(s, *encoders_.transport, encoders_.outputs, encoders_.dropped_before_clock);
  diagnoseLink(s, link);
  s.add("glitches", encoder_board_->tracker().glitches());
  s.add("counter re-anchorings", encoder_board_->tracker().resyncs());
  s.add("counter gaps (beyond the unambiguous travel)", encoder_board_->tracker().gaps());
  s.add("counter resets (link reconnected)", encoder_board_->counterResets());
  s.add("dynamo trusted", encoder_board_->tracker().dynamoTrusted());
  addCounts(s, "rejected", link.rejected);
  summarise(s, *encoders_.transport, encoders_.last_output,
            params_.stale_periods * encoders_.period, link.rejected.total(),
            &encoders_.reported_rejections);
}

void Driver::diagnoseCompass(diagnostic_updater::DiagnosticStatusWrapper& s) {
  std::lock_guard<std::mutex> lock(compass_.mutex);
  const boards::CompassStats cs = compass_device_->stats();
  addCommon(s, *compass_.transport, compass_.outputs, compass_.dropped_before_clock);
  s.add("sentences", cs.sentences);
  s.add("headings", cs.headings);
  s.add("discarded bytes", cs.discarded_bytes);
  addCounts(s, "rejected", cs.rejected);
  addCounts(s, "ignored", cs.ignored);
  summarise(s, *compass_.transport, compass_.last_output, params_.stale_periods * compass_.period,
            cs.rejected.total(), &compass_.reported_rejections);
}

void Driver::diagnoseSonar(diagnostic_updater::DiagnosticStatusWrapper& s) {
  std::lock_guard<std::mutex> lock(sonar_.mutex);
  const boards::LinkStats link = sonar_board_->stats();
  addCommon(s, *sonar_.transport, sonar_.outputs, sonar_.dropped_before_clock);
  diagnoseLink(s, link);
  {
    std::lock_guard<std::mutex> command_lock(command_mutex_);
    s.add("belt pattern", static_cast<int>(belt_pattern_));
    s.add("belt max range (m)", belt_max_range_);
  }
  for (std::size_t t = 0; t < turret_angle_.size(); ++t) {
    s.add(params_.robot.turrets.units[t].name + " angle (rad)", turret_angle_[t]);
  }
  addCounts(s, "rejected", link.rejected);
  addCounts(s, "out of limits", sonar_.out_of_limits);
  summarise(s, *sonar_.transport, sonar_.last_output, params_.stale_periods * sonar_.period,
            link.rejected.total() + sonar_.out_of_limits.total(), &sonar_.reported_rejections);
}

void Driver::diagnoseBeacons(diagnostic_updater::DiagnosticStatusWrapper& s) {
  std::lock_guard<std::mutex> lock(beacons_.mutex);
  const boards::LinkStats link = beacon_board_->stats();
  addCommon(s, *beacons_.transport, beacons_.outputs, beacons_.dropped_before_clock);
  diagnoseLink(s, link);
  s.add("emitters", params_.beacons.emitters.size());
  addCounts(s, "rejected", link.rejected);
  addCounts(s, "no signal", beacon_board_->noSignal());
  summarise(s, *beacons_.transport, beacons_.last_output, params_.stale_periods * beacons_.period,
            link.rejected.total(), &beacons_.reported_rejections);
}

}  // namespace ros_adapter
}  // namespace robot_driver
