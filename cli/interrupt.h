#pragma once
// Ctrl-C during a long command. The first SIGINT only raises a flag: the work in progress notices it at
// its next check (throw_if_interrupted), unwinds, and nothing is written under an output's final name.
// A second SIGINT exits at once (status 130) for when the first is not noticed quickly enough; even
// then the final name is untouched, since outputs are only ever renamed into place when complete.
namespace tt {

// Installs the handler (idempotent). Call before the work that should be interruptible.
void install_interrupt_handler();

// True once a SIGINT has arrived since install_interrupt_handler.
bool interrupt_requested();

// Throws Error("interrupted (SIGINT): <what> not written") when interrupt_requested().
void throw_if_interrupted(const char* what);

}  // namespace tt
