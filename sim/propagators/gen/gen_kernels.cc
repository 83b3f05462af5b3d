// Build-time generator of the compiled Taylor kernels.
//
// Records the flight model's tape for every shape in generated_shapes()
// (sim/propagators/compiled/shapes.h), with the same record_flight_tape the
// interpreter uses, and writes each tape as straight-line C++: for every
// node in tape order, the recurrence of its operation (recurrences.h, or
// series.h's own with --exact) on rows of a fixed-stride array. Nothing is
// derived by hand: the code is a transcription of the tape.
//
//   gen_kernels OUTDIR NUM_FILES [--exact]
//
// writes OUTDIR/kernels_0.cc .. kernels_{NUM_FILES-1}.cc (the kernels, spread
// over the files so a parallel build compiles them side by side) and
// OUTDIR/kernels.cc (the table of them). A file is rewritten only when its
// text changes, so regenerating does not recompile what did not change.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "sim/constants/constants.h"
#include "sim/taylor/compiled/kernel.h"
#include "sim/propagators/compiled/shapes.h"
#include "sim/taylor/compiled/signature.h"

using namespace marsim;
using namespace marsim::taylor;
using marsim::taylor::compiled::kMaxOrder;

namespace {

std::string row(int n) { return "c[" + std::to_string(n) + "]"; }

struct Emitted {
  std::string order0;  // body of sweep0
  std::string orderk;  // body of sweepk<K>
  int num_inv = 0;
};

// The reciprocals a kernel keeps, inv[0], inv[1], ...: each computed in
// sweep0 (into its code o0) as it is asked for.
class Reciprocals {
 public:
  explicit Reciprocals(std::ostream& o0) : o0_(o0) {}
  // inv[n] = 1.0 / (of), computed at this point of sweep0; returns "inv[n]".
  std::string add(const std::string& of) {
    const std::string r = next();
    ++count_;
    o0_ << "  " << r << " = 1.0 / (" << of << ");\n";
    return r;
  }
  // The name the next one will have.
  std::string next() const { return "inv[" + std::to_string(count_) + "]"; }
  int count() const { return count_; }

 private:
  std::ostream& o0_;
  int count_ = 0;
};

// A node's row W, its operands' rows F and G ("" for none) and its
// constant kc, as the kernel names them.
struct Operands {
  std::string W, F, G, kc;
};

// A node's recurrence: its value at order 0, its coefficient at order K.
struct NodeCode {
  std::string z, k;
};

// A node with no recurrence (a variable, time, a constant, a parameter):
// its order-0 rows written into o0; false for any other node.
bool emit_leaf(const Node<double>& nd, const Operands& x, std::ostream& o0) {
  switch (nd.op) {
    case Op::kVar: return true;
    case Op::kTime: o0 << "  " << x.W << "[0] = t0;\n  " << x.W << "[1] = 1.0;\n"; return true;
    case Op::kConst: o0 << "  " << x.W << "[0] = " << x.kc << ";\n"; return true;
    case Op::kParam: o0 << "  " << x.W << "[0] = prm[" << nd.a << "];\n"; return true;
    default: return false;
  }
}

bool is_elementary_function(Op op) {
  return op == Op::kSqrt || op == Op::kPow || op == Op::kExp || op == Op::kLog || op == Op::kSin ||
         op == Op::kCos;
}

// The recurrence of sqrt, pow, exp, log, sin or cos. Mirrors Series<S>::run.
NodeCode function_code(Op op, const Operands& x, bool exact, Reciprocals& inv) {
  const std::string &W = x.W, &F = x.F, &G = x.G, &kc = x.kc;
  std::string z, k;
  switch (op) {
    case Op::kSqrt:
      z = "std::sqrt(" + F + "[0])";
      if (exact) {
        k = "d::sqrt(" + F + ", " + W + ", K)";
      } else {
        // The reciprocal needs w[0]: computed right after it (emit).
        k = "rec::sqrt<K>(" + F + ", " + W + ", " + inv.next() + ")";
      }
      break;
    case Op::kPow:
      z = "std::pow(" + F + "[0], " + kc + ")";
      k = exact ? "d::pow(" + F + ", " + W + ", " + kc + ", K)"
                : "rec::pow<K>(" + F + ", " + W + ", " + kc + ", " + inv.add(F + "[0]") + ")";
      break;
    case Op::kExp:
      z = "std::exp(" + F + "[0])";
      k = exact ? "d::exp(" + F + ", " + W + ", K)" : "rec::exp<K>(" + F + ", " + W + ")";
      break;
    case Op::kLog:
      z = "std::log(" + F + "[0])";
      k = exact ? "d::log(" + F + ", " + W + ", K)" : "rec::log<K>(" + F + ", " + W + ", " + inv.add(F + "[0]") + ")";
      break;
    case Op::kSin:
      z = "std::sin(" + F + "[0])";
      k = exact ? "d::sin_from_cos(" + F + ", " + G + ", K)" : "rec::sin_from_cos<K>(" + F + ", " + G + ")";
      break;
    case Op::kCos:
      z = "std::cos(" + F + "[0])";
      k = exact ? "-d::sin_from_cos(" + F + ", " + G + ", K)" : "-rec::sin_from_cos<K>(" + F + ", " + G + ")";
      break;
    default: break;
  }
  return {z, k};
}

// The recurrence of an arithmetic node: on two series, on a series and a
// constant (C) or on a series and a constant series (P). Mirrors
// Series<S>::run.
NodeCode arithmetic_code(Op op, const Operands& x, bool exact, Reciprocals& inv) {
  const std::string &W = x.W, &F = x.F, &G = x.G, &kc = x.kc;
  std::string z, k;
  switch (op) {
    case Op::kAdd: z = F + "[0] + " + G + "[0]"; k = F + "[K] + " + G + "[K]"; break;
    case Op::kSub: z = F + "[0] - " + G + "[0]"; k = F + "[K] - " + G + "[K]"; break;
    case Op::kMul:
      z = "d::mul(" + F + ", " + G + ", 0)";
      k = exact ? "d::mul(" + F + ", " + G + ", K)" : "rec::mul<K>(" + F + ", " + G + ")";
      break;
    case Op::kDiv:
      z = "d::div(" + F + ", " + G + ", " + W + ", 0)";
      k = exact ? "d::div(" + F + ", " + G + ", " + W + ", K)"
                : "rec::div<K>(" + F + ", " + G + ", " + W + ", " + inv.add(G + "[0]") + ")";
      break;
    case Op::kAddC: z = F + "[0] + " + kc; k = F + "[K]"; break;
    case Op::kCSub: z = kc + " - " + F + "[0]"; k = "-" + F + "[K]"; break;
    case Op::kMulC: z = kc + " * " + F + "[0]"; k = kc + " * " + F + "[K]"; break;
    case Op::kCDiv:
      z = "d::cdiv(" + kc + ", " + F + ", " + W + ", 0)";
      k = exact ? "d::cdiv(" + kc + ", " + F + ", " + W + ", K)"
                : "rec::cdiv<K>(" + F + ", " + W + ", " + inv.add(F + "[0]") + ")";
      break;
    case Op::kSqr:
      z = "d::sqr(" + F + ", 0)";
      k = exact ? "d::sqr(" + F + ", K)" : "rec::sqr<K>(" + F + ")";
      break;
    case Op::kAddP: z = F + "[0] + " + G + "[0]"; k = F + "[K]"; break;
    case Op::kSubP: z = F + "[0] - " + G + "[0]"; k = F + "[K]"; break;
    case Op::kPSub: z = G + "[0] - " + F + "[0]"; k = "-" + F + "[K]"; break;
    case Op::kMulP: z = F + "[0] * " + G + "[0]"; k = F + "[K] * " + G + "[0]"; break;
    case Op::kDivP:
      z = F + "[0] / " + G + "[0]";
      k = exact ? F + "[K] / " + G + "[0]" : F + "[K] * " + inv.add(G + "[0]");
      break;
    case Op::kPDiv:
      z = "d::cdiv(" + G + "[0], " + F + ", " + W + ", 0)";
      k = exact ? "d::cdiv(" + G + "[0], " + F + ", " + W + ", K)"
                : "rec::cdiv<K>(" + F + ", " + W + ", " + inv.add(F + "[0]") + ")";
      break;
    default: break;
  }
  return {z, k};
}

// The code of one tape, node by node in tape order.
Emitted emit(const Tape<double>& tape, bool exact) {
  Emitted e;
  std::ostringstream o0, ok;
  Reciprocals inv(o0);
  const auto& nodes = tape.nodes();
  const int nv = tape.num_vars();
  // State coefficients of order K from the derivatives' order K - 1.
  for (int v = 0; v < nv; ++v)
    ok << "  " << row(v) << "[K] = " << row(tape.deriv(v)) << "[K - 1]"
       << (exact ? " / double(K);\n" : " * (1.0 / K);\n");
  for (int i = nv; i < tape.size(); ++i) {
    const auto& nd = nodes[i];
    const Operands x{row(i), nd.a >= 0 ? row(nd.a) : "", nd.b >= 0 ? row(nd.b) : "",
                     "kc[" + std::to_string(i) + "]"};
    if (emit_leaf(nd, x, o0)) continue;
    const NodeCode c = is_elementary_function(nd.op) ? function_code(nd.op, x, exact, inv)
                                                     : arithmetic_code(nd.op, x, exact, inv);
    o0 << "  " << x.W << "[0] = " << c.z << ";\n";
    if (nd.op == Op::kSqrt && !exact) inv.add("2.0 * " + x.W + "[0]");
    if (!tape.constant_series(i)) ok << "  " << x.W << "[K] = " << c.k << ";\n";
  }
  e.order0 = o0.str();
  e.orderk = ok.str();
  e.num_inv = inv.count();
  return e;
}

void write_if_changed(const std::string& path, const std::string& text) {
  {
    std::ifstream in(path);
    std::stringstream old;
    old << in.rdbuf();
    if (in && old.str() == text) return;
  }
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("gen_kernels: cannot write " + path);
}

// One kernel to generate: a tape and the shape it was recorded for.
struct Gen {
  std::uint64_t sig;
  compiled::FlightShape shape;
  std::unique_ptr<Tape<double>> tape;
};

// The tapes of every generated shape, one per distinct signature. The model
// has the constants of a Mars flight: their values do not enter the code
// (it reads them from the run's own tape), only the structure they give the
// tape does.
std::vector<Gen> record_distinct_tapes() {
  atmosphere::Profile atm;
  atm.gamma = kGammaMarsAir;
  atm.gas_constant_J_kgK = kMolarGas_J_molK / kMolarMassMars_kg_mol;
  std::vector<Gen> gens;
  std::set<std::uint64_t> seen;
  for (const auto& fs : compiled::generated_shapes()) {
    FlightModel fm;
    fm.vehicle.drag = fs.with_drag;
    fm.atmosphere = fs.with_drag ? &atm : nullptr;
    auto tape = record_flight_tape<double>(fm, fs.tape);
    const auto sig = compiled::tape_signature(*tape);
    if (!seen.insert(sig).second) continue;
    gens.push_back({sig, fs, std::move(tape)});
  }
  return gens;
}

// Kernel number g: its sweeps in namespace g<g> and its Kernel entry.
void write_kernel(std::ostream& out, size_t g, const Gen& gen, const Emitted& e) {
  const std::string ns = "g" + std::to_string(g);
  const auto& s = gen.shape.tape;
  out << "// Kernel " << g << ": drag " << gen.shape.with_drag << ", engine " << s.engine_on
      << ", attitude " << (s.mode == ThrustMode::kAttitude) << ", turning " << s.turning
      << ", degrees " << s.temperature_degree << "/" << s.density_degree << ", inv_r "
      << s.uses_inv_r << "; " << gen.tape->size() << " nodes\n";
  out << "namespace " << ns << " {\n";
  out << "void sweep0(Rows c, [[maybe_unused]] const double* kc, [[maybe_unused]] const double* prm,\n"
         "            [[maybe_unused]] double* inv, [[maybe_unused]] double t0) {\n"
      << e.order0 << "}\n";
  out << "template <int K>\nvoid sweepk(Rows c, [[maybe_unused]] const double* kc,\n"
         "            [[maybe_unused]] const double* inv) {\n"
      << e.orderk << "}\n}  // namespace " << ns << "\n";
  out << "extern const Kernel kKernel" << g << ";\n";
  out << "const Kernel kKernel" << g << " = {" << gen.sig << "ull, " << gen.tape->size() << ", "
      << gen.tape->num_params() << ", " << e.num_inv << ", " << gen.shape.with_drag << ", "
      << s.engine_on << ", " << (s.mode == ThrustMode::kAttitude) << ", " << s.turning << ", "
      << s.uses_inv_r << ", " << s.temperature_degree << ", " << s.density_degree << ",\n    &"
      << ns << "::sweep0, {nullptr";
  for (int k = 1; k <= kMaxOrder; ++k) out << ", &" << ns << "::sweepk<" << k << ">";
  out << "}};\n\n";
}

// Writes the kernels spread over num_files files and their table
// (kernels.cc) into dir; exact kernels (for the tests) in their own
// namespace, beside the fast.
void write_kernels(const std::vector<Gen>& gens, const std::string& dir, int num_files, bool exact) {
  const std::string open_ns = exact ? "namespace exact {\n" : "";
  const std::string close_ns = exact ? "}  // namespace exact\n" : "";
  std::vector<std::ostringstream> files(num_files);
  for (int f = 0; f < num_files; ++f)
    files[f] << "// Generated by sim/propagators/gen/gen_kernels.cc from the flight model's tapes: do not edit.\n"
                "#include <cmath>\n\n#include \"sim/taylor/compiled/recurrences.h\"\n\n"
                "namespace marsim::taylor::compiled {\n" + open_ns + "namespace d = marsim::taylor::detail;\n\n";
  std::ostringstream table;
  table << "// Generated by sim/propagators/gen/gen_kernels.cc: do not edit.\n"
           "#include \"sim/taylor/compiled/kernel.h\"\n\nnamespace marsim::taylor::compiled {\n"
        << open_ns << "\n";
  std::ostringstream list;
  for (size_t g = 0; g < gens.size(); ++g) {
    write_kernel(files[g % num_files], g, gens[g], emit(*gens[g].tape, exact));
    table << "extern const Kernel kKernel" << g << ";\n";
    list << "    &kKernel" << g << ",\n";
  }
  table << "\nnamespace {\nconst Kernel* const kAll[] = {\n" << list.str() << "};\n}  // namespace\n\n"
        << "int num_kernels() { return " << gens.size() << "; }\n"
        << "const Kernel& kernel(int i) { return *kAll[i]; }\n\n" << close_ns
        << "}  // namespace marsim::taylor::compiled\n";
  for (int f = 0; f < num_files; ++f) {
    files[f] << close_ns << "}  // namespace marsim::taylor::compiled\n";
    write_if_changed(dir + "/kernels_" + std::to_string(f) + ".cc", files[f].str());
  }
  write_if_changed(dir + "/kernels.cc", table.str());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: gen_kernels OUTDIR NUM_FILES [--exact]\n");
    return 2;
  }
  const std::string dir = argv[1];
  const int num_files = std::stoi(argv[2]);
  const bool exact = argc > 3 && std::string(argv[3]) == "--exact";
  const std::vector<Gen> gens = record_distinct_tapes();
  write_kernels(gens, dir, num_files, exact);
  std::printf("gen_kernels: %zu kernels in %d files (%s)\n", gens.size(), num_files,
              exact ? "exact" : "fast");
  return 0;
}
