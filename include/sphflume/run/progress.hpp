#pragma once
// What a run says on stderr while it goes: a progress line (simulated time, percent, dt, steps/s, ETA) every
// half second on a terminal, every 10 s into a file; and the events the user must hear of at once (a
// particle taken out, a checkpoint that could not be written), on a line of their own.
#include <chrono>
#include <string>

namespace sphflume {

class ProgressLine {
 public:
  // From simulated time t_begin and step count steps_begin towards t_end.
  ProgressLine(bool enabled, double t_begin, long steps_begin, double t_end);
  // After a step: prints when the interval since the last line has passed.
  void update(double t, long steps, double dt);
  // A message on a line of its own (after a progress line on a terminal, a new line first).
  void announce(const std::string& message) const;
  // Ends the progress line on a terminal.
  void finish() const;

 private:
  bool enabled_, tty_;
  double t_begin_, t_end_;
  long steps_begin_;
  std::chrono::steady_clock::time_point start_, last_;
};

// h:mm:ss, or "--" for a time not known yet.
std::string eta_text(double seconds);

}  // namespace sphflume
