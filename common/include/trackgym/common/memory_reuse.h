#pragma once
// KeepFreedMemoryForReuse: makes glibc malloc serve large blocks from the
// heap and keep freed memory instead of returning it to the kernel.
//
// Why: the learner allocates and frees tens of MB of tensors per update, the
// replay server a frame buffer per stored frame. By default glibc maps each
// large block afresh (mmap) and unmaps it on free, so every update pays
// kernel page faults for memory it just released — measured at a quarter of
// the learner's time in a running cluster. Call once, early in main().
// Memory use then stays near the process's peak instead of shrinking.

namespace trackgym {

void KeepFreedMemoryForReuse();

}  // namespace trackgym
