// A bus inside one process, for the unit tests of the protocol: every
// MemoryNode on a MemoryBus gets what any of them publishes on a channel it
// has subscribed to at that moment (its own messages too, as on udpm), on
// the thread that waits on it (wait_until), as LCM delivers. The test's
// hooks: a fault function decides for each message and receiver how many
// copies arrive (0: lost, 2: duplicated) and how late (a later message can
// overtake a delayed one: reordered); inject() puts any bytes on the bus,
// as a sender outside the run (a forger, noise) would.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "lockstep/node.h"

namespace marsim::lockstep {

class MemoryNode;

class MemoryBus {
 public:
  struct Packet {
    std::string from;  // the sender's name ("" for inject)
    std::string channel;
    Bytes bytes;       // as sent (with a key: the MAC included)
  };
  struct Delivery {
    int copies = 1;        // 0: lost
    double delay_s = 0.0;  // after this long
  };
  using Fault = std::function<Delivery(const Packet& p, const std::string& to)>;

  // Called for every message and receiver, one call at a time.
  void set_fault(Fault fault);
  // Bytes on `channel` from outside the run, to every subscriber.
  void inject(const std::string& channel, const Bytes& bytes);
  // How many messages were published on `channel` (injected ones too).
  long published(const std::string& channel) const;

 private:
  friend class MemoryNode;
  void attach(MemoryNode* node);
  void detach(MemoryNode* node);
  void post(const Packet& p);

  mutable std::mutex mutex_;
  std::vector<MemoryNode*> nodes_;
  Fault fault_;
  std::map<std::string, long> published_;
};

class MemoryNode : public Node {
 public:
  MemoryNode(MemoryBus& bus, const NodeOptions& opt);
  ~MemoryNode() override;

  bool wait_until(double until_s, const std::function<bool()>& stop) override;

 private:
  friend class MemoryBus;
  struct Queued {
    double due_s;
    std::uint64_t seq;
    Subscription* sub;
    Bytes bytes;
  };
  void listen(Subscription* sub) override;
  void transmit(const std::string& channel, const unsigned char* data, std::size_t size) override;
  // From the bus (any thread): queue for each subscription of p's channel.
  void enqueue(const MemoryBus::Packet& p, double delay_s);
  // Takes the next message due by now, if any.
  bool take_due(Queued* out);

  MemoryBus& bus_;
  std::mutex mutex_;
  std::condition_variable arrived_;
  std::multimap<std::string, Subscription*> channels_;
  std::vector<Queued> queue_;
  std::uint64_t seq_ = 0;
};

}  // namespace marsim::lockstep
