// marsim-integrator: the state integrator and the lockstep clock of a
// distributed run (docs/lockstep.md). Each frame it ticks with the state,
// resends until guidance, atmosphere and logger have answered, integrates
// the frame, and publishes the Taylor telemetry and events.
#include <boost/program_options.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "atmosphere/lcm/atmosphere_codec.h"
#include "sim/lcm/command_codec.h"
#include "lockstep/node.h"
#include "lockstep/process_options.h"
#include "marsim/abort_t.hpp"
#include "marsim/atmosphere_model_t.hpp"
#include "marsim/event_t.hpp"
#include "marsim/frame_ack_t.hpp"
#include "marsim/frame_tick_t.hpp"
#include "marsim/guidance_command_t.hpp"
#include "marsim/run_summary_t.hpp"
#include "marsim/taylor_step_t.hpp"
#include "sim/flight/sequencer.h"
#include "sim/model/reference_frames.h"
#include "sim/flight/summary.h"

namespace po = boost::program_options;
using namespace marsim;

namespace {

constexpr int kExitConfig = 2, kExitAbort = 3;

vehicle_state_t state_message(std::int64_t run_id, std::int64_t frame, double t, const State& x,
                              const FlightSetup& s, FlightPhase phase) {
  const Derived d = derive(t, x, s.scenario.planet, s.model.atmosphere);
  vehicle_state_t m{};
  m.run_id = run_id;
  m.frame = frame;
  m.t_s = t;
  for (int i = 0; i < 3; ++i) {
    m.r_I[i] = x[i];
    m.v_I[i] = x[i + 3];
  }
  m.mass_kg = x[6];
  m.altitude_km = d.altitude_km;
  m.latitude_deg = d.latitude_deg;
  m.longitude_deg = d.longitude_deg;
  m.ground_speed_m_s = d.ground_speed_m_s;
  m.inertial_speed_m_s = d.inertial_speed_m_s;
  m.flight_path_deg = d.flight_path_deg;
  m.heading_deg = d.heading_deg;
  m.mach = d.mach;
  m.dynamic_pressure_Pa = d.dynamic_pressure_Pa;
  m.phase = static_cast<int8_t>(phase);
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  net::ProcessOptions o;
  double period = 2.0, rate = 0.0, resend_ms = 20.0;
  po::options_description extra("integrator");
  extra.add_options()("period", po::value(&period), "frame period [s] (the guidance period)")(
      "rate", po::value(&rate), "pace frames at this multiple of real time (0: as fast as possible)")(
      "resend-ms", po::value(&resend_ms), "resend an unanswered tick after this long [ms]")(
      "no-wall-time", "summary with \"wall_s\": null (byte-comparable runs)");
  if (int rc = net::parse_process_options(argc, argv, "marsim-integrator", extra, true, o); rc >= 0) return rc;
  FlightSetup setup;
  try {
    if (!(period > 0)) throw ConfigError("--period must be > 0");
    setup = prepare_flight(load_scenario(o.scenario, o.sets));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-integrator: %s\n", e.what());
    return kExitConfig;
  }
  const std::int64_t run_id = o.run_id;
  const double timeout = o.timeout_s;
  const auto& vm = o.vm;
  try {
    net::Node node(o.node("integrator"));
    const std::vector<std::string> participants{"guidance", "atmosphere", "logger"};
    std::map<std::string, double> last_heard;
    std::set<std::string> ready;
    std::map<std::int64_t, guidance_command_t> commands;
    std::map<std::int64_t, atmosphere_model_t> atmospheres;
    std::map<std::string, std::int64_t> acked;  // highest frame each acknowledged
    std::string abort_reason;

    node.subscribe<frame_ack_t>(net::kAck, [&](const frame_ack_t& a, const lcm::ReceiveBuffer&) {
      last_heard[a.participant] = net::now_s();
      if (a.frame < 0) ready.insert(a.participant);
      auto it = acked.find(a.participant);
      if (it == acked.end()) acked.emplace(a.participant, a.frame);
      else it->second = std::max(it->second, a.frame);
    });
    node.subscribe<guidance_command_t>(net::kCommand, [&](const guidance_command_t& c, const lcm::ReceiveBuffer&) {
      last_heard["guidance"] = net::now_s();
      commands.emplace(c.frame, c);
    });
    node.subscribe<atmosphere_model_t>(net::kAtmosphere, [&](const atmosphere_model_t& m, const lcm::ReceiveBuffer&) {
      last_heard["atmosphere"] = net::now_s();
      atmospheres.emplace(m.frame, m);
    });
    node.subscribe<abort_t>(net::kAbort, [&](const abort_t& a, const lcm::ReceiveBuffer&) {
      if (a.participant != "integrator") abort_reason = a.participant + " aborted: " + a.reason;
    });

    auto abort_run = [&](const std::string& reason) {
      abort_t a;
      a.run_id = run_id;
      a.participant = "integrator";
      a.reason = reason;
      for (int i = 0; i < 5; ++i) node.publish(net::kAbort, a);
      std::fprintf(stderr, "marsim-integrator: run %lld aborted: %s\n", static_cast<long long>(run_id),
                   reason.c_str());
      return kExitAbort;
    };

    // Start-up handshake: tick frame -1 until every participant is subscribed.
    {
      frame_tick_t roll{};
      roll.run_id = run_id;
      roll.frame = -1;
      roll.period_s = period;
      roll.state = state_message(run_id, -1, 0.0, setup.x0, setup, FlightPhase::kBurn);
      const double start = net::now_s();
      while (ready.size() < participants.size()) {
        node.publish(net::kTick, roll);
        node.wait_until(net::now_s() + 0.05, [&] { return ready.size() == participants.size(); });
        if (!abort_reason.empty()) return abort_run(abort_reason);
        if (net::now_s() - start > std::max(timeout, 10.0)) {
          std::string missing;
          for (const auto& p : participants)
            if (!ready.count(p)) missing += (missing.empty() ? "" : ", ") + p;
          return abort_run("start-up: no answer from " + missing + " within " +
                           std::to_string(std::max(timeout, 10.0)) + " s");
        }
      }
    }

    FrameIntegrator fi(setup);
    std::unique_ptr<atmosphere::Profile> atm;
    atmosphere_model_t last_atm_msg{};
    bool have_atm_msg = false;
    std::vector<taylor_step_t> prev_telemetry;
    std::vector<event_t> prev_events;
    run_summary_t summary_msg{};
    summary_msg.run_id = run_id;
    const double wall_start = net::now_s();
    std::int64_t frames_done = 0;
    for (std::int64_t k = 0;; ++k) {
      frames_done = k;
      const bool final = fi.ended();
      const double t_k = final ? fi.t() : frame_time(k, period);
      if (rate > 0) {
        const double due = wall_start + t_k / rate;
        while (net::now_s() < due) node.wait_until(due, [] { return false; });
      }
      frame_tick_t tick{};
      tick.run_id = run_id;
      tick.frame = k;
      tick.t_s = t_k;
      tick.period_s = period;
      tick.prev_telemetry_count = static_cast<int32_t>(prev_telemetry.size());
      tick.prev_event_count = static_cast<int32_t>(prev_events.size());
      tick.final = final;
      tick.state = state_message(run_id, k, fi.t(), fi.x(), setup, fi.phase());
      if (final) {
        std::ostringstream js;
        SummaryOptions so;
        so.wall_time = !vm.count("no-wall-time");
        write_summary_json(js, setup, fi.result(), so);
        summary_msg.summary_json = js.str();
      }
      auto answered = [&]() {
        auto has = [&](const std::string& p) { return acked.count(p) && acked[p] >= k; };
        if (final) return has("guidance") && has("atmosphere") && has("logger");
        return commands.count(k) && atmospheres.count(k) && has("logger");
      };
      const double frame_start = net::now_s();
      for (auto& p : participants) last_heard.emplace(p, frame_start);
      bool first = true;
      while (!answered()) {
        if (!first) {  // a resend: everything the logger may have missed
          for (const auto& m : prev_telemetry) node.publish(net::kTaylor, m);
          for (const auto& m : prev_events) node.publish(net::kEvent, m);
        }
        if (final) node.publish(net::kSummary, summary_msg);
        node.publish(net::kTick, tick);
        first = false;
        node.wait_until(net::now_s() + resend_ms * 1e-3, answered);
        if (!abort_reason.empty()) return abort_run(abort_reason);
        const double now = net::now_s();
        for (const auto& p : participants) {
          const bool waiting = p == "guidance"     ? (final ? !(acked.count(p) && acked[p] >= k) : !commands.count(k))
                               : p == "atmosphere" ? (final ? !(acked.count(p) && acked[p] >= k) : !atmospheres.count(k))
                                                   : !(acked.count(p) && acked[p] >= k);
          if (waiting && now - std::max(last_heard[p], frame_start) > timeout) {
            char why[160];
            std::snprintf(why, sizeof why, "no answer from %s for %.1f s (frame %lld, t = %.3f s)",
                          p.c_str(), timeout, static_cast<long long>(k), t_k);
            return abort_run(why);
          }
        }
      }
      if (final) break;
      // Integrate the frame.
      const FrameCommand cmd = net::from_message(commands.at(k));
      // No sections: no atmosphere (vacuum, or drag off). A profile like the
      // last frame's is not rebuilt.
      const atmosphere_model_t& am = atmospheres.at(k);
      if (!have_atm_msg || !net::same_profile(am, last_atm_msg)) {
        atm.reset();
        if (am.n_sections > 0) atm = std::make_unique<atmosphere::Profile>(net::from_message(am));
        last_atm_msg = am;
        have_atm_msg = true;
      }
      std::vector<TaylorStepRecord> tel;
      std::vector<FlightEvent> evs;
      fi.advance(frame_time(k + 1, period), cmd, atm.get(), &tel, &evs);
      commands.erase(k);
      atmospheres.erase(k);
      prev_telemetry.clear();
      prev_events.clear();
      for (size_t i = 0; i < tel.size(); ++i) {
        taylor_step_t m{};
        m.run_id = run_id;
        m.frame = k;
        m.index = static_cast<int32_t>(i);
        m.t0_s = tel[i].t0_s;
        m.h_s = tel[i].h_s;
        m.order = tel[i].order;
        m.n_vars = kStateSize;
        m.coefficients = tel[i].coefficients;
        m.n_coefficients = static_cast<int32_t>(m.coefficients.size());
        prev_telemetry.push_back(m);
        node.publish(net::kTaylor, m);
      }
      for (size_t i = 0; i < evs.size(); ++i) {
        event_t m{};
        m.run_id = run_id;
        m.frame = k;
        m.index = static_cast<int32_t>(i);
        m.t_s = evs[i].t_s;
        m.kind = evs[i].kind;
        m.detail = evs[i].detail;
        for (int j = 0; j < 3; ++j) {
          m.r_I[j] = evs[i].x[j];
          m.v_I[j] = evs[i].x[j + 3];
        }
        m.mass_kg = evs[i].x[6];
        prev_events.push_back(m);
        node.publish(net::kEvent, m);
      }
    }
    const RunResult r = fi.result();
    std::fprintf(stderr,
                 "marsim-integrator: run %lld done: frames %lld, %.3f s wall, %ld steps; malformed %ld, "
                 "dropped %ld, foreign %ld messages\n",
                 static_cast<long long>(run_id), static_cast<long long>(frames_done),
                 net::now_s() - wall_start, r.flight.stats.steps,
                 node.malformed(), node.dropped(), node.foreign());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-integrator: %s\n", e.what());
    return 1;
  }
}
