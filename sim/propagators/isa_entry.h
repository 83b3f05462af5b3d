// The copies of the propagators compiled for other instruction sets
// (CMake MARSIM_ISAS, cmake/MarsimIsa.cmake): each is one object whose
// symbols all carry a prefix of its own but one, its entry, which gives
// this table. make_propagators (the baseline copy, the library itself)
// flies a spec's ISA through it.
#pragma once

#include "sim/propagators/make_propagator.h"

namespace marsim {

namespace isa {
enum class Isa;  // sim/isa/isa.h
}

namespace taylor {
template <class S>
class Tape;
namespace compiled {
struct Kernel;
}
}  // namespace taylor

struct IsaEntry {
  const char* isa;  // isa::name of the copy's ISA
  Propagators<double> (*make_double)(const IntegratorSpec&, const FlightModel&);
  Propagators<quad> (*make_quad)(const IntegratorSpec&, const FlightModel&);
  long (*num_compiled)();  // the copy's CompiledSeries counts
  long (*num_fallbacks)();
  int (*num_kernels)();  // the copy's own kernels (compiled for its ISA)
  const taylor::compiled::Kernel& (*kernel)(int i);
  long (*num_made)();  // make_propagators calls the copy answered
  // The copy's interpreter (series.h, compiled for its ISA): coefficients
  // 0..order of every node of `tape` about (t0, x0), node n's at
  // out[n * (order + 1)] (tests: the same numbers as the baseline's).
  void (*interpret)(const taylor::Tape<double>& tape, double t0, const double* x0, int order, double* out);
};

// The copy of `isa` this build linked; null for the baseline (the library
// itself) and for an ISA not built.
const IsaEntry* isa_entry(isa::Isa isa);

// The sums of every copy's CompiledSeries counts (the baseline's own not included).
long isa_copies_num_compiled();
long isa_copies_num_fallbacks();

}  // namespace marsim
