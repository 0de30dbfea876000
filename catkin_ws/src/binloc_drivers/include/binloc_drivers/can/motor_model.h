// MotorModel: the neck axis as the simulated drive sees it: a velocity PI loop commanding a
// torque (saturated), a rigid inertia with viscous friction, and mechanical end stops where the
// joint stops dead. Integrated with a fixed internal step. ROS-free.
#pragma once

namespace binloc_drivers {
namespace canopen {

struct MotorParams {
  double inertia = 0.01;                   // kg m^2, joint side (head + reducer)
  double viscous = 0.02;                   // N m s / rad
  double max_torque = 1.5;                 // N m (saturation of the current loop)
  double velocity_kp = 2.0;                // N m per rad/s
  double velocity_ki = 100.0;              // N m per rad
  double brake_torque = 1.0;               // N m, holding brake, engaged whenever the torque is off
  double stop_min = -3.0, stop_max = 3.0;  // rad, mechanical end stops
  double dt = 0.0005;                      // s, integration step
};

class MotorModel {
 public:
  explicit MotorModel(const MotorParams& p, double position = 0.0) : p_(p), position_(position) {}
  // Advance by `duration` seconds following `velocity_reference`; without torque the holding
  // brake stops the joint (a dry friction of brake_torque) and holds it.
  void advance(double duration, double velocity_reference, bool torque_enabled);
  double position() const { return position_; }
  double velocity() const { return velocity_; }
  double torque() const { return torque_; }
  bool atStop() const { return at_stop_; }
  bool saturated() const { return saturated_; }

 private:
  MotorParams p_;
  double position_ = 0.0, velocity_ = 0.0, torque_ = 0.0, integral_ = 0.0, carry_ = 0.0;
  bool at_stop_ = false, saturated_ = false;
};

}  // namespace canopen
}  // namespace binloc_drivers
