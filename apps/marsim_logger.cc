// marsim-logger: the lockstep participant that keeps the record of a run.
// It acknowledges frame k only when it holds every message of frame k-1,
// and writes each frame once, in a canonical order, so that no frame is
// missing and two runs give the same bytes:
//   run.lcmlog      every message of the run (lcm-logplayer replays it);
//                   timestamps are simulation time [us]
//   trajectory.csv  one row per frame
//   summary.json    the run summary (schema marsim.summary.v1)
// Each frame is flushed as it is written: a log cut by a crash stays readable.
#include <boost/program_options.hpp>
#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <vector>

#include "lockstep/node.h"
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

struct Raw {
  std::string channel;
  std::vector<unsigned char> bytes;
  double t_s = 0;
};

Raw raw(const char* channel, const lcm::ReceiveBuffer& rb, double t) {
  const auto* p = static_cast<const unsigned char*>(rb.data);
  return Raw{channel, std::vector<unsigned char>(p, p + rb.data_size), t};
}

struct Frame {
  bool has_tick = false;
  frame_tick_t tick;
  Raw tick_raw, command, atmosphere;
  bool has_command = false, has_atmosphere = false;
  std::map<int, Raw> telemetry, events;
};

const char* phase_name(int p) { return p == 0 ? "burn" : p == 1 ? "coast" : "ended"; }

}  // namespace

int main(int argc, char** argv) {
  lockstep::ProcessOptions o;
  o.seed = 4;
  std::string out_dir = ".";
  po::options_description extra("logger");
  extra.add_options()("out", po::value(&out_dir), "output folder");
  if (int rc = lockstep::parse_process_options(argc, argv, "marsim-logger", extra, false, o); rc >= 0) return rc;
  const std::int64_t run_id = o.run_id;
  try {
    std::filesystem::create_directories(out_dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-logger: %s\n", e.what());
    return 2;
  }
  try {
    lockstep::Node node(o.node("logger"));
    lcm::LogFile log(out_dir + "/run.lcmlog", "w");
    std::FILE* csv = std::fopen((out_dir + "/trajectory.csv").c_str(), "w");
    if (!log.good() || !csv) {
      std::fprintf(stderr, "marsim-logger: cannot write into %s\n", out_dir.c_str());
      return 1;
    }
    std::fprintf(csv,
                 "frame,t_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,mass_kg,altitude_km,latitude_deg,"
                 "longitude_deg,ground_speed_m_s,inertial_speed_m_s,flight_path_deg,heading_deg,"
                 "mach,dynamic_pressure_Pa,phase\n");
    std::map<std::int64_t, Frame> frames;
    std::int64_t written = -1;  // frames written so far: 0..written
    std::string summary;
    bool summary_written = false;

    auto write = [&](const Raw& r) {
      lcm::LogEvent ev;
      ev.eventnum = 0;
      ev.timestamp = static_cast<int64_t>(std::llround(r.t_s * 1e6));
      ev.channel = r.channel;
      ev.datalen = static_cast<int32_t>(r.bytes.size());
      ev.data = const_cast<unsigned char*>(r.bytes.data());
      log.writeEvent(&ev);
    };
    auto csv_row = [&](const frame_tick_t& t) {
      const auto& s = t.state;
      std::fprintf(csv, "%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%s\n",
                   static_cast<long long>(t.frame), s.t_s, s.r_I[0], s.r_I[1], s.r_I[2], s.v_I[0], s.v_I[1],
                   s.v_I[2], s.mass_kg, s.altitude_km, s.latitude_deg, s.longitude_deg, s.ground_speed_m_s,
                   s.inertial_speed_m_s, s.flight_path_deg, s.heading_deg, s.mach, s.dynamic_pressure_Pa,
                   phase_name(s.phase));
    };
    // Frame k is complete when its tick, command and atmosphere are here and
    // the next tick's counts of telemetry and events are met.
    auto complete = [&](std::int64_t k) {
      auto it = frames.find(k), nx = frames.find(k + 1);
      if (it == frames.end() || nx == frames.end() || !it->second.has_tick || !nx->second.has_tick) return false;
      const Frame& f = it->second;
      const frame_tick_t& next = nx->second.tick;
      return f.has_command && f.has_atmosphere &&
             static_cast<int>(f.telemetry.size()) == next.prev_telemetry_count &&
             static_cast<int>(f.events.size()) == next.prev_event_count;
    };
    auto flush_ready = [&]() {
      while (complete(written + 1)) {
        Frame& f = frames[written + 1];
        f.command.t_s = f.atmosphere.t_s = f.tick.t_s;
        write(f.tick_raw);
        csv_row(f.tick);
        write(f.command);
        write(f.atmosphere);
        // Telemetry and events in time order (both already are, by index).
        auto ti = f.telemetry.begin();
        auto ei = f.events.begin();
        while (ti != f.telemetry.end() || ei != f.events.end()) {
          if (ei == f.events.end() || (ti != f.telemetry.end() && ti->second.t_s <= ei->second.t_s))
            write((ti++)->second);
          else
            write((ei++)->second);
        }
        ++written;
        frames.erase(written);
        std::fflush(log.getFilePtr());
        std::fflush(csv);
      }
    };
    auto finish = [&](const Frame& last) {
      if (summary_written) return;
      write(last.tick_raw);
      csv_row(last.tick);
      Raw s{lockstep::kSummary, {}, last.tick.t_s};
      run_summary_t m;
      m.run_id = run_id;
      m.summary_json = summary;
      s.bytes.resize(m.getEncodedSize());
      m.encode(s.bytes.data(), 0, static_cast<int>(s.bytes.size()));
      write(s);
      std::fflush(log.getFilePtr());
      std::fclose(csv);
      csv = nullptr;
      std::ofstream(out_dir + "/summary.json") << summary;
      summary_written = true;
    };

    node.subscribe<guidance_command_t>(lockstep::kCommand, [&](const guidance_command_t& c, const lcm::ReceiveBuffer& rb) {
      if (c.frame <= written) return;
      Frame& f = frames[c.frame];
      if (!f.has_command) { f.command = raw(lockstep::kCommand, rb, c.t_s); f.has_command = true; }
    });
    node.subscribe<atmosphere_model_t>(lockstep::kAtmosphere, [&](const atmosphere_model_t& a, const lcm::ReceiveBuffer& rb) {
      if (a.frame <= written) return;
      Frame& f = frames[a.frame];
      if (!f.has_atmosphere) {
        const double t = f.has_tick ? f.tick.t_s : 0.0;
        f.atmosphere = raw(lockstep::kAtmosphere, rb, t);
        f.has_atmosphere = true;
      }
    });
    node.subscribe<taylor_step_t>(lockstep::kTaylor, [&](const taylor_step_t& s, const lcm::ReceiveBuffer& rb) {
      if (s.frame <= written) return;
      frames[s.frame].telemetry.emplace(s.index, raw(lockstep::kTaylor, rb, s.t0_s));
    });
    node.subscribe<event_t>(lockstep::kEvent, [&](const event_t& e, const lcm::ReceiveBuffer& rb) {
      if (e.frame <= written) return;
      frames[e.frame].events.emplace(e.index, raw(lockstep::kEvent, rb, e.t_s));
    });
    node.subscribe<run_summary_t>(lockstep::kSummary, [&](const run_summary_t& s, const lcm::ReceiveBuffer&) {
      summary = s.summary_json;
    });
    lockstep::ParticipantOptions popt;
    popt.timeout_s = o.timeout_s;
    std::int64_t final_frame = -1;
    const int rc = lockstep::run_participant(
        node, popt,
        [&](const frame_tick_t& t, bool) {
          if (t.frame > written) {
            Frame& f = frames[t.frame];
            if (!f.has_tick) {
              f.tick = t;
              f.has_tick = true;
              // The tick came through the participant's own subscription;
              // re-encode it (identical bytes: LCM encoding is canonical).
              Raw r{lockstep::kTick, std::vector<unsigned char>(t.getEncodedSize()), t.t_s};
              t.encode(r.bytes.data(), 0, static_cast<int>(r.bytes.size()));
              f.tick_raw = r;
            }
          }
          flush_ready();
          if (t.final) final_frame = t.frame;
          // Acknowledge frame k once frame k-1 is written.
          if (!t.final && written >= t.frame - 1) lockstep::send_ack(node, t.frame);
        },
        [&]() {
          if (final_frame < 0 || written < final_frame - 1 || summary.empty()) return false;
          finish(frames[final_frame]);
          return true;
        });
    if (!summary_written) {
      if (csv) std::fclose(csv);
      std::fprintf(stderr, "marsim-logger: the run ended before its summary; %lld frames are in %s/run.lcmlog\n",
                   static_cast<long long>(written + 1), out_dir.c_str());
    }
    return rc;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-logger: %s\n", e.what());
    return 1;
  }
}
