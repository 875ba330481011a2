// A team of threads for the raster stage: the calling thread and helpers that wait
// between jobs, each running one part of a job (docs/design.md, Threads).
#pragma once

namespace easel {

constexpr int kMaxThreads = 8;

// How many threads a frame may be drawn on: 1 in the plain-memory WebAssembly build,
// which has no threads; in the shared-memory one the machine's cores, at most
// kMaxThreads, which is the pool of workers the module starts with plus the render
// thread (Makefile, PTHREAD_POOL_SIZE), so that no part ever waits for a worker to
// load; natively kMaxThreads.
int available_threads();

class ThreadTeam {
 public:
  ThreadTeam() = default;
  ThreadTeam(const ThreadTeam&) = delete;
  ThreadTeam& operator=(const ThreadTeam&) = delete;
  ~ThreadTeam();

  // Runs part(i) for every i in [0, parts) at once, part 0 on the calling thread,
  // and returns when all are done; parts is at most available_threads(). Helpers
  // are started the first time a job needs them and kept, so a steady frame
  // allocates nothing.
  template <class Part>
  void run(int parts, Part& part) {
    run(
        parts, [](void* p, int i) { (*static_cast<Part*>(p))(i); }, &part);
  }

 private:
  using Job = void (*)(void*, int);
  struct Shared;
  void run(int parts, Job job, void* context);
  static void help(Shared& s, int index);
  Shared* shared_ = nullptr;
};

// The team the raster stage draws with: there is one pipeline, and one frame at a time.
ThreadTeam& frame_team();

}  // namespace easel
