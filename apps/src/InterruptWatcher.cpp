#include "InterruptWatcher.h"

#include <cstdlib>
#include <ctime>
#include <iostream>

#include <pthread.h>

namespace singularis::apps
{
    InterruptWatcher::InterruptWatcher()
    {
        sigemptyset(&signals_);
        sigaddset(&signals_, SIGINT);
        pthread_sigmask(SIG_BLOCK, &signals_, &previous_);
        struct sigaction byDefault{};
        byDefault.sa_handler = SIG_DFL;
        sigaction(SIGINT, &byDefault, &previousAction_);
        thread_ = std::thread([this] {
            const timespec wait{0, 100'000'000};
            while (!done_)
                if (sigtimedwait(&signals_, nullptr, &wait) == SIGINT)
                {
                    if (interrupted_)
                        std::_Exit(130);
                    interrupted_ = true;
                    std::cerr << "\ninterrupted: stopping and writing what was found (Ctrl-C again to quit)" << std::endl;
                }
        });
    }

    InterruptWatcher::~InterruptWatcher()
    {
        done_ = true;
        thread_.join();
        sigaction(SIGINT, &previousAction_, nullptr);
        pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
    }
}
