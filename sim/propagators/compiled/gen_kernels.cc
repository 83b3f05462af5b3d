// Build-time generator of the flight model's compiled Taylor kernels.
//
// Records the flight model's tape for every shape in generated_shapes()
// (shapes.h), with the same record_flight_tape the interpreter uses, and
// hands each distinct tape to the Taylor layer's emitter
// (sim/taylor/compiled/emit.h), which writes it as straight-line C++ from
// the table of operations (sim/taylor/ops.h). Nothing is derived by hand:
// the code is a transcription of the tape.
//
//   gen_kernels OUTDIR NUM_FILES [--exact [--reference] | --lanes MAX_ORDER]
//
// --exact: in series.h's exact arithmetic (MARSIM_TSI_EXACT: the kernels
// the flights run, bit for bit the interpreter's); with --reference in
// namespace compiled::exact, a second set beside the flights' own
// (compiled_kernels_test's).
// --lanes: the same kernels over lanes, orders 1 to MAX_ORDER, in
// namespace marsim::taylor::compiled::lanes: sim/taylor/compiled/lane_kernel.h,
// for sim/ensemble; only the shapes of the gimbal mode, engine on or off,
// which the sweeps fly: the guided flights' attitude-mode kernels fly
// alone in an ensemble, and each lane kernel costs build time.
//
// writes OUTDIR/kernels_0.cc .. kernels_{NUM_FILES-1}.cc (the kernels, spread
// over the files so a parallel build compiles them side by side) and
// OUTDIR/kernels.cc (the table of them). A file is rewritten only when its
// text changes, so regenerating does not recompile what did not change.
#include <cstdio>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "sim/constants/constants.h"
#include "sim/propagators/compiled/shapes.h"
#include "sim/taylor/compiled/emit.h"
#include "sim/taylor/compiled/signature.h"

using namespace marsim;
using namespace marsim::taylor;

namespace {

// The tapes of every generated shape, one per distinct signature. The model
// has the constants of a Mars flight: their values do not enter the code
// (it reads them from the run's own tape), only the structure they give the
// tape does.
std::vector<std::unique_ptr<Tape<double>>> record_distinct_tapes(std::vector<compiled::KernelSource>* out,
                                                                 bool gimbal_only) {
  atmosphere::Profile atm;
  atm.gamma = kGammaMarsAir;
  atm.gas_constant_J_kgK = kMolarGas_J_molK / kMolarMassMars_kg_mol;
  std::vector<std::unique_ptr<Tape<double>>> tapes;
  std::set<std::uint64_t> seen;
  for (const auto& fs : compiled::generated_shapes()) {
    if (gimbal_only && fs.tape.mode != ThrustMode::kGimbal) continue;
    FlightModel fm;
    fm.vehicle.drag = fs.with_drag;
    fm.atmosphere = fs.with_drag ? &atm : nullptr;
    auto tape = record_flight_tape<double>(fm, fs.tape);
    const auto sig = compiled::tape_signature(*tape);
    if (!seen.insert(sig).second) continue;
    out->push_back({sig, compiled::shape_id(fs), compiled::describe(fs), tape.get()});
    tapes.push_back(std::move(tape));
  }
  return tapes;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: gen_kernels OUTDIR NUM_FILES [--exact [--reference] | --lanes MAX_ORDER]\n");
    return 2;
  }
  const std::string dir = argv[1];
  const int num_files = std::stoi(argv[2]);
  const bool exact = argc > 3 && std::string(argv[3]) == "--exact";
  const bool reference = exact && argc > 4 && std::string(argv[4]) == "--reference";
  const bool lanes = argc > 4 && std::string(argv[3]) == "--lanes";
  compiled::KernelForm form = lanes ? compiled::kLaneForm : compiled::kScalarForm;
  if (lanes) form.max_order = std::stoi(argv[4]);
  std::vector<compiled::KernelSource> srcs;
  const auto tapes = record_distinct_tapes(&srcs, lanes);
  compiled::write_kernels(srcs, dir, num_files, exact,
                          reference ? "marsim::taylor::compiled::exact"
                          : lanes   ? "marsim::taylor::compiled::lanes"
                                    : "marsim::taylor::compiled",
                          "sim/propagators/compiled/gen_kernels.cc from the flight model's tapes", form);
  std::printf("gen_kernels: %zu kernels in %d files (%s)\n", srcs.size(), num_files,
              exact ? "exact" : lanes ? "fast, lanes" : "fast");
  return 0;
}
