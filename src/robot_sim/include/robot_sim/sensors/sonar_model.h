#pragma once
// Ultrasonic ranging by a walk over the beam (Leonard's sonar model, with echo amplitudes).
//
// The occupied cells that meet the beam are visited in order of their nearest point to the
// transducer; every one casts an angular shadow on what lies behind it. A visible cell sends
// the pulse back when it is a corner, edge or post (diffuse) anywhere in the beam, or a plane
// seen within the critical angle of its normal; a plane seen more obliquely reflects the pulse
// away (a specular miss). A returned echo is heard when its amplitude is above the receiver's
// threshold: the amplitude falls off with the range (spreading and air absorption) and with
// the off-axis angle (the beam pattern, twice: out and back), and fluctuates from pulse to
// pulse, so the cone's edge is not a hard wall. The first echo heard gives the range: the
// distance to the nearest point of the reflecting cell inside the beam (the surface itself,
// not a cell centre).
//
// An obstacle nearer than the dead zone (min_range) echoes while the transducer still rings
// and its receiver is blanked; the strong near echo and its multiple reflections keep the
// receiver above its threshold when the blanking ends, so the board detects at once and cannot
// time it: it reports an echo "too close" (board protocol: echo flag set, range 0; REP-117:
// -Inf), never "no echo", which downstream would read as free space.
//
// Range noise, random misses (interference) and spurious echoes (crosstalk) are applied on top.

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "robot_sim/common/pose2.h"
#include "robot_sim/common/random_stream.h"
#include "robot_sim/world/world.h"

namespace robot_sim {

struct SonarParameters {
  double half_angle = 0.2182;      // rad, half the beam's nominal cone (robot.yaml field_of_view)
  double min_range = 0.30;         // m, dead zone
  double max_range = 5.0;          // m
  double critical_angle = 0.3491;  // rad (20 deg): steeper incidence reflects away
  // Echo amplitude in dB above the detection threshold (echoAmplitude below).
  double echo_snr_1m_db = 30.0;           // on the axis, a plane at normal incidence, 1 m
  double spreading_db_per_decade = 20.0;  // geometric spreading (a plane: 20 log10 of the range)
  double absorption_db_per_m = 1.3;       // air at 40 kHz, per metre of the two-way path
  double beam_edge_loss_db = 20.0;        // two-way beam pattern loss at half_angle (Gaussian)
  double diffuse_loss_db = 6.0;           // corners, edges and posts return less than a plane
  double amplitude_fluctuation_db = 3.0;  // standard deviation of the pulse-to-pulse fluctuation
  double range_stddev = 0.01;             // m, range noise at zero range
  double range_stddev_per_metre = 0.01;   // extra noise per metre of range
  double miss_probability = 0.01;         // an echo lost to interference
  double spurious_probability = 0.02;     // a false echo, uniform over [min_range, max_range]
};

// Noise-free amplitude (dB above the threshold) of an echo from `range` (m) and `off_axis`
// (rad) off the beam's axis:
//   echo_snr_1m_db - spreading_db_per_decade log10(r / 1 m) - absorption_db_per_m 2 (r - 1 m)
//   - beam_edge_loss_db (off_axis / half_angle)^2 - (diffuse ? diffuse_loss_db : 0).
// A pulse's echo is heard when amplitude + fluctuation > 0, the fluctuation being
// N(0, amplitude_fluctuation_db): the detection probability is Phi(amplitude / fluctuation).
double echoAmplitude(const SonarParameters& parameters, double range, double off_axis,
                     bool diffuse);
// Probability that an echo of this amplitude (dB) is heard.
double detectionProbability(const SonarParameters& parameters, double amplitude_db);
// The widest off-axis angle (rad) from which an echo can still be heard (3 standard deviations
// of fluctuation at the nearest range): the walk covers this wider cone.
double beamWalkHalfAngle(const SonarParameters& parameters);

// A cell that meets the beam, with the nearest point of its square inside the beam.
struct BeamCell {
  CellIndex cell;
  double range = 0.0;  // m, transducer to the nearest point
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  double off_axis = 0.0;         // rad, of that point, counter-clockwise positive
  double low = 0.0, high = 0.0;  // rad, the angular extent of the square inside the beam
};

// The cells whose square meets the sector (apex and axis `pose`, half_angle, max_range) and for
// which `keep` is true, by increasing range. The candidates come from fusion_core's
// ConeIterator (centre-in-cone) over a cone widened by half a cell's diagonal; the exact
// square-sector intersection is computed here (beamCells test: against brute force).
std::vector<BeamCell> beamCells(const GridGeometry& geometry, const Pose2& pose, double half_angle,
                                double max_range,
                                const std::function<bool(const CellIndex&)>& keep);

struct Echo {
  bool found = false;      // an echo above the threshold came back
  bool too_close = false;  // it came from inside the dead zone: detected but not timed
  double range = 0.0;      // m, to the nearest point of the reflecting cell inside the beam
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  // that point, in the map
  double incidence = 0.0;                           // rad, 0 for diffuse reflectors
  double off_axis = 0.0;                            // rad
  double amplitude_db = 0.0;                        // including the fluctuation
};

// The echo of a pulse fired from `pose` (position and beam axis in the map) whose amplitude
// fluctuates by `fluctuation_db`; noise-free otherwise.
Echo traceEcho(const World& world, const Pose2& pose, const SonarParameters& parameters,
               double fluctuation_db = 0.0);
// One pulse: draws its fluctuation from `random` (one number), then traces the echo.
Echo firePulse(const World& world, const Pose2& pose, const SonarParameters& parameters,
               RandomStream& random);

struct SonarMeasurement {
  bool echo = false;
  bool too_close = false;  // with echo: inside the dead zone, range 0
  double range = 0.0;
};

// One transducer's reading: the traced echo with range noise, misses and spurious echoes.
// `path_range` replaces the echo's range when the receiver is not at the emitter (turrets).
SonarMeasurement measureSonar(const Echo& echo, double path_range,
                              const SonarParameters& parameters, RandomStream& random);

}  // namespace robot_sim
