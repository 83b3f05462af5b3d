// marsim-integrator: the state integrator and the lockstep clock of a
// distributed run (docs/lockstep.md). The clock is lockstep's run_clock;
// this process wires it to the flight sequencer: each frame the guidance
// command and the atmosphere model the participants answered go into the
// sequencer, and its Taylor steps and events come out as messages.
#include <boost/program_options.hpp>
#include <algorithm>
#include <stdexcept>
#include <cstdio>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "marsim/version.h"
#include "sim/isa/isa.h"
#include "atmosphere/lcm/atmosphere_codec.h"
#include "lockstep/clock.h"
#include "lockstep/process_options.h"
#include "lockstep/udpm_node.h"
#include "sim/flight/console.h"
#include "sim/flight/sequencer.h"
#include "sim/flight/summary.h"
#include "sim/lcm/command_codec.h"
#include "sim/lcm/flight_messages.h"
#include "sim/model/lcm/telemetry_codec.h"
#include "exit_codes.h"
#include "progress.h"

namespace po = boost::program_options;
using namespace marsim;

namespace {

constexpr int kExitConfig = exit_code::kBadInput;

// The participants every flight waits on (docs/lockstep.md).
const char* const kGuidance = "guidance";
const char* const kAtmosphereServer = "atmosphere";
const char* const kLogger = "logger";

// An answer the clock took: it decoded when the clock read its frame.
template <class Msg>
Msg decoded(const lockstep::Bytes& b) {
  Msg m;
  if (!lockstep::decode_message(b.data(), b.size(), &m)) throw std::logic_error("an answer taken does not decode");
  return m;
}

// A frame's message, numbered and encoded.
template <class Msg>
lockstep::Bytes framed(Msg m, std::int64_t run_id, std::int64_t frame, std::size_t index) {
  m.run_id = run_id;
  m.frame = frame;
  m.index = static_cast<std::int32_t>(index);
  return lockstep::encode_message(m);
}

// Guidance answers a command, the atmosphere server a model (one that can
// be flown), the logger acknowledges (it holds frame k-1); then any
// --participant, acknowledging.
std::vector<lockstep::Participant> participants(const std::vector<std::string>& extra) {
  std::vector<lockstep::Participant> all{
      lockstep::answering<guidance_command_t>(kGuidance, lockstep::kCommand),
      lockstep::answering<atmosphere_model_t>(kAtmosphereServer, lockstep::kAtmosphere,
                                              [](const atmosphere_model_t& m) { return net::usable(m); }),
      lockstep::acknowledging(kLogger)};
  for (const auto& name : extra) all.push_back(lockstep::acknowledging(name));
  return all;
}

// Each accepted step of a frame: the clock's working() (which beats at most
// every heartbeat period).
class Working : public StepObserver<double> {
 public:
  explicit Working(const std::function<void()>& working) : working_(working) {}
  void on_step(const double&, const State&) override { working_(); }

 private:
  const std::function<void()>& working_;
};

class Flight : public lockstep::ClockWork {
 public:
  Flight(const FlightSetup& setup, bool wall_time, Progress* progress)
      : sequencer_(setup), wall_time_(wall_time), progress_(progress) {}

  bool ended() const override { return sequencer_.ended(); }
  double t_s() const override { return sequencer_.t(); }
  lockstep::TickState state() const override {
    return net::to_message(sequencer_.t(), sequencer_.x(), sequencer_.setup(), sequencer_.phase());
  }
  void integrate(std::int64_t run_id, std::int64_t frame, double t_next_s, const lockstep::Answers& answers,
                 lockstep::FrameOutput* out, const std::function<void()>& working) override {
    const guidance_command_t command = decoded<guidance_command_t>(answers.at(kGuidance));
    const atmosphere_model_t am = decoded<atmosphere_model_t>(answers.at(kAtmosphereServer));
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
    // Every accepted step tells the clock it works (its heartbeat, docs/lockstep.md).
    Working beat(working);
    sequencer_.set_observer(&beat);
    sequencer_.advance(t_next_s, net::from_message(command), atm_.get(), &steps, &evs);
    sequencer_.set_observer(nullptr);
    // Encoding a million steps takes seconds too; each step's coefficients
    // go once encoded (a frame of a million steps held both, 1.8 GB).
    for (std::size_t i = 0; i < steps.size(); ++i) {
      out->telemetry.push_back(framed(net::to_message(steps[i]), run_id, frame, i));
      std::vector<double>().swap(steps[i].coefficients);
      working();
    }
    for (std::size_t i = 0; i < evs.size(); ++i) out->events.push_back(framed(net::to_message(evs[i]), run_id, frame, i));
    progress_->frame(sequencer_.t(), sequencer_.x(), sequencer_.phase());
  }
  lockstep::Bytes summary(std::int64_t run_id) const override {
    std::ostringstream js;
    SummaryOptions so;
    so.wall_time = wall_time_;
    const RunResult run = sequencer_.result();
    write_summary_json(js, sequencer_.setup(), run, so);
    run_summary_t m = net::to_message(sequencer_.setup(), run, js.str());
    m.run_id = run_id;
    return lockstep::encode_message(m);
  }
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

struct IntegratorOptions {
  lockstep::ProcessOptions process;
  lockstep::ClockOptions clock;
  double resend_ms = 20.0;
  std::string progress_mode = "none";
  std::string isa;  // --isa: [integrator] isa's override
  std::vector<std::string> extra_participants;
};

// Every --participant needs a name of its own: not one of the run's
// processes, nor another --participant's. Returns an exit code, or -1.
int check_participant_names(const std::vector<std::string>& extra) {
  for (std::size_t i = 0; i < extra.size(); ++i) {
    const std::string& name = extra[i];
    const bool taken = name == kGuidance || name == kAtmosphereServer || name == kLogger || name == "integrator" ||
                       std::find(extra.begin(), extra.begin() + i, name) != extra.begin() + i;
    if (name.empty() || taken) {
      std::fprintf(stderr, "marsim-integrator: --participant '%s': a name of its own is needed\n", name.c_str());
      return kExitConfig;
    }
  }
  return -1;
}

// The command line into io; returns an exit code, or -1 to run.
int parse_options(int argc, char** argv, IntegratorOptions& io) {
  po::options_description extra("integrator");
  extra.add_options()("version", "print the version")(
      "period", po::value(&io.clock.period_s), "frame period [s] (the guidance period)")(
      "rate", po::value(&io.clock.rate), "pace frames at this multiple of real time (0: as fast as possible)")(
      "resend-ms", po::value(&io.resend_ms), "resend an unanswered tick after this long [ms]")(
      "progress", po::value(&io.progress_mode), "status line on stdout: tty (rewritten in place), lines (every 5 s) or none")(
      "no-wall-time", "summary with \"wall_s\": null (byte-comparable runs)")(
      "isa", po::value(&io.isa), "instruction set the propagators run in: auto|baseline|x86-64-v3|x86-64-v4 (overrides [integrator] isa)")(
      "participant", po::value(&io.extra_participants)->composing(),
      "wait also on this process (its node name), which acknowledges every tick; repeatable");
  if (int rc = lockstep::parse_process_options(argc, argv, "marsim-integrator", extra, true, io.process); rc >= 0)
    return rc;
  if (io.progress_mode != "tty" && io.progress_mode != "lines" && io.progress_mode != "none") {
    std::fprintf(stderr, "marsim-integrator: --progress %s: tty, lines or none\n", io.progress_mode.c_str());
    return kExitConfig;
  }
  if (int rc = check_participant_names(io.extra_participants); rc >= 0) return rc;
  if (io.process.vm.count("isa")) {
    if (const std::string why = isa::option_error(io.isa); !why.empty()) {
      std::fprintf(stderr, "marsim-integrator: %s\n", why.c_str());
      return kExitConfig;
    }
    io.process.sets.push_back("integrator.isa=" + io.isa);
  }
  io.clock.resend_s = io.resend_ms * 1e-3;
  io.clock.timeout_s = io.process.timeout_s;
  io.clock.handshake_min_s = io.process.join_timeout_s;
  return -1;
}

// Runs the clock over the flight until its end and reports the run;
// returns the exit code.
int run_flight_clock(const IntegratorOptions& io, const FlightSetup& setup) {
  try {
    lockstep::UdpmNode node(io.process.node("integrator"));
    Progress progress(io.progress_mode, setup);
    Flight flight(setup, !io.process.vm.count("no-wall-time"), &progress);
    lockstep::ClockReport report;
    const int clock_rc = lockstep::run_clock(node, io.clock, participants(io.extra_participants), flight, &report);
    progress.done();
    if (int rc = clock_rc; rc != 0) {
      if (node.ignored_any())
        std::fprintf(stderr, "marsim-integrator: ignored messages: %s\n", node.ignored_report().c_str());
      return rc;
    }
    std::fprintf(stderr,
                 "marsim-integrator: run %lld done: frames %lld, %.3f s wall, %ld steps; ignored messages: %s\n",
                 static_cast<long long>(io.process.run_id), static_cast<long long>(report.frames), report.wall_s,
                 flight.steps(), node.ignored_report().c_str());
    const RunResult r = flight.result();
    warn_above_table("marsim-integrator", setup, r);
    if (!planned(setup.scenario.coast, r.flight.ended_by)) {
      std::fprintf(stderr, "marsim-integrator: the flight ended by %s, not as the scenario plans%s%s\n",
                   to_string(r.flight.ended_by), r.flight.end_detail.empty() ? "" : ": ", r.flight.end_detail.c_str());
      return exit_code::kOffPlan;
    }
    return exit_code::kOk;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-integrator: %s\n", e.what());
    return exit_code::kFailure;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (answer_version(argc, argv, "marsim-integrator")) {  // and the instruction set a run would use
    std::printf("%s\n", isa::version_line().c_str());
    return 0;
  }
  IntegratorOptions io;
  if (int rc = parse_options(argc, argv, io); rc >= 0) return rc;
  FlightSetup setup;
  try {
    if (!(io.clock.period_s > 0)) throw ConfigError("--period must be > 0");
    setup = prepare_flight(load_scenario(io.process.scenario, io.process.sets));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-integrator: %s\n", e.what());
    return kExitConfig;
  }
  return run_flight_clock(io, setup);
}
