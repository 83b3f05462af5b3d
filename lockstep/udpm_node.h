// The Node over LCM (liblcm's udpm or whatever NodeOptions::url names):
// what every marsim process runs on. Each subscription holds up to 10 000
// messages; NodeOptions::drop_rate drops that fraction of what arrives
// (the multi-process fault tests, --drop-rate).
#pragma once

#include <lcm/lcm-cpp.hpp>

#include <memory>
#include <random>

#include "lockstep/node.h"

namespace marsim::lockstep {

class UdpmNode : public Node {
 public:
  // Throws std::runtime_error when LCM cannot be opened.
  explicit UdpmNode(const NodeOptions& opt);
  ~UdpmNode() override;

  bool wait_until(double until_s, const std::function<bool()>& stop) override;

 private:
  void listen(Subscription* sub) override;
  void transmit(const std::string& channel, const unsigned char* data, std::size_t size) override;
  static void on_raw(const lcm::ReceiveBuffer* rb, const std::string& channel, Subscription* sub);

  std::unique_ptr<lcm::LCM> lcm_;
  std::mt19937_64 rng_;
};

}  // namespace marsim::lockstep
