// marsim-inject: publishes malformed messages on marsim channels, for the
// test that they are counted and ignored: bytes with a wrong fingerprint,
// well-formed messages cut short, and messages with a valid fingerprint
// whose string length or array count is negative (lcm-gen's decoders throw
// on those).
//   marsim-inject SECONDS [--lcm-url URL]
#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "marsim/version.h"
#include "lockstep/node.h"
#include "marsim/abort_t.hpp"
#include "marsim/atmosphere_model_t.hpp"
#include "marsim/frame_ack_t.hpp"
#include "marsim/frame_tick_t.hpp"
#include "marsim/guidance_command_t.hpp"
#include "marsim/taylor_step_t.hpp"

namespace {

template <class Msg>
std::vector<unsigned char> encoded(const Msg& m) {
  std::vector<unsigned char> b(m.getEncodedSize());
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

// Overwrites the big-endian int32 at `offset` (after the 8-byte fingerprint).
void put_int32(std::vector<unsigned char>& b, size_t offset, std::int32_t v) {
  const auto u = static_cast<std::uint32_t>(v);
  for (int i = 0; i < 4; ++i) b[offset + i] = static_cast<unsigned char>(u >> (24 - 8 * i));
}

}  // namespace

int main(int argc, char** argv) {
  if (marsim::answer_version(argc, argv, "marsim-inject")) return 0;
  if (marsim::answer_help(argc, argv, "usage: marsim-inject SECONDS [--lcm-url URL]\n"
                                      "  publishes malformed messages on marsim's channels for SECONDS (default 3)\n"))
    return 0;
  const double seconds = argc > 1 ? std::atof(argv[1]) : 3.0;
  std::string url = argc > 3 && !std::strcmp(argv[2], "--lcm-url") ? argv[3] : "";
  lcm::LCM lcm(url);
  if (!lcm.good()) return 1;
  // A valid command, then its truncated and corrupted versions.
  marsim::guidance_command_t c{};
  c.run_id = 7;
  std::vector<unsigned char> ok(c.getEncodedSize());
  c.encode(ok.data(), 0, static_cast<int>(ok.size()));
  std::vector<unsigned char> wrong_fingerprint = ok;
  wrong_fingerprint[0] ^= 0xff;
  std::vector<unsigned char> noise(64);
  for (size_t i = 0; i < noise.size(); ++i) noise[i] = static_cast<unsigned char>(i * 37 + 11);
  // Valid fingerprints, hostile counts: an abort whose participant string
  // has length 0, a Taylor step with n_coefficients = -1, an atmosphere
  // with n_sections = -1 (offsets from the .lcm field order).
  marsim::abort_t a{};
  a.run_id = 7;
  std::vector<unsigned char> abort_empty_string = encoded(a);
  put_int32(abort_empty_string, 8 + 8, 0);
  marsim::taylor_step_t ts{};
  std::vector<unsigned char> taylor_negative = encoded(ts);
  put_int32(taylor_negative, 8 + 8 + 8 + 4 + 8 + 8 + 4 + 4, -1);
  marsim::atmosphere_model_t am{};
  std::vector<unsigned char> atmosphere_negative = encoded(am);
  put_int32(atmosphere_negative, 8 + 8 * 3 + 8 * 2 + 1 + 8 * 4, -1);
  const struct {
    const char* channel;
    const std::vector<unsigned char>* bytes;
  } hostile[] = {{marsim::lockstep::kAbort, &abort_empty_string},
                 {marsim::lockstep::kTaylor, &taylor_negative},
                 {marsim::lockstep::kAtmosphere, &atmosphere_negative}};
  const char* channels[] = {marsim::lockstep::kTick, marsim::lockstep::kAck, marsim::lockstep::kCommand,
                            marsim::lockstep::kAtmosphere, marsim::lockstep::kTaylor, marsim::lockstep::kEvent,
                            marsim::lockstep::kSummary, marsim::lockstep::kAbort};
  long sent = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    for (const char* ch : channels) {
      lcm.publish(ch, ok.data(), static_cast<unsigned>(ok.size() / 2));  // truncated
      lcm.publish(ch, wrong_fingerprint.data(), static_cast<unsigned>(wrong_fingerprint.size()));
      lcm.publish(ch, noise.data(), static_cast<unsigned>(noise.size()));
      sent += 3;
    }
    for (const auto& h : hostile) {
      lcm.publish(h.channel, h.bytes->data(), static_cast<unsigned>(h.bytes->size()));
      ++sent;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::printf("marsim-inject: %ld malformed messages sent\n", sent);
  return 0;
}
