#include "sim/ensemble/fiber.h"

#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <stdexcept>
#include <utility>

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/common_interface_defs.h>
#define MARSIM_FIBER_ASAN 1
#endif

#if !defined(__x86_64__)
#error "sim/ensemble/fiber.cc: the context switch is written for x86-64 only"
#endif

// marsim_fiber_switch(save, to): pushes the callee-saved registers and the
// MXCSR and x87 control words, stores the stack pointer in *save, takes
// `to` as the stack pointer and pops the same from it. A new stack is laid
// out so that its first switch returns into marsim_fiber_start, which calls
// r13(r12) on a 16-byte aligned stack (the System V ABI's call).
extern "C" void marsim_fiber_switch(void** save, void* to);
extern "C" void marsim_fiber_start();
asm(R"(
  .text
  .p2align 4
  .globl marsim_fiber_switch
  .hidden marsim_fiber_switch
  .type marsim_fiber_switch, @function
marsim_fiber_switch:
  pushq %rbp
  pushq %rbx
  pushq %r12
  pushq %r13
  pushq %r14
  pushq %r15
  subq $8, %rsp
  stmxcsr (%rsp)
  fnstcw 4(%rsp)
  movq %rsp, (%rdi)
  movq %rsi, %rsp
  ldmxcsr (%rsp)
  fldcw 4(%rsp)
  addq $8, %rsp
  popq %r15
  popq %r14
  popq %r13
  popq %r12
  popq %rbx
  popq %rbp
  ret
  .size marsim_fiber_switch, .-marsim_fiber_switch
  .p2align 4
  .globl marsim_fiber_start
  .hidden marsim_fiber_start
  .type marsim_fiber_start, @function
marsim_fiber_start:
  movq %r12, %rdi
  callq *%r13
  ud2
  .size marsim_fiber_start, .-marsim_fiber_start
)");

namespace marsim::ensemble {

Fiber::Fiber(std::size_t stack_bytes) : stack_bytes_(stack_bytes) {
  const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  stack_bytes_ = (stack_bytes_ + page - 1) / page * page;
  // One guard page below the stack: an overflow faults instead of writing
  // into the heap.
  void* p = mmap(nullptr, stack_bytes_ + page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_STACK, -1, 0);
  if (p == MAP_FAILED) throw std::runtime_error("ensemble: no memory for a lane's stack");
  mprotect(p, page, PROT_NONE);
  stack_ = static_cast<char*>(p) + page;
  // The new stack, from its 16-byte aligned top: the return address
  // (marsim_fiber_start) 24 bytes below it, under it what the switch pops.
  auto top = (reinterpret_cast<std::uintptr_t>(stack_) + stack_bytes_) & ~std::uintptr_t(15);
  auto* slot = reinterpret_cast<std::uint64_t*>(top - 24 - 56);
  std::uint32_t mxcsr;
  std::uint16_t fcw;
  asm volatile("stmxcsr %0" : "=m"(mxcsr));
  asm volatile("fnstcw %0" : "=m"(fcw));
  slot[0] = mxcsr | (std::uint64_t(fcw) << 32);
  slot[1] = slot[2] = 0;                                         // r15, r14
  slot[3] = reinterpret_cast<std::uint64_t>(&Fiber::main);       // r13: what to call
  slot[4] = reinterpret_cast<std::uint64_t>(this);               // r12: its argument
  slot[5] = slot[6] = 0;                                         // rbx, rbp
  slot[7] = reinterpret_cast<std::uint64_t>(&marsim_fiber_start);  // the return address
  sp_ = slot;
}

Fiber::~Fiber() {
  const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  munmap(static_cast<char*>(stack_) - page, stack_bytes_ + page);
}

void Fiber::start(std::function<void()> job) {
  if (job_) throw std::logic_error("ensemble: a lane given a job while it has one");
  job_ = std::move(job);
}

std::exception_ptr Fiber::take_error() { return std::exchange(error_, nullptr); }

void Fiber::resume() {
#ifdef MARSIM_FIBER_ASAN
  __sanitizer_start_switch_fiber(&asan_fake_, stack_, stack_bytes_);
#endif
  marsim_fiber_switch(&caller_sp_, sp_);
#ifdef MARSIM_FIBER_ASAN
  __sanitizer_finish_switch_fiber(asan_fake_, nullptr, nullptr);
#endif
}

void Fiber::switch_out() {
#ifdef MARSIM_FIBER_ASAN
  void* fake = nullptr;
  __sanitizer_start_switch_fiber(&fake, caller_bottom_, caller_size_);
  marsim_fiber_switch(&sp_, caller_sp_);
  __sanitizer_finish_switch_fiber(fake, &caller_bottom_, &caller_size_);
#else
  marsim_fiber_switch(&sp_, caller_sp_);
#endif
}

void Fiber::suspend() { switch_out(); }

void Fiber::main(Fiber* f) {
#ifdef MARSIM_FIBER_ASAN
  __sanitizer_finish_switch_fiber(nullptr, &f->caller_bottom_, &f->caller_size_);
#endif
  for (;;) {
    try {
      f->job_();
    } catch (...) {
      f->error_ = std::current_exception();
    }
    f->job_ = nullptr;
    f->switch_out();  // idle until the next job's resume()
  }
}

}  // namespace marsim::ensemble
