// A lockstep process's view of the bus: raw messages (bytes on a channel)
// in and out, waiting with a deadline, and the counts of what it ignored.
// With a key (NodeOptions::key) every message published carries a MAC after
// its bytes, and a message received without a valid one is counted as
// unauthenticated and ignored (lockstep/auth.h, docs/lockstep.md); the
// handlers see the message's bytes without the MAC. On top, typed
// subscriptions that filter by run id and count (and survive) malformed
// messages, and typed publishing.
//
// Node is the interface, the transport its implementation's:
// UdpmNode (lockstep/udpm_node.h) is LCM, MemoryNode (lockstep/memory_bus.h)
// a bus inside one process for the unit tests.
#pragma once

#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "lockstep/auth.h"
#include "lockstep/channels.h"
#include "lockstep/counts.h"

namespace marsim::lockstep {

using Bytes = std::vector<unsigned char>;

struct NodeOptions {
  std::string name;        // who we are, for messages and errors
  std::int64_t run_id = 0;
  std::string url;         // UdpmNode: empty, LCM_DEFAULT_URL or LCM's default
  double drop_rate = 0.0;  // UdpmNode, test only: drop this fraction of received messages
  std::uint64_t seed = 1;  // of the drop-rate generator
  std::optional<Key> key;  // set: sign what is sent, accept only what is signed
};

double now_s();  // monotonic clock [s]

// Decodes an lcm-gen message from its bytes; false when they are not one.
// lcm-gen's decoders return < 0 for a short buffer or a wrong fingerprint,
// but throw (std::length_error, std::bad_alloc) for a negative string
// length or array count behind a valid fingerprint; counts_fit checks the
// counts first.
template <class Msg>
bool decode_message(const unsigned char* data, std::size_t size, Msg* m) {
  try {
    return counts_fit(static_cast<const Msg*>(nullptr), data, size) &&
           m->decode(data, 0, static_cast<int>(size)) >= 0;
  } catch (const std::exception&) {
    return false;
  }
}

template <class Msg>
Bytes encode_message(const Msg& m) {
  Bytes b(static_cast<std::size_t>(m.getEncodedSize()));
  if (m.encode(b.data(), 0, static_cast<int>(b.size())) != static_cast<int>(b.size()))
    throw std::runtime_error("cannot encode a message");
  return b;
}

class Node {
 public:
  // A message's bytes (with a key: authenticated, the MAC taken off).
  using RawHandler = std::function<void(const lcm::ReceiveBuffer&)>;

  explicit Node(const NodeOptions& opt) : opt_(opt) {}
  virtual ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  const NodeOptions& options() const { return opt_; }

  // handler(bytes) for every message on `channel` (with a key: every
  // authenticated one).
  void subscribe_raw(const std::string& channel, RawHandler handler);
  // Sends `size` bytes on `channel` (with a key: signed).
  void publish_raw(const std::string& channel, const unsigned char* data, std::size_t size);

  // Handles messages until `until_s` (now_s() clock) or until stop() says
  // so after a message; returns whether stop() became true.
  virtual bool wait_until(double until_s, const std::function<bool()>& stop) = 0;

  // handler(msg, raw bytes) for every well-formed message of this run.
  template <class Msg>
  void subscribe(const std::string& channel,
                 std::function<void(const Msg&, const lcm::ReceiveBuffer&)> handler,
                 bool filter_run_id = true) {
    subscribe_raw(channel, [this, handler, filter_run_id](const lcm::ReceiveBuffer& rb) {
      Msg m;
      if (!decode_message(static_cast<const unsigned char*>(rb.data), rb.data_size, &m)) {
        ++malformed_;
        return;
      }
      if constexpr (has_run_id<Msg>::value) {
        if (filter_run_id && m.run_id != opt_.run_id) {
          ++foreign_;
          return;
        }
      }
      handler(m, rb);
    });
  }

  template <class Msg>
  void publish(const std::string& channel, const Msg& m) {
    const Bytes b = encode_message(m);
    publish_raw(channel, b.data(), b.size());
  }

  // With a key: the MAC of `payload` on `channel` (what publish appends);
  // without: empty. The logger writes messages as they were sent.
  Bytes mac_of(const std::string& channel, const Bytes& payload) const;

  // What a process's own filters ignore (a frame far outside the window, a
  // summary before the final tick, another run's answer) is counted here,
  // to be reported.
  void count_out_of_window() { ++out_of_window_; }
  void count_malformed() { ++malformed_; }
  void count_foreign() { ++foreign_; }

  long malformed() const { return malformed_; }
  long dropped() const { return dropped_; }
  long foreign() const { return foreign_; }
  long unauthenticated() const { return unauthenticated_; }
  long out_of_window() const { return out_of_window_; }
  // Anything ignored at all.
  bool ignored_any() const {
    return malformed_ + dropped_ + foreign_ + unauthenticated_ + out_of_window_ > 0;
  }
  // "malformed 0, unauthenticated 0, foreign 0, out of window 0, dropped 0".
  std::string ignored_report() const;

 protected:
  // One subscription: what the transport hands each message on `channel`.
  struct Subscription {
    Node* node;
    std::string channel;
    RawHandler handler;
  };
  // The transport: deliver every message on sub->channel to receive(); send bytes.
  virtual void listen(Subscription* sub) = 0;
  virtual void transmit(const std::string& channel, const unsigned char* data, std::size_t size) = 0;
  // A message as it arrived: verified (with a key), then handled.
  void receive(Subscription& sub, const lcm::ReceiveBuffer& rb);
  void count_dropped() { ++dropped_; }

 private:
  template <class T, class = void>
  struct has_run_id : std::false_type {};
  template <class T>
  struct has_run_id<T, std::void_t<decltype(std::declval<T>().run_id)>> : std::true_type {};

  NodeOptions opt_;
  std::vector<std::unique_ptr<Subscription>> subs_;
  long malformed_ = 0, dropped_ = 0, foreign_ = 0, unauthenticated_ = 0, out_of_window_ = 0;
};

// FNV-1a of a file's bytes (the atmosphere table's checksum).
std::int64_t file_checksum(const std::string& path);

}  // namespace marsim::lockstep
