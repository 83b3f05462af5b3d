// The in-memory bus and the Node on it: delivery to subscribers only (a
// late subscriber misses what went before), the test hooks (lost,
// duplicated, delayed and so reordered, injected messages), and the
// node's filters as the udpm node has them: MAC, run id, malformed.
#include "lockstep/memory_bus.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "marsim/frame_ack_t.hpp"

namespace marsim::lockstep {
namespace {

NodeOptions named(const std::string& name, std::int64_t run_id = 1) {
  NodeOptions o;
  o.name = name;
  o.run_id = run_id;
  return o;
}

frame_ack_t ack(std::int64_t run_id, std::int64_t frame) {
  frame_ack_t a;
  a.run_id = run_id;
  a.frame = frame;
  a.participant = "p";
  a.status = 0;
  return a;
}

// Frames received on "C" by a typed subscription of `node`.
using Frames = std::shared_ptr<std::vector<std::int64_t>>;
Frames listen_frames(Node& node) {
  auto got = std::make_shared<std::vector<std::int64_t>>();
  node.subscribe<frame_ack_t>("C", [got](const frame_ack_t& a, const lcm::ReceiveBuffer&) { got->push_back(a.frame); });
  return got;
}

void drain(Node& node, double s = 0.03) { node.wait_until(now_s() + s, [] { return false; }); }

TEST(MemoryBus, DeliversToSubscribersOnlyAndToTheSenderToo) {
  MemoryBus bus;
  MemoryNode a(bus, named("a")), b(bus, named("b"));
  Frames at_a = listen_frames(a);
  a.publish("C", ack(1, 0));  // b is not subscribed yet: lost to it
  Frames at_b = listen_frames(b);
  a.publish("C", ack(1, 1));
  a.publish("OTHER", ack(1, 2));
  drain(a);
  drain(b);
  EXPECT_EQ(*at_a, (std::vector<std::int64_t>{0, 1}));
  EXPECT_EQ(*at_b, (std::vector<std::int64_t>{1}));
  EXPECT_EQ(bus.published("C"), 2);
}

TEST(MemoryBus, HooksLoseDuplicateAndDelayByReceiver) {
  MemoryBus bus;
  MemoryNode tx(bus, named("tx")), lost(bus, named("lost")), twice(bus, named("twice")), late(bus, named("late"));
  Frames at_lost = listen_frames(lost), at_twice = listen_frames(twice), at_late = listen_frames(late);
  bus.set_fault([](const MemoryBus::Packet& p, const std::string& to) {
    frame_ack_t a;
    a.decode(p.bytes.data(), 0, static_cast<int>(p.bytes.size()));
    if (to == "lost") return MemoryBus::Delivery{0, 0.0};
    if (to == "twice") return MemoryBus::Delivery{2, 0.0};
    if (to == "late" && a.frame == 0) return MemoryBus::Delivery{1, 0.02};  // overtaken by frame 1
    return MemoryBus::Delivery{};
  });
  tx.publish("C", ack(1, 0));
  tx.publish("C", ack(1, 1));
  drain(lost);
  drain(twice);
  drain(late);
  EXPECT_TRUE(at_lost->empty());
  EXPECT_EQ(lost.dropped(), 0);  // the bus lost it, not the node
  EXPECT_EQ(*at_twice, (std::vector<std::int64_t>{0, 0, 1, 1}));
  EXPECT_EQ(*at_late, (std::vector<std::int64_t>{1, 0}));
}

TEST(MemoryBus, NodesFilterOtherRunsAndCountMalformedBytes) {
  MemoryBus bus;
  MemoryNode rx(bus, named("rx", 7));
  Frames got = listen_frames(rx);
  bus.inject("C", encode_message(ack(7, 3)));
  bus.inject("C", encode_message(ack(8, 4)));  // another run
  bus.inject("C", Bytes{0, 1, 2});             // noise
  Bytes cut = encode_message(ack(7, 5));
  cut.resize(cut.size() - 3);                  // truncated
  bus.inject("C", cut);
  drain(rx);
  EXPECT_EQ(*got, (std::vector<std::int64_t>{3}));
  EXPECT_EQ(rx.foreign(), 1);
  EXPECT_EQ(rx.malformed(), 2);
  EXPECT_EQ(rx.ignored_report(), "malformed 2, unauthenticated 0, foreign 1, out of window 0, dropped 0");
}

TEST(MemoryBus, WithAKeyOnlySignedMessagesOfThisChannelPass) {
  MemoryBus bus;
  Key key{};
  key[0] = 9;
  NodeOptions signed_opts = named("tx");
  signed_opts.key = key;
  NodeOptions rx_opts = named("rx");
  rx_opts.key = key;
  MemoryNode tx(bus, signed_opts), rx(bus, rx_opts);
  Frames got = listen_frames(rx);
  std::vector<std::size_t> sizes;
  rx.subscribe_raw("C", [&](const lcm::ReceiveBuffer& rb) { sizes.push_back(rb.data_size); });
  tx.publish("C", ack(1, 1));
  bus.inject("C", encode_message(ack(1, 2)));  // unsigned
  // Signed for another channel: the tag covers the channel.
  Bytes moved = encode_message(ack(1, 3));
  const Bytes tag = tx.mac_of("D", moved);
  moved.insert(moved.end(), tag.begin(), tag.end());
  bus.inject("C", moved);
  drain(rx);
  EXPECT_EQ(*got, (std::vector<std::int64_t>{1}));
  EXPECT_EQ(rx.unauthenticated(), 4);  // two forgeries, for each subscription
  ASSERT_EQ(sizes.size(), 1u);
  EXPECT_EQ(sizes[0], encode_message(ack(1, 1)).size());  // the handler sees the message without its MAC
}

TEST(MemoryBus, WaitUntilReturnsWhenStopHoldsOrAtTheDeadline) {
  MemoryBus bus;
  MemoryNode a(bus, named("a"));
  Frames got = listen_frames(a);
  const double t0 = now_s();
  EXPECT_FALSE(a.wait_until(t0 + 0.02, [&] { return !got->empty(); }));
  EXPECT_GE(now_s() - t0, 0.02);
  std::thread sender([&bus] {
    MemoryNode b(bus, named("b"));
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    b.publish("C", ack(1, 9));
  });
  EXPECT_TRUE(a.wait_until(now_s() + 2.0, [&] { return !got->empty(); }));
  sender.join();
  EXPECT_EQ(*got, (std::vector<std::int64_t>{9}));
}

}  // namespace
}  // namespace marsim::lockstep
