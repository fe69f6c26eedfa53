#pragma once
// How glibc malloc gets its memory from the kernel, for the processes that
// allocate and free a lot (learner, replay server, actor).
//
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

// BackMallocWithHugePages: re-executes the calling program, once, with
// glibc.malloc.hugetlb=1 added to GLIBC_TUNABLES, so that glibc asks the
// kernel for 2 MB transparent huge pages for the memory it takes (THP in
// "madvise" mode, as on this machine, only gives them to memory that asks).
//
// Why: the replay table grows by one ~4–60 KB frame buffer at a time, and
// each new 4 KB page costs a page fault, expensive in this VM: 272,000 in
// 6 s of ingest, with the server at 1.03 CPUs; with huge pages 672 faults
// and 0.74 CPUs (docs/replay.md). Call first thing in main(), before any
// thread or file exists. Returns at once when GLIBC_TUNABLES already sets
// glibc.malloc.hugetlb (the re-executed process, or a user's choice), or
// when exec fails, in which case the program runs on without huge pages.
void BackMallocWithHugePages(char** argv);

}  // namespace trackgym
