#include "fusion_core/experiments/fusion_experiment.h"

#include "fusion_core/experiments/thesis_nodes.h"

#include <cmath>
#include <limits>
#include <queue>
#include <random>

namespace fusion_core {
namespace state {

namespace {

enum class EventType { kControl = 0, kObserve = 1, kArrival = 2, kCycleEnd = 3, kRecord = 4 };

struct Event {
  double time;
  EventType type;
  std::uint64_t sequence;
  int node;   // observing / receiving node
  int index;  // slot, control index or message index
  bool operator>(const Event& o) const {
    if (time != o.time) return time > o.time;
    if (type != o.type) return static_cast<int>(type) > static_cast<int>(o.type);
    return sequence > o.sequence;
  }
};

void record(Track& track, const CommonEstimate& e) {
  track.mean.push_back(e.mean);
  track.covariance.push_back(e.covariance);
}

PlanarEstimate planar(const std::string& node, const CommonEstimate& e) {
  PlanarEstimate p;
  p.node = node;
  p.stamp = e.stamp;
  p.mean = e.mean;
  p.covariance = e.covariance;
  return p;
}

CommonEstimate centralEstimate(const ThesisCentralizedFilter& central, double t) {
  StateVector<6> x;
  StateMatrix<6> P;
  central.predicted(t, x, P);
  CommonEstimate e;
  e.stamp = t;
  e.mean = x.head<3>();
  e.covariance = P.topLeftCorner<3, 3>();
  return e;
}

template <int K>
ExperimentResult run(const StateFusionConfig& config, const ThesisScenario& scenario) {
  const ScenarioConfig& sc = scenario.config();
  ExperimentResult result;
  NodeList<K> nodes = makeThesisNodes<K>(config);
  StateFusionConfig standalone_config = config;
  standalone_config.node.assimilate_peers = false;
  std::unique_ptr<FusionNode<K>> standalone;
  if constexpr (K == 6) {
    standalone = makeSharedModelNode(standalone_config, kBeaconSensor);
  } else {
    standalone = makePerSensorNode(standalone_config, kBeaconSensor);
  }
  ThesisCentralizedFilter central(config);
  for (auto& n : nodes) n->reset(0.0);
  standalone->reset(0.0);
  central.reset(0.0);

  // The delay of a message depends only on (sender, receiver, slot), so that runs that differ
  // in one node's faults keep the other pairs' delays (thesis: their tables are unchanged).
  auto delay = [&](int sender, int receiver, std::uint32_t slot) {
    std::seed_seq seq{sc.seed, 0x5eedu, static_cast<std::uint32_t>(sender),
                      static_cast<std::uint32_t>(receiver), slot};
    std::mt19937 rng(seq);
    return sc.delay_min + std::exponential_distribution<double>(1.0 / sc.delay_mean)(rng);
  };
  std::priority_queue<Event, std::vector<Event>, std::greater<Event>> events;
  std::uint64_t sequence = 0;
  auto push = [&](double time, EventType type, int node, int index) {
    events.push(Event{time, type, sequence++, node, index});
  };
  for (std::size_t i = 0; i < scenario.controls().size(); ++i) {
    push(scenario.controls()[i].first, EventType::kControl, -1, static_cast<int>(i));
  }
  for (int k = 0; k < sc.slots; ++k) {
    for (int s = 0; s < kThesisSensors; ++s) {
      const double request = scenario.reading(s, k).request;
      push(request, EventType::kObserve, s, k);
      push(request + config.listen_window, EventType::kCycleEnd, s, k);
    }
    push(scenario.slotTime(k) + 0.8 * sc.sample_period, EventType::kRecord, -1, k);
  }
  const double outage_begin = sc.beacon_receive_outage_start >= 0
                                  ? scenario.slotTime(sc.beacon_receive_outage_start)
                                  : std::numeric_limits<double>::infinity();
  const double outage_end = outage_begin + sc.beacon_receive_outage_slots * sc.sample_period;

  std::vector<Contribution<K>> messages;
  std::array<std::uint32_t, 3> sent{};
  // A node listens only during its window (Fig. 3-3): a message arriving while the window is
  // closed is read when the next one opens, after the node's next observation (which makes
  // it obsolete if older than that observation by more than epsilon, as in the thesis).
  std::array<bool, 3> listening{};
  std::array<std::vector<int>, 3> unread;
  auto deliver = [&](int node, int message, double now) {
    nodes[node]->receive(messages[message], now);
  };
  while (!events.empty()) {
    const Event e = events.top();
    events.pop();
    switch (e.type) {
      case EventType::kControl: {
        const auto& c = scenario.controls()[e.index];
        for (auto& n : nodes) n->addControl(c.first, c.second);
        standalone->addControl(c.first, c.second);
        central.addControl(c.first, c.second);
        break;
      }
      case EventType::kObserve: {
        const ScenarioReading& r = scenario.reading(e.node, e.index);
        FusionNode<K>& node = *nodes[e.node];
        listening[e.node] = true;
        if (!r.present) {
          // A silent sensor's node still runs its cycle: it predicts to the slot (as a
          // nodelet on its timer does) and assimilates its peers at the window's end.
          node.missedSlot(e.index);
          node.advanceTo(r.request);
          if (e.node == kBeaconSensor) {
            standalone->missedSlot(e.index);
            standalone->advanceTo(r.request);
          }
          for (int m : unread[e.node]) deliver(e.node, m, e.time);
          unread[e.node].clear();
          break;
        }
        SensorReading reading;
        reading.slot = e.index;
        reading.stamp = r.stamp;
        reading.request_stamp = r.request;
        reading.z = r.z;
        Contribution<K> c;
        const ObservationOutcome outcome = node.observe(reading, &c);
        if (outcome == ObservationOutcome::kValidated) {
          result.nis[e.node].push_back(node.stats().last_nis);
          if (c.H.rows() > 0) {
            ++sent[e.node];
            messages.push_back(c);
            for (int j = 0; j < kThesisSensors; ++j) {
              if (j == e.node) continue;
              const double arrival = c.stamp + delay(e.node, j, c.slot);
              if (j == kBeaconSensor && arrival >= outage_begin && arrival < outage_end) {
                ++result.not_delivered[j][e.node];  // Case 2 exp. 2: S2 receives nothing
                continue;
              }
              push(arrival, EventType::kArrival, j, static_cast<int>(messages.size() - 1));
            }
          }
        }
        if (e.node == kBeaconSensor) standalone->observe(reading, nullptr);
        // The centralized filter gets the reading at once, stamped like the node does.
        if (reading.request_stamp - reading.stamp <= config.node.accept_delay) {
          const double stamp = config.node.late_reading_stamp == LateReadingStamp::kRequest
                                   ? std::max(reading.stamp, reading.request_stamp)
                                   : reading.stamp;
          central.beginGroup(stamp);
          central.addMeasurement(e.node, reading.z);
          central.commitGroup();
        }
        // Raw sensor errors.
        const PlanarPose truth = scenario.truth(r.stamp);
        if (e.node == kBeaconSensor && config.beacon_model == BeaconModel::kPose) {
          result.beacon_position_error.push_back(std::hypot(r.z(0) - truth.x, r.z(1) - truth.y));
        }
        if (e.node == kOdometerSensor) {
          result.odometer_position_error.push_back(std::hypot(r.z(0) - truth.x, r.z(1) - truth.y));
        }
        if (e.node != kBeaconSensor || config.beacon_model == BeaconModel::kPose) {
          const int row = e.node == kCompassSensor ? 0 : 2;
          result.heading_error[e.node].push_back(wrapAngle(r.z(row) - truth.theta));
        }
        for (int m : unread[e.node]) deliver(e.node, m, e.time);
        unread[e.node].clear();
        break;
      }
      case EventType::kArrival:
        if (listening[e.node]) {
          deliver(e.node, e.index, e.time);
        } else {
          unread[e.node].push_back(e.index);
        }
        break;
      case EventType::kCycleEnd:
        nodes[e.node]->assimilate();
        listening[e.node] = false;
        break;
      case EventType::kRecord: {
        // Record at the latest update of this slot (every estimate predicted to it), so that
        // the covariances are the posteriors and not inflated by a long prediction.
        double t = central.lastUpdate();
        for (auto& n : nodes) t = std::max(t, n->lastUpdate());
        if (!result.t.empty()) t = std::max(t, result.t.back());
        result.t.push_back(t);
        const PlanarPose p = scenario.truth(t);
        result.truth.emplace_back(p.x, p.y, p.theta);
        std::vector<PlanarEstimate> candidates;
        for (int s = 0; s < kThesisSensors; ++s) {
          const CommonEstimate est = nodes[s]->predictedEstimate(t);
          record(result.nodes[s], est);
          candidates.push_back(planar(thesisSensorName(s), est));
        }
        record(result.standalone_beacon, standalone->predictedEstimate(t));
        record(result.centralized, centralEstimate(central, t));
        const auto best = config.selection == SelectionRule::kBhattacharyya
                              ? selectBhattacharyya(candidates)
                              : selectMinDeterminant(candidates);
        const int chosen = best ? static_cast<int>(*best) : 0;
        result.selected_node.push_back(chosen);
        result.selected.mean.push_back(candidates[chosen].mean);
        result.selected.covariance.push_back(candidates[chosen].covariance);
        break;
      }
    }
  }
  for (int i = 0; i < kThesisSensors; ++i) {  // messages still unread or queued at the end
    for (int m : unread[i]) deliver(i, m, scenario.endTime());
    nodes[i]->assimilate();
  }
  for (int i = 0; i < kThesisSensors; ++i) result.slots[i] = static_cast<std::uint32_t>(sc.slots);
  for (int i = 0; i < kThesisSensors; ++i) {
    result.own[i] = nodes[i]->stats();
    for (int j = 0; j < kThesisSensors; ++j) {
      result.counters[i][j] = nodes[i]->counters(j);
      if (i != j) result.not_delivered[i][j] += result.slots[j] - sent[j];
    }
  }
  result.centralized_rejected = central.rejected();
  return result;
}

}  // namespace

ExperimentResult runThesisExperiment(const StateFusionConfig& config,
                                     const ThesisScenario& scenario) {
  if (config.variant == ModelVariant::kPerSensor) {
    return run<3>(config, scenario);
  }
  return run<6>(config, scenario);
}

double rmsPositionError(const Track& track, const std::vector<Eigen::Vector3d>& truth) {
  double sum = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    sum += (track.mean[i].head<2>() - truth[i].head<2>()).squaredNorm();
  }
  return truth.empty() ? 0.0 : std::sqrt(sum / truth.size());
}

double rmsHeadingError(const Track& track, const std::vector<Eigen::Vector3d>& truth) {
  double sum = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const double d = wrapAngle(track.mean[i](2) - truth[i](2));
    sum += d * d;
  }
  return truth.empty() ? 0.0 : std::sqrt(sum / truth.size());
}

double rmsValue(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v * v;
  return values.empty() ? 0.0 : std::sqrt(sum / values.size());
}

std::pair<double, double> positionDifference(const Track& a, const Track& b) {
  double max = 0.0, sum = 0.0;
  const std::size_t n = std::min(a.mean.size(), b.mean.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double d = (a.mean[i].head<2>() - b.mean[i].head<2>()).norm();
    max = std::max(max, d);
    sum += d * d;
  }
  return {max, n == 0 ? 0.0 : std::sqrt(sum / n)};
}

}  // namespace state
}  // namespace fusion_core
