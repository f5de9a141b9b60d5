#include "render/interrupt.h"

#include <atomic>
#include <csignal>
#include <thread>

#include <pthread.h>
#include <time.h>

#include "util/temporary_file.h"

namespace spectrace {

namespace {

std::atomic<int> pending{0};
std::atomic<long long> first_at_ms{0};

long long now_ms() {  // clock_gettime is async-signal-safe
    timespec t{};
    clock_gettime(CLOCK_MONOTONIC, &t);
    return static_cast<long long>(t.tv_sec) * 1000 + t.tv_nsec / 1000000;
}

// The first request to stop (a signal, or a closed stdout) and when it came; false if one came before.
bool first_request(int signal) {
    int none = 0;
    if (!pending.compare_exchange_strong(none, signal)) return false;
    first_at_ms.store(now_ms());
    return true;
}

// The first signal asks to stop; a second one ends the process, as the default action does; but
// not one that comes with the first (timeout(1) signals the process and then its group: one
// request, delivered twice). True: end now.
bool note_signal(int signal) {
    if (first_request(signal)) return false;
    const long long first = first_at_ms.load();  // 0: the first request is being stamped right now
    return first != 0 && now_ms() - first >= 250;
}

extern "C" void on_signal(int signal) {
    if (!note_signal(signal)) return;
    std::signal(signal, SIG_DFL);
    std::raise(signal);
}

// Ctrl-C, kill, a closed terminal and Ctrl-\\ all ask to stop and save.
constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};

sigset_t stop_signals() {
    sigset_t set;
    sigemptyset(&set);
    for (int s : kStopSignals) sigaddset(&set, s);
    return set;
}

// Waits for the stop signals, which every other thread blocks.
void wait_for_signals(sigset_t set) {
    for (;;) {
        int signal = 0;
        if (sigwait(&set, &signal) != 0 || !note_signal(signal)) continue;
        remove_temporaries_in_flight();
        std::signal(signal, SIG_DFL);
        pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
        std::raise(signal);
    }
}

}  // namespace

// The signals are taken by one thread of our own with sigwait, and blocked in every other: the
// threads PoCL starts later inherit the mask. A handler alone is not enough: PoCL's kernel compiler
// (LLVM) installs handlers of its own over ours for SIGINT and SIGTERM, and two signals that come
// together (as timeout(1) sends them) then now and then killed the process before anything was
// written (measured: 1 to 4 renders in 12). The handler stays as the fallback for a thread that does not block them.
void install_interrupt_handlers() {
    for (int s : kStopSignals) std::signal(s, on_signal);
    // A closed stdout (`spectrace render ... | head -1`) is a failed write, not a death: the
    // progress display then asks to stop (report_stdout_closed), and the render is saved.
    std::signal(SIGPIPE, SIG_IGN);
    const sigset_t set = stop_signals();
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::thread(wait_for_signals, set).detach();
}

int interrupt_signal() { return pending.load(); }

void request_interrupt(int signal) { pending.store(signal); }

void report_stdout_closed() { first_request(SIGPIPE); }

}  // namespace spectrace
