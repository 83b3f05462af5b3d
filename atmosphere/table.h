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
  // Where the rows came from, for messages: the table's path and each row's
  // line number in it (empty for a column built in code).
  std::string file;
  std::vector<int> line;
  // Mars-GRAM's density standard deviation per row [% of the density]
  // (column sigD; density_sigma_pct in a CSV), empty when the table has none.
  std::vector<double> density_sigma_pct;

  // "FILE, column at lat X, lon Y" (or "FILE:LINE" for row i when known).
  std::string where() const;
  std::string where_row(size_t i) const;
};

struct TableError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads a Mars-GRAM OUTPUT.txt (or a CSV with height_km, lat_deg, lon_deg,
// density_kg_m3, temperature_K columns). Throws TableError naming the file
// and line for anything malformed: a field that is not a strict decimal
// number (atmosphere/parse_number.h), a height outside [-10, 10000] km,
// heights not strictly increasing within a column, a density outside
// (0, 100] kg/m^3 or a temperature outside (0, 10000] K, a latitude outside
// [-90, 90] or a longitude outside [-360, 360] deg, a row with too few or
// too many fields, a column of fewer than 4 rows.
//
// A table cut at a line boundary: the rows themselves cannot tell, so the
// reader asks the Mars-GRAM namelist that wrote the table. Mars-GRAM reads
// its inputs from a namelist file ($INPUT_M10 ... $END; shipped beside the
// table, data/mars-gram/MarsGRAM_namelist.txt) whose OUTFL names the table
// it writes, NPOS the number of positions (rows) and FHGT, DELHGT the first
// height and the step. When a file in the table's folder whose name contains
// "namelist" or starts with "input" (Mars-GRAM's own inputstd0.txt) is such a
// namelist naming this table, the table must have NPOS x NMONTE rows, and
// (for a vertical profile in MOLA heights: DELLAT = DELLON = 0, MOLAhgts = 1,
// NMONTE = 1) row i must be at FHGT + i DELHGT (to the 0.005 km the table
// prints): a cut, deleted or duplicated row is an error naming the file and
// the line. A namelist with a trajectory file (TRAJFL) or NPOS = 0 implies
// no count. A table without such a namelist (a CSV, a user's own) is taken
// as it is, and the shape checks above are all it gets.
std::vector<Column> read_table(const std::string& path);

// The files read_table consults as namelists beside the table at `path`: a
// regular file of at most 1 MiB in its folder whose name, any case, holds
// "namelist" or starts with "input"; sorted. (Whether one names the table
// as its OUTFL is read_table's question.)
std::vector<std::string> namelists_beside(const std::string& path);

}  // namespace marsim::atmosphere
