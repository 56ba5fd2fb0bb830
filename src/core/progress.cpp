// terminal_progress(): a progress bar on stderr for long work, drawn only when stderr is a
// terminal. Redraws at most every kRedrawInterval (and whenever the whole percent changes after
// that interval), may be called from many threads at once, and ends its line when the fraction
// reaches 1. A later call below 1 starts a new bar (the next phase of the work).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <mutex>
#include <string>
#include <unistd.h>

#include <volfuse/progress.hpp>

namespace volfuse {

namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kRedrawInterval = std::chrono::milliseconds(100);
constexpr int kBarWidth = 30;

class TerminalBar {
public:
    explicit TerminalBar(std::string label) : label_(std::move(label)) {}

    void update(double fraction) {
        fraction = std::clamp(fraction, 0.0, 1.0);
        const int percent = int(fraction * 100.0);
        std::lock_guard<std::mutex> lock(mutex_);
        const Clock::time_point now = Clock::now();
        if (fraction >= 1.0) {
            if (!finished_)
                draw(1.0, 100, true);
            finished_ = true;
            return;
        }
        if (finished_) { // a new phase after a finished bar
            finished_ = false;
            last_percent_ = -1;
        } else if (percent == last_percent_ || now - last_draw_ < kRedrawInterval) {
            return;
        }
        last_draw_ = now;
        last_percent_ = percent;
        draw(fraction, percent, false);
    }

private:
    void draw(double fraction, int percent, bool end_line) {
        const int filled = int(fraction * kBarWidth + 0.5);
        std::string bar(std::size_t(filled), '#');
        bar.append(std::size_t(kBarWidth - filled), '.');
        std::fprintf(stderr, "\r%s [%s] %3d%%%s", label_.c_str(), bar.c_str(), percent,
                     end_line ? "\n" : "");
        std::fflush(stderr);
    }

    std::string label_;
    std::mutex mutex_;
    Clock::time_point last_draw_{};
    int last_percent_ = -1;
    bool finished_ = false;
};

} // namespace

Progress terminal_progress(const std::string& label) {
    if (!::isatty(STDERR_FILENO))
        return {};
    auto bar = std::make_shared<TerminalBar>(label);
    return [bar](double fraction) { bar->update(fraction); };
}

} // namespace volfuse
