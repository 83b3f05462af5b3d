// Instruction sets the ISA-dependent code (the propagators: the Runge-Kutta
// side, the TSI propagator and its compiled kernels) is built for, which of
// them this CPU runs, and the choice of one at start-up ([integrator] isa,
// --isa). Pure: no model, no LCM. docs/tsi.md, "Instruction sets".
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace marsim::isa {

// x86-64 micro-architecture levels (the psABI's): the baseline is the
// compiler's default (SSE2); v3 adds AVX2, FMA, BMI1/2, F16C, LZCNT,
// MOVBE; v4 adds AVX-512 F/BW/CD/DQ/VL.
enum class Isa { kBaseline, kX86_64_V3, kX86_64_V4 };

inline constexpr Isa kAllIsas[] = {Isa::kBaseline, Isa::kX86_64_V3, Isa::kX86_64_V4};

// "baseline", "x86-64-v3", "x86-64-v4".
const char* name(Isa isa);
std::optional<Isa> parse(std::string_view text);  // a name above; nothing otherwise

// Whether this CPU executes `isa`'s instructions (__builtin_cpu_supports).
bool cpu_supports(Isa isa);
// The CPU features `isa` needs that this CPU lacks ("avx2 fma"; empty: none).
std::string missing_features(Isa isa);

// The instruction sets this build compiled the propagators for (CMake
// MARSIM_ISAS), in the order of kAllIsas.
std::vector<Isa> built();
bool is_built(Isa isa);

// The best built ISA this CPU runs (the last of built() it supports).
// std::nullopt only in a build whose every ISA this CPU lacks.
std::optional<Isa> best_available();

// A request ("auto" or a name) resolved to the ISA a run uses. Throws
// std::invalid_argument with a message that says why (an unknown name
// lists the valid ones; an ISA the CPU lacks names the missing features;
// one this build did not compile names MARSIM_ISAS), without naming where
// the request came from: the caller adds the key or option.
Isa resolve(std::string_view request);

// A tool's --isa VALUE checked: "" when it resolves, else
// "--isa VALUE: why" (resolve's words).
std::string option_error(std::string_view request);

// The valid requests, for messages and --help: "auto|baseline|x86-64-v3|x86-64-v4".
const char* request_choices();

// One line for --version: "isa: x86-64-v3 (auto; built: baseline x86-64-v3; cpu: baseline x86-64-v3)".
std::string version_line();

}  // namespace marsim::isa
