// Flight in frames: the lockstep run's unit of work. Each frame the guidance
// command and the atmosphere for the vehicle's position are fixed; the
// integrator advances the state across the frame, through the burn,
// cut-off and coast, and reports the Taylor steps and events on the way.
// marsim-solo --frames and the distributed marsim-integrator both run this,
// so their results are identical to the bit.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "atmosphere/profile.h"
#include "sim/flight/setup.h"
#include "sim/flight/run.h"

namespace marsim {

struct FrameCommand {
  ThrustCommand thrust;     // engine on at the frame start, direction, throttle
  double cutoff_t_s = -1;   // engine cut-off inside the frame; < 0: none
};

struct TaylorStepRecord {
  double t0_s = 0, h_s = 0;
  int order = 0;
  std::vector<double> coefficients;  // variable-major, kStateSize x (order + 1)
};

struct FlightEvent {
  double t_s = 0;
  std::string kind;    // liftoff, section, cutoff, burnout, apoapsis, altitude, impact, time, circularisation
  std::string detail;
  State x{};
};

enum class FlightPhase { kBurn = 0, kCoast = 1, kEnded = 2 };

// A guidance computer: the command for the frame starting at t_k.
using GuidanceFunction = std::function<FrameCommand(double t_k, double period_s, const State& x)>;

class FrameIntegrator {
 public:
  explicit FrameIntegrator(const FlightSetup& setup);
  ~FrameIntegrator();

  // Advances from (t, x) to t_next (or the end of the flight) under cmd in
  // atmosphere atm (null: the setup's own). Appends what happened.
  void advance(double t_next, const FrameCommand& cmd, const atmosphere::Profile* atm,
               std::vector<TaylorStepRecord>* telemetry, std::vector<FlightEvent>* events);

  double t() const { return t_; }
  const State& x() const { return x_; }
  FlightPhase phase() const { return phase_; }
  bool ended() const { return phase_ == FlightPhase::kEnded; }
  // Burn-out, coast end, circularisation, statistics (valid once ended).
  RunResult result() const;
  const FlightSetup& setup() const { return setup_; }
  void set_observer(StepObserver<double>* o) { observer_ = o; }

 private:
  class Recorder;
  Stop<double> propagate(const ThrustCommand& cmd, double t_end, const StopRequest& base,
                         Recorder* rec);

  FlightSetup setup_;
  FlightModel model_;  // setup_.model with the frame's atmosphere
  std::unique_ptr<Propagator<double>> main_, prephase_;
  double t_ = 0;
  State x_{};
  FlightPhase phase_ = FlightPhase::kBurn;
  FlightResult<double> result_{};
  double wall_s_ = 0;
  StepObserver<double>* observer_ = nullptr;
  static constexpr int kUnknownSection = -1000;
  int section_ = kUnknownSection;
  bool lifted_off_ = false;
  // Attitude dynamics (attitude-mode commands): angles and rates at t_.
  bool has_attitude_ = false;
  double pitch_ = 0, pitch_rate_ = 0, azimuth_ = 0, azimuth_rate_ = 0;
  ThrustCommand turn(const ThrustCommand& cmd, double t_next);
  int stage_ = 0;
  double stage_start_t_ = 0, stage_start_mass_ = 0;
  double stage_end_mass() const;
};

// Start of frame k: k times the period (no accumulated rounding).
inline double frame_time(long k, double period_s) { return static_cast<double>(k) * period_s; }

// The whole flight in frames of `period_s`, in one process (marsim-solo
// --frames): guidance and atmosphere as the distributed run computes them.
RunResult run_framed(const FlightSetup& setup, double period_s, const GuidanceFunction& guidance,
                     StepObserver<double>* observer = nullptr);

}  // namespace marsim
