// marsim-atmosphere serve: the atmosphere server of a distributed run. Loads
// and fits the scenario's table once; each frame publishes the profile at the
// vehicle's position (the bilinear blend of the grid); answers point queries.
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>

#include "lcmtypes/atmosphere_codec.h"
#include "lcmtypes/node.h"
#include "lcmtypes/participant.h"
#include "marsim/atmosphere_query_t.hpp"
#include "marsim/atmosphere_reply_t.hpp"
#include "sim/flight.h"

namespace po = boost::program_options;
using namespace marsim;

int serve(int argc, char** argv) {
  std::string scenario_path, url;
  std::vector<std::string> sets;
  std::int64_t run_id = 1;
  double timeout = 5.0, drop = 0.0;
  std::uint64_t seed = 3;
  po::options_description opts("marsim-atmosphere serve SCENARIO [options]");
  opts.add_options()("help,h", "this help")("scenario", po::value(&scenario_path), "scenario file")(
      "set", po::value(&sets)->composing(), "override a key: section.key=value")(
      "run-id", po::value(&run_id), "run identifier")("lcm-url", po::value(&url), "LCM URL")(
      "timeout", po::value(&timeout), "give up when the integrator is silent this long [s]")(
      "drop-rate", po::value(&drop), "test only: drop this fraction of received messages")(
      "seed", po::value(&seed), "seed of the drop-rate generator");
  po::positional_options_description pos;
  pos.add("scenario", 1);
  po::variables_map vm;
  FlightSetup setup;
  try {
    po::store(po::command_line_parser(argc, argv).options(opts).positional(pos).run(), vm);
    po::notify(vm);
    if (vm.count("help") || scenario_path.empty()) {
      std::cout << opts << "\n";
      return vm.count("help") ? 0 : 2;
    }
    setup = prepare_flight(load_scenario(scenario_path, sets));
    if (!setup.grid && setup.model.atmosphere == nullptr) {
      // Vacuum or drag off: the server still answers, with the table's fit if any.
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-atmosphere: %s\n", e.what());
    return 2;
  }
  try {
    net::Node node({"atmosphere", run_id, url, drop, seed});
    const std::int64_t checksum =
        setup.scenario.atmosphere.table.empty() ? 0 : net::file_checksum(setup.scenario.atmosphere.table);
    std::map<std::pair<double, double>, atmosphere_model_t> cache;
    bool told_clamped = false;
    auto model_at = [&](double lat, double lon) -> atmosphere_model_t {
      atmosphere_model_t m{};
      bool clamped = false;
      double lat_used = lat, lon_used = lon;
      if (setup.grid) {
        auto b = setup.grid->at(lat, lon);
        clamped = b.clamped;
        if (clamped && !told_clamped) {
          std::fprintf(stderr,
                       "marsim-atmosphere: lat %.4f, lon %.4f is outside the table's grid; using its "
                       "edge at lat %.4f, lon %.4f (said once; every message carries clamped)\n",
                       lat, lon, b.lat_used_deg, b.lon_used_deg);
          told_clamped = true;
        }
        lat_used = b.lat_used_deg;
        lon_used = b.lon_used_deg;
        auto it = cache.find({lat_used, lon_used});
        if (it != cache.end()) return it->second;
        m = net::to_message(b.profile);
      } else if (setup.atmosphere) {
        m = net::to_message(*setup.atmosphere);
      }
      m.table_checksum = checksum;
      m.latitude_deg = lat_used;
      m.longitude_deg = lon_used;
      m.clamped = clamped;
      if (setup.grid) {
        if (cache.size() > 1024) cache.clear();
        cache.emplace(std::make_pair(lat_used, lon_used), m);
      }
      return m;
    };
    std::map<std::int64_t, atmosphere_model_t> sent;
    node.subscribe<atmosphere_query_t>(net::kAtmQuery, [&](const atmosphere_query_t& q, const lcm::ReceiveBuffer&) {
      atmosphere_reply_t r{};
      r.request_id = q.request_id;
      const atmosphere_model_t m = model_at(q.latitude_deg, q.longitude_deg);
      if (m.n_sections > 0) {
        const atmosphere::Profile p = net::from_message(m);
        p.eval(q.height_km * 1e3, r.temperature_K, r.density_kg_m3);
        r.pressure_Pa = r.density_kg_m3 * p.gas_constant_J_kgK * r.temperature_K;
        r.speed_of_sound_m_s = std::sqrt(p.gamma * p.gas_constant_J_kgK * r.temperature_K);
      }
      r.clamped = m.clamped;
      node.publish(net::kAtmReply, r);
    }, false);
    net::ParticipantOptions po_;
    po_.timeout_s = timeout;
    return net::run_participant(node, po_, [&](const frame_tick_t& t, bool fresh) {
      // A resent tick: the logger may also lack the previous frame's answer.
      if (!fresh) {
        auto prev = sent.find(t.frame - 1);
        if (prev != sent.end()) node.publish(net::kAtmosphere, prev->second);
      }
      if (t.final) return;
      auto it = sent.find(t.frame);
      if (it == sent.end()) {
        atmosphere_model_t m = model_at(t.state.latitude_deg, t.state.longitude_deg);
        m.run_id = run_id;
        m.frame = t.frame;
        it = sent.emplace(t.frame, m).first;
        if (sent.size() > 64) sent.erase(sent.begin());
      }
      node.publish(net::kAtmosphere, it->second);
    });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-atmosphere: %s\n", e.what());
    return 1;
  }
}
