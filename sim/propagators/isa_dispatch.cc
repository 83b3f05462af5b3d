#include <utility>

#include "sim/isa/isa.h"
#include "sim/propagators/isa_entry.h"

// The entries of the copies this build has (cmake/MarsimIsa.cmake defines
// MARSIM_HAVE_ISA_TAG for each).
extern "C" {
#ifdef MARSIM_HAVE_ISA_x86_64_v3
const marsim::IsaEntry* marsim_isa_entry_x86_64_v3();
#endif
#ifdef MARSIM_HAVE_ISA_x86_64_v4
const marsim::IsaEntry* marsim_isa_entry_x86_64_v4();
#endif
}

namespace marsim {

const IsaEntry* isa_entry(isa::Isa isa) {
  using Entry = const IsaEntry* (*)();
  static const std::pair<isa::Isa, Entry> copies[] = {
      {isa::Isa::kBaseline, nullptr},  // the library itself, no copy
#ifdef MARSIM_HAVE_ISA_x86_64_v3
      {isa::Isa::kX86_64_V3, &marsim_isa_entry_x86_64_v3},
#endif
#ifdef MARSIM_HAVE_ISA_x86_64_v4
      {isa::Isa::kX86_64_V4, &marsim_isa_entry_x86_64_v4},
#endif
  };
  for (const auto& [which, entry] : copies)
    if (which == isa && entry != nullptr) return entry();
  return nullptr;
}

long isa_copies_num_compiled() {
  long n = 0;
  for (isa::Isa i : isa::kAllIsas)
    if (const IsaEntry* e = isa_entry(i)) n += e->num_compiled();
  return n;
}

long isa_copies_num_fallbacks() {
  long n = 0;
  for (isa::Isa i : isa::kAllIsas)
    if (const IsaEntry* e = isa_entry(i)) n += e->num_fallbacks();
  return n;
}

}  // namespace marsim
