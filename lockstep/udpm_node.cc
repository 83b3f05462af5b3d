#include "lockstep/udpm_node.h"

#include <poll.h>

namespace marsim::lockstep {

UdpmNode::UdpmNode(const NodeOptions& opt) : Node(opt), rng_(opt.seed) {
  lcm_ = std::make_unique<lcm::LCM>(opt.url);
  if (!lcm_->good())
    throw std::runtime_error(opt.name + ": cannot open LCM" +
                             (opt.url.empty() ? std::string() : " at " + opt.url) +
                             " (is there a multicast route? see scripts/run.sh)");
}

UdpmNode::~UdpmNode() = default;

void UdpmNode::listen(Subscription* sub) {
  lcm::Subscription* s = lcm_->subscribeFunction(sub->channel, &UdpmNode::on_raw, sub);
  s->setQueueCapacity(10000);
}

void UdpmNode::on_raw(const lcm::ReceiveBuffer* rb, const std::string&, Subscription* sub) {
  auto* n = static_cast<UdpmNode*>(sub->node);
  if (n->options().drop_rate > 0) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    if (u(n->rng_) < n->options().drop_rate) {
      n->count_dropped();
      return;
    }
  }
  n->receive(*sub, *rb);
}

void UdpmNode::transmit(const std::string& channel, const unsigned char* data, std::size_t size) {
  if (lcm_->publish(channel, data, static_cast<unsigned>(size)) != 0)
    throw std::runtime_error(options().name + ": LCM publish on " + channel + " failed");
}

bool UdpmNode::wait_until(double until_s, const std::function<bool()>& stop) {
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

}  // namespace marsim::lockstep
