#pragma once

#include <atomic>
#include <csignal>
#include <thread>

namespace singularis::apps
{
    /** Ctrl-C without a global: SIGINT is blocked in this thread and in every thread started while
        the watcher lives (the solver's workers inherit the mask); a watcher thread takes it with
        sigtimedwait and raises flag(), so that a long computation stops and writes what it has
        found. A second Ctrl-C exits at once with code 130, leaving no output file (they are written
        at the end). While watching, the disposition is the default one: an inherited SIG_IGN
        (background jobs of a shell) would discard the signal before sigtimedwait sees it. */
    class InterruptWatcher
    {
    public:
        InterruptWatcher();
        ~InterruptWatcher();
        InterruptWatcher(const InterruptWatcher &) = delete;
        InterruptWatcher &operator=(const InterruptWatcher &) = delete;

        const std::atomic<bool> &flag() const
        {
            return interrupted_;
        }

    private:
        sigset_t signals_{};
        sigset_t previous_{};
        struct sigaction previousAction_{};
        std::atomic<bool> interrupted_{false};
        std::atomic<bool> done_{false};
        std::thread thread_;
    };
}
