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
[[noreturn]] void WaitForInterrupt(sigset_t signals)
{
  int signal = 0;
  while (::sigwait(&signals, &signal) != 0)
  {
  }
  const int removed = AnimSegOutput::RemoveRegisteredTemporaries();
  const std::string message = std::string("animseg: interrupted by ") +
    (signal == SIGINT ? "SIGINT" : "SIGTERM") +
    (removed > 0 ? "; the unfinished output was removed\n" : "\n");
  const ssize_t ignored = ::write(STDERR_FILENO, message.data(), message.size());
  (void)ignored;
  ::_exit(128 + signal); // the interrupted work must not go on, nor static destructors run
}
} // namespace

void HandleInterrupts()
{
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  std::thread(WaitForInterrupt, signals).detach();
}
} // namespace animseg_cli
