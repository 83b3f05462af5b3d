#include "lockstep/node.h"

#include <algorithm>
#include <chrono>
#include <fstream>

namespace marsim::lockstep {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

Node::~Node() = default;

void Node::subscribe_raw(const std::string& channel, RawHandler handler) {
  auto sub = std::make_unique<Subscription>(Subscription{this, channel, std::move(handler)});
  listen(sub.get());
  subs_.push_back(std::move(sub));
}

void Node::publish_raw(const std::string& channel, const unsigned char* data, std::size_t size) {
  if (!opt_.key) {  // as without authentication: the message's bytes only
    transmit(channel, data, size);
    return;
  }
  Bytes b(data, data + size);
  const Mac tag = message_mac(*opt_.key, channel, data, size);
  b.insert(b.end(), tag.begin(), tag.end());
  transmit(channel, b.data(), b.size());
}

void Node::receive(Subscription& sub, const lcm::ReceiveBuffer& rb) {
  if (!opt_.key) {
    sub.handler(rb);
    return;
  }
  // Verified before anything decodes it; the handler sees the message
  // bytes only.
  const auto* bytes = static_cast<const unsigned char*>(rb.data);
  if (rb.data_size < kMacBytes ||
      !verify_mac(*opt_.key, sub.channel, bytes, rb.data_size - kMacBytes, bytes + rb.data_size - kMacBytes)) {
    ++unauthenticated_;
    return;
  }
  lcm::ReceiveBuffer payload = rb;
  payload.data_size = rb.data_size - static_cast<uint32_t>(kMacBytes);
  sub.handler(payload);
}

Bytes Node::mac_of(const std::string& channel, const Bytes& payload) const {
  if (!opt_.key) return {};
  const Mac tag = message_mac(*opt_.key, channel, payload.data(), payload.size());
  return Bytes(tag.begin(), tag.end());
}

std::string Node::ignored_report() const {
  return "malformed " + std::to_string(malformed_) + ", unauthenticated " + std::to_string(unauthenticated_) +
         ", foreign " + std::to_string(foreign_) + ", out of window " + std::to_string(out_of_window_) +
         ", dropped " + std::to_string(dropped_);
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
