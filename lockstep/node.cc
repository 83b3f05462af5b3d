#include "lockstep/node.h"

#include <poll.h>

#include <algorithm>
#include <chrono>
#include <fstream>

namespace marsim::lockstep {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

Node::Node(const NodeOptions& opt) : opt_(opt), rng_(opt.seed) {
  lcm_ = std::make_unique<lcm::LCM>(opt.url);
  if (!lcm_->good())
    throw std::runtime_error(opt.name + ": cannot open LCM" +
                             (opt.url.empty() ? std::string() : " at " + opt.url) +
                             " (is there a multicast route? see scripts/run.sh)");
}

Node::~Node() = default;

void Node::on_raw(const lcm::ReceiveBuffer* rb, const std::string& channel, Sub* sub) {
  Node* n = sub->node;
  if (n->opt_.drop_rate > 0) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    if (u(n->rng_) < n->opt_.drop_rate) {
      ++n->dropped_;
      return;
    }
  }
  if (!n->opt_.key) {
    sub->dispatch(*rb);
    return;
  }
  // Verified before anything decodes it; the handler sees the message
  // bytes only.
  const auto* bytes = static_cast<const unsigned char*>(rb->data);
  if (rb->data_size < kMacBytes ||
      !verify_mac(*n->opt_.key, channel, bytes, rb->data_size - kMacBytes, bytes + rb->data_size - kMacBytes)) {
    ++n->unauthenticated_;
    return;
  }
  lcm::ReceiveBuffer payload = *rb;
  payload.data_size = rb->data_size - static_cast<uint32_t>(kMacBytes);
  sub->dispatch(payload);
}

void Node::append_mac(const std::string& channel, std::vector<unsigned char>& b, std::size_t payload) const {
  const Mac tag = message_mac(*opt_.key, channel, b.data(), payload);
  std::copy(tag.begin(), tag.end(), b.begin() + static_cast<std::ptrdiff_t>(payload));
}

std::vector<unsigned char> Node::mac_of(const std::string& channel, const std::vector<unsigned char>& payload) const {
  if (!opt_.key) return {};
  const Mac tag = message_mac(*opt_.key, channel, payload.data(), payload.size());
  return std::vector<unsigned char>(tag.begin(), tag.end());
}

std::string Node::ignored_report() const {
  return "malformed " + std::to_string(malformed_) + ", unauthenticated " + std::to_string(unauthenticated_) +
         ", foreign " + std::to_string(foreign_) + ", out of window " + std::to_string(out_of_window_) +
         ", dropped " + std::to_string(dropped_);
}

bool Node::wait_until(double until_s, const std::function<bool()>& stop) {
  if (stop()) return true;
  const int fd = lcm_->getFileno();
  while (true) {
    const double left = until_s - now_s();
    if (left <= 0) return stop();
    pollfd p{fd, POLLIN, 0};
    const int ms = static_cast<int>(left * 1000.0) + 1;
    const int r = ::poll(&p, 1, ms);
    if (r > 0) {
      lcm_->handle();
      if (stop()) return true;
    }
  }
}

std::int64_t file_checksum(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::uint64_t h = 1469598103934665603ull;
  char c;
  while (in.get(c)) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return static_cast<std::int64_t>(h);
}

}  // namespace marsim::lockstep
