// What bench/tsi_vs_rkf78's two files share: the methods, the run's
// options, a flight's measured points, and the parts that print figures
// beside the speed ratios (tsi_vs_rkf78_parts.cc).
#pragma once

#include <string>
#include <vector>

#include "bench/timing/timing_protocol.h"
#include "sim/flight/setup.h"

namespace marsim::bench {

struct Method {
  const char* name;
  const char* integrator;
  const char* knots;  // rk_knots
  bool compiled;
  int order;  // TSI: 0 = Jorba-Zou's from the tolerance
};
extern const Method kMethods[10];
extern const char* const kRkPeers[6];

struct Options {
  bool quick = false;
  std::vector<int> tol_exponents;  // tolerances 10^-e
  timing::ProtocolOptions timing;
  long sweep_cases = 40;
  // The instruction set both sides run in (--isa, resolved: sim/isa/isa.h),
  // set on every flight's and the sweep's scenario.
  std::string isa = "baseline";
};

// One flight of one method at one tolerance.
struct Point {
  std::string method;
  double tol = 0;
  long steps = 0, rhs = 0;
  double error = 0;              // max relative position/velocity error at the end
  std::vector<double> repeat_s;  // per repeat: the minimum over the rounds [s]
  double best_s = 0;             // the minimum over the repeats [s]
  double time_s(int which) const { return which < 0 ? best_s : repeat_s.at(which); }
};

struct Flight {
  std::string vehicle, launch;
  FlightSetup base;
  std::vector<Point> points;
};

// The flight `base` flown by method m at tolerance tol.
FlightSetup with_method(const FlightSetup& base, const Method& m, double tol);

// How this binary and the kernels were built, and how it times.
void print_header(const Options& opt);
// Interpreter time / compiled time, tolerance by tolerance (same steps).
void print_compiled_vs_interpreter(const std::vector<Flight>& flights);
// One Taylor sweep set of the burn tape, compiled and interpreted, per node and order.
void per_node_figures(const FlightSetup& setup, const Options& opt);
// Where each method's steps go at one tolerance.
void step_anatomy(const FlightSetup& base, const std::string& vehicle, const char* launch, double tol);

// Cases a second of a sweep file's first cases flown through the study's
// run_case in this thread: TSI in lanes (sim/ensemble) and alone, RKF78
// alone; the ratio is the faster TSI's against RKF78, `lanes` its flights
// at once (1: alone).
struct SweepRate {
  std::string name;
  int lanes = 1;
  double tsi_per_s = 0, rkf78_per_s = 0, ratio = 0, spread = 0;
  double tsi_alone_per_s = 0, lanes_gain = 0, lanes_gain_spread = 0;
};
SweepRate sweep_rate(const Options& opt, const std::string& name);  // a sweep of study/sweeps/

// A TSI burn step's multiply-adds over (its measured time x the machine's
// measured scalar multiply-add peak).
double fma_peak_fraction(const std::vector<Flight>& flights, const Options& opt);

}  // namespace marsim::bench
