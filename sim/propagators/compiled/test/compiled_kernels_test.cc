// The generated Taylor kernels (gen_kernels.cc) against the interpreter
// (series.h) they were generated from: every coefficient of every node, for
// every kernel, orders 1 to 30, to 1e-14 relative; the degree padding; and
// flights that use them.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "sim/flight/setup.h"
#include "sim/flight/run.h"
#include "sim/isa/isa.h"
#include "sim/propagators/compiled/flight_series.h"
#include "sim/propagators/compiled/shapes.h"
#include "sim/propagators/isa_entry.h"
#include "sim/propagators/tsi_propagator.h"
#include "sim/taylor/ops.h"

namespace marsim {
namespace {

using taylor::Series;
using taylor::Tape;
using taylor::compiled::CompiledSeries;
using taylor::compiled::Kernel;

const std::string kWoolley = std::string(MARSIM_SOURCE_DIR) + "/scenarios/mars_woolley.ini";

const FlightSetup& woolley() {
  static const FlightSetup s = prepare_flight(load_scenario(kWoolley));
  return s;
}

TapeShape shape_of(const Kernel& k) { return taylor::compiled::flight_shape(k.shape).tape; }
bool with_drag(const Kernel& k) { return taylor::compiled::flight_shape(k.shape).with_drag; }

// A region of the Woolley atmosphere with the shape's degrees: a real
// section's coefficients, cut or extended by small terms.
atmosphere::Region region_for(const TapeShape& s, const atmosphere::Profile& atm) {
  if (s.uses_inv_r) return atm.region(atm.num_sections());
  if (s.temperature_degree == 0 && s.density_degree == 0) return atm.region(-1);
  atmosphere::Region r = atm.region(3);
  for (auto* p : {&r.temperature_K, &r.ln_density}) {
    const int want = p == &r.temperature_K ? s.temperature_degree : s.density_degree;
    for (int k = p->degree + 1; k <= want; ++k) p->c[k] = 1e-3 * p->c[k - 1] / k;
    for (int k = want + 1; k <= atmosphere::kMaxDegree; ++k) p->c[k] = 0;
    p->degree = want;
  }
  return r;
}

ThrustCommand command_for(const TapeShape& s) {
  ThrustCommand c;
  c.engine_on = s.engine_on;
  c.mode = s.mode;
  c.eps_rad = 0.3;
  c.psi_rad = -0.02;
  c.pitch_rad = 0.7;
  c.azimuth_rad = 1.2;
  c.turning = s.turning;
  c.t_ref_s = 40.0;
  c.pitch_rate = -0.004;
  c.pitch_accel = 1e-5;
  c.azimuth_rate = 0.001;
  c.azimuth_accel = -2e-6;
  return c;
}

// A state in the middle of the region (or 60 km up), climbing at 1.5 km/s.
State state_for(const atmosphere::Region& reg, const FlightModel& fm) {
  const double h = reg.temperature_K.degree > 0 ? reg.temperature_K.mid_m + 0.3 / reg.temperature_K.inv_half
                                                 : (reg.uses_inv_r ? 180e3 : -1e3);
  const double r = fm.planet.radius_m + h;
  return State{r * 0.6, r * 0.8, 0.0, -900.0, 1000.0, 700.0, 180.0};
}

// What "equal to 1e-14 relative" can mean for a coefficient whose terms
// cancel (altitude = |r| - R; a product's sum of terms of both signs): two
// correct roundings of the same recurrences differ there by the rounding
// error the value carries, which can exceed 1e-14 of the small result. So
// the test allows the larger of 1e-14 relative and that error, estimated
// by running error analysis alongside the interpreter (first order: each
// recurrence's error from its arguments' errors, plus u (k + 3) times the
// magnitude of its terms). A wrong recurrence misses by far more.
class RoundingErrors {
 public:
  RoundingErrors(const Tape<double>& tape, const Series<double>& s, int order)
      : tape_(tape), s_(s), e_(tape.size(), std::vector<double>(order + 1, 0.0)) {
    for (int k = 0; k <= order; ++k) {
      for (int v = 0; v < tape.num_vars(); ++v)
        e_[v][k] = k == 0 ? 0.0 : e_[tape.deriv(v)][k - 1] / k + u * val(v, k);
      for (int i = tape.num_vars(); i < tape.size(); ++i) e_[i][k] = node_error(i, k);
    }
  }
  // Per node and order, the error bound of its coefficient.
  const std::vector<std::vector<double>>& errors() const { return e_; }

 private:
  static constexpr double u = 1.1102230246251565e-16;

  double val(int node, int k) const { return std::abs(s_.coeffs(node)[k]); }
  // sum_j (E_f[j] |g[k-j]| + |f[j]| E_g[k-j]) weighted, and sum_j |f[j] g[k-j]| weighted
  template <class Weight>
  double prop(int f, int g, int lo, int hi, int k, Weight weight, double* terms) const {
    double err = 0, mag = 0;
    for (int j = lo; j <= hi; ++j) {
      const double wgt = weight(j);
      err += wgt * (e_[f][j] * val(g, k - j) + val(f, j) * e_[g][k - j]);
      mag += wgt * val(f, j) * val(g, k - j);
    }
    *terms = mag;
    return err;
  }
  static double one(int) { return 1.0; }
  static double index(int j) { return double(j); }

  // Node i at order k: its operands, |coefficient| and rounding allowance.
  struct At {
    int i, k, a, b;
    double w, ru;
  };

  double node_error(int i, int k) const {
    const auto& nd = tape_.nodes()[i];
    return arithmetic_error(nd, At{i, k, nd.a, nd.b, val(i, k), (k + 3) * u});
  }

  // The leaves (no error), sums, products and quotients; the rest are
  // function_error's.
  double arithmetic_error(const taylor::Node<double>& nd, const At& at) const {
    using taylor::Op;
    const auto [i, k, a, b, w, ru] = at;
    double mag = 0;
    switch (nd.op) {
      case Op::kAdd: case Op::kSub: return e_[a][k] + e_[b][k] + u * w;
      case Op::kAddC: case Op::kCSub: return e_[a][k] + u * w;
      case Op::kMulC: return std::abs(nd.c) * e_[a][k] + u * w;
      case Op::kAddP: case Op::kSubP: case Op::kPSub: return e_[a][k] + (k == 0 ? e_[b][0] : 0.0) + u * w;
      case Op::kMulP: return e_[a][k] * val(b, 0) + val(a, k) * e_[b][0] + u * w;
      case Op::kDivP: return (e_[a][k] + w * e_[b][0]) / val(b, 0) + 2 * u * w;
      case Op::kMul: case Op::kSqr: {  // (prop sets mag: two statements, not one sum)
        const double err = prop(a, nd.op == Op::kSqr ? a : b, 0, k, k, one, &mag);
        return err + ru * mag;
      }
      case Op::kDiv: {
        const double err = k > 0 ? prop(b, i, 1, k, k, one, &mag) : 0.0;
        return (e_[a][k] + err + w * e_[b][0] + ru * (val(a, k) + mag)) / val(b, 0);
      }
      case Op::kCDiv: case Op::kPDiv: {
        const double c0 = k > 0 ? 0.0 : (nd.op == Op::kCDiv ? std::abs(nd.c) : val(b, 0));
        const double ec = nd.op == Op::kPDiv && k == 0 ? e_[b][0] : 0.0;
        const double err = k > 0 ? prop(a, i, 1, k, k, one, &mag) : 0.0;
        return (ec + err + w * e_[a][0] + ru * (c0 + mag)) / val(a, 0);
      }
      case Op::kVar: case Op::kTime: case Op::kConst: case Op::kParam: return 0;
      default: return function_error(nd, at);
    }
  }

  // sqrt, pow, exp, log, sin and cos (any other operation fails the test).
  double function_error(const taylor::Node<double>& nd, const At& at) const {
    using taylor::Op;
    const auto [i, k, a, b, w, ru] = at;
    double mag = 0;
    switch (nd.op) {
      case Op::kSqrt: {
        const double w0 = val(i, 0);
        if (k == 0) return e_[a][0] / (2 * w0) + u * w;
        const double err = k > 1 ? prop(i, i, 1, k - 1, k, one, &mag) : 0.0;
        return (e_[a][k] + err + 2 * w * e_[i][0] + ru * (val(a, k) + mag)) / (2 * w0);
      }
      case Op::kPow: {
        const double al = nd.c, f0 = val(a, 0);
        if (k == 0) return std::abs(al) * w * e_[a][0] / f0 + u * w;
        const double err = prop(i, a, 0, k - 1, k, [&](int j) { return std::abs(k * al - j * (al + 1)); }, &mag);
        return (err + ru * mag) / (k * f0) + w * e_[a][0] / f0;
      }
      case Op::kExp: {
        if (k == 0) return w * e_[a][0] + u * w;
        const double err = prop(a, i, 1, k, k, index, &mag);
        return (err + ru * mag) / k;
      }
      case Op::kLog: {
        const double f0 = val(a, 0);
        if (k == 0) return e_[a][0] / f0 + u * w;
        const double err = k > 1 ? prop(i, a, 1, k - 1, k, index, &mag) : 0.0;
        return (e_[a][k] + err / k + w * e_[a][0] + ru * (val(a, k) + mag / k)) / f0;
      }
      case Op::kSin: case Op::kCos: {
        if (k == 0) return val(b, 0) * e_[a][0] + u * w;
        const double err = prop(a, b, 1, k, k, index, &mag);
        return (err + ru * mag) / k;
      }
      default:
        ADD_FAILURE() << "no error bound for operation " << taylor::op_info(nd.op).name;
        return 0;
    }
  }

  const Tape<double>& tape_;
  const Series<double>& s_;
  std::vector<std::vector<double>> e_;
};

std::vector<std::vector<double>> rounding_errors(const Tape<double>& tape, const Series<double>& s,
                                                 int order) {
  return RoundingErrors(tape, s, order).errors();
}

// |got - want| <= max(1e-14 |want|, 2 x its rounding error), per coefficient.
int count_mismatches(const double* got, const double* want, const std::vector<double>& scale, int order,
                     std::string* first) {
  int bad = 0;
  for (int k = 0; k <= order; ++k) {
    const double tol = std::max(1e-14 * std::abs(want[k]), 2 * scale[k]);
    if (!(std::abs(got[k] - want[k]) <= tol)) {
      if (bad++ == 0 && first) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "order %d: %.17g vs %.17g (rel %.2e; rounding error %.3g)", k, got[k],
                      want[k], std::abs(got[k] - want[k]) / std::abs(want[k]), scale[k]);
        *first = buf;
      }
    }
  }
  return bad;
}

// A kernel's case: the Woolley model (drag off for a vacuum kernel), the
// tape of the kernel's shape with the parameters of a region and a command
// of that shape, and a state in that region.
struct KernelCase {
  FlightModel fm;
  TapeShape shape;
  std::unique_ptr<Tape<double>> tape;
  State x;
  KernelCase(const FlightSetup& setup, const Kernel& k) : fm(setup.model), shape(shape_of(k)) {
    if (!with_drag(k)) fm.vehicle.drag = false;
    const auto reg = region_for(shape, *setup.model.atmosphere);
    tape = record_flight_tape<double>(fm, shape);
    std::vector<double> values;
    append_param_values<double>(values, reg, drag_coeffs(fm.drag, 2),
                                thrust_coeffs(fm.vehicle, command_for(shape)));
    EXPECT_EQ(static_cast<int>(values.size()), tape->num_params());
    for (int p = 0; p < tape->num_params(); ++p) tape->set_param(p, values[p]);
    x = state_for(reg, fm);
  }
  // cs bound to this case's tape, to the highest order.
  bool bind(CompiledSeries* cs) const { return cs->reset(fm, shape, *tape, taylor::compiled::kMaxOrder); }
};

TEST(CompiledKernels, GeneratedForEveryShape) {
  // The generator's shapes, deduplicated by structure: there are kernels.
  EXPECT_GE(taylor::compiled::num_kernels(), 20);
}

// Every node's coefficients, every kernel, orders 1..30, against the
// interpreter on the same tape with the same parameters.
TEST(CompiledKernels, EveryCoefficientMatchesTheInterpreter) {
  const FlightSetup& setup = woolley();
  ASSERT_NE(setup.model.atmosphere, nullptr);
  long compared = 0, nonzero = 0, loose = 0, by_bound = 0, identical = 0;
  double used = 0;  // the largest |fast - interpreter| / allowance
  for (int i = 0; i < taylor::compiled::num_kernels(); ++i) {
    const Kernel& k = taylor::compiled::kernel(i);
    const KernelCase kcase(setup, k);
    const State& x = kcase.x;
    CompiledSeries cs;
    ASSERT_TRUE(kcase.bind(&cs)) << "kernel " << i;
    EXPECT_EQ(&cs.kernel(), &k) << "kernel " << i;
    // The interpreter on the kernel's own tape, so every node compares.
    Tape<double> ktape = cs.kernel_tape();
    for (int order = 1; order <= taylor::compiled::kMaxOrder; ++order) {
      cs.compute(55.0, x.data(), order);
      for (int p = 0; p < ktape.num_params(); ++p) ktape.set_param(p, cs.kernel_params()[p]);
      Series<double> ref(&ktape, order);
      ref.compute(55.0, x.data(), order);
      const auto scale = rounding_errors(ktape, ref, order);
      for (int n = 0; n < ktape.size(); ++n) {
        std::string first;
        const int bad = count_mismatches(cs.row(n), ref.coeffs(n), scale[n], order, &first);
        EXPECT_EQ(bad, 0) << "kernel " << i << " order " << order << " node " << n << " op "
                          << taylor::op_info(ktape.nodes()[n].op).name << ": " << first;
        compared += order + 1;
        // How tight the allowance is: would an error of 1e-12 relative pass?
        for (int kk = 0; kk <= order; ++kk) {
          const double want = ref.coeffs(n)[kk];
          const double allowance = std::max(1e-14 * std::abs(want), 2 * scale[n][kk]);
          if (allowance > 0) used = std::max(used, std::abs(cs.row(n)[kk] - want) / allowance);
          identical += cs.row(n)[kk] == want;
          if (want == 0) continue;
          ++nonzero;
          if (std::max(1e-14 * std::abs(want), 2 * scale[n][kk]) >= 1e-12 * std::abs(want)) ++loose;
          if (2 * scale[n][kk] > 1e-14 * std::abs(want)) ++by_bound;
        }
      }
    }
  }
  EXPECT_GT(compared, 100000);
  // How much the allowance gives away (reported, not asserted: exactness
  // of the transcription is the exact kernels' test below).
  std::printf("compared %ld coefficients, %ld nonzero; allowance above 1e-14 relative for %ld, "
              "at or above 1e-12 relative for %ld; the fast kernels use at most %.3f of it; %ld bit for bit\n",
              compared, nonzero, by_bound, loose, used, identical);
  // The exact build's flight kernels are series.h's arithmetic: the interpreter's to the bit.
  if (MARSIM_TEST_TSI_EXACT) {
    EXPECT_EQ(identical, compared) << "MARSIM_TSI_EXACT: the flights' kernels are exact";
  }
}

// The transcription itself: the exact build of every kernel (series.h's
// own recurrences, no hoisted reciprocals) against the interpreter, every
// node and coefficient, orders 1..30, to 1e-14 relative without any
// allowance; and in fact bit for bit, as reported.
TEST(CompiledKernels, ExactKernelsEqualTheInterpreter) {
  const FlightSetup& setup = woolley();
  namespace ex = taylor::compiled::exact;
  ASSERT_EQ(ex::num_kernels(), taylor::compiled::num_kernels());
  long compared = 0, identical = 0;
  for (int i = 0; i < taylor::compiled::num_kernels(); ++i) {
    const Kernel& k = taylor::compiled::kernel(i);
    const Kernel* e = nullptr;
    for (int j = 0; j < ex::num_kernels(); ++j)
      if (ex::kernel(j).signature == k.signature) e = &ex::kernel(j);
    ASSERT_NE(e, nullptr) << "kernel " << i;
    const KernelCase kcase(setup, k);
    const State& x = kcase.x;
    CompiledSeries cs;
    ASSERT_TRUE(kcase.bind(&cs)) << "kernel " << i;
    Tape<double> ktape = cs.kernel_tape();
    for (int order = 1; order <= taylor::compiled::kMaxOrder; ++order) {
      cs.compute_with(*e, 55.0, x.data(), order);
      for (int p = 0; p < ktape.num_params(); ++p) ktape.set_param(p, cs.kernel_params()[p]);
      Series<double> ref(&ktape, order);
      ref.compute(55.0, x.data(), order);
      for (int n = 0; n < ktape.size(); ++n) {
        int bad = 0;
        for (int kk = 0; kk <= order; ++kk) {
          const double got = cs.row(n)[kk], want = ref.coeffs(n)[kk];
          if (!(std::abs(got - want) <= 1e-14 * std::abs(want))) ++bad;
          identical += got == want;
          ++compared;
        }
        EXPECT_EQ(bad, 0) << "kernel " << i << " order " << order << " node " << n;
      }
    }
  }
  std::printf("exact kernels: %ld coefficients compared, %ld bit for bit the interpreter's\n", compared,
              identical);
  EXPECT_GT(compared, 100000);
}

// The copy's interpreter (series.h compiled for its ISA) on ktape against
// the baseline's, ref: how many of the coefficients are bit for bit equal.
long same_as_copys_interpreter(const IsaEntry& entry, const Tape<double>& ktape, const Series<double>& ref,
                               const State& x, int order) {
  std::vector<double> out(static_cast<size_t>(ktape.size()) * (order + 1));
  entry.interpret(ktape, 55.0, x.data(), order, out.data());
  long same = 0;
  for (int n = 0; n < ktape.size(); ++n)
    for (int k = 0; k <= order; ++k) same += out[static_cast<size_t>(n) * (order + 1) + k] == ref.coeffs(n)[k];
  return same;
}

// The kernels of each other ISA's copy this CPU runs (cmake/MarsimIsa.cmake:
// the same generated sources, compiled with -march=ISA), every kernel and
// node, orders 1..kMaxOrder, against the baseline interpreter: within the
// rounding allowance above (FMA contraction and vector code round
// otherwise); in the exact build (MARSIM_TSI_EXACT) bit for bit. The
// copy's own interpreter gives the baseline's numbers bit for bit in every
// build: series.h's exact forms never fuse a product into an FMA.
TEST(CompiledKernels, EveryIsaCopysKernelsMatchTheInterpreter) {
  const FlightSetup& setup = woolley();
  int copies = 0;
  for (isa::Isa which : isa::kAllIsas) {
    const IsaEntry* entry = isa_entry(which);
    if (entry == nullptr || !isa::cpu_supports(which)) continue;
    ++copies;
    ASSERT_EQ(entry->num_kernels(), taylor::compiled::num_kernels()) << isa::name(which);
    long compared = 0, identical = 0, interpreted_alike = 0;
    for (int i = 0; i < entry->num_kernels(); ++i) {
      const Kernel& k = entry->kernel(i);
      EXPECT_NE(&k, &taylor::compiled::kernel(i)) << "the copy's own kernel table";
      const KernelCase kcase(setup, k);
      CompiledSeries cs;
      ASSERT_TRUE(kcase.bind(&cs)) << isa::name(which) << " kernel " << i;
      Tape<double> ktape = cs.kernel_tape();
      for (int order = 1; order <= taylor::compiled::kMaxOrder; ++order) {
        cs.compute_with(k, 55.0, kcase.x.data(), order);
        for (int p = 0; p < ktape.num_params(); ++p) ktape.set_param(p, cs.kernel_params()[p]);
        Series<double> ref(&ktape, order);
        ref.compute(55.0, kcase.x.data(), order);
        const auto scale = rounding_errors(ktape, ref, order);
        interpreted_alike += same_as_copys_interpreter(*entry, ktape, ref, kcase.x, order);
        for (int n = 0; n < ktape.size(); ++n) {
          std::string first;
          EXPECT_EQ(count_mismatches(cs.row(n), ref.coeffs(n), scale[n], order, &first), 0)
              << isa::name(which) << " kernel " << i << " order " << order << " node " << n << ": " << first;
          for (int kk = 0; kk <= order; ++kk) identical += cs.row(n)[kk] == ref.coeffs(n)[kk];
          compared += order + 1;
        }
      }
    }
    std::printf("%s copy: %ld coefficients compared, %ld bit for bit the interpreter's; its interpreter: %ld\n",
                isa::name(which), compared, identical, interpreted_alike);
    EXPECT_GT(compared, 100000);
    EXPECT_EQ(interpreted_alike, compared) << isa::name(which) << ": the copy's interpreter rounds as the baseline's";
    if (MARSIM_TEST_TSI_EXACT) {
      EXPECT_EQ(identical, compared) << isa::name(which) << ": the exact kernels round as the interpreter";
    }
  }
  if (copies == 0) GTEST_SKIP() << "no other ISA's copy this CPU runs in this build (MARSIM_ISAS)";
}

// The kernels' shape ids (kernel.h's opaque number) are the flight's: every
// generated shape survives the round trip, and every kernel's id names a
// shape whose tape has the kernel's signature.
TEST(CompiledKernels, ShapeIdsRoundTripAndNameTheKernelsTapes) {
  using taylor::compiled::flight_shape;
  using taylor::compiled::shape_id;
  for (const auto& fs : taylor::compiled::generated_shapes()) {
    const auto back = flight_shape(shape_id(fs));
    EXPECT_EQ(back.with_drag, fs.with_drag);
    EXPECT_FALSE(back.tape < fs.tape || fs.tape < back.tape) << taylor::compiled::describe(fs);
  }
  const FlightSetup& setup = woolley();
  std::vector<int> ops(taylor::kNumOps, 0);
  for (int i = 0; i < taylor::compiled::num_kernels(); ++i) {
    const Kernel& k = taylor::compiled::kernel(i);
    const KernelCase kcase(setup, k);
    CompiledSeries cs;
    ASSERT_TRUE(kcase.bind(&cs)) << "kernel " << i;
    EXPECT_EQ(cs.kernel().shape, k.shape) << "kernel " << i;
    for (const auto& nd : cs.kernel_tape().nodes()) ++ops[static_cast<int>(nd.op)];
  }
  // Which rows of the table the flight's kernels run (each row's closed
  // forms are recurrences_test's; here the flight's tapes).
  std::printf("operations in the flight kernels' tapes:");
  for (int op = 0; op < taylor::kNumOps; ++op) std::printf(" %s %d", taylor::kOps[op].name, ops[op]);
  std::printf("\n");
  EXPECT_GT(ops[static_cast<int>(taylor::Op::kDiv)], 0);
}

// The shape of the burn (gimbal mode) in region reg.
TapeShape burn_shape(const atmosphere::Region& reg) {
  TapeShape shape;
  shape.engine_on = true;
  shape.temperature_degree = reg.temperature_K.degree;
  shape.density_degree = reg.ln_density.degree;
  return shape;
}

// The burn tape of `shape` in region reg, its parameters set (C_D segment
// `segment`).
std::unique_ptr<Tape<double>> burn_tape(const FlightModel& fm, const atmosphere::Region& reg,
                                        const TapeShape& shape, int segment) {
  auto tape = record_flight_tape<double>(fm, shape);
  std::vector<double> values;
  append_param_values<double>(values, reg, drag_coeffs(fm.drag, segment),
                              thrust_coeffs(fm.vehicle, command_for(shape)));
  for (int p = 0; p < tape->num_params(); ++p) tape->set_param(p, values[p]);
  return tape;
}

// A section of lower degree runs the padded kernel: its outputs and state
// coefficients are the interpreter's on the unpadded tape.
TEST(CompiledKernels, PaddedDegreesMatchTheInterpreter) {
  const FlightSetup& setup = woolley();
  const auto& atm = *setup.model.atmosphere;
  for (int sec : {0, atm.num_sections() - 1}) {
    for (int d : {1, 2, 5}) {
      atmosphere::Region reg = atm.region(sec);
      reg.temperature_K.degree = std::min(reg.temperature_K.degree, d);
      const TapeShape shape = burn_shape(reg);
      auto tape = burn_tape(setup.model, reg, shape, 1);
      const State x = state_for(reg, setup.model);
      CompiledSeries cs;
      ASSERT_TRUE(cs.reset(setup.model, shape, *tape, 20));
      EXPECT_GT(cs.kernel_tape().size(), tape->size());  // padded
      cs.compute(10.0, x.data(), 20);
      Series<double> ref(tape.get(), 20);
      ref.compute(10.0, x.data(), 20);
      const auto scale = rounding_errors(*tape, ref, 20);
      for (int v = 0; v < tape->num_vars(); ++v)
        EXPECT_EQ(count_mismatches(cs.coeffs(v), ref.coeffs(v), scale[v], 20, nullptr), 0) << "var " << v;
      for (int o = 0; o < tape->num_outputs(); ++o)
        EXPECT_EQ(count_mismatches(cs.coeffs(tape->output(o)), ref.coeffs(tape->output(o)),
                                   scale[tape->output(o)], 20, nullptr), 0)
            << "section " << sec << " degree " << d << " output " << o;
    }
  }
}

// A series hands its row array on to the next series of its kernel in the
// thread. What the first left there (a higher order, another state and
// time) changes none of the next one's coefficients: they equal those of a
// series with a new array, bit for bit.
TEST(CompiledKernels, AHandedOnRowArrayGivesTheCoefficientsOfANewOne) {
  const FlightSetup& setup = woolley();
  const atmosphere::Region reg = setup.model.atmosphere->region(3);
  const TapeShape shape = burn_shape(reg);
  auto tape = burn_tape(setup.model, reg, shape, 2);
  const State x = state_for(reg, setup.model);
  State y = x;
  y[3] += 50.0;
  y[5] -= 20.0;
  const double* first_rows = nullptr;
  {
    CompiledSeries first;
    ASSERT_TRUE(first.reset(setup.model, shape, *tape, taylor::compiled::kMaxOrder));
    first.compute(30.0, y.data(), taylor::compiled::kMaxOrder);
    first_rows = first.row(0);
  }
  CompiledSeries handed, fresh;
  ASSERT_TRUE(handed.reset(setup.model, shape, *tape, 12));
  ASSERT_TRUE(fresh.reset(setup.model, shape, *tape, 12));
  EXPECT_EQ(handed.row(0), first_rows);  // the first series' array
  EXPECT_NE(fresh.row(0), first_rows);
  handed.compute(10.0, x.data(), 12);
  fresh.compute(10.0, x.data(), 12);
  long differ = 0;
  for (int n = 0; n < handed.kernel_tape().size(); ++n)
    for (int k = 0; k <= 12; ++k) differ += handed.row(n)[k] != fresh.row(n)[k];
  EXPECT_EQ(differ, 0);
}

// The shipped ascents find a kernel for every tape they meet, and fly as
// the interpreter does: to the tolerance (the fast kernels round
// differently), bit for bit in the exact build.
TEST(CompiledKernels, FlightsUseThemAndAgreeWithTheInterpreter) {
  for (const char* name : {"mars_woolley.ini", "mars_benito.ini", "coast_only.ini"}) {
    FlightSetup s = prepare_flight(load_scenario(std::string(MARSIM_SOURCE_DIR) + "/scenarios/" + name));
    s.scenario.integrator.method = "tsi";
    s.scenario.integrator.tolerance = 1e-12;
    const long fallbacks = CompiledSeries::num_fallbacks(), used = CompiledSeries::num_compiled();
    s.scenario.integrator.tsi_compiled = true;
    const RunResult a = run_flight(s);
    EXPECT_EQ(CompiledSeries::num_fallbacks(), fallbacks) << name;
    EXPECT_GT(CompiledSeries::num_compiled(), used) << name;
    s.scenario.integrator.tsi_compiled = false;
    const RunResult b = run_flight(s);
    for (int i = 0; i < kStateSize; ++i) {
      const double scale = i < 3 ? 3.4e6 : (i < 6 ? 3e3 : 100.0);
      EXPECT_NEAR(a.flight.coast_end.x[i], b.flight.coast_end.x[i], 1e-9 * scale) << name << " " << i;
      if (MARSIM_TEST_TSI_EXACT) {
        EXPECT_EQ(a.flight.coast_end.x[i], b.flight.coast_end.x[i]) << name << " " << i;
      }
    }
  }
}

}  // namespace
}  // namespace marsim
