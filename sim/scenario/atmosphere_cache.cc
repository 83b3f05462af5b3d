#include "sim/scenario/atmosphere_cache.h"

#include <fstream>
#include <sstream>

namespace marsim {

std::string AtmosphereCache::key_of(const Scenario& sc) {
  const AtmosphereSpec& a = sc.atmosphere;
  std::ostringstream k;
  k << std::hexfloat << a.model << '\n'
    << a.stride << '\n'
    << a.temperature_tol_K << '\n'
    << a.density_tol << '\n'
    << (a.density_dispersion != 0.0) << '\n'  // dispersible: the maps made (not the scale nor the seed)
    << sc.planet.mu_m3_s2 << '\n'
    << sc.planet.radius_m << '\n'
    << a.table << '\n';
  std::string key = k.str();
  // The tables' bytes, read whole (one read a table: the key is made for
  // every case of a sweep).
  for (const std::string& path : a.tables) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    const std::streamoff size = in ? static_cast<std::streamoff>(in.tellg()) : -1;
    if (size <= 0) return "";  // an empty or unreadable table: not cached
    key += path;
    key += '\n';
    const size_t at = key.size();
    key.resize(at + static_cast<size_t>(size));
    in.seekg(0);
    if (!in.read(&key[at], size)) return "";
    key += '\0';
  }
  return key;
}

const NominalAtmosphere* AtmosphereCache::find(const std::string& key) {
  if (key.empty()) return nullptr;
  auto it = entries_.find(key);
  if (it == entries_.end()) {
    ++misses_;
    return nullptr;
  }
  ++hits_;
  return &it->second;
}

void AtmosphereCache::put(const std::string& key, NominalAtmosphere a) {
  if (key.empty()) return;
  if (static_cast<int>(entries_.size()) >= kMaxEntries) entries_.clear();
  entries_[key] = std::move(a);
}

}  // namespace marsim
