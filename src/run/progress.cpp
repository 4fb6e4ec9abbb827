#include "sphflume/run/progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <unistd.h>

namespace sphflume {

std::string eta_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--";
  char buf[32];
  const long s = static_cast<long>(seconds);
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

ProgressLine::ProgressLine(bool enabled, double t_begin, long steps_begin, double t_end)
    : enabled_(enabled), tty_(isatty(STDERR_FILENO) != 0), t_begin_(t_begin), t_end_(t_end),
      steps_begin_(steps_begin), start_(std::chrono::steady_clock::now()), last_(start_) {}

void ProgressLine::update(double t, long steps, double dt) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() <= (tty_ ? 0.5 : 10.0)) return;
  last_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  const double frac = (t - t_begin_) / std::max(t_end_ - t_begin_, 1e-300);  // of this segment
  std::fprintf(stderr, "%st = %.4f s (%5.1f%%)  dt = %.3g s  %.0f steps/s  ETA %s%s", tty_ ? "\r" : "", t,
               100.0 * t / t_end_, dt, static_cast<double>(steps - steps_begin_) / wall,
               eta_text(wall * (1.0 - frac) / std::max(frac, 1e-12)).c_str(), tty_ ? "   " : "\n");
  std::fflush(stderr);
}

void ProgressLine::announce(const std::string& message) const {
  std::fprintf(stderr, "%s%s\n", tty_ ? "\n" : "", message.c_str());
}

void ProgressLine::finish() const {
  if (enabled_ && tty_) std::fprintf(stderr, "\n");
}

}  // namespace sphflume
