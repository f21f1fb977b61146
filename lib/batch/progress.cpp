#include "batch/progress.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace pgb::bench {

std::string formatDuration(double seconds) {
  if (!(seconds >= 0) || !std::isfinite(seconds)) return "?";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else if (s >= 60)
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld s", s);
  return buf;
}

double etaSeconds(const BatchProgress& p) {
  const int made = p.runs_done - p.runs_resumed;
  if (made <= 0) return -1.0;
  return p.elapsed_s / made * (p.runs_total - p.runs_done);
}

std::string progressText(const BatchProgress& p) {
  std::ostringstream s;
  s << p.runs_done << "/" << p.runs_total << " runs, " << p.successes << " successful";
  if (p.runs_resumed > 0) s << " (" << p.runs_resumed << " from the log)";
  s << ", " << formatDuration(p.elapsed_s) << " elapsed";
  const double eta = etaSeconds(p);
  if (p.runs_done < p.runs_total) s << ", ETA " << (eta < 0 ? "?" : formatDuration(eta));
  return s.str();
}

ProgressReporter::ProgressReporter(std::ostream& out, bool terminal, int every_runs, double every_s)
    : out_(out), terminal_(terminal), every_runs_(every_runs), every_s_(every_s) {}

void ProgressReporter::update(const BatchProgress& p) {
  const bool last = p.runs_done >= p.runs_total;
  if (terminal_) {
    // Redrawn at most five times a second, and at the end.
    if (!last && p.elapsed_s - last_s_ < 0.2) return;
    last_s_ = p.elapsed_s;
    constexpr int kWidth = 24;
    const int filled = p.runs_total > 0 ? kWidth * p.runs_done / p.runs_total : kWidth;
    out_ << "\r[" << std::string(static_cast<size_t>(filled), '#')
         << std::string(static_cast<size_t>(kWidth - filled), '.') << "] " << progressText(p)
         << "\x1b[K" << std::flush;
    drawn_ = true;
    return;
  }
  if (!last && p.runs_done - last_runs_ < every_runs_ && p.elapsed_s - last_s_ < every_s_) return;
  last_runs_ = p.runs_done;
  last_s_ = p.elapsed_s;
  out_ << "progress: " << progressText(p) << "\n" << std::flush;
}

void ProgressReporter::finish() {
  if (terminal_ && drawn_) out_ << "\n" << std::flush;
  drawn_ = false;
}

}  // namespace pgb::bench
