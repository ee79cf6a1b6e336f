#include "CliInterrupts.h"

#include "AnimSegTemporaryRegistry.h"

#include <csignal>
#include <string>
#include <thread>

#include <pthread.h>
#include <unistd.h>

namespace animseg_cli
{
namespace
{
sigset_t InterruptSignals()
{
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  return signals;
}

[[noreturn]] void WaitForInterrupt(sigset_t signals, std::string program)
{
  int signal = 0;
  while (::sigwait(&signals, &signal) != 0)
  {
  }
  const int removed = AnimSegOutput::RemoveRegisteredTemporaries();
  const std::string message = program + ": interrupted by " +
    (signal == SIGINT ? "SIGINT" : "SIGTERM") +
    (removed > 0 ? "; the unfinished output was removed\n" : "\n");
  const ssize_t ignored = ::write(STDERR_FILENO, message.data(), message.size());
  (void)ignored;
  ::_exit(128 + signal); // the interrupted work must not go on, nor static destructors run
}
} // namespace

void HandleInterrupts(const std::string& program)
{
  const sigset_t signals = InterruptSignals();
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  std::thread(WaitForInterrupt, signals, program).detach();
}

void UnblockInterrupts()
{
  const sigset_t signals = InterruptSignals();
  pthread_sigmask(SIG_UNBLOCK, &signals, nullptr);
}
} // namespace animseg_cli
