#include "lockstep/counts.h"

#include <cstdint>
#include <vector>

namespace marsim::lockstep {
namespace {

template <class Msg>
std::size_t encoded_size(const Msg& m) {
  return static_cast<std::size_t>(m.getEncodedSize());
}

// LCM's integers are big-endian.
std::int64_t int32_at(const unsigned char* p) {
  const std::uint32_t u = (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
  return static_cast<std::int32_t>(u);
}

// LCM encodes a string as its int32 length (with the NUL), its bytes, a NUL.
constexpr std::size_t kEmptyStringBytes = 4 + 1;

// The layouts, from the types' own encodings: with every array empty the
// count fields are the last bytes before the arrays' places.
struct TaylorLayout {
  std::size_t empty;     // bytes with n_coefficients = 0 and kind ""
  std::size_t count_at;  // n_coefficients: before the coefficients and the kind, the last field
  TaylorLayout() : empty(encoded_size(taylor_step_t{})), count_at(empty - kEmptyStringBytes - 4) {}
};

struct AtmosphereLayout {
  std::size_t empty;        // bytes with n_sections = n_coefficients = 0
  std::size_t per_section;  // bytes one section adds
  AtmosphereLayout() {
    atmosphere_model_t m{};
    empty = encoded_size(m);
    m.n_sections = 1;
    m.h_lo_m = m.h_hi_m = m.t_mid_m = m.t_half_m = m.ln_rho_mid_m = m.ln_rho_half_m = {0.0};
    m.t_degree = m.ln_rho_degree = {0};
    per_section = encoded_size(m) - empty;
  }
};

}  // namespace

bool counts_fit(const taylor_step_t*, const unsigned char* data, std::size_t size) {
  static const TaylorLayout layout;
  if (size < layout.empty) return false;
  const std::int64_t n = int32_at(data + layout.count_at);
  if (n < 0 || static_cast<std::size_t>(n) > (size - layout.empty) / sizeof(double)) return false;
  // The kind after the coefficients: its length (with the NUL) within the bytes.
  const std::size_t kind_at = layout.count_at + 4 + static_cast<std::size_t>(n) * sizeof(double);
  const std::int64_t length = int32_at(data + kind_at);
  return length >= 1 && static_cast<std::size_t>(length) <= size - kind_at - 4;
}

bool counts_fit(const atmosphere_model_t*, const unsigned char* data, std::size_t size) {
  static const AtmosphereLayout layout;
  if (size < layout.empty) return false;
  const std::int64_t sections = int32_at(data + layout.empty - 8);
  if (sections < 0 || static_cast<std::size_t>(sections) > (size - layout.empty) / layout.per_section) return false;
  const std::size_t arrays = static_cast<std::size_t>(sections) * layout.per_section;
  const std::int64_t n = int32_at(data + layout.empty - 4 + arrays);
  return n >= 0 && static_cast<std::size_t>(n) <= (size - layout.empty - arrays) / sizeof(double);
}

}  // namespace marsim::lockstep
