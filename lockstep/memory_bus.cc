#include "lockstep/memory_bus.h"

#include <algorithm>
#include <chrono>

namespace marsim::lockstep {

void MemoryBus::set_fault(Fault fault) {
  std::lock_guard<std::mutex> lock(mutex_);
  fault_ = std::move(fault);
}

void MemoryBus::inject(const std::string& channel, const Bytes& bytes) { post({"", channel, bytes}); }

long MemoryBus::published(const std::string& channel) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = published_.find(channel);
  return it == published_.end() ? 0 : it->second;
}

void MemoryBus::attach(MemoryNode* node) {
  std::lock_guard<std::mutex> lock(mutex_);
  nodes_.push_back(node);
}

void MemoryBus::detach(MemoryNode* node) {
  std::lock_guard<std::mutex> lock(mutex_);
  nodes_.erase(std::remove(nodes_.begin(), nodes_.end(), node), nodes_.end());
}

void MemoryBus::post(const Packet& p) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++published_[p.channel];
  for (MemoryNode* n : nodes_) {
    const Delivery d = fault_ ? fault_(p, n->options().name) : Delivery{};
    for (int i = 0; i < d.copies; ++i) n->enqueue(p, d.delay_s);
  }
}

MemoryNode::MemoryNode(MemoryBus& bus, const NodeOptions& opt) : Node(opt), bus_(bus) { bus_.attach(this); }

MemoryNode::~MemoryNode() { bus_.detach(this); }

void MemoryNode::listen(Subscription* sub) {
  std::lock_guard<std::mutex> lock(mutex_);
  channels_.emplace(sub->channel, sub);
}

void MemoryNode::transmit(const std::string& channel, const unsigned char* data, std::size_t size) {
  bus_.post({options().name, channel, Bytes(data, data + size)});
}

void MemoryNode::enqueue(const MemoryBus::Packet& p, double delay_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto range = channels_.equal_range(p.channel);
  if (range.first == range.second) return;  // nobody listens: gone, as on udpm
  const double due = now_s() + delay_s;
  for (auto it = range.first; it != range.second; ++it) queue_.push_back({due, seq_++, it->second, p.bytes});
  arrived_.notify_all();
}

bool MemoryNode::take_due(Queued* out) {
  auto first = std::min_element(queue_.begin(), queue_.end(), [](const Queued& a, const Queued& b) {
    return a.due_s < b.due_s || (a.due_s == b.due_s && a.seq < b.seq);
  });
  if (first == queue_.end() || first->due_s > now_s()) return false;
  *out = std::move(*first);
  queue_.erase(first);
  return true;
}

bool MemoryNode::wait_until(double until_s, const std::function<bool()>& stop) {
  if (stop()) return true;
  while (true) {
    Queued q;
    bool got = false;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      got = take_due(&q);
      if (!got) {
        double next = until_s;
        for (const Queued& e : queue_) next = std::min(next, e.due_s);
        const double left = next - now_s();
        if (now_s() >= until_s) return stop();
        arrived_.wait_for(lock, std::chrono::duration<double>(std::max(left, 0.0)));
        continue;
      }
    }
    lcm::ReceiveBuffer rb{};
    rb.data = q.bytes.data();
    rb.data_size = static_cast<uint32_t>(q.bytes.size());
    receive(*q.sub, rb);
    if (stop()) return true;
  }
}

}  // namespace marsim::lockstep
