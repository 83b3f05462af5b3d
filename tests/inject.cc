// marsim-inject: publishes malformed messages on marsim channels, for the
// test that they are counted and ignored: bytes with a wrong fingerprint,
// and well-formed messages cut short.
//   marsim-inject SECONDS [--lcm-url URL]
#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "lockstep/node.h"
#include "marsim/frame_ack_t.hpp"
#include "marsim/frame_tick_t.hpp"
#include "marsim/guidance_command_t.hpp"

int main(int argc, char** argv) {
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
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::printf("marsim-inject: %ld malformed messages sent\n", sent);
  return 0;
}
