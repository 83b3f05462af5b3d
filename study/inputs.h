// What a sweep's result file was flown from (docs/sweeps.md, The result
// file): the marsim version, the instruction set, the command-line options
// that change the cases, and a hash (FNV-1a 64) of the bytes of every file
// the cases read: the sweep file, its scenario and the scenario's
// atmosphere tables. The file's first lines record them; --resume refuses
// a file whose record differs, naming the input that changed.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "study/sweep_file.h"

namespace marsim::study {

// FNV-1a, 64 bits: a checksum, not a defence against a forger.
std::uint64_t fnv1a64(std::string_view bytes);
std::string hex64(std::uint64_t h);  // 16 hex digits

// One input: its role ("marsim", "isa", "options", "sweep", "scenario",
// "atmosphere_table"), what identifies it (a hash, a version), and the
// file it is, if any (shown, not compared: a moved folder still matches).
struct Input {
  std::string role, value, path;
};

// The instruction set sp's cases fly in: the machine, the ISA the
// propagators run in (the scenario's [integrator] isa after [set] and
// --isa, auto resolved: sim/isa/isa.h) and whether the TSI kernels are the
// exact ones (MARSIM_TSI_EXACT). Rows flown in another are refused by --resume.
std::string build_isa(const SweepSpec& sp);
// The ISA alone, as isa::name gives it ("baseline", "x86-64-v3", ...).
std::string sweep_isa(const SweepSpec& sp);

// Every input of sp's cases. Throws ConfigError for a file it cannot read.
std::vector<Input> record_inputs(const SweepSpec& sp, const std::string& marsim_version);

// The record as the file's first lines, each starting with '#'.
std::vector<std::string> input_lines(const std::vector<Input>& inputs);

// Why a file's first '#' lines do not record `now` ("" when they do): the
// first input that differs, by role, with both values.
std::string changed_input(const std::vector<std::string>& file_lines, const std::vector<Input>& now);

}  // namespace marsim::study
