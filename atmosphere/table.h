// Mars-GRAM output tables (OUTPUT.txt as written by Mars-GRAM 2005 and 2010):
// columns found by their header names, every other column ignored.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace marsim::atmosphere {

// One vertical column of a table, altitudes increasing.
struct Column {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  std::vector<double> height_km;
  std::vector<double> density_kg_m3;
  std::vector<double> temperature_K;
};

struct TableError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads a Mars-GRAM OUTPUT.txt (or a CSV with height_km, lat_deg, lon_deg,
// density_kg_m3, temperature_K columns). Throws TableError naming the file
// and line for anything malformed.
std::vector<Column> read_table(const std::string& path);

}  // namespace marsim::atmosphere
