// marsim-logger: the lockstep participant that keeps the record of a run.
// It acknowledges frame k only when it holds every message of frame k-1,
// and writes each frame once, in a canonical order, so that no frame is
// missing and two runs give the same bytes:
//   run.lcmlog      every message of the run (lcm-logplayer replays it);
//                   timestamps are simulation time [us]
//   trajectory.csv  one row per frame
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
#include "lockstep/node.h"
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

namespace po = boost::program_options;
using namespace marsim;

namespace {

logger::RawMessage raw(const char* channel, const lcm::ReceiveBuffer& rb, double t) {
  const auto* p = static_cast<const unsigned char*>(rb.data);
  return {channel, std::vector<unsigned char>(p, p + rb.data_size), t};
}

const char* phase_name(int p) { return p == 0 ? "burn" : p == 1 ? "coast" : "ended"; }

}  // namespace

int main(int argc, char** argv) {
  if (answer_version(argc, argv, "marsim-logger")) return 0;
  lockstep::ProcessOptions o;
  o.seed = 4;
  std::string out_dir = ".";
  po::options_description extra("logger");
  extra.add_options()("version", "print the version")(
      "out", po::value(&out_dir), "output folder");
  if (int rc = lockstep::parse_process_options(argc, argv, "marsim-logger", extra, false, o); rc >= 0) return rc;
  const std::int64_t run_id = o.run_id;
  try {
    std::filesystem::create_directories(out_dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-logger: %s\n", e.what());
    return exit_code::kIo;
  }
  const std::string log_path = out_dir + "/run.lcmlog", csv_path = out_dir + "/trajectory.csv",
                    summary_path = out_dir + "/summary.json";
  try {
    lockstep::Node node(o.node("logger"));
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
    csv.write(
        "frame,t_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,mass_kg,altitude_km,latitude_deg,"
        "longitude_deg,ground_speed_m_s,inertial_speed_m_s,flight_path_deg,heading_deg,"
        "mach,dynamic_pressure_Pa,phase\n");
    run_summary_t summary{};  // the clock's, typed fields and JSON text
    bool summary_written = false;

    // The log holds each message as it was sent: with a key, its MAC after
    // it (the frame log keeps the authenticated bytes only, and re-encodes
    // the tick and the summary).
    auto write = [&](const logger::RawMessage& r) {
      if (!io_error.empty()) return;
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
    auto csv_row = [&](const frame_tick_t& t) {
      const auto& s = t.state;
      if (!io_error.empty()) return;
      std::fprintf(csv.get(), "%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%s\n",
                   static_cast<long long>(t.frame), s.t_s, s.r_I[0], s.r_I[1], s.r_I[2], s.v_I[0], s.v_I[1],
                   s.v_I[2], s.mass_kg, s.altitude_km, s.latitude_deg, s.longitude_deg, s.ground_speed_m_s,
                   s.inertial_speed_m_s, s.flight_path_deg, s.heading_deg, s.mach, s.dynamic_pressure_Pa,
                   phase_name(s.phase));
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
