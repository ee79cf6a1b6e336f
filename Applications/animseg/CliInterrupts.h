/**
 * Interrupted runs leave nothing behind: SIGINT and SIGTERM are blocked in every thread and
 * taken by one dedicated thread (sigwait, so that no work happens in a signal handler), which
 * removes the temporaries the writers registered (AnimSegTemporaryRegistry.h: staged folders and
 * files, an earlier output moved aside) and ends the process with 128 + the signal (130 for
 * SIGINT, 143 for SIGTERM) without running any further code of the interrupted work.
 */
#ifndef animseg_CliInterrupts_h
#define animseg_CliInterrupts_h

#include <string>

namespace animseg_cli
{
/// Blocks SIGINT and SIGTERM and starts the thread that waits for them; its message starts with
/// `program` ("animseg: interrupted by SIGINT"). Call first in main, before any other thread
/// starts: threads inherit the blocked signals.
void HandleInterrupts(const std::string& program = "animseg");

/// Unblocks SIGINT and SIGTERM in the calling thread: before it replaces this process with
/// another program (exec), which inherits the signal mask.
void UnblockInterrupts();
} // namespace animseg_cli

#endif
