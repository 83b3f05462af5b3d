// marsim-integrator: the state integrator and the lockstep clock of a
// distributed run (docs/lockstep.md). The clock is lockstep's run_clock;
// this process wires it to the flight sequencer: each frame the guidance
// command and the atmosphere model the participants answered go into the
// sequencer, and its Taylor steps and events come out as messages.
#include <boost/program_options.hpp>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "marsim/version.h"
#include "atmosphere/lcm/atmosphere_codec.h"
#include "lockstep/clock.h"
#include "lockstep/process_options.h"
#include "lockstep/udpm_node.h"
#include "sim/flight/sequencer.h"
#include "sim/flight/summary.h"
#include "sim/lcm/command_codec.h"
#include "sim/lcm/flight_messages.h"
#include "exit_codes.h"
#include "progress.h"

namespace po = boost::program_options;
using namespace marsim;

namespace {

constexpr int kExitConfig = exit_code::kBadInput;

class Flight : public lockstep::ClockWork {
 public:
  Flight(const FlightSetup& setup, bool wall_time, Progress* progress)
      : sequencer_(setup), wall_time_(wall_time), progress_(progress) {}

  bool ended() const override { return sequencer_.ended(); }
  double t_s() const override { return sequencer_.t(); }
  vehicle_state_t state() const override {
    return net::to_message(sequencer_.t(), sequencer_.x(), sequencer_.setup(), sequencer_.phase());
  }
  void integrate(double t_next_s, const guidance_command_t& command, const atmosphere_model_t& am,
                 std::vector<taylor_step_t>* telemetry, std::vector<event_t>* events) override {
    // No sections: no atmosphere (vacuum, or drag off). A profile like the
    // last frame's is not rebuilt.
    if (!have_atm_msg_ || !net::same_profile(am, last_atm_msg_)) {
      atm_.reset();
      if (am.n_sections > 0) atm_ = std::make_unique<atmosphere::Profile>(net::from_message(am));
      last_atm_msg_ = am;
      have_atm_msg_ = true;
    }
    std::vector<TaylorStepRecord> steps;
    std::vector<FlightEvent> evs;
    sequencer_.advance(t_next_s, net::from_message(command), atm_.get(), &steps, &evs);
    for (const auto& s : steps) telemetry->push_back(net::to_message(s));
    for (const auto& e : evs) events->push_back(net::to_message(e));
    progress_->frame(sequencer_.t(), sequencer_.x(), sequencer_.phase());
  }
  run_summary_t summary() const override {
    std::ostringstream js;
    SummaryOptions so;
    so.wall_time = wall_time_;
    const RunResult run = sequencer_.result();
    write_summary_json(js, sequencer_.setup(), run, so);
    return net::to_message(sequencer_.setup(), run, js.str());
  }
  bool accepts(const atmosphere_model_t& am) const override { return net::usable(am); }
  long steps() const { return sequencer_.result().flight.stats.steps; }
  RunResult result() const { return sequencer_.result(); }

 private:
  FlightSequencer<double> sequencer_;
  bool wall_time_;
  Progress* progress_;
  std::unique_ptr<atmosphere::Profile> atm_;
  atmosphere_model_t last_atm_msg_{};
  bool have_atm_msg_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  if (answer_version(argc, argv, "marsim-integrator")) return 0;
  lockstep::ProcessOptions o;
  lockstep::ClockOptions clock;
  double resend_ms = 20.0;
  std::string progress_mode = "none";
  po::options_description extra("integrator");
  extra.add_options()("version", "print the version")(
      "period", po::value(&clock.period_s), "frame period [s] (the guidance period)")(
      "rate", po::value(&clock.rate), "pace frames at this multiple of real time (0: as fast as possible)")(
      "resend-ms", po::value(&resend_ms), "resend an unanswered tick after this long [ms]")(
      "progress", po::value(&progress_mode), "status line on stdout: tty (rewritten in place), lines (every 5 s) or none")(
      "no-wall-time", "summary with \"wall_s\": null (byte-comparable runs)");
  if (int rc = lockstep::parse_process_options(argc, argv, "marsim-integrator", extra, true, o); rc >= 0) return rc;
  if (progress_mode != "tty" && progress_mode != "lines" && progress_mode != "none") {
    std::fprintf(stderr, "marsim-integrator: --progress %s: tty, lines or none\n", progress_mode.c_str());
    return kExitConfig;
  }
  clock.resend_s = resend_ms * 1e-3;
  clock.timeout_s = o.timeout_s;
  FlightSetup setup;
  try {
    if (!(clock.period_s > 0)) throw ConfigError("--period must be > 0");
    setup = prepare_flight(load_scenario(o.scenario, o.sets));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-integrator: %s\n", e.what());
    return kExitConfig;
  }
  try {
    lockstep::UdpmNode node(o.node("integrator"));
    Progress progress(progress_mode, setup);
    Flight flight(setup, !o.vm.count("no-wall-time"), &progress);
    lockstep::ClockReport report;
    const int clock_rc = lockstep::run_clock(node, clock, flight, &report);
    progress.done();
    if (int rc = clock_rc; rc != 0) {
      if (node.ignored_any())
        std::fprintf(stderr, "marsim-integrator: ignored messages: %s\n", node.ignored_report().c_str());
      return rc;
    }
    std::fprintf(stderr,
                 "marsim-integrator: run %lld done: frames %lld, %.3f s wall, %ld steps; ignored messages: %s\n",
                 static_cast<long long>(o.run_id), static_cast<long long>(report.frames), report.wall_s,
                 flight.steps(), node.ignored_report().c_str());
    const RunResult r = flight.result();
    if (!planned(setup.scenario.coast, r.flight.ended_by)) {
      std::fprintf(stderr, "marsim-integrator: the flight ended by %s, not as the scenario plans%s%s\n",
                   to_string(r.flight.ended_by), r.flight.end_detail.empty() ? "" : ": ", r.flight.end_detail.c_str());
      return exit_code::kOffPlan;
    }
    return exit_code::kOk;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-integrator: %s\n", e.what());
    return 1;
  }
}
