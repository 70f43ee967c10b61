// What a page first written costs on this machine (docs/pipeline.md 8a, "What a fork costs
// here"): fresh anonymous memory, the same with transparent huge pages asked for, and pages
// copied on write after a fork (in the child and in the parent). Fork-based workers pay the
// copy for every page of the caller's heap they write.
//   page_cost [MB (64)]
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace {
double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// µs per 4 KB page to write one byte in each page of [p, p + n).
double touch(volatile char* p, std::size_t n, char v) {
  const double t0 = now();
  for (std::size_t i = 0; i < n; i += 4096) p[i] = v;
  return (now() - t0) / static_cast<double>(n / 4096) * 1e6;
}

char* map(std::size_t n, bool huge) {
  const std::size_t align = 2u << 20;
  void* raw = mmap(nullptr, n + align, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) {
    std::perror("page_cost: mmap");
    std::exit(1);
  }
  char* p = reinterpret_cast<char*>((reinterpret_cast<std::uintptr_t>(raw) + align - 1) & ~(align - 1));
  if (huge && madvise(p, n, MADV_HUGEPAGE) != 0) std::perror("page_cost: madvise(MADV_HUGEPAGE)");
  return p;
}
}  // namespace

int main(int argc, char** argv) {
  const std::size_t mb = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 64;
  const std::size_t n = mb << 20;
  std::printf("fresh pages:            %6.2f us per 4 KB page\n", touch(map(n, false), n, 1));
  std::printf("fresh, MADV_HUGEPAGE:   %6.2f us per 4 KB page\n", touch(map(n, true), n, 1));
  char* p = map(n, false);
  touch(p, n, 1);
  std::printf("written again:          %6.2f us per 4 KB page\n", touch(p, n, 2));
  std::fflush(stdout);
  int fd[2];
  if (pipe(fd) != 0) return 1;
  const pid_t pid = fork();
  if (pid == 0) {
    const double us = touch(p, n, 3);
    if (write(fd[1], &us, sizeof us) != sizeof us) _exit(1);
    _exit(0);
  }
  double child = 0;
  if (read(fd[0], &child, sizeof child) != sizeof child) return 1;
  waitpid(pid, nullptr, 0);
  std::printf("copied on write, child: %6.2f us per 4 KB page\n", child);
  std::printf("after it, the parent:   %6.2f us per 4 KB page\n", touch(p, n, 4));
  std::printf("page_cost: %zu MB per case\n", mb);
}
