#include "core/threads.h"

#include <algorithm>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

#ifdef __EMSCRIPTEN__
#include <emscripten/threading.h>
#endif

namespace easel {

int available_threads() {
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
  return 1;
#elif defined(__EMSCRIPTEN__)
  return std::clamp(emscripten_num_logical_cores(), 1, kMaxThreads);  // the pool's size, plus one
#else
  return kMaxThreads;  // natively a thread starts at once, whatever the cores
#endif
}

// What the helpers and the calling thread share: the job, and a generation number
// that tells a waiting helper a new one has begun.
struct ThreadTeam::Shared {
  std::mutex lock;
  std::condition_variable begun, finished;
  std::vector<std::thread> helpers;
  uint64_t generation = 0;
  Job job = nullptr;
  void* context = nullptr;
  int parts = 0;
  int running = 0;  // helpers still working on this generation's parts
  bool stopping = false;
};

// Helper `index` (1 and up) runs part `index` of every job that has that many parts.
void ThreadTeam::help(Shared& s, int index) {
  uint64_t seen = 0;
  std::unique_lock<std::mutex> hold(s.lock);
  for (;;) {
    s.begun.wait(hold, [&] { return s.stopping || s.generation != seen; });
    if (s.stopping) return;
    seen = s.generation;
    if (index >= s.parts) continue;
    const Job job = s.job;
    void* context = s.context;
    hold.unlock();
    job(context, index);
    hold.lock();
    if (--s.running == 0) s.finished.notify_one();
  }
}

void ThreadTeam::run(int parts, Job job, void* context) {
  parts = std::clamp(parts, 1, available_threads());
  if (parts == 1) return job(context, 0);
  if (!shared_) shared_ = new Shared;
  Shared& s = *shared_;
  while (int(s.helpers.size()) < parts - 1) {
    const int index = int(s.helpers.size()) + 1;
    s.helpers.emplace_back([&s, index] { help(s, index); });
  }
  {
    std::lock_guard<std::mutex> hold(s.lock);
    s.job = job, s.context = context, s.parts = parts, s.running = parts - 1;
    ++s.generation;
  }
  s.begun.notify_all();
  job(context, 0);
  std::unique_lock<std::mutex> hold(s.lock);
  s.finished.wait(hold, [&] { return s.running == 0; });
}

ThreadTeam::~ThreadTeam() {
  if (!shared_) return;
  {
    std::lock_guard<std::mutex> hold(shared_->lock);
    shared_->stopping = true;
  }
  shared_->begun.notify_all();
  for (std::thread& t : shared_->helpers) t.join();
  delete shared_;
}

ThreadTeam& frame_team() {
  static ThreadTeam team;
  return team;
}

}  // namespace easel
