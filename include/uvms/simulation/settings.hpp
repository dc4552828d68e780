#pragma once
/// \file
/// Settings of the plant's actuators and sensors (design §5); scenario files set them
/// (docs/scenario_format.md).

#include <array>

namespace uvms {

/// Plant-side actuators (design §5).
struct ActuatorSettings {
  double thruster_time_constant = 0.0;  ///< first-order thrust lag, s; 0 = none
  double servo_bandwidth_hz = 10.0;     ///< joint velocity loop bandwidth
  double servo_integral_hz = 2.0;       ///< PI integral corner frequency
};

/// Plant-side sensors (design §5).
struct SensorSettings {
  double tracker_rate_hz = 60.0;
  double tracker_latency = 0.0;     ///< s
  double position_noise = 0.0005;   ///< σ, m
  double attitude_noise = 0.0005;   ///< σ, rad (each of roll, pitch, yaw)
  double encoder_resolution = 0.0;  ///< rad per count; 0 = ideal
  double velocity_filter_hz = 1.0;  ///< first-order filter on differenced tracker samples
};

}  // namespace uvms
