#pragma once
// Long work off the UI thread (segmentation, the first fit, exports): one job at a time on a std::jthread,
// with a progress fraction and a status line the UI shows while the window keeps drawing.

#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace likeness::studio {

class BackgroundJob {
  public:
    // Reports progress in [0, 1] and what is being done; callable from the job's thread.
    using Progress = std::function<void(double fraction, const std::string& status)>;

    ~BackgroundJob();
    // Starts `work` on a new thread. Precondition: !running(). An Error (or std::exception) thrown by the work
    // becomes failure().
    // `done`: what the studio says when it succeeded (empty: nothing).
    void start(std::string title, std::function<void(const Progress&)> work, std::string done = {});
    bool running() const { return running_; }
    // Waits for the job to end (headless use and tests).
    void wait();
    // Collects the finished job: true once after it ended (then failure() and title() describe it).
    bool collect();

    const std::string& title() const { return title_; }
    double progress() const { return progress_; }
    std::string status() const;
    // The message of the error the last job ended with; empty when it succeeded.
    const std::string& failure() const { return failure_; }
    // What to say when it succeeded (start's `done`).
    const std::string& doneMessage() const { return done_; }

  private:
    std::string title_;
    std::atomic<bool> running_{false}, finished_{false};
    std::atomic<double> progress_{0};
    mutable std::mutex mutex_;
    std::string status_, failure_, done_;
    std::jthread thread_;
};

}  // namespace likeness::studio
