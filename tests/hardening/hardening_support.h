#pragma once
// Helpers of the hardening tests: a temporary directory, running the f2s
// binary (F2S_BINARY, set by f2s_test) with a wall clock and a hard cap, and
// checking that a written scene holds only finite numbers.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

extern char** environ;

namespace f2s_hardening {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

inline std::string SourceDir() {
  const char* d = std::getenv("F2S_SOURCE_DIR");
  return d && *d ? d : ".";
}

inline std::string Binary() {
  const char* b = std::getenv("F2S_BINARY");
  return b && *b ? b : "f2s";
}

class TempDir {
 public:
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "f2s_hardening_XXXXXX").string();
    std::vector<char> buf(tmpl.begin(), tmpl.end());
    buf.push_back('\0');
    if (!mkdtemp(buf.data())) std::abort();
    path_ = buf.data();
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string operator/(const std::string& name) const { return (fs::path(path_) / name).string(); }
  const std::string& path() const { return path_; }
  // Names in the directory (to find stray temporary files).
  std::vector<std::string> Entries() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(path_)) out.push_back(e.path().filename().string());
    return out;
  }

 private:
  std::string path_;
};

inline std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

inline void WriteJson(const std::string& path, const Json& j) { WriteText(path, j.dump(1) + "\n"); }

// A running f2s: stdout and stderr go to files in `dir`.
class Process {
 public:
  Process(const std::vector<std::string>& args, const TempDir& dir, const std::string& tag = "f2s")
      : out_path_(dir / (tag + ".stdout")), err_path_(dir / (tag + ".stderr")) {
    std::vector<std::string> argv{Binary()};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> cargs;
    for (auto& a : argv) cargs.push_back(a.data());
    cargs.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, 2, err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    start_ = Clock::now();
    if (posix_spawn(&pid_, cargs[0], &fa, nullptr, cargs.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&fa);
  }
  ~Process() {
    if (pid_ > 0 && !done_) {
      kill(pid_, SIGKILL);
      int st;
      waitpid(pid_, &st, 0);
    }
  }
  pid_t pid() const { return pid_; }
  bool started() const { return pid_ > 0; }
  double Elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  std::string Stdout() const { return ReadText(out_path_); }
  std::string Stderr() const { return ReadText(err_path_); }

  // Waits up to `cap_s`; returns false (and kills the process) on a hang.
  bool Wait(double cap_s) {
    while (!done_) {
      int st = 0;
      pid_t r = waitpid(pid_, &st, WNOHANG);
      if (r == pid_) {
        done_ = true;
        wall_s_ = Elapsed();
        exited_ = WIFEXITED(st);
        exit_code_ = exited_ ? WEXITSTATUS(st) : -1;
        signal_ = WIFSIGNALED(st) ? WTERMSIG(st) : 0;
        return true;
      }
      if (Elapsed() > cap_s) {
        kill(pid_, SIGKILL);
        waitpid(pid_, &st, 0);
        done_ = true;
        wall_s_ = Elapsed();
        signal_ = SIGKILL;
        return false;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return true;
  }
  // Waits until stderr contains `text`, the process ends, or `cap_s` passes.
  bool WaitForStderr(const std::string& text, double cap_s) {
    while (Elapsed() < cap_s) {
      if (Stderr().find(text) != std::string::npos) return true;
      int st = 0;
      if (waitpid(pid_, &st, WNOHANG) == pid_) {
        done_ = true;
        wall_s_ = Elapsed();
        exited_ = WIFEXITED(st);
        exit_code_ = exited_ ? WEXITSTATUS(st) : -1;
        signal_ = WIFSIGNALED(st) ? WTERMSIG(st) : 0;
        return false;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }
  bool done() const { return done_; }
  bool exited() const { return exited_; }
  int exit_code() const { return exit_code_; }
  int signal() const { return signal_; }  // the signal that ended it, 0 if it exited
  double wall_s() const { return wall_s_; }

 private:
  std::string out_path_, err_path_;
  pid_t pid_ = -1;
  Clock::time_point start_;
  bool done_ = false, exited_ = false;
  int exit_code_ = -1, signal_ = 0;
  double wall_s_ = 0;
};

struct RunResult {
  bool finished = false;  // false: killed at the cap (a hang)
  bool exited = false;    // false: ended by a signal (a crash)
  int exit_code = -1, signal = 0;
  double wall_s = 0;
  std::string out, err;
};

inline RunResult RunF2s(const std::vector<std::string>& args, const TempDir& dir, double cap_s = 300,
                     const std::string& tag = "f2s") {
  Process p(args, dir, tag);
  RunResult r;
  if (!p.started()) return r;
  r.finished = p.Wait(cap_s);
  r.exited = p.exited();
  r.exit_code = p.exit_code();
  r.signal = p.signal();
  r.wall_s = p.wall_s();
  r.out = p.Stdout();
  r.err = p.Stderr();
  return r;
}

inline std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string line; std::getline(ss, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

// The first number in `j` that is not finite or is a null where the scene
// format wants numbers (nlohmann writes NaN as null); "" when all are fine.
inline std::string FirstBadNumber(const Json& j, const std::string& pointer = "") {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) return pointer;
  if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) {
      if (j[i].is_null()) return pointer + "/" + std::to_string(i) + " (null)";
      std::string b = FirstBadNumber(j[i], pointer + "/" + std::to_string(i));
      if (!b.empty()) return b;
    }
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (it.value().is_null()) return pointer + "/" + it.key() + " (null)";
      std::string b = FirstBadNumber(it.value(), pointer + "/" + it.key());
      if (!b.empty()) return b;
    }
  }
  return "";
}

// A rectangular room w x d (inner faces at +-w/2, +-d/2), walls 0.1 m thick,
// a door on the south wall; furniture added by the caller.
inline Json RectRoom(double w, double d) {
  auto wall = [](const std::string& name, double x, double z, double len, double facing) {
    return Json{{"name", name}, {"location", {x, 1.25, z}}, {"dimensions", {len, 2.5, 0.1}}, {"facing", facing}};
  };
  Json rs = Json::array();
  rs.push_back(wall("wall_n", 0, -0.5 * d - 0.05, w + 0.2, 180));
  rs.push_back(wall("wall_e", 0.5 * w + 0.05, 0, d + 0.2, 270));
  rs.push_back(wall("wall_s", 0, 0.5 * d + 0.05, w + 0.2, 0));
  rs.push_back(wall("wall_w", -0.5 * w - 0.05, 0, d + 0.2, 90));
  rs.push_back(Json{{"name", "door_main"},  {"type", "door"},   {"location", {0.25 * w, 1.05, 0.5 * d + 0.05}},
                    {"dimensions", {0.9, 2.1, 0.05}}, {"facing", 0}, {"swing", "in"}, {"hinge", "right"}});
  return Json{{"room_structure", rs}, {"furniture", Json::array()}};
}

inline Json Box(const std::string& name, double x, double z, double w, double h, double d, double facing = 0) {
  return Json{{"name", name}, {"orientation", "directional"}, {"location", {x, 0.5 * h, z}},
              {"dimensions", {w, h, d}}, {"facing", facing}};
}

// The T1 basics every hostile scene is solved with.
inline Json BasicConstraints() {
  Json cs = Json::array();
  cs.push_back({{"id", "inside"}, {"criterion", "S1"}, {"kind", "inside_room"}});
  cs.push_back({{"id", "no_overlap"}, {"criterion", "S1"}, {"kind", "no_overlap"}});
  return Json{{"format", "function2scene/constraints@1"}, {"constraints", cs}};
}

}  // namespace f2s_hardening
