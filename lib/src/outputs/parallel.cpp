// outputs/parallel.cpp — outputs written in forked processes (outputs/parallel.h).
#include "sciagraph/outputs/parallel.h"

#include "sciagraph/core/error.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <filesystem>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <numeric>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace sciagraph::outputs {

namespace {

bool single_threaded() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.compare(0, 8, "Threads:") == 0) return std::atoi(line.c_str() + 8) <= 1;
  return false;
}

// An error as it travels back: kind ('I' InputError, 'E' other), then file, element and message
// separated by NUL bytes.
std::string encode(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const InputError& x) {
    // InputError's what() is composed from file and element; keep the parts to rebuild it.
    const std::string w = x.what();
    std::string msg = w;
    std::string prefix = x.file();
    if (!x.element().empty()) prefix += (prefix.empty() ? "" : ": ") + x.element();
    if (!prefix.empty() && w.compare(0, prefix.size() + 2, prefix + ": ") == 0) msg = w.substr(prefix.size() + 2);
    return std::string("I") + x.file() + '\0' + x.element() + '\0' + msg;
  } catch (const std::exception& x) {
    return std::string("E") + '\0' + '\0' + x.what();
  } catch (...) {
    return std::string("E") + '\0' + '\0' + "unknown error";
  }
}

[[noreturn]] void rethrow(const std::string& s) {
  const std::size_t a = s.find('\0', 1), b = a == std::string::npos ? a : s.find('\0', a + 1);
  if (s.empty() || b == std::string::npos) throw std::runtime_error("writing outputs: a writer process failed");
  const std::string file = s.substr(1, a - 1), element = s.substr(a + 1, b - a - 1), what = s.substr(b + 1);
  if (s[0] == 'I') throw InputError(file, element, what);
  throw std::runtime_error(what);
}

// Runs tasks in order (pointers into `all`); the first error, as its task's index, a space and
// the encoded error, or "".
std::string run_here(const std::vector<OutputTask>& all, const std::vector<const OutputTask*>& tasks) {
  std::string first;
  for (const OutputTask* t : tasks) {  // every task, even after a failure: nothing else is lost
    try {
      t->write();
    } catch (...) {
      if (first.empty()) first = std::to_string(t - all.data()) + " " + encode(std::current_exception());
    }
  }
  return first;
}

// Splits run_here's result into the task index and the encoded error.
std::pair<std::size_t, std::string> split(const std::string& r) {
  const std::size_t sp = r.find(' ');
  if (sp == std::string::npos) return {0, r};
  return {static_cast<std::size_t>(std::strtoul(r.c_str(), nullptr, 10)), r.substr(sp + 1)};
}

struct Child {
  pid_t pid = -1;
  int fd = -1;
  std::vector<const OutputTask*> tasks;
};

}  // namespace

int write_outputs(const std::vector<OutputTask>& tasks, int jobs) {
  const int n = static_cast<int>(tasks.size());
  // jobs = 0 (every core, the default): one process. Measured on this kind of machine (a VM
  // whose first write to a page costs 10-15 us: bench/page_cost), the forked writers lost every
  // time, because each process then pays a fault for every page it writes (reference counts and
  // exact values in the scene's and maps' nodes) — a one-mesh OBJ city of 1,000 boxes 0.14 s in
  // one process vs 0.19 s in two, 10,000 boxes 1.14 vs 1.44 s, the 4,000-site city under two
  // suns 4.7 vs 4.9 s, a sun study's files 0.031 vs 0.055 s (docs/benchmarks.md, session 14).
  // An explicit jobs > 1 still writes side by side.
  int procs = std::min(jobs > 0 ? jobs : 1, n);
  if (procs > 1 && !single_threaded()) procs = 1;
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  if (procs <= 1) {
    std::vector<const OutputTask*> all;
    for (const auto& t : tasks) all.push_back(&t);
    const std::string err = run_here(tasks, all);
    if (!err.empty()) rethrow(split(err).second);
    return 1;
  }
  // The heaviest task here; the others dealt to the children, heaviest first, each to the
  // child with the least weight so far.
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return tasks[a].weight > tasks[b].weight; });
  std::vector<Child> kids(static_cast<std::size_t>(procs - 1));
  std::vector<double> load(kids.size(), 0);
  for (int k = 1; k < n; ++k) {
    const std::size_t c = static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    kids[c].tasks.push_back(&tasks[order[k]]);
    load[c] += tasks[order[k]].weight;
  }
  // Each process writes its files in the order given: a writer's doubles come from the lazy
  // numbers' intervals, which an earlier writer's exact evaluations may have tightened.
  for (auto& kid : kids) std::sort(kid.tasks.begin(), kid.tasks.end());
  std::cout.flush();
  std::cerr.flush();
  for (auto& kid : kids) {
    int fd[2];
    if (pipe(fd) != 0) throw std::runtime_error(std::string("writing outputs: pipe: ") + std::strerror(errno));
    const pid_t pid = fork();
    if (pid < 0) {
      close(fd[0]);
      close(fd[1]);
      kid.tasks.clear();  // written here instead, below
      continue;
    }
    if (pid == 0) {
      close(fd[0]);
      const std::string err = run_here(tasks, kid.tasks);
      std::size_t off = 0;
      while (off < err.size()) {
        const ssize_t w = write(fd[1], err.data() + off, err.size() - off);
        if (w <= 0) break;
        off += static_cast<std::size_t>(w);
      }
      close(fd[1]);
      _exit(err.empty() ? 0 : 1);
    }
    close(fd[1]);
    kid.pid = pid;
    kid.fd = fd[0];
  }
  // This process: the heaviest task, and the tasks of children that could not be started.
  std::vector<const OutputTask*> mine{&tasks[order[0]]};
  for (auto& kid : kids)
    if (kid.pid < 0) mine.insert(mine.end(), kid.tasks.begin(), kid.tasks.end());
  const std::string my_err = run_here(tasks, mine);
  // Wait for every child; keep the first error in task order.
  std::vector<std::string> errs(static_cast<std::size_t>(n));
  auto index = [&](const OutputTask* t) { return static_cast<std::size_t>(t - tasks.data()); };
  if (!my_err.empty()) {
    auto [k, e] = split(my_err);
    errs[std::min(k, errs.size() - 1)] = e;
  }
  int used = 1;
  for (auto& kid : kids) {
    if (kid.pid < 0) continue;
    ++used;
    std::string msg;
    char buf[4096];
    for (;;) {
      const ssize_t r = read(kid.fd, buf, sizeof buf);
      if (r > 0) msg.append(buf, static_cast<std::size_t>(r));
      else if (r < 0 && errno == EINTR) continue;
      else break;
    }
    close(kid.fd);
    int status = 0;
    while (waitpid(kid.pid, &status, 0) < 0 && errno == EINTR) {
    }
    std::size_t at = kid.tasks.empty() ? 0 : index(kid.tasks.front());
    if (!msg.empty()) std::tie(at, msg) = split(msg);
    if (WIFSIGNALED(status)) {
      std::string files;
      for (const OutputTask* t : kid.tasks) files += (files.empty() ? "" : ", ") + t->path;
      msg = std::string("E") + '\0' + '\0' + "writing " + files + ": the writer process was killed by signal " +
            std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
    } else if (msg.empty() && (!WIFEXITED(status) || WEXITSTATUS(status) != 0)) {
      msg = std::string("E") + '\0' + '\0' + "writing outputs: a writer process exited with status " +
            std::to_string(WEXITSTATUS(status));
    }
    if (!msg.empty() && errs[std::min(at, errs.size() - 1)].empty()) errs[std::min(at, errs.size() - 1)] = msg;
  }
  for (const auto& e : errs)
    if (!e.empty()) rethrow(e);
  return used;
}

void make_output_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir, "", "cannot create the output directory (" + ec.message() + ")");
}

}  // namespace sciagraph::outputs
