// A lockstep participant's view of LCM: typed subscriptions that filter by
// run id, count (and survive) malformed messages (any that does not decode,
// whatever its bytes), and can drop a fraction
// of what arrives for fault-injection tests; waiting with a deadline.
// With a key (NodeOptions::key) every message published carries a MAC after
// its bytes, and a message received without a valid one is counted as
// unauthenticated and ignored (lockstep/auth.h, docs/lockstep.md).
#pragma once

#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "lockstep/auth.h"
#include "lockstep/counts.h"

namespace marsim::lockstep {

// Channel names of a run.
inline const char* const kTick = "MARSIM_TICK";
inline const char* const kAck = "MARSIM_ACK";
inline const char* const kCommand = "MARSIM_COMMAND";
inline const char* const kAtmosphere = "MARSIM_ATMOSPHERE";
inline const char* const kTaylor = "MARSIM_TAYLOR";
inline const char* const kEvent = "MARSIM_EVENT";
inline const char* const kSummary = "MARSIM_SUMMARY";
inline const char* const kAbort = "MARSIM_ABORT";
inline const char* const kAtmQuery = "MARSIM_ATM_QUERY";
inline const char* const kAtmReply = "MARSIM_ATM_REPLY";

struct NodeOptions {
  std::string name;        // who we are, for messages and errors
  std::int64_t run_id = 0;
  std::string url;         // empty: LCM_DEFAULT_URL or LCM's default
  double drop_rate = 0.0;  // test only: drop this fraction of received messages
  std::uint64_t seed = 1;
  std::optional<Key> key;  // set: sign what is sent, accept only what is signed
};

double now_s();  // monotonic clock [s]

class Node {
 public:
  explicit Node(const NodeOptions& opt);
  ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  const NodeOptions& options() const { return opt_; }
  lcm::LCM& lcm() { return *lcm_; }

  // handler(msg, raw bytes) for every well-formed message of this run (with
  // a key: authenticated; the bytes are the message's without the MAC).
  template <class Msg>
  void subscribe(const std::string& channel,
                 std::function<void(const Msg&, const lcm::ReceiveBuffer&)> handler,
                 bool filter_run_id = true) {
    auto sub = std::make_unique<Sub>();
    sub->node = this;
    sub->channel = channel;
    sub->dispatch = [this, handler, filter_run_id](const lcm::ReceiveBuffer& rb) {
      Msg m;
      // lcm-gen's decoders return < 0 for a short buffer or a wrong
      // fingerprint, but throw (std::length_error, std::bad_alloc) for a
      // negative string length or array count behind a valid fingerprint.
      bool ok = false;
      try {
        ok = counts_fit(static_cast<const Msg*>(nullptr), static_cast<const unsigned char*>(rb.data),
                        static_cast<std::size_t>(rb.data_size)) &&
             m.decode(rb.data, 0, rb.data_size) >= 0;
      } catch (const std::exception&) {
        ok = false;
      }
      if (!ok) {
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
    };
    lcm::Subscription* s = lcm_->subscribeFunction(channel, &Node::on_raw, sub.get());
    s->setQueueCapacity(10000);
    subs_.push_back(std::move(sub));
  }

  template <class Msg>
  void publish(const std::string& channel, const Msg& m) {
    if (!opt_.key) {  // as without authentication: the bytes of today
      if (lcm_->publish(channel, &m) != 0)
        throw std::runtime_error(opt_.name + ": LCM publish on " + channel + " failed");
      return;
    }
    const int n = m.getEncodedSize();
    std::vector<unsigned char> b(static_cast<std::size_t>(n) + kMacBytes);
    if (m.encode(b.data(), 0, n) != n) throw std::runtime_error(opt_.name + ": cannot encode for " + channel);
    append_mac(channel, b, static_cast<std::size_t>(n));
    if (lcm_->publish(channel, b.data(), static_cast<unsigned>(b.size())) != 0)
      throw std::runtime_error(opt_.name + ": LCM publish on " + channel + " failed");
  }

  // With a key: the MAC of `payload` on `channel` (what publish appends);
  // without: empty. The logger writes messages as they were sent.
  std::vector<unsigned char> mac_of(const std::string& channel, const std::vector<unsigned char>& payload) const;

  // A participant's own filters (a frame far outside the window, a summary
  // before the final tick) count what they ignore here, to be reported.
  void count_out_of_window() { ++out_of_window_; }
  void count_malformed() { ++malformed_; }

  // Handles messages until `until_s` (now_s() clock) or until stop() says
  // so after a message; returns whether stop() became true.
  bool wait_until(double until_s, const std::function<bool()>& stop);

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

 private:
  template <class T, class = void>
  struct has_run_id : std::false_type {};
  template <class T>
  struct has_run_id<T, std::void_t<decltype(std::declval<T>().run_id)>> : std::true_type {};

  struct Sub {
    Node* node;
    std::string channel;
    std::function<void(const lcm::ReceiveBuffer&)> dispatch;
  };
  static void on_raw(const lcm::ReceiveBuffer* rb, const std::string& channel, Sub* sub);
  void append_mac(const std::string& channel, std::vector<unsigned char>& b, std::size_t payload) const;

  NodeOptions opt_;
  std::unique_ptr<lcm::LCM> lcm_;
  std::vector<std::unique_ptr<Sub>> subs_;
  std::mt19937_64 rng_;
  long malformed_ = 0, dropped_ = 0, foreign_ = 0, unauthenticated_ = 0, out_of_window_ = 0;
};

// FNV-1a of a file's bytes (the atmosphere table's checksum).
std::int64_t file_checksum(const std::string& path);

}  // namespace marsim::lockstep
