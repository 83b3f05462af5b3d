#include "lockstep/abort.h"

#include <cstdio>

#include "marsim/abort_t.hpp"

namespace marsim::lockstep {

void publish_abort(Node& node, const std::string& reason, const std::string& what) {
  abort_t a;
  a.run_id = node.options().run_id;
  a.participant = node.options().name;
  a.reason = reason;
  for (int i = 0; i < kAbortRepeats; ++i) node.publish(kAbort, a);
  std::fprintf(stderr, "marsim-%s: %s: %s\n", node.options().name.c_str(), what.c_str(), reason.c_str());
}

}  // namespace marsim::lockstep
