#include "studio/background_job.h"

#include <cassert>
#include <exception>

namespace likeness::studio {

BackgroundJob::~BackgroundJob() {
    wait();
}

void BackgroundJob::start(std::string title, std::function<void(const Progress&)> work, std::string done) {
    assert(!running_);
    wait();
    title_ = std::move(title);
    done_ = std::move(done);
    progress_ = 0;
    failure_.clear();
    status_.clear();
    finished_ = false;
    running_ = true;
    thread_ = std::jthread([this, work = std::move(work)] {
        const Progress progress = [this](double fraction, const std::string& status) {
            progress_ = fraction;
            std::lock_guard lock(mutex_);
            status_ = status;
        };
        std::string failure;
        try {
            work(progress);
        } catch (const std::exception& e) {
            failure = e.what();
        }
        {
            std::lock_guard lock(mutex_);
            failure_ = failure;
        }
        progress_ = 1;
        finished_ = true;
        running_ = false;
    });
}

void BackgroundJob::wait() {
    if (thread_.joinable()) thread_.join();
}

bool BackgroundJob::collect() {
    if (!finished_ || running_) return false;
    wait();
    finished_ = false;
    return true;
}

std::string BackgroundJob::status() const {
    std::lock_guard lock(mutex_);
    return status_;
}

}  // namespace likeness::studio
