// `sphflume study SCENE --vary key=v1,v2 ...`: every combination checked before any run starts, then run as
// `sphflume run` child processes (--jobs at a time, each in its folder with its log.txt), so that a run that
// fails or is killed leaves the others and the study standing. A rerun of the same command goes on: a
// folder whose run.json is this combination's final result is kept, one with a checkpoint is resumed.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <thread>

#include "app/commands.hpp"
#include "app/python_tool.hpp"
#include "app/run_json.hpp"
#include "app/study.hpp"
#include "sphflume/coupling/flume_scene.hpp"
#include "sphflume/io/scene_fingerprint.hpp"

extern char** environ;

namespace sphflume::app {
namespace {

std::vector<std::string> all_sets(const StudyRequest& rq, const StudyRun& run) {
  std::vector<std::string> sets = rq.sets;
  sets.insert(sets.end(), run.sets.begin(), run.sets.end());
  return sets;
}

// Each combination loaded as its run will load it: a key the schema lacks, a value of the wrong type or one
// that another key refuses stops the study here, naming the combination. Its warnings once each.
std::vector<std::string> check_combinations(const StudyRequest& rq, const std::vector<StudyRun>& runs, std::string& name) {
  std::vector<std::string> fingerprints;
  std::set<std::string> warned;
  for (const auto& run : runs) {
    try {
      const LoadedScene ls = load_flume_scene(rq.scene, all_sets(rq, run));
      name = ls.scene.name;
      fingerprints.push_back(scene_fingerprint(ls.scene));
      for (const auto& w : ls.warnings)
        if (warned.insert(w).second) std::cerr << "warning: " << run.folder << ": " << w << "\n";
    } catch (const SceneError& e) {
      throw SceneError("study run " + run.folder + ": " + e.what());
    }
  }
  return fingerprints;
}

enum class OnDisk { none, checkpoint, finished };
// A run.json cut short (the run killed while writing it, a full disk) is no finished run: it runs again.
OnDisk on_disk(const std::string& dir, const std::string& fingerprint) {
  nlohmann::ordered_json j;
  try {
    j = read_run_json(dir);
  } catch (const RunJsonError&) {
    j = nlohmann::ordered_json::object();
  }
  if (j.contains("status") && j["status"] != "stopped_by_user" && j.value("scene_fingerprint", "") == fingerprint)
    return OnDisk::finished;
  return std::filesystem::exists(dir + "/checkpoint.h5") ? OnDisk::checkpoint : OnDisk::none;
}

// `sphflume run` for one combination, its output in dir/log.txt; the child's pid.
pid_t spawn_run(const StudyRequest& rq, const StudyRun& run, const std::string& dir, int threads, bool resume) {
  const std::string exe = std::filesystem::read_symlink("/proc/self/exe").string();
  std::vector<std::string> args{exe, "run", rq.scene, "--out", dir, "--no-plot", "--threads", std::to_string(threads)};
  if (resume) args.push_back("--resume");
  for (const auto& s : all_sets(rq, run)) args.insert(args.end(), {"--set", s});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const std::string log = dir + "/log.txt";
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error("sphflume study: cannot start " + exe + " for " + run.folder);
  return pid;
}

}  // namespace

int study_command(const StudyRequest& rq) {
  const auto axes = parse_study_axes(rq.vary);
  if (axes.empty()) throw SceneError("sphflume study: give at least one --vary key.path=v1,v2,...");
  const auto runs = study_runs(axes);
  std::string name;
  const auto fingerprints = check_combinations(rq, runs, name);
  const std::string out = rq.out_dir.empty() ? "out/" + name + "_study" : rq.out_dir;
  const int jobs = std::max(1, rq.jobs);
  const int threads = rq.threads > 0 ? rq.threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / jobs);
  std::printf("study of %s: %zu runs in %s, %d at a time on %d threads each\n", rq.scene.c_str(), runs.size(), out.c_str(),
              jobs, threads);
  std::fflush(stdout);
  stop_on_sigint();
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  bool stopped = false;
  auto wait_one = [&] {
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0 && errno == EINTR) return;
    if (pid <= 0) throw std::runtime_error(std::string("study: cannot wait for its runs: ") + std::strerror(errno));
    const std::size_t k = running.at(pid);
    running.erase(pid);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (code == 130) stopped = true;
    std::printf("  %s: exit %d (%s/log.txt)\n", runs[k].folder.c_str(), code, (out + "/" + runs[k].folder).c_str());
    std::fflush(stdout);
  };
  while (next < runs.size() && !stopped && !stop_requested()) {
    const std::string dir = out + "/" + runs[next].folder;
    const OnDisk state = on_disk(dir, fingerprints[next]);
    if (state == OnDisk::finished) {
      std::printf("  %s: done before, kept\n", runs[next].folder.c_str());
      ++next;
      continue;
    }
    if (running.size() >= static_cast<std::size_t>(jobs)) {
      wait_one();
      continue;
    }
    std::filesystem::create_directories(dir);
    running[spawn_run(rq, runs[next], dir, threads, state == OnDisk::checkpoint)] = next;
    std::printf("  %s: %s\n", runs[next].folder.c_str(), state == OnDisk::checkpoint ? "resumed" : "started");
    std::fflush(stdout);
    ++next;
  }
  while (!running.empty()) wait_one();
  std::vector<nlohmann::ordered_json> rows;
  for (const auto& run : runs) rows.push_back(study_row(axes, run, read_run_json(out + "/" + run.folder)));
  write_study_csv(out + "/study.csv", rows);
  nlohmann::ordered_json j{{"scene", rq.scene}, {"sets", rq.sets}, {"vary", nlohmann::ordered_json::array()}, {"runs", rows}};
  for (const auto& a : axes) j["vary"].push_back({{"key", a.key}, {"values", a.values}});
  {
    std::ofstream f(out + "/study.json.tmp");
    f << j.dump(2) << "\n";
  }
  std::filesystem::rename(out + "/study.json.tmp", out + "/study.json");
  std::printf("study.csv, study.json in %s\n", out.c_str());
  if (stopped || stop_requested()) {
    std::printf("stopped: the same command goes on (finished runs kept, stopped ones resumed from their checkpoints)\n");
    return 130;
  }
  std::fflush(stdout);
  run_python_tool("study_plot.py", {out}, "study.csv and study.json are complete");
  return 0;
}

}  // namespace sphflume::app
