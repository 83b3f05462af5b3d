#include "atmosphere/grid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <utility>

namespace marsim::atmosphere {
namespace {

// p(alpha s' + beta) as a polynomial in s'.
std::vector<double> compose_affine(const std::vector<double>& c, double alpha, double beta) {
  std::vector<double> r{c.back()};
  for (int k = static_cast<int>(c.size()) - 2; k >= 0; --k) {
    std::vector<double> next(r.size() + 1, 0.0);
    for (size_t j = 0; j < r.size(); ++j) {
      next[j + 1] += alpha * r[j];
      next[j] += beta * r[j];
    }
    next[0] += c[k];
    r = next;
  }
  return r;
}

// A section's polynomial re-expressed on [lo, hi].
std::vector<double> rescale(const ScaledPoly& p, double mid, double half) {
  return compose_affine(p.c, half / p.half_m, (mid - p.mid_m) / p.half_m);
}

const Section& containing(const Profile& p, double lo_m) {
  return p.sections[std::max(0, std::min(p.num_sections() - 1, p.index(lo_m)))];
}

}  // namespace

Profile blend_profiles(const std::vector<const Profile*>& ps, const std::vector<double>& w) {
  std::set<double> bounds;
  for (const Profile* p : ps) {
    if (std::abs(p->bottom_m() - ps[0]->bottom_m()) > 1e-6 || std::abs(p->top_m() - ps[0]->top_m()) > 1e-6)
      throw TableError("blend: columns cover different altitude ranges");
    for (const auto& s : p->sections) bounds.insert(s.h_lo_m);
  }
  bounds.insert(ps[0]->top_m());
  const std::vector<double> b(bounds.begin(), bounds.end());
  Profile out = *ps[0];
  out.sections.clear();
  for (size_t i = 0; i + 1 < b.size(); ++i) {
    const double mid = 0.5 * (b[i] + b[i + 1]), half = 0.5 * (b[i + 1] - b[i]);
    Section sec;
    sec.h_lo_m = b[i];
    sec.h_hi_m = b[i + 1];
    for (auto* part : {&sec.temperature_K, &sec.ln_density}) {
      part->mid_m = mid;
      part->half_m = half;
    }
    for (size_t c = 0; c < ps.size(); ++c) {
      if (w[c] == 0.0) continue;
      const Section& src = containing(*ps[c], mid);
      const auto t = rescale(src.temperature_K, mid, half);
      const auto l = rescale(src.ln_density, mid, half);
      if (sec.temperature_K.c.size() < t.size()) sec.temperature_K.c.resize(t.size(), 0.0);
      if (sec.ln_density.c.size() < l.size()) sec.ln_density.c.resize(l.size(), 0.0);
      for (size_t k = 0; k < t.size(); ++k) sec.temperature_K.c[k] += w[c] * t[k];
      for (size_t k = 0; k < l.size(); ++k) sec.ln_density.c[k] += w[c] * l[k];
    }
    out.sections.push_back(sec);
  }
  out.finalize();
  return out;
}

Grid::Grid(std::vector<Column> columns, const GridOptions& opt, const std::string& source)
    : Grid(
          columns,
          [&](size_t i) {
            FittedColumn f;
            f.profile = fit_profile(columns[i], opt.fit, opt.mu_m3_s2, opt.radius_m, opt.gas_constant_J_kgK,
                                    opt.gamma, &f.report);
            return f;
          },
          source) {}

Grid::Grid(const std::vector<Column>& columns, const std::function<FittedColumn(size_t)>& fitted,
           const std::string& source) {
  std::set<double> lat_set, lon_set;
  std::map<std::pair<double, double>, size_t> index;
  for (size_t i = 0; i < columns.size(); ++i) {
    lat_set.insert(columns[i].lat_deg);
    lon_set.insert(columns[i].lon_deg);
    if (!index.emplace(std::make_pair(columns[i].lat_deg, columns[i].lon_deg), i).second)
      throw TableError(source + ": two columns at lat " + std::to_string(columns[i].lat_deg) +
                       ", lon " + std::to_string(columns[i].lon_deg));
  }
  // Every column covers the same heights: the blend of two columns needs
  // one range, and a column that ends early is a table cut short (a file of
  // several columns cut at a line boundary leaves its last column short).
  for (const auto& c : columns) {
    const Column& first = columns.front();
    if (c.height_km.empty() || first.height_km.empty()) continue;  // read_table never gives one
    if (std::abs(c.height_km.front() - first.height_km.front()) > 1e-9 ||
        std::abs(c.height_km.back() - first.height_km.back()) > 1e-9) {
      char b[200];
      std::snprintf(b, sizeof b, ": heights %.2f - %.2f km, but the %s covers %.2f - %.2f km; every column of a grid covers the same heights (a table cut short?)",
                    c.height_km.front(), c.height_km.back(), first.where().c_str(), first.height_km.front(),
                    first.height_km.back());
      throw TableError((c.file.empty() ? source + ", " : std::string()) + c.where() + b);
    }
  }
  lats_.assign(lat_set.begin(), lat_set.end());
  lons_.assign(lon_set.begin(), lon_set.end());
  for (double la : lats_)
    for (double lo : lons_) {
      auto it = index.find({la, lo});
      if (it == index.end())
        throw TableError(source + ": the grid has a hole: no column at lat " + std::to_string(la) +
                         ", lon " + std::to_string(lo));
      FittedColumn f = fitted(it->second);
      profiles_.push_back(std::move(f.profile));
      reports_.push_back(std::move(f.report));
    }
}

Grid::Blend Grid::at(double lat, double lon) const {
  Blend b;
  auto locate = [](const std::vector<double>& axis, double x, bool& clamped, int& i, double& f) {
    if (x < axis.front() || x > axis.back()) clamped = clamped || axis.size() > 1 || x != axis.front();
    const double xc = std::clamp(x, axis.front(), axis.back());
    if (axis.size() == 1) { i = 0; f = 0; return xc; }
    i = static_cast<int>(std::upper_bound(axis.begin(), axis.end(), xc) - axis.begin()) - 1;
    i = std::clamp(i, 0, static_cast<int>(axis.size()) - 2);
    f = (xc - axis[i]) / (axis[i + 1] - axis[i]);
    return xc;
  };
  int i, j;
  double fi, fj;
  b.lat_used_deg = locate(lats_, lat, b.clamped, i, fi);
  b.lon_used_deg = locate(lons_, lon, b.clamped, j, fj);
  // A NaN key would break the map's ordering (undefined behaviour): such a
  // point is computed (into NaN coefficients) but never cached.
  const bool cacheable = std::isfinite(b.lat_used_deg) && std::isfinite(b.lon_used_deg);
  auto cached = cacheable ? blends_.find({b.lat_used_deg, b.lon_used_deg}) : blends_.end();
  if (cached != blends_.end()) {
    b.profile = cached->second;
    return b;
  }
  const int i1 = lats_.size() > 1 ? i + 1 : i, j1 = lons_.size() > 1 ? j + 1 : j;
  std::vector<const Profile*> ps{&column(i, j), &column(i, j1), &column(i1, j), &column(i1, j1)};
  std::vector<double> w{(1 - fi) * (1 - fj), (1 - fi) * fj, fi * (1 - fj), fi * fj};
  b.profile = std::make_shared<const Profile>(blend_profiles(ps, w));
  if (!cacheable) return b;
  if (blends_.size() > 4096) blends_.clear();
  blends_.emplace(std::make_pair(b.lat_used_deg, b.lon_used_deg), b.profile);
  return b;
}

}  // namespace marsim::atmosphere
