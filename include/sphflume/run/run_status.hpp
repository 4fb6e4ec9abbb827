#pragma once
// How a run ended, and what that means to a user: the word run.json's "status" holds, the stability line,
// and the program's exit code.

namespace sphflume {

enum class RunStatus {
  ok,               // reached time.end
  stopped_by_user,  // Ctrl-C (RunOptions::stop): the state, run.json and a checkpoint are written
  unstable,         // the stability watch found a fault: the cause names it; the last good state is on disk
  failed_in_step    // a step threw (the paddle passed its stroke or velocity limit): the cause names it
};

// The status as one word ("ok", "stopped_by_user", "unstable", "failed_in_step").
const char* run_status_word(RunStatus s);
// Reads run_status_word back; throws std::invalid_argument for any other word.
RunStatus run_status_from_word(const char* word);

// 0 ok, 130 stopped by the user (as a shell reports SIGINT), 3 unstable or failed in a step.
constexpr int exit_code(RunStatus s) {
  return s == RunStatus::ok ? 0 : s == RunStatus::stopped_by_user ? 130 : 3;
}

}  // namespace sphflume
