#include "sim/isa/isa.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace marsim::isa {
namespace {

// The CPU's flags as the kernel reports them (/proc/cpuinfo), an
// independent reading of what __builtin_cpu_supports sees.
std::string cpuinfo_flags() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("flags", 0) == 0) return " " + line.substr(line.find(':') + 1) + " ";
  return "";
}

bool has_flag(const std::string& flags, const char* f) { return flags.find(" " + std::string(f) + " ") != std::string::npos; }

TEST(Isa, NamesRoundTrip) {
  for (Isa i : kAllIsas) EXPECT_EQ(parse(name(i)), i);
  EXPECT_FALSE(parse("x86-64-v5"));
  EXPECT_FALSE(parse("auto"));
  EXPECT_FALSE(parse(""));
}

TEST(Isa, DetectionAgreesWithProcCpuinfo) {
  const std::string flags = cpuinfo_flags();
  if (flags.empty()) GTEST_SKIP() << "no /proc/cpuinfo";
  EXPECT_TRUE(cpu_supports(Isa::kBaseline));
  const bool v3 = has_flag(flags, "avx2") && has_flag(flags, "fma") && has_flag(flags, "bmi2") &&
                  has_flag(flags, "bmi1") && has_flag(flags, "f16c") && has_flag(flags, "movbe") &&
                  has_flag(flags, "abm") && has_flag(flags, "avx");
  EXPECT_EQ(cpu_supports(Isa::kX86_64_V3), v3) << missing_features(Isa::kX86_64_V3);
  const bool v4 = v3 && has_flag(flags, "avx512f") && has_flag(flags, "avx512bw") && has_flag(flags, "avx512cd") &&
                  has_flag(flags, "avx512dq") && has_flag(flags, "avx512vl");
  EXPECT_EQ(cpu_supports(Isa::kX86_64_V4), v4) << missing_features(Isa::kX86_64_V4);
  if (!v4) {
    EXPECT_NE(missing_features(Isa::kX86_64_V4).find("avx512"), std::string::npos);
  }
}

TEST(Isa, AutoPicksTheBestBuiltTheCpuRuns) {
  const Isa a = resolve("auto");
  EXPECT_TRUE(is_built(a));
  EXPECT_TRUE(cpu_supports(a));
  for (Isa i : built()) {
    if (cpu_supports(i)) {
      EXPECT_LE(static_cast<int>(i), static_cast<int>(a));
    }
  }
  // On a CPU with x86-64-v3 (this project's machines) a build with it picks it.
  if (is_built(Isa::kX86_64_V3) && cpu_supports(Isa::kX86_64_V3) && !cpu_supports(Isa::kX86_64_V4)) {
    EXPECT_EQ(a, Isa::kX86_64_V3);
  }
}

std::string resolve_error(const char* request) {
  try {
    resolve(request);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Isa, BadRequestsSayWhy) {
  EXPECT_NE(resolve_error("avx2").find("one of auto|baseline|x86-64-v3|x86-64-v4"), std::string::npos);
  if (!cpu_supports(Isa::kX86_64_V4)) {
    EXPECT_NE(resolve_error("x86-64-v4").find("lacks: "), std::string::npos) << resolve_error("x86-64-v4");
  }
  for (Isa i : kAllIsas) {
    if (!cpu_supports(i)) continue;
    if (is_built(i)) {
      EXPECT_EQ(resolve(name(i)), i);
    } else {
      EXPECT_NE(resolve_error(name(i)).find("MARSIM_ISAS"), std::string::npos);
    }
  }
  EXPECT_EQ(option_error("auto"), "");
  EXPECT_EQ(option_error("sse9").rfind("--isa sse9: 'sse9' is no instruction set", 0), 0u) << option_error("sse9");
}

}  // namespace
}  // namespace marsim::isa
