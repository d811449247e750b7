#include "sarnwalk/sim/mujoco_messages.h"

#include <atomic>
#include <mutex>

#include <mujoco/mujoco.h>

namespace sarnwalk::sim {
namespace {

thread_local MessageSink* current_sink = nullptr;
std::atomic<int> unattributed_warnings{0};

void OnWarning(const char* message) {
  if (current_sink != nullptr) {
    ++current_sink->warnings;
    current_sink->last_warning = message;
  } else {
    unattributed_warnings.fetch_add(1, std::memory_order_relaxed);
  }
}

[[noreturn]] void OnError(const char* message) { throw MujocoError(message); }

}  // namespace

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_warning = OnWarning;
    mju_user_error = OnError;
  });
}

ScopedMessageSink::ScopedMessageSink(MessageSink* sink) : previous_(current_sink) {
  InstallMujocoHandlers();
  current_sink = sink;
}

ScopedMessageSink::~ScopedMessageSink() { current_sink = previous_; }

int UnattributedWarningCount() { return unattributed_warnings.load(std::memory_order_relaxed); }

}  // namespace sarnwalk::sim
