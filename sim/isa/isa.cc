#include "sim/isa/isa.h"

#include <algorithm>
#include <stdexcept>

namespace marsim::isa {

const char* name(Isa isa) {
  switch (isa) {
    case Isa::kBaseline: return "baseline";
    case Isa::kX86_64_V3: return "x86-64-v3";
    case Isa::kX86_64_V4: return "x86-64-v4";
  }
  return "?";
}

std::optional<Isa> parse(std::string_view text) {
  for (Isa i : kAllIsas)
    if (text == name(i)) return i;
  return std::nullopt;
}

const char* request_choices() { return "auto|baseline|x86-64-v3|x86-64-v4"; }

namespace {

struct Feature {
  const char* name;
  bool present;
};

// The features each level adds (the x86-64 psABI's level table; the
// baseline's SSE2 every x86-64 CPU has). __builtin_cpu_supports reads the
// CPUID bits once (libgcc's __cpu_indicator_init) and checks the OS saves
// the AVX state (XGETBV).
std::vector<Feature> features_of(Isa isa) {
  std::vector<Feature> f;
#if defined(__x86_64__) && defined(__GNUC__)
  __builtin_cpu_init();
  if (isa == Isa::kX86_64_V3 || isa == Isa::kX86_64_V4) {
    f.push_back({"avx", __builtin_cpu_supports("avx") != 0});
    f.push_back({"avx2", __builtin_cpu_supports("avx2") != 0});
    f.push_back({"fma", __builtin_cpu_supports("fma") != 0});
    f.push_back({"bmi", __builtin_cpu_supports("bmi") != 0});
    f.push_back({"bmi2", __builtin_cpu_supports("bmi2") != 0});
    f.push_back({"f16c", __builtin_cpu_supports("f16c") != 0});
    f.push_back({"movbe", __builtin_cpu_supports("movbe") != 0});
    f.push_back({"lzcnt", __builtin_cpu_supports("abm") != 0});
  }
  if (isa == Isa::kX86_64_V4) {
    f.push_back({"avx512f", __builtin_cpu_supports("avx512f") != 0});
    f.push_back({"avx512bw", __builtin_cpu_supports("avx512bw") != 0});
    f.push_back({"avx512cd", __builtin_cpu_supports("avx512cd") != 0});
    f.push_back({"avx512dq", __builtin_cpu_supports("avx512dq") != 0});
    f.push_back({"avx512vl", __builtin_cpu_supports("avx512vl") != 0});
  }
#else
  if (isa != Isa::kBaseline) f.push_back({"x86-64", false});
#endif
  return f;
}

}  // namespace

std::string missing_features(Isa isa) {
  std::string out;
  for (const Feature& f : features_of(isa))
    if (!f.present) out += (out.empty() ? "" : " ") + std::string(f.name);
  return out;
}

bool cpu_supports(Isa isa) { return missing_features(isa).empty(); }

std::vector<Isa> built() {
  std::vector<Isa> out;
  const std::string_view list = MARSIM_ISAS_BUILT;  // CMake MARSIM_ISAS, ','-separated
  for (Isa i : kAllIsas) {
    const std::string_view n = name(i);
    for (size_t pos = 0; pos <= list.size();) {
      const size_t end = std::min(list.find(',', pos), list.size());
      if (list.substr(pos, end - pos) == n) out.push_back(i);
      pos = end + 1;
    }
  }
  return out;
}

bool is_built(Isa isa) {
  for (Isa i : built())
    if (i == isa) return true;
  return false;
}

std::optional<Isa> best_available() {
  std::optional<Isa> best;
  for (Isa i : built())
    if (cpu_supports(i)) best = i;
  return best;
}

Isa resolve(std::string_view request) {
  if (request == "auto") {
    if (auto b = best_available()) return *b;
    throw std::invalid_argument("this CPU runs none of the instruction sets this build compiled (MARSIM_ISAS = " +
                                std::string(MARSIM_ISAS_BUILT) + ")");
  }
  const auto isa = parse(request);
  if (!isa)
    throw std::invalid_argument("'" + std::string(request) + "' is no instruction set: one of " + request_choices());
  if (!cpu_supports(*isa))
    throw std::invalid_argument(std::string(name(*isa)) + " needs CPU features this CPU lacks: " + missing_features(*isa));
  if (!is_built(*isa))
    throw std::invalid_argument(std::string(name(*isa)) + " was not compiled in this build (CMake MARSIM_ISAS = " +
                                std::string(MARSIM_ISAS_BUILT) + ")");
  return *isa;
}

std::string option_error(std::string_view request) {
  try {
    resolve(request);
  } catch (const std::invalid_argument& e) {
    return "--isa " + std::string(request) + ": " + e.what();
  }
  return "";
}

std::string version_line() {
  std::string b, c;
  for (Isa i : built()) {
    b += (b.empty() ? "" : " ") + std::string(name(i));
    if (cpu_supports(i)) c += (c.empty() ? "" : " ") + std::string(name(i));
  }
  const auto best = best_available();
  return std::string("isa: ") + (best ? name(*best) : "none") + " (auto; built: " + b + "; this cpu runs: " +
         (c.empty() ? "none" : c) + ")";
}

}  // namespace marsim::isa
