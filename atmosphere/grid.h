// Several fitted columns on a latitude-longitude grid, and the bilinear
// blend of the four around a point: a blend of polynomials is again a
// polynomial, so the blended profile serves a Taylor integrator as well.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "atmosphere/fit.h"
#include "atmosphere/profile.h"
#include "atmosphere/table.h"
#include "sim/constants/constants.h"

namespace marsim::atmosphere {

struct GridOptions {
  FitOptions fit;
  double mu_m3_s2 = kMuMars_m3_s2;
  double radius_m = kRadiusMola_m;
  double gas_constant_J_kgK = kGasConstantMars_J_kgK;
  double gamma = kGammaMarsAir;
};

class Grid {
 public:
  // Columns from one or several tables; throws TableError for a grid with a
  // hole (a latitude-longitude pair with no column) or mismatched columns.
  Grid(std::vector<Column> columns, const GridOptions& opt, const std::string& source);
  // Columns fitted already: fitted(i) gives column i's profile and report
  // (atmosphere/dispersion_fit.h). The same checks of the grid.
  struct FittedColumn {
    Profile profile;
    FitReport report;
  };
  Grid(const std::vector<Column>& columns, const std::function<FittedColumn(size_t)>& fitted,
       const std::string& source);

  const std::vector<double>& latitudes() const { return lats_; }
  const std::vector<double>& longitudes() const { return lons_; }
  const Profile& column(int ilat, int ilon) const { return profiles_[ilat * lons_.size() + ilon]; }
  const FitReport& report(int ilat, int ilon) const { return reports_[ilat * lons_.size() + ilon]; }

  struct Blend {
    std::shared_ptr<const Profile> profile;
    bool clamped = false;  // the point was outside the grid and was clamped to its edge
    double lat_used_deg = 0, lon_used_deg = 0;
  };
  // The bilinear blend at (lat, lon); outside the grid, clamped and said so.
  // Blends are kept by the point they were taken at (a one-column table, or
  // a vehicle outside the grid, asks for the same blend every frame); not
  // thread-safe.
  Blend at(double lat_deg, double lon_deg) const;

 private:
  std::vector<double> lats_, lons_;
  std::vector<Profile> profiles_;
  std::vector<FitReport> reports_;
  mutable std::map<std::pair<double, double>, std::shared_ptr<const Profile>> blends_;
};

// sum_i w_i p_i as one profile over the union of the section bounds.
Profile blend_profiles(const std::vector<const Profile*>& profiles, const std::vector<double>& weights);

}  // namespace marsim::atmosphere
