// marsim-atmosphere serve: the atmosphere server of a distributed run. Loads
// and fits the scenario's table once; each frame publishes the profile at the
// vehicle's position (the bilinear blend of the grid); answers point queries.
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "atmosphere/lcm/atmosphere_codec.h"
#include "exit_codes.h"
#include "atmosphere/parse_number.h"
#include "lockstep/udpm_node.h"
#include "apps/options/tool_options.h"
#include "lockstep/participant.h"
#include "lockstep/process_options.h"
#include "marsim/atmosphere_query_t.hpp"
#include "marsim/atmosphere_reply_t.hpp"
#include "sim/scenario/atmosphere_setup.h"

using namespace marsim;

bool strict_number(const std::string& program, const std::string& name, const std::string& text, double& out,
                   double lo, double hi, bool open_lo, const char* unit);

// marsim-atmosphere ask: one point query to a running server over LCM.
int ask(int argc, char** argv) {
  namespace po = boost::program_options;
  const std::string program = "marsim-atmosphere ask";
  double h = NAN, lat = 0, lon = 0, wait_s = 3;
  std::string url, key_file;
  std::vector<std::string> rest;
  po::options_description opts;
  opts.add_options()("height-km", po::value<std::string>())("lat", po::value<std::string>())(
      "lon", po::value<std::string>())("wait", po::value<std::string>())("lcm-url", po::value(&url))(
      "key", po::value(&key_file))("args", po::value(&rest));
  po::positional_options_description pos;
  pos.add("args", -1);
  po::variables_map vm;
  if (tools::parse_tool_options(argc, argv, 1, program, opts, pos, vm) >= 0) return exit_code::kBadInput;
  if (!rest.empty()) {
    std::fprintf(stderr, "%s: unknown argument %s\n", program.c_str(), atmosphere::printable(rest.front()).c_str());
    return exit_code::kBadInput;
  }
  // Every number strictly (atmosphere/parse_number.h): atof read "abc" as 0.
  auto number = [&](const char* name, double& out, double lo, double hi, bool open_lo, const char* unit) {
    return !vm.count(name) || strict_number(program, name, vm[name].as<std::string>(), out, lo, hi, open_lo, unit);
  };
  if (!number("height-km", h, -1e6, 1e6, false, " km") || !number("lat", lat, -90, 90, false, "") ||
      !number("lon", lon, -360, 360, false, "") || !number("wait", wait_s, 0, 3600, true, " s"))
    return exit_code::kBadInput;
  std::optional<lockstep::Key> key;
  if (vm.count("key")) {
    try {
      key = lockstep::load_key(key_file);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: --key: %s\n", program.c_str(), e.what());
      return exit_code::kBadInput;
    }
  }
  if (std::isnan(h)) {
    std::fprintf(stderr, "usage: marsim-atmosphere ask --height-km H [--lat D --lon D] [--wait S] [--lcm-url URL] "
                         "[--key FILE]\n");
    return exit_code::kBadInput;
  }
  lockstep::UdpmNode node({"ask", 0, url, 0.0, 1, key});
  atmosphere_query_t q{};
  q.request_id = static_cast<std::int64_t>(lockstep::now_s() * 1e6);
  q.height_km = h;
  q.latitude_deg = lat;
  q.longitude_deg = lon;
  bool got = false;
  atmosphere_reply_t reply{};
  node.subscribe<atmosphere_reply_t>(lockstep::kAtmReply, [&](const atmosphere_reply_t& r, const lcm::ReceiveBuffer&) {
    if (r.request_id == q.request_id) { reply = r; got = true; }
  }, false);
  const double end = lockstep::now_s() + wait_s;
  while (!got && lockstep::now_s() < end) {
    node.publish(lockstep::kAtmQuery, q);  // resent: udpm may drop it
    node.wait_until(std::min(end, lockstep::now_s() + 0.2), [&] { return got; });
  }
  if (!got) {
    std::fprintf(stderr, "marsim-atmosphere ask: no server answered within %.1f s\n", wait_s);
    return exit_code::kLostParticipant;  // docs/exit-codes.md: no process answered
  }
  std::printf("height %.6g km MOLA: density %.6e kg/m^3, temperature %.4f K, pressure %.6e Pa, "
              "speed of sound %.4f m/s%s\n", h, reply.density_kg_m3, reply.temperature_K, reply.pressure_Pa,
              reply.speed_of_sound_m_s, reply.clamped ? " (outside the grid: clamped to its edge)" : "");
  return 0;
}

namespace {

// The profile the server publishes for a position: the grid's blend there
// (a position outside the grid clamped to its edge, said once on stderr),
// or the launch site's profile without a grid; no sections: no atmosphere.
// Blends are kept (at most 1024 positions) so that a frame at the same
// position as another gets the same message without blending again.
class ModelAt {
 public:
  ModelAt(const FlightAtmosphere& atm, std::int64_t checksum) : atm_(atm), checksum_(checksum) {}

  atmosphere_model_t operator()(double lat, double lon) {
    atmosphere_model_t m{};
    bool clamped = false;
    double lat_used = lat, lon_used = lon;
    if (atm_.grid) {
      auto b = atm_.grid->at(lat, lon);
      clamped = b.clamped;
      if (clamped && !told_clamped_) tell_clamped(lat, lon, b.lat_used_deg, b.lon_used_deg);
      lat_used = b.lat_used_deg;
      lon_used = b.lon_used_deg;
      auto it = cache_.find({lat_used, lon_used});
      if (it != cache_.end()) return it->second;
      m = net::to_message(*b.profile);
    } else if (atm_.at_launch) {
      m = net::to_message(*atm_.at_launch);
    }
    m.table_checksum = checksum_;
    m.latitude_deg = lat_used;
    m.longitude_deg = lon_used;
    m.clamped = clamped;
    if (atm_.grid) {
      if (cache_.size() > 1024) cache_.clear();
      cache_.emplace(std::make_pair(lat_used, lon_used), m);
    }
    return m;
  }

 private:
  void tell_clamped(double lat, double lon, double lat_used, double lon_used) {
    if (atm_.grid->latitudes().size() == 1 && atm_.grid->longitudes().size() == 1)
      std::fprintf(stderr,
                   "marsim-atmosphere: notice: one table column (lat %.4f, lon %.4f) stands for "
                   "the atmosphere everywhere, as expected for a single-site table\n",
                   lat_used, lon_used);
    else
      std::fprintf(stderr,
                   "marsim-atmosphere: lat %.4f, lon %.4f is outside the table's grid; using its "
                   "edge at lat %.4f, lon %.4f (said once; every message carries clamped)\n",
                   lat, lon, lat_used, lon_used);
    told_clamped_ = true;
  }

  const FlightAtmosphere& atm_;
  std::int64_t checksum_;
  std::map<std::pair<double, double>, atmosphere_model_t> cache_;
  bool told_clamped_ = false;
};

// Point queries (marsim-atmosphere ask) answered from the profile at the
// query's position; one whose position or height is not a number has no
// answer (and must not become a key of the cache): counted in *ignored.
void answer_queries(lockstep::Node& node, ModelAt& model_at, long* ignored) {
  lockstep::Node* n = &node;
  ModelAt* at = &model_at;
  node.subscribe<atmosphere_query_t>(lockstep::kAtmQuery, [n, at, ignored](const atmosphere_query_t& q, const lcm::ReceiveBuffer&) {
    if (!std::isfinite(q.latitude_deg) || !std::isfinite(q.longitude_deg) || !std::isfinite(q.height_km)) {
      ++*ignored;
      return;
    }
    atmosphere_reply_t r{};
    r.request_id = q.request_id;
    const atmosphere_model_t m = (*at)(q.latitude_deg, q.longitude_deg);
    if (m.n_sections > 0) {
      const atmosphere::Profile p = net::from_message(m);
      p.eval(q.height_km * 1e3, r.temperature_K, r.density_kg_m3);
      r.pressure_Pa = r.density_kg_m3 * p.gas_constant_J_kgK * r.temperature_K;
      r.speed_of_sound_m_s = std::sqrt(p.gamma * p.gas_constant_J_kgK * r.temperature_K);
    }
    r.clamped = m.clamped;
    n->publish(lockstep::kAtmReply, r);
  }, false);
}

}  // namespace

int serve(int argc, char** argv) {
  lockstep::ProcessOptions o;
  o.seed = 3;
  if (int rc = lockstep::parse_process_options(argc, argv, "marsim-atmosphere serve", {}, true, o); rc >= 0)
    return rc;
  Scenario sc;
  FlightAtmosphere atm;
  try {
    sc = load_scenario(o.scenario, o.sets);
    atm = prepare_atmosphere(sc);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-atmosphere: %s\n", e.what());
    return exit_code::kBadInput;
  }
  const std::int64_t run_id = o.run_id;
  try {
    lockstep::UdpmNode node(o.node("atmosphere"));
    ModelAt model_at(atm, sc.atmosphere.table.empty() ? 0 : lockstep::file_checksum(sc.atmosphere.table));
    lockstep::AnswerCache<atmosphere_model_t> sent;
    long ignored_queries = 0;
    answer_queries(node, model_at, &ignored_queries);
    const int rc = lockstep::run_participant(node, o.participant(), [&](const frame_tick_t& t, bool fresh) {
      lockstep::answer_tick<atmosphere_model_t>(node, lockstep::kAtmosphere, sent, t, fresh, [&] {
        atmosphere_model_t m = model_at(t.state.latitude_deg, t.state.longitude_deg);
        m.run_id = run_id;
        m.frame = t.frame;
        return m;
      });
    });
    // run_participant reported what the node ignored; these the server itself.
    if (ignored_queries > 0)
      std::fprintf(stderr, "marsim-atmosphere: ignored %ld queries whose position or height was not a number\n",
                   ignored_queries);
    return rc;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-atmosphere: %s\n", e.what());
    return marsim::exit_code::kFailure;
  }
}
