// Parameters of the physics simulation of a hexapod on a terrain.
//
// One struct with documented defaults (docs/design.md "Simulator",
// docs/simulator.md). The robot itself — masses, lengths, servo gains and
// torque limits, foot friction, the servo dead band and reference noise, the
// IMU noise — comes from the HexapodModel; these are the engine's settings
// and the rules that end a run.
#pragma once

#include <numbers>

namespace foothold {

/// Engine settings and run-ending rules of HexapodSimulation.
struct SimulationParams {
  /// Fixed physics step [s], in (0, 0.01]. 1/150 s: the direct solver's
  /// slip does not change from 0.5 ms to 8 ms steps, its cost per step does
  /// not depend on the step, and the 20 ms servo frame is exactly 3 steps
  /// (docs/simulator.md "Engine profiles").
  double time_step = 1.0 / 150.0;
  /// Use ODE's direct solver (dWorldStep, an exact LCP solution each step)
  /// rather than the iterative QuickStep, whose 20 iterations leave 2.3× the
  /// slip on rough ground with kinetic friction.
  bool direct_solver = true;
  int solver_iterations = 20;  ///< QuickStep iterations, 1..1000 (direct_solver false)
  double solver_relaxation =
      1.3;                    ///< QuickStep over-relaxation factor, (0, 2) (direct_solver false)
  double erp = 0.2;           ///< global error reduction parameter [-], (0, 1]
  double cfm = 1e-5;          ///< global constraint force mixing, ≥ 0
  double contact_erp = 0.2;   ///< error reduction of foot contacts [-], (0, 1]
  double contact_cfm = 1e-5;  ///< constraint force mixing of foot contacts, ≥ 0
  int max_contacts_per_foot = 3;  ///< contact points per foot and step, 1..8
  /// Period at which the servos take a new noisy reference [s] (a hobby
  /// servo's 50 Hz PWM frame): the reference noise of the model is drawn
  /// once per frame and joint. ≥ time_step.
  double servo_frame_period = 0.02;
  /// Roll or pitch beyond this ends the run as a fall [rad], in (0, π/2].
  double fall_angle = 45.0 * std::numbers::pi / 180.0;
  /// The trunk counts as touching the terrain when a point of its underside
  /// is less than this above the terrain surface [m], ≥ 0.
  double trunk_contact_tolerance = 0.0;
  /// Spacing of the points sampled on the trunk's underside for the touch test [m], > 0.
  double trunk_sample_spacing = 0.01;
  /// The run ends ("left the terrain") when a foot or the trunk centre comes
  /// closer than this to the height field's edge [m], ≥ 0.
  double edge_margin = 0.02;
  /// Speeds above these mean the simulation diverged (SimulationError)
  /// [m/s] and [rad/s], > 0.
  double max_linear_speed = 20.0;
  double max_angular_speed = 500.0;

  /// Throws InputError naming the first field out of range.
  void validate() const;
};

}  // namespace foothold
