#pragma once
// MuJoCo's process-wide message hooks, made per-simulation and thread-safe.
//
// mju_user_warning / mju_user_error are global function pointers in MuJoCo. They are installed
// once (InstallMujocoHandlers, idempotent, thread-safe) and never uninstalled, so MuJoCo never prints
// to stdout or writes MUJOCO_LOG.TXT. A warning is counted in the sink that the calling thread has
// made current with a ScopedMessageSink (thread_local), or in a process-wide atomic counter when none
// is current. An error throws MujocoError out of the MuJoCo call that raised it (libmujoco is built
// with unwind tables); callers turn it into UserError (loading) or SimStatus::kUnstable (stepping).
//
// Caveat: MuJoCo's XML compiler reports its own errors and warnings through the error buffer of
// mj_loadXML (model_loader.h), which may install handlers of its own while it compiles;
// LoadModelXml serializes compiles, and worlds are compiled before stepping threads start.
#include <stdexcept>
#include <string>

namespace sarnwalk::sim {

// a MuJoCo error (mju_error) raised inside a MuJoCo call.
class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// where warnings of the current thread go.
struct MessageSink {
  int warnings = 0;           // warnings received
  std::string last_warning;   // text of the most recent warning
};

// installs the hooks (first call only).
void InstallMujocoHandlers();

// makes `sink` current for this thread for its lifetime; restores the previous sink.
class ScopedMessageSink {
 public:
  explicit ScopedMessageSink(MessageSink* sink);
  ~ScopedMessageSink();
  ScopedMessageSink(const ScopedMessageSink&) = delete;
  ScopedMessageSink& operator=(const ScopedMessageSink&) = delete;

 private:
  MessageSink* previous_;
};

// warnings raised while no sink was current, process-wide.
int UnattributedWarningCount();

}  // namespace sarnwalk::sim
