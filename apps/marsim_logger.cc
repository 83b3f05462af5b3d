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
#include <cstring>
#include <filesystem>
#include <cerrno>
#include <memory>
#include <iostream>
#include <map>
#include <vector>

#include "atmosphere/lcm/atmosphere_codec.h"
#include "exit_codes.h"
#include "marsim/version.h"
#include "lockstep/udpm_node.h"
#include "output_file.h"
#include "logger/frame_log.h"
#include "lockstep/participant.h"
#include "lockstep/process_options.h"
#include "marsim/atmosphere_model_t.hpp"
#include "marsim/event_t.hpp"
#include "marsim/frame_tick_t.hpp"
#include "marsim/guidance_command_t.hpp"
#include "marsim/run_summary_t.hpp"
#include "marsim/taylor_step_t.hpp"
#include "sim/flight/setup.h"
#include "sim/flight/trajectory_csv.h"
#include "sim/lcm/flight_messages.h"

namespace po = boost::program_options;
using namespace marsim;

namespace {

logger::RawMessage raw(const char* channel, const lcm::ReceiveBuffer& rb, double t) {
  const auto* p = static_cast<const unsigned char*>(rb.data);
  return {channel, std::vector<unsigned char>(p, p + rb.data_size), t};
}

}  // namespace

int main(int argc, char** argv) {
  if (answer_version(argc, argv, "marsim-logger")) return 0;
  lockstep::ProcessOptions o;
  o.seed = 4;
  std::string out_dir = ".", scenario_path;
  std::vector<std::string> sets;
  double sample_s = 1.0;
  po::options_description extra("logger");
  extra.add_options()("version", "print the version")(
      "out", po::value(&out_dir), "output folder")(
      "scenario", po::value(&scenario_path), "the run's scenario: planet and atmosphere of trajectory.csv's derived columns")(
      "set", po::value(&sets)->composing(), "the run's overrides of the scenario: section.key=value (repeatable)")(
      "sample-s", po::value(&sample_s), "trajectory.csv: a row every S seconds, plus every event; 0: every step");
  if (int rc = lockstep::parse_process_options(argc, argv, "marsim-logger", extra, false, o); rc >= 0) return rc;
  const std::int64_t run_id = o.run_id;
  if (!(sample_s >= 0) || !std::isfinite(sample_s)) {
    std::fprintf(stderr, "marsim-logger: --sample-s %g: must be a finite number >= 0 [s]\n", sample_s);
    return exit_code::kBadInput;
  }
  // The planet and atmosphere of the derived columns: the scenario's, as
  // marsim-solo uses them; without one, Mars in vacuum (Mach and q zero).
  FlightSetup setup;
  if (!scenario_path.empty()) {
    try {
      setup = prepare_flight(load_scenario(scenario_path, sets));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "marsim-logger: %s\n", e.what());
      return exit_code::kBadInput;
    }
  }  try {
    std::filesystem::create_directories(out_dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-logger: %s\n", e.what());
    return exit_code::kIo;
  }
  const std::string log_path = out_dir + "/run.lcmlog", csv_path = out_dir + "/trajectory.csv",
                    summary_path = out_dir + "/summary.json";
  try {
    lockstep::UdpmNode node(o.node("logger"));
    // An earlier run's results go first: this folder will hold this run's.
    for (const auto& p : {summary_path, log_path, csv_path}) output::remove_result(p);
    output::OutputFile csv(csv_path);
    csv.keep_partial();
    auto log = std::make_unique<lcm::LogFile>(log_path + ".part", "w");
    if (!log->good()) throw output::OutputError("cannot create " + log_path + ".part: " + std::strerror(errno));
    std::string io_error;  // the first failed write: the run stops on it
    auto log_failed = [&](const char* what) {
      if (io_error.empty()) io_error = std::string(what) + " " + log_path + ".part: " + std::strerror(errno);
    };
    auto flush_log = [&] {
      errno = 0;
      if (std::fflush(log->getFilePtr()) != 0 || std::ferror(log->getFilePtr())) log_failed("cannot write");
    };
    auto checked = [&](auto&& f) {  // a write into the CSV, its failure kept
      if (!io_error.empty()) return;
      try {
        f();
      } catch (const output::OutputError& e) {
        io_error = e.what();
      }
    };
    TrajectoryCsv trajectory(csv.get(), setup.scenario.planet, setup.model.atmosphere, sample_s);
    // The frame being logged: its start, Taylor steps and events.
    bool started = false;
    double frame_t_s = 0;
    State frame_x{};
    std::vector<TaylorStepRecord> frame_steps;
    std::vector<FlightEvent> frame_events;
    run_summary_t summary{};  // the clock's, typed fields and JSON text
    bool summary_written = false;

    // The log holds each message as it was sent: with a key, its MAC after
    // it (the frame log keeps the authenticated bytes only, and re-encodes
    // the tick and the summary).
    auto write = [&](const logger::RawMessage& r) {
      if (!io_error.empty()) return;
      const int n = static_cast<int>(r.bytes.size());
      if (r.channel == lockstep::kTaylor) {
        taylor_step_t m;
        if (m.decode(r.bytes.data(), 0, n) == n) frame_steps.push_back(net::from_message(m));
      } else if (r.channel == lockstep::kEvent) {
        event_t m;
        if (m.decode(r.bytes.data(), 0, n) == n) frame_events.push_back(net::from_message(m));
      }
      std::vector<unsigned char> bytes = r.bytes;
      const std::vector<unsigned char> tag = node.mac_of(r.channel, r.bytes);
      bytes.insert(bytes.end(), tag.begin(), tag.end());
      lcm::LogEvent ev;
      ev.eventnum = 0;
      ev.timestamp = static_cast<int64_t>(std::llround(r.t_s * 1e6));
      ev.channel = r.channel;
      ev.datalen = static_cast<int32_t>(bytes.size());
      ev.data = bytes.data();
      errno = 0;
      if (log->writeEvent(&ev) != 0) log_failed("cannot write");
    };
    // Each tick starts a frame: the one before it is complete.
    auto csv_row = [&](const frame_tick_t& t) {
      if (!io_error.empty()) return;
      const auto& st = t.state;
      checked([&] {
        if (started) trajectory.frame(frame_t_s, frame_x, frame_steps, frame_events);
        frame_t_s = st.t_s;
        for (int i = 0; i < 3; ++i) {
          frame_x[i] = st.r_I[i];
          frame_x[3 + i] = st.v_I[i];
        }
        frame_x[6] = st.mass_kg;
        if (!started) trajectory.start(frame_x);
        started = true;
      });
      frame_steps.clear();
      frame_events.clear();
    };
    logger::FrameLog frames(write, csv_row);
    // Each frame is flushed as it is written: a log cut by a crash stays readable.
    auto flush_ready = [&]() {
      if (frames.flush_ready() > 0) {
        flush_log();
        checked([&] { csv.flush(); });
      }
    };
    // The whole run is written: close, check and rename into place.
    auto finish = [&](std::int64_t final_frame) {
      if (summary_written) return;
      run_summary_t m = summary;
      m.run_id = run_id;
      frames.finish(final_frame, m);
      flush_log();
      log.reset();  // closes the log (its writes are flushed and checked above)
      checked([&] { csv.close(); });
      checked([&] {
        output::OutputFile js(summary_path);
        js.write(summary.summary_json);
        js.close();
        output::commit_part(log_path);
        csv.commit();
        js.commit();  // last: summary.json says the run is whole
      });
      summary_written = true;
    };

    // Messages for frames far past the log's (forged or stray) are counted
    // and ignored, never stored.
    auto taken = [&](bool in_window) {
      if (!in_window) node.count_out_of_window();
    };
    std::int64_t final_frame = -1;
    node.subscribe<guidance_command_t>(lockstep::kCommand, [&](const guidance_command_t& c, const lcm::ReceiveBuffer& rb) {
      taken(frames.add_command(c.frame, raw(lockstep::kCommand, rb, c.t_s)));
    });
    node.subscribe<atmosphere_model_t>(lockstep::kAtmosphere, [&](const atmosphere_model_t& a, const lcm::ReceiveBuffer& rb) {
      // One that decodes but cannot be flown is ignored, as the clock
      // ignores it: the log holds what was flown.
      if (!net::usable(a)) {
        node.count_malformed();
        return;
      }
      taken(frames.add_atmosphere(a.frame, raw(lockstep::kAtmosphere, rb, 0.0)));
    });
    node.subscribe<taylor_step_t>(lockstep::kTaylor, [&](const taylor_step_t& s, const lcm::ReceiveBuffer& rb) {
      taken(frames.add_taylor_step(s.frame, s.index, raw(lockstep::kTaylor, rb, s.t0_s)));
    });
    node.subscribe<event_t>(lockstep::kEvent, [&](const event_t& e, const lcm::ReceiveBuffer& rb) {
      taken(frames.add_event(e.frame, e.index, raw(lockstep::kEvent, rb, e.t_s)));
    });
    node.subscribe<run_summary_t>(lockstep::kSummary, [&](const run_summary_t& s, const lcm::ReceiveBuffer&) {
      // The clock sends it just before every final tick until we answer;
      // one that came before (not the run's) is forgotten at each tick.
      summary = s;
    });
    lockstep::ParticipantOptions popt;
    popt.timeout_s = o.timeout_s;
    const int rc = lockstep::run_participant(
        node, popt,
        [&](const frame_tick_t& t, bool) {
          if (!io_error.empty()) return;  // no acknowledgement: the run cannot be recorded
          taken(frames.add_tick(t));
          if (!t.is_final && final_frame < 0) summary = run_summary_t{};
          flush_ready();
          if (!io_error.empty()) return;
          if (t.is_final) final_frame = t.frame;
          // Acknowledge frame k once frame k-1 is written.
          if (!t.is_final && frames.written() >= t.frame - 1) lockstep::send_ack(node, t.frame);
        },
        [&]() {
          if (!io_error.empty()) return false;
          if (final_frame < 0 || frames.written() < final_frame - 1 || summary.summary_json.empty()) return false;
          finish(final_frame);
          return io_error.empty();
        },
        [&]() { return io_error; });  // a failed write ends the run (an abort naming the file)
    if (!io_error.empty()) {
      std::fprintf(stderr, "marsim-logger: the run is not recorded completely: %s\n", io_error.c_str());
      return exit_code::kIo;
    }
    if (!summary_written) {
      std::fprintf(stderr, "marsim-logger: the run ended before its summary; %lld frames are in %s.part\n",
                   static_cast<long long>(frames.written() + 1), log_path.c_str());
    }
    return rc;
  } catch (const output::OutputError& e) {
    std::fprintf(stderr, "marsim-logger: %s\n", e.what());
    return exit_code::kIo;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-logger: %s\n", e.what());
    return exit_code::kFailure;
  }
}
