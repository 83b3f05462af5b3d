// The guidance computer: fixed angles, a time profile of angles, or the
// closed-loop ascent law; one command per poll (frame).
#pragma once

#include <string>

#include "guidance/ascent.h"
#include "sim/flight/sequencer.h"
#include "sim/scenario/scenario.h"

namespace marsim::guidance {

// The constant-angle command of the thesis.
FrameCommand fixed_command(const Scenario& sc, double t_k, double period_s);

// A target the vehicle cannot reach at all (its whole propellant gives less
// speed than the target needs): a scenario error to a single run, the
// case's reason (unreachable) to a sweep.
struct TargetOutOfReach : ConfigError {
  using ConfigError::ConfigError;
};

class Guidance {
 public:
  // Throws ConfigError for a configuration that cannot fly (a target below
  // the surface, or one the vehicle's propellant cannot reach).
  explicit Guidance(const Scenario& sc);
  FrameCommand command(double t_k, double period_s, const State& x);
  const AscentMemory& memory() const { return memory_; }
  const AscentCommand& last_ascent() const { return last_; }
  // Why the guidance gave up in flight (empty while it flies); the command
  // of that poll carries it (FrameCommand::target_unreachable).
  const std::string& failure() const { return failure_; }

 private:
  Scenario sc_;
  AscentConfig config_;
  AscentTarget target_;
  AscentMemory memory_;
  AscentCommand last_;
  std::string failure_;
  // The apoapsis cut-off ([guidance] cutoff_apoapsis_km): the last poll's
  // time, state and command (what the drag estimate compares against).
  struct LastPoll {
    bool valid = false;
    double t_s = 0;
    State x{};
    ThrustCommand thrust;
  } poll_;
  void cut_off_on_apoapsis(double t_k, double period_s, const State& x, FrameCommand& c);
};

// The target plane's normal for a launch site and inclination (the plane
// through the site, heading north-east), or, without an inclination, the
// plane of the launch heading.
Vec3<double> target_plane_normal(const LaunchSite& site, const Planet& planet,
                                 const std::optional<double>& inclination_deg);

}  // namespace marsim::guidance
