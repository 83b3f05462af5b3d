// The flight sequencer: the one piece of code that flies a flight, phase by
// phase (burn, staging, cut-off, coast, circularisation), over any scalar
// (double, or float128 for the reference). Time is cut into lockstep
// frames: each frame the guidance command and the atmosphere for the
// vehicle's position are fixed, and the sequencer advances the state across
// the frame, reporting the Taylor steps and events on the way. An unframed
// flight is one frame with no end (run_flight); marsim-solo --frames and
// the distributed marsim-integrator fly frames of the guidance period, so
// their results are identical to the bit.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "atmosphere/profile.h"
#include "sim/flight/setup.h"
#include "sim/model/telemetry.h"
#include "sim/propagators/make_propagator.h"

namespace marsim {

// The command of a lockstep frame.
struct FrameCommand {
  ThrustCommand thrust;     // engine on at the frame start, direction, throttle
  double cutoff_t_s = -1;   // engine cut-off inside the frame; < 0: none
  // Non-empty: the guidance found its target out of reach (why, in words);
  // the flight ends target_unreachable at the frame's start, unflown.
  std::string target_unreachable;
};

enum class FlightPhase { kBurn = 0, kCoast = 1, kEnded = 2 };

// A flight and how long it took.
struct RunResult {
  std::string method;
  double tolerance = 0.0;
  FlightResult<double> flight;
  double wall_s = 0.0;
};

template <class S>
class FlightSequencer {
 public:
  // Flies setup with the integrator `spec` (the scenario's by default).
  explicit FlightSequencer(const FlightSetup& setup);
  FlightSequencer(const FlightSetup& setup, const IntegratorSpec& spec);
  ~FlightSequencer();

  // Advances from (t, x) to t_next (or the end of the flight) under cmd in
  // atmosphere atm (null: the setup's own). Appends what happened.
  void advance(double t_next, const FrameCommand& cmd, const atmosphere::Profile* atm,
               std::vector<TaylorStepRecord>* telemetry, std::vector<FlightEvent>* events);

  const S& t() const { return t_; }
  const StateT<S>& x() const { return x_; }
  FlightPhase phase() const { return phase_; }
  bool ended() const { return phase_ == FlightPhase::kEnded; }
  // Burn-out, coast end, circularisation, statistics (valid once ended).
  FlightResult<S> flight_result() const;
  RunResult result() const;  // double only
  const FlightSetup& setup() const { return setup_; }
  void set_observer(StepObserver<S>* o) { observer_ = o; }

 private:
  class Recorder;
  struct Guard;
  Stop<S> propagate(const ThrustCommand& cmd, double t_end, const StopRequest& base, Recorder* rec);
  ThrustCommand turn(const ThrustCommand& cmd, double t_next);
  double stage_end_mass() const;
  void event(std::vector<FlightEvent>* events, const char* kind, const std::string& detail) const;
  void end_off_plan(EndedBy why, const std::string& detail, std::vector<FlightEvent>* events);
  void coast_end(StopReason reason, double t_stop_s, std::vector<FlightEvent>* events);
  // advance()'s pieces: the frame's recorder, lift-off, the burn and the
  // coast up to the frame's end, and the diagnosis of an off-plan end.
  void record_into(Recorder& rec, std::vector<TaylorStepRecord>* telemetry, std::vector<FlightEvent>* events);
  bool lift_off(const ThrustCommand& thrust, std::vector<FlightEvent>* events);
  double burn_cutoff_s(const FrameCommand& cmd, double m_end_kg) const;
  void fly_burn(double t_next, const FrameCommand& cmd, const ThrustCommand& thrust, Recorder& rec,
                std::vector<FlightEvent>* events);
  void end_in_burn_impact(const StopRequest& burn, std::vector<FlightEvent>* events);
  void record_stage(double m_now_kg);
  void separate_stage(std::vector<FlightEvent>* events);
  void fly_coast(double t_next, const ThrustCommand& off, Recorder& rec, std::vector<FlightEvent>* events);
  std::string stall_detail(const ThrustCommand& active) const;
  void end_in_step_failure(const StepFailure& e, const ThrustCommand& active, std::vector<FlightEvent>* events);

  FlightSetup setup_;
  IntegratorSpec spec_;
  FlightModel model_;  // setup_.model with the frame's atmosphere
  Propagators<S> props_;
  S t_ = S(0);
  StateT<S> x_{};
  FlightPhase phase_ = FlightPhase::kBurn;
  FlightResult<S> result_{};
  double wall_s_ = 0;
  std::unique_ptr<Guard> guard_;  // caps, stall and finiteness checks, the last good state
  StepObserver<S>* observer_ = nullptr;
  static constexpr int kUnknownSection = -1000;
  static constexpr double kLaunchFromRestPrephase_s = 0.01;
  int section_ = kUnknownSection;
  TableCoverage coverage_;
  std::string tables_;      // the scenario's table files, for the messages  // the flight against its table's top (started with the first frame)
  bool lifted_off_ = false;
  std::optional<EndedBy> burn_failure_;  // a guided burn the guidance did not end (fly_burn)
  // Attitude dynamics (attitude-mode commands): angles and rates at t_.
  bool has_attitude_ = false;
  double pitch_ = 0, pitch_rate_ = 0, azimuth_ = 0, azimuth_rate_ = 0;
  int stage_ = 0;
  S stage_start_t_ = S(0), stage_start_mass_ = S(0);
};

extern template class FlightSequencer<double>;
extern template class FlightSequencer<quad>;

// Start of frame k: k times the period (no accumulated rounding).
inline double frame_time(long k, double period_s) { return static_cast<double>(k) * period_s; }

// The command of an unframed flight: the scenario's burn until its
// duration, in one frame with no end.
FrameCommand unframed_command(const FlightSetup& setup);

// A guidance computer: the command for the frame starting at t_k.
using GuidanceFunction = std::function<FrameCommand(double t_k, double period_s, const State& x)>;

// Each frame's start, Taylor steps and events, as the distributed
// integrator publishes them (marsim-solo's trajectory.csv).
using FrameSink = std::function<void(double t_start_s, const State& x_start,
                                     const std::vector<TaylorStepRecord>& steps,
                                     const std::vector<FlightEvent>& events)>;

// The whole flight in frames of `period_s`, in one process (marsim-solo
// --frames): guidance and atmosphere as the distributed run computes them;
// each frame handed to `sink` when given.
RunResult run_framed(const FlightSetup& setup, double period_s, const GuidanceFunction& guidance,
                     StepObserver<double>* observer = nullptr, const FrameSink* sink = nullptr);

}  // namespace marsim
