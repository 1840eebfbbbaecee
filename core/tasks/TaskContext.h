#pragma once
// What every long computation takes: a stop_token to cancel, a progress sink (0..1) and a log sink.
// Sinks may be empty; they are called from the worker thread, so GUI sinks must marshal to the GUI
// thread themselves. A task that sees stop requested returns Error{ErrorCode::Cancelled, ...}.
#include <functional>
#include <stop_token>
#include <string>
#include <string_view>

namespace scantag {

enum class LogLevel { Debug, Info, Warning, Error };

struct TaskContext {
    std::stop_token stop;
    std::function<void(double)> progress;                      // fraction done, 0..1
    std::function<void(LogLevel, std::string_view)> log;

    bool cancelled() const { return stop.stop_requested(); }
    void report(double fraction) const {
        if (progress) progress(fraction < 0 ? 0 : (fraction > 1 ? 1 : fraction));
    }
    void info(std::string_view msg) const { if (log) log(LogLevel::Info, msg); }
    void warn(std::string_view msg) const { if (log) log(LogLevel::Warning, msg); }

    // A child context mapping its 0..1 onto [begin, end] of this one, for multi-stage tasks.
    TaskContext sub(double begin, double end) const {
        TaskContext child{stop, {}, log};
        if (progress) {
            auto parent = progress;
            child.progress = [parent, begin, end](double f) { parent(begin + (end - begin) * f); };
        }
        return child;
    }
};

} // namespace scantag
