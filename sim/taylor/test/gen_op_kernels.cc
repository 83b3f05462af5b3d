// The kernel generator for the tests of the table of operations: writes
// the tape of every operation's case (op_cases.h) as a compiled kernel, by
// the same emitter as the flight's (emit.h), fast and exact.
//
//   gen_op_kernels OUTDIR NUM_FILES [--exact]
#include <cstdio>
#include <string>

#include "sim/taylor/compiled/emit.h"
#include "sim/taylor/compiled/signature.h"
#include "sim/taylor/test/op_cases.h"

int main(int argc, char** argv) {
  using namespace marsim::taylor;
  if (argc < 3) {
    std::fprintf(stderr, "usage: gen_op_kernels OUTDIR NUM_FILES [--exact]\n");
    return 2;
  }
  const bool exact = argc > 3 && std::string(argv[3]) == "--exact";
  const auto tape = test::record_op_cases();
  compiled::write_kernels({{compiled::tape_signature(*tape), 0, "every operation's case", tape.get()}}, argv[1], std::stoi(argv[2]),
                          exact, exact ? "marsim::taylor::compiled::op_cases_exact" : "marsim::taylor::compiled::op_cases_fast",
                          "sim/taylor/test/gen_op_kernels.cc from op_cases.h");
  return 0;
}
