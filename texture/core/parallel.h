#pragma once
// Parallel loops that ThreadSanitizer can check.
//
// TBB hands a loop's pieces to worker threads, and waits for them, with atomics inside libtbb.so; Debian
// builds libtbb (and Embree, which builds its BVH on TBB's workers) without -fsanitize=thread, so TSan
// sees none of that synchronisation and reports every read a worker makes of what the spawning thread
// wrote as a race. Suppressing those reports by a TBB frame would hide real races in our loop bodies
// too, since every body runs under such a frame.
//
// So the hand-off is declared instead: HandOff::release() before the work is given out, acquire() where
// a worker starts, and the same in the other direction when a worker finishes and the spawning thread
// resumes (TSan's __tsan_release / __tsan_acquire on a sync address, which join vector clocks exactly as
// the hidden atomics do). Without TSan they compile to nothing. parallel_for below wraps tbb::parallel_for
// with both edges; Embree's callbacks acquire the edge released before rtcCommitScene.
//
// One more thing TBB hands over unseen: the task object itself. Whichever thread split a range wrote the
// task's copy of the loop's closure and of its sub-range, and the thread that runs it reads them before
// any acquire of ours can have happened (the closure is where the hand-off's address is kept). TSan
// usually matches such a report to TBB's header frames and the suppressions drop it, but once the
// writer's stack has aged out of its history (`failed to restore the stack`) the report names only our
// reading frame, so it can get through on a loaded machine. Those two reads, and nothing else, are
// therefore made with TSan's read checks off (read_task_owned below), into locals the body then uses.
//
// What is then left for TSan to report is what it should: two workers touching the same data without
// synchronisation, and the spawning thread racing with a worker outside the loop's hand-off.
#include <tbb/parallel_for.h>

#if defined(__SANITIZE_THREAD__)
#define TT_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define TT_TSAN 1
#endif
#endif

#ifdef TT_TSAN
extern "C" void __tsan_acquire(void* addr);
extern "C" void __tsan_release(void* addr);
extern "C" void AnnotateIgnoreReadsBegin(const char* file, int line);
extern "C" void AnnotateIgnoreReadsEnd(const char* file, int line);
#endif

namespace tt {

// One synchronisation point (a happens-before edge from every release() to every later acquire()).
class HandOff {
 public:
#ifdef TT_TSAN
  void release() { __tsan_release(&tag_); }
  void acquire() { __tsan_acquire(&tag_); }
#else
  void release() {}
  void acquire() {}
#endif

 private:
  [[maybe_unused]] char tag_ = 0;
};

// A copy of a value that lives in a TBB task object, read with TSan's read checks off. The calls on
// either side are opaque to the compiler and the task object is reachable from libtbb, so the loads
// cannot move out of the window.
template <class T>
T read_task_owned(const T& value) {
#ifdef TT_TSAN
  AnnotateIgnoreReadsBegin(__FILE__, __LINE__);
  T copy = value;
  AnnotateIgnoreReadsEnd(__FILE__, __LINE__);
  return copy;
#else
  return value;
#endif
}

// tbb::parallel_for(range, body) with its hand-off in both directions visible to TSan.
template <class Range, class Body>
void parallel_for(const Range& range, const Body& body) {
  struct Loop {
    HandOff start, done;
    const Body* body;
  } loop{{}, {}, &body};
  Loop* const shared = &loop;
  loop.start.release();
  tbb::parallel_for(range, [shared](const Range& task_range) {
    Loop* const self = read_task_owned(shared);
    const Range sub = read_task_owned(task_range);
    self->start.acquire();
    (*self->body)(sub);
    self->done.release();
  });
  loop.done.acquire();
}

// The index form: body(i) for i in [begin, end).
template <class Index, class Body>
void parallel_for(Index begin, Index end, const Body& body) {
  tt::parallel_for(tbb::blocked_range<Index>(begin, end), [&](const tbb::blocked_range<Index>& r) {
    for (Index i = r.begin(); i != r.end(); ++i) body(i);
  });
}

}  // namespace tt
