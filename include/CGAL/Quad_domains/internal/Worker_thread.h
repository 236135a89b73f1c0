// One helper thread that runs one job at a time while the caller runs another: the two path
// searches of each step of the simplification (one per open port) are independent, and there
// are tens of thousands of steps, so the thread is kept and handed jobs with a short spin
// before it sleeps, rather than started for each.
#ifndef CGAL_QUAD_DOMAINS_INTERNAL_WORKER_THREAD_H
#define CGAL_QUAD_DOMAINS_INTERNAL_WORKER_THREAD_H

#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace CGAL {
namespace Quad_domains {
namespace internal {

class Worker_thread
{
public:
  Worker_thread() : thread_([this] { loop(); }) {}
  Worker_thread(const Worker_thread&) = delete;
  Worker_thread& operator=(const Worker_thread&) = delete;

  ~Worker_thread()
  {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_one();
    thread_.join();
  }

  /// Runs `job` on the helper thread; call `wait()` before the next `start()`.
  void start(std::function<void()> job)
  {
    job_ = std::move(job);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_.store(false, std::memory_order_relaxed);
      pending_.store(true, std::memory_order_release);
    }
    wake_.notify_one();
  }

  /// Waits for the job; an exception it threw is thrown here, in the caller's thread.
  void wait()
  {
    for(int i = 0; i < spins && !done_.load(std::memory_order_acquire); ++i) relax(i);
    std::unique_lock<std::mutex> lock(mutex_);
    finished_.wait(lock, [this] { return done_.load(std::memory_order_acquire); });
    if(error_ != nullptr) {
      std::exception_ptr e = error_;
      error_ = nullptr;
      std::rethrow_exception(e);
    }
  }

private:
  static constexpr int spins = 1 << 16; // a few milliseconds at most

  // A pause, and now and then a yield: on a machine busy with other work the spinning thread
  // then hands its core to whoever needs it instead of starving it.
  static void relax(int i)
  {
#if defined(__x86_64__) || defined(__i386__)
    if(i % 32 != 31) {
      __builtin_ia32_pause();
      return;
    }
#endif
    (void)i;
    std::this_thread::yield();
  }

  void loop()
  {
    for(;;) {
      for(int i = 0; i < spins && !pending_.load(std::memory_order_acquire); ++i) relax(i);
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [this] { return stop_ || pending_.load(std::memory_order_acquire); });
        if(stop_) return;
        pending_.store(false, std::memory_order_relaxed);
      }
      try {
        job_();
      } catch(...) {
        error_ = std::current_exception(); // read by wait() after done_
      }
      {
        std::lock_guard<std::mutex> lock(mutex_);
        done_.store(true, std::memory_order_release);
      }
      finished_.notify_one();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  std::atomic<bool> pending_{false}, done_{true};
  bool stop_ = false;
  std::function<void()> job_;
  std::exception_ptr error_;
  std::thread thread_; // last: it starts running in the constructor
};

} // namespace internal
} // namespace Quad_domains
} // namespace CGAL

#endif
