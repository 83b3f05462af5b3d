// A stackful coroutine for the ensemble's lanes: a job runs on its own
// stack and suspends itself (suspend()) back to whoever resumed it. One
// thread; no scheduling of its own. x86-64 only (a hand-written switch of
// the callee-saved registers, the SSE and x87 control words and the stack
// pointer: no system call, unlike ucontext's swapcontext).
#pragma once

#include <cstddef>
#include <exception>
#include <functional>

namespace marsim::ensemble {

class Fiber {
 public:
  explicit Fiber(std::size_t stack_bytes = std::size_t(1) << 20);
  ~Fiber();
  Fiber(const Fiber&) = delete;
  Fiber& operator=(const Fiber&) = delete;

  // Gives an idle fiber its next job (it starts at the next resume()).
  void start(std::function<void()> job);
  // Runs the job until it suspends or ends. Only from outside the fiber.
  void resume();
  // From inside the job: back to resume()'s caller.
  void suspend();
  bool idle() const { return !job_; }
  // What the last job threw (rethrow it or not), then cleared.
  std::exception_ptr take_error();

 private:
  static void main(Fiber* f);
  void switch_out();
  void* stack_ = nullptr;
  std::size_t stack_bytes_;
  void* sp_ = nullptr;         // the fiber's saved stack pointer while it is suspended
  void* caller_sp_ = nullptr;  // resume()'s caller's while the fiber runs
  std::function<void()> job_;
  std::exception_ptr error_;
  void* asan_fake_ = nullptr;  // AddressSanitizer's fake stack of the side switched from
  const void* caller_bottom_ = nullptr;
  std::size_t caller_size_ = 0;
};

}  // namespace marsim::ensemble
