// A participant's answers by frame (guidance commands, atmosphere models):
// each frame is answered once and the same answer resent, so a resent tick
// never changes what the run sees. Bounded: only the newest `window` frames
// are kept; an answer for a frame older than every kept one is not stored.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>

namespace marsim::lockstep {

template <class Msg>
class AnswerCache {
 public:
  explicit AnswerCache(std::size_t window = 64) : window_(window) {}

  // The answer for `frame`: the stored one, or make() (then stored).
  Msg answer(std::int64_t frame, const std::function<Msg()>& make) {
    if (auto it = answers_.find(frame); it != answers_.end()) return it->second;
    Msg m = make();
    const bool older_than_all = answers_.size() >= window_ && frame < answers_.begin()->first;
    if (!older_than_all) {
      answers_.emplace(frame, m);
      while (answers_.size() > window_) answers_.erase(answers_.begin());
    }
    return m;
  }

  // The stored answer for `frame`, or null.
  const Msg* find(std::int64_t frame) const {
    auto it = answers_.find(frame);
    return it == answers_.end() ? nullptr : &it->second;
  }

  std::size_t size() const { return answers_.size(); }

 private:
  std::size_t window_;
  std::map<std::int64_t, Msg> answers_;
};

}  // namespace marsim::lockstep
