// marsim-logger: the lockstep participant that keeps the record of a run.
// It acknowledges frame k only when it holds every message of frame k-1,
// and writes each frame once, in a canonical order, so that no frame is
// missing and two runs give the same bytes:
//   run.lcmlog      every message of the run (lcm-logplayer replays it);
//                   timestamps are simulation time [us]
//   trajectory.csv  the trajectory sampled from the Taylor telemetry every
//                   --sample-s seconds plus every event, as marsim-solo
//                   writes it (docs/trajectory.md); derived quantities need
//                   the planet and atmosphere of --scenario
//   summary.json    the run summary (schema marsim.summary.v2, docs/summary.md)
// Each is written as NAME.part, every write checked, and renamed to NAME
// only when the run is complete (summary.json last): a folder with
// summary.json holds one whole run. A failed run leaves its .part files
// (each frame is flushed as it is written: a log cut by a crash still reads)
// and exits 5 naming the file when a write failed (docs/exit-codes.md).
#include <boost/program_options.hpp>
#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "atmosphere/lcm/atmosphere_codec.h"
#include "exit_codes.h"
#include "marsim/version.h"
#include "lockstep/udpm_node.h"
#include "logger/trajectory/output_file.h"
#include "logger/run_recorder.h"
#include "lockstep/participant.h"
#include "lockstep/process_options.h"
#include "marsim/atmosphere_model_t.hpp"
#include "marsim/event_t.hpp"
#include "marsim/frame_tick_t.hpp"
#include "marsim/guidance_command_t.hpp"
#include "marsim/run_summary_t.hpp"
#include "marsim/taylor_step_t.hpp"
#include "sim/scenario/atmosphere_setup.h"

namespace po = boost::program_options;
using namespace marsim;

namespace {

struct LoggerOptions {
  lockstep::ProcessOptions process;
  std::string out_dir = ".", scenario_path;
  std::vector<std::string> sets;
  double sample_s = 1.0;
};

// The command line; returns an exit code, or -1 to run.
int parse_options(int argc, char** argv, LoggerOptions& lo) {
  lo.process.seed = 4;
  po::options_description extra("logger");
  extra.add_options()("version", "print the version")(
      "out", po::value(&lo.out_dir), "output folder")(
      "scenario", po::value(&lo.scenario_path), "the run's scenario: planet and atmosphere of trajectory.csv's derived columns")(
      "set", po::value(&lo.sets)->composing(), "the run's overrides of the scenario: section.key=value (repeatable)")(
      "sample-s", po::value(&lo.sample_s), "trajectory.csv: a row every S seconds, plus every event; 0: every step");
  if (int rc = lockstep::parse_process_options(argc, argv, "marsim-logger", extra, false, lo.process); rc >= 0) return rc;
  if (!(lo.sample_s >= 0) || !std::isfinite(lo.sample_s)) {
    std::fprintf(stderr, "marsim-logger: --sample-s %g: must be a finite number >= 0 [s]\n", lo.sample_s);
    return exit_code::kBadInput;
  }
  return -1;
}

// The planet and atmosphere of the derived columns: the scenario's, as
// marsim-solo uses them; without one, Mars in vacuum (Mach and q zero).
// Then the output folder. Returns an exit code, or -1 to run.
int prepare(const LoggerOptions& lo, Scenario& sc, FlightAtmosphere& atm) {
  if (!lo.scenario_path.empty()) {
    try {
      sc = load_scenario(lo.scenario_path, lo.sets);
      atm = prepare_atmosphere(sc);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "marsim-logger: %s\n", e.what());
      return exit_code::kBadInput;
    }
  }
  try {
    std::filesystem::create_directories(lo.out_dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-logger: %s\n", e.what());
    return exit_code::kIo;
  }
  return -1;
}

logger::RawMessage raw(const char* channel, const lcm::ReceiveBuffer& rb, double t) {
  const auto* p = static_cast<const unsigned char*>(rb.data);
  return {channel, std::vector<unsigned char>(p, p + rb.data_size), t};
}

// The run's messages into the frame log. Messages for frames far past the
// log's (forged or stray) are counted and ignored, never stored.
void subscribe_run_messages(lockstep::Node& node, RunRecorder& rec) {
  // The callbacks outlive this function: they hold the node, the frame log
  // and the recorder by pointer.
  lockstep::Node* n = &node;
  logger::FrameLog* frames = &rec.frames();
  auto taken = [n](bool in_window) {
    if (!in_window) n->count_out_of_window();
  };
  node.subscribe<guidance_command_t>(lockstep::kCommand, [frames, taken](const guidance_command_t& c, const lcm::ReceiveBuffer& rb) {
    taken(frames->add_command(c.frame, raw(lockstep::kCommand, rb, c.t_s)));
  });
  node.subscribe<atmosphere_model_t>(lockstep::kAtmosphere, [n, frames, taken](const atmosphere_model_t& a, const lcm::ReceiveBuffer& rb) {
    // One that decodes but cannot be flown is ignored, as the clock
    // ignores it: the log holds what was flown.
    if (!net::usable(a)) {
      n->count_malformed();
      return;
    }
    taken(frames->add_atmosphere(a.frame, raw(lockstep::kAtmosphere, rb, 0.0)));
  });
  node.subscribe<taylor_step_t>(lockstep::kTaylor, [frames, taken](const taylor_step_t& s, const lcm::ReceiveBuffer& rb) {
    taken(frames->add_taylor_step(s.frame, s.index, raw(lockstep::kTaylor, rb, s.t0_s)));
  });
  node.subscribe<event_t>(lockstep::kEvent, [frames, taken](const event_t& e, const lcm::ReceiveBuffer& rb) {
    taken(frames->add_event(e.frame, e.index, raw(lockstep::kEvent, rb, e.t_s)));
  });
  RunRecorder* r = &rec;
  node.subscribe<run_summary_t>(lockstep::kSummary, [r](const run_summary_t& s, const lcm::ReceiveBuffer&) {
    // The clock sends it just before every final tick until we answer;
    // one that came before (not the run's) is forgotten at each tick.
    r->summary() = s;
  });
}

// Takes part in the run until its end, acknowledging frame k only once
// frame k-1 is written; returns the exit code.
int record_run(lockstep::Node& node, RunRecorder& rec, const lockstep::ParticipantOptions& popt,
               std::int64_t run_id) {
  std::int64_t final_frame = -1;
  const int rc = lockstep::run_participant(
      node, popt,
      [&](const frame_tick_t& t, bool) {
        if (!rec.io_error().empty()) return;  // no acknowledgement: the run cannot be recorded
        if (!rec.frames().add_tick(t)) node.count_out_of_window();
        if (!t.is_final && final_frame < 0) rec.summary() = run_summary_t{};
        rec.flush_ready();
        if (!rec.io_error().empty()) return;
        if (t.is_final) final_frame = t.frame;
        // Acknowledge frame k once frame k-1 is written. Until then each tick
        // gets frame k-1's acknowledgement again (still true): the clock
        // hears that the logger works, not an answer. A frame of a million
        // Taylor steps takes minutes to arrive, and the clock took the
        // silence for a lost logger (docs/lockstep.md, Endings).
        if (!t.is_final && rec.frames().written() >= t.frame - 1)
          lockstep::send_ack(node, t.frame);
        else if (t.frame >= 1 && rec.frames().written() < t.frame - 1)
          lockstep::send_ack(node, t.frame - 1);
      },
      [&]() {
        if (!rec.io_error().empty()) return false;
        if (final_frame < 0 || rec.frames().written() < final_frame - 1 || rec.summary().summary_json.empty())
          return false;
        rec.finish(final_frame, run_id);
        return rec.io_error().empty();
      },
      [&]() { return rec.io_error(); });  // a failed write ends the run (an abort naming the file)
  if (!rec.io_error().empty()) {
    std::fprintf(stderr, "marsim-logger: the run is not recorded completely: %s\n", rec.io_error().c_str());
    return exit_code::kIo;
  }
  if (!rec.summary_written()) {
    std::fprintf(stderr, "marsim-logger: the run ended before its summary; %lld frames are in %s.part\n",
                 static_cast<long long>(rec.frames().written() + 1), rec.log_path().c_str());
  }
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  if (answer_version(argc, argv, "marsim-logger")) return 0;
  LoggerOptions lo;
  if (int rc = parse_options(argc, argv, lo); rc >= 0) return rc;
  Scenario sc;
  FlightAtmosphere atm;
  if (int rc = prepare(lo, sc, atm); rc >= 0) return rc;
  try {
    lockstep::UdpmNode node(lo.process.node("logger"));
    RunRecorder rec(node, lo.out_dir, sc.planet, atm.at_launch.get(), lo.sample_s);
    subscribe_run_messages(node, rec);
    return record_run(node, rec, lo.process.participant(), lo.process.run_id);
  } catch (const output::OutputError& e) {
    std::fprintf(stderr, "marsim-logger: %s\n", e.what());
    return exit_code::kIo;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-logger: %s\n", e.what());
    return exit_code::kFailure;
  }
}
