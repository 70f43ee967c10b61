// light/workers.cpp — forked worker processes for the light pass's exact per-receiver work
// (workers.h has the contract, docs/pipeline.md "Workers" the reasons and the measurements).
//
// The wire: each worker writes frames [u32 length][u8 type][payload] to its own pipe:
//   'R' one receiver: i32 face, 4 × i64 counts, then the FaceOcclusion (below);
//   'E' the worker failed: its exception's message (then it exits 1);
//   'D' the worker is done: f64 seconds spent encoding.
// A FaceOcclusion: u8 state; area, exposed_area, hidden_area as (planar, scale_sq); the exposed
// then the hidden pieces (u32 count; each: outer ring, u32 hole count, holes; a ring: u32 n, n
// points); u32 n, n × i32 occluders. A point: two rationals; a rational: numerator then
// denominator, each an i32 signed limb count (GMP's _mp_size) and its limbs as in memory — the
// same machine and binary on both ends, so no byte order or limb size question, and no
// canonicalization on the way back: GMP keeps every mpq_class in lowest terms, and those are
// the bits that are copied.
#include "light/workers.h"

#include <fcntl.h>
#include <gmpxx.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace sciagraph::detail {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Everything a FaceOcclusion holds is sent; a new member must be sent too.
struct SentFaceOcclusion {
  FaceState state;
  std::vector<PolygonWithHoles2> exposed, hidden;
  ExactArea area, exposed_area, hidden_area;
  std::vector<int> occluders;
};
static_assert(sizeof(FaceOcclusion) == sizeof(SentFaceOcclusion),
              "FaceOcclusion changed: send the new member in encode() and decode()");
static_assert(std::is_same<std::decay_t<decltype(CGAL::exact(std::declval<FT>()))>, mpq_class>::value,
              "the wire sends Epeck's exact numbers as mpq_class");

using ExactPoint = Kernel::Exact_kernel::Point_2;

// ------------------------------------------------------------------------------- encoding

class Encoder {
 public:
  std::string out;
  void u8(std::uint8_t v) { out.push_back(static_cast<char>(v)); }
  template <class T>
  void raw(const T& v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void u32(std::size_t v) { raw(static_cast<std::uint32_t>(v)); }
  void mpz(mpz_srcptr z) {
    const std::int32_t size = z->_mp_size;
    raw(size);
    out.append(reinterpret_cast<const char*>(mpz_limbs_read(z)), mpz_size(z) * sizeof(mp_limb_t));
  }
  void rational(const mpq_class& q) {
    mpz(mpq_numref(q.get_mpq_t()));
    mpz(mpq_denref(q.get_mpq_t()));
  }
  void ft(const FT& x) { rational(CGAL::exact(x)); }
  void area(const ExactArea& a) {
    ft(a.planar);
    ft(a.scale_sq);
  }
  void ring(const Polygon2& p) {
    u32(p.size());
    for (const Point2& v : p.vertices()) {
      const ExactPoint& e = CGAL::exact(v);
      rational(e.x());
      rational(e.y());
    }
  }
  void pieces(const std::vector<PolygonWithHoles2>& ps) {
    u32(ps.size());
    for (const auto& p : ps) {
      ring(p.outer_boundary());
      u32(p.number_of_holes());
      for (auto h = p.holes_begin(); h != p.holes_end(); ++h) ring(*h);
    }
  }
  // A frame: its length is patched in by end().
  std::size_t begin(char type) {
    const std::size_t at = out.size();
    u32(0);
    u8(static_cast<std::uint8_t>(type));
    return at;
  }
  void end(std::size_t at) {
    const std::uint32_t n = static_cast<std::uint32_t>(out.size() - at - sizeof(std::uint32_t));
    std::memcpy(&out[at], &n, sizeof n);
  }
};

void encode(Encoder& e, int i, const ReceiverCounts& c, const FaceOcclusion& f) {
  const std::size_t at = e.begin('R');
  e.raw(static_cast<std::int32_t>(i));
  e.raw(c.exact_pairs);
  e.raw(c.no_candidates);
  e.raw(c.booleans);
  e.raw(c.hulls);
  e.u8(static_cast<std::uint8_t>(f.state));
  e.area(f.area);
  e.area(f.exposed_area);
  e.area(f.hidden_area);
  e.pieces(f.exposed);
  e.pieces(f.hidden);
  e.u32(f.occluders.size());
  for (int j : f.occluders) e.raw(static_cast<std::int32_t>(j));
  e.end(at);
}

// ------------------------------------------------------------------------------- decoding

class Decoder {
 public:
  Decoder(const char* p, const char* end) : p_(p), end_(end) {}
  template <class T>
  T raw() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, p_, sizeof v);
    p_ += sizeof v;
    return v;
  }
  std::uint8_t u8() { return raw<std::uint8_t>(); }
  std::size_t u32() { return raw<std::uint32_t>(); }
  void mpz(mpz_ptr z) {
    const std::int32_t size = raw<std::int32_t>();
    const std::size_t n = static_cast<std::size_t>(size < 0 ? -static_cast<long long>(size) : size);
    need(n * sizeof(mp_limb_t));
    if (n == 0) {
      mpz_set_ui(z, 0);
      return;
    }
    std::memcpy(mpz_limbs_write(z, static_cast<mp_size_t>(n)), p_, n * sizeof(mp_limb_t));
    mpz_limbs_finish(z, size);
    p_ += n * sizeof(mp_limb_t);
  }
  mpq_class rational() {
    mpq_class q;
    mpz(mpq_numref(q.get_mpq_t()));
    mpz(mpq_denref(q.get_mpq_t()));
    return q;
  }
  FT ft() { return FT(rational()); }
  ExactArea area() {
    ExactArea a;
    a.planar = ft();
    a.scale_sq = ft();
    return a;
  }
  Point2 point() {
    mpq_class x = rational(), y = rational();
    // A leaf holding the exact point (its interval computed from it): no lazy DAG to evaluate.
    return Point2(Point2::Rep(ExactPoint(std::move(x), std::move(y))));
  }
  Polygon2 ring() {
    const std::size_t n = u32();
    std::vector<Point2> v;
    v.reserve(n);
    for (std::size_t k = 0; k < n; ++k) v.push_back(point());
    return Polygon2(v.begin(), v.end());
  }
  std::vector<PolygonWithHoles2> pieces() {
    std::vector<PolygonWithHoles2> ps(u32());
    for (auto& p : ps) {
      Polygon2 outer = ring();
      std::vector<Polygon2> holes(u32());
      for (auto& h : holes) h = ring();
      p = PolygonWithHoles2(outer, holes.begin(), holes.end());
    }
    return ps;
  }
  bool at_end() const { return p_ == end_; }

 private:
  void need(std::size_t n) const {
    if (static_cast<std::size_t>(end_ - p_) < n) throw std::runtime_error("light pass worker: truncated frame");
  }
  const char* p_;
  const char* end_;
};

// One 'R' frame's payload into faces[i]; returns i.
int decode(Decoder& d, std::vector<FaceOcclusion>& faces, ReceiverCounts& c) {
  const int i = d.raw<std::int32_t>();
  if (i < 0 || static_cast<std::size_t>(i) >= faces.size())
    throw std::runtime_error("light pass worker: a result for face " + std::to_string(i) + ", which does not exist");
  c.exact_pairs += d.raw<long long>();
  c.no_candidates += d.raw<long long>();
  c.booleans += d.raw<long long>();
  c.hulls += d.raw<long long>();
  FaceOcclusion& f = faces[static_cast<std::size_t>(i)];
  f.state = static_cast<FaceState>(d.u8());
  f.area = d.area();
  f.exposed_area = d.area();
  f.hidden_area = d.area();
  f.exposed = d.pieces();
  f.hidden = d.pieces();
  f.occluders.resize(d.u32());
  for (int& j : f.occluders) j = d.raw<std::int32_t>();
  if (!d.at_end()) throw std::runtime_error("light pass worker: a longer frame than its contents");
  return i;
}

// ------------------------------------------------------------------------------- the worker

// The receivers still to hand out, shared by the workers (an anonymous shared mapping).
struct Schedule {
  std::atomic<long long> next{0};
};
static_assert(std::atomic<long long>::is_always_lock_free, "the schedule's counter is shared across processes");

// Guided chunks: a share of what is left, so that the last chunks are small and no worker
// waits long for another at the end.
bool next_chunk(Schedule& s, long long total, int jobs, long long& begin, long long& end) {
  long long b = s.next.load();
  for (;;) {
    if (b >= total) return false;
    const long long n = std::max<long long>(1, (total - b) / (8LL * jobs));
    if (s.next.compare_exchange_weak(b, b + n)) {
      begin = b;
      end = b + n;
      return true;
    }
  }
}

bool write_all(int fd, const std::string& s) {
  const char* p = s.data();
  std::size_t left = s.size();
  while (left > 0) {
    const ssize_t w = write(fd, p, left);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    left -= static_cast<std::size_t>(w);
  }
  return true;
}

[[noreturn]] void worker_main(int k, int fd, pid_t parent, Schedule& sched, const std::vector<int>& receivers,
                              int jobs, const std::function<ReceiverCounts(int, FaceOcclusion&)>& work,
                              std::vector<FaceOcclusion>& faces, const std::function<void(int, int)>& hook) {
  // A crash must end the worker: drop handlers the parent installed (a test framework's, say).
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGPIPE, SIGINT, SIGTERM}) std::signal(sig, SIG_DFL);
  // Die with the parent (and do not start if it is already gone).
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(1);
  Encoder e;
  double encode_s = 0;
  auto flush = [&] {
    if (!write_all(fd, e.out)) _exit(1);  // the parent is gone
    e.out.clear();
  };
  try {
    const long long total = static_cast<long long>(receivers.size());
    long long b = 0, en = 0;
    auto last = Clock::now();
    while (next_chunk(sched, total, jobs, b, en)) {
      for (long long r = b; r < en; ++r) {
        const int i = receivers[static_cast<std::size_t>(r)];
        if (hook) hook(k, i);
        FaceOcclusion& f = faces[static_cast<std::size_t>(i)];
        const ReceiverCounts c = work(i, f);
        const auto te = Clock::now();
        encode(e, i, c, f);
        f = FaceOcclusion();  // sent: this copy is not needed any more
        const auto now = Clock::now();
        encode_s += std::chrono::duration<double>(now - te).count();
        // Send often enough for the parent's progress and to keep both sides busy.
        if (e.out.size() > (1u << 20) || now - last > std::chrono::milliseconds(50)) {
          flush();
          last = now;
        }
      }
    }
    const std::size_t at = e.begin('D');
    e.raw(encode_s);
    e.end(at);
    flush();
  } catch (const std::exception& ex) {
    const std::size_t at = e.begin('E');
    e.out.append(ex.what());
    e.end(at);
    write_all(fd, e.out);
    _exit(1);
  } catch (...) {
    const std::size_t at = e.begin('E');
    e.out.append("unknown exception");
    e.end(at);
    write_all(fd, e.out);
    _exit(1);
  }
  close(fd);
  _exit(0);
}

// ------------------------------------------------------------------------------- the parent

struct Worker {
  pid_t pid = -1;
  int fd = -1;
  std::string buf;
  std::size_t pos = 0;
  bool done = false, eof = false, reaped = false;
  int status = 0;
  std::string error;  // from an 'E' frame
};

// Kills and reaps what is left of the workers however run_workers ends (no zombie, no orphan).
struct Crew {
  std::vector<Worker> w;
  void* shared = MAP_FAILED;
  ~Crew() {
    for (auto& x : w)
      if (x.pid > 0 && !x.reaped) kill(x.pid, SIGKILL);
    reap();
    for (auto& x : w)
      if (x.fd >= 0) close(x.fd);
    if (shared != MAP_FAILED) munmap(shared, sizeof(Schedule));
  }
  void reap() {
    for (auto& x : w) {
      if (x.pid <= 0 || x.reaped) continue;
      while (waitpid(x.pid, &x.status, 0) < 0 && errno == EINTR) {
      }
      x.reaped = true;
    }
  }
};

std::string describe(const Worker& x, int k, int jobs) {
  std::string s = "light pass: worker " + std::to_string(k + 1) + " of " + std::to_string(jobs) + " (pid " +
                  std::to_string(x.pid) + ") ";
  if (!x.error.empty()) return s + "failed: " + x.error;
  if (WIFSIGNALED(x.status)) {
    const int sig = WTERMSIG(x.status);
    const char* name = strsignal(sig);
    return s + "was killed by signal " + std::to_string(sig) + " (" + (name ? name : "?") + ")";
  }
  if (WIFEXITED(x.status))
    return s + "exited with status " + std::to_string(WEXITSTATUS(x.status)) + " before sending all its results";
  return s + "ended before sending all its results";
}

}  // namespace

int available_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  const long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? static_cast<int>(n) : 1;
}

int thread_count() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.compare(0, 8, "Threads:") == 0) return std::max(1, std::atoi(line.c_str() + 8));
  return 1;
}

int worker_count(int jobs, long long receivers, long long work, long long min_work) {
  long long n = jobs > 0 ? jobs : available_cores();
  n = std::min(n, receivers);
  if (n < 2 || work < min_work) return 1;
  if (thread_count() > 1) return 1;  // fork would copy only this thread (workers.h)
  return static_cast<int>(n);
}

WorkerRun run_workers(const std::vector<int>& receivers, int jobs,
                      const std::function<ReceiverCounts(int, FaceOcclusion&)>& work,
                      std::vector<FaceOcclusion>& faces,
                      const std::function<void(long long, long long)>& progress,
                      const std::function<void(int, int)>& hook) {
  WorkerRun run;
  Crew crew;
  crew.shared = mmap(nullptr, sizeof(Schedule), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (crew.shared == MAP_FAILED) throw std::runtime_error(std::string("light pass: mmap: ") + std::strerror(errno));
  Schedule& sched = *new (crew.shared) Schedule();
  std::cout.flush();
  std::cerr.flush();
  const pid_t parent = getpid();
  for (int k = 0; k < jobs; ++k) {
    int fd[2];
    if (pipe(fd) != 0) throw std::runtime_error(std::string("light pass: pipe: ") + std::strerror(errno));
    const pid_t pid = fork();
    if (pid < 0) {
      const int err = errno;
      close(fd[0]);
      close(fd[1]);
      throw std::runtime_error(std::string("light pass: fork: ") + std::strerror(err));
    }
    if (pid == 0) {
      close(fd[0]);
      for (auto& x : crew.w) close(x.fd);  // the other workers' pipes are the parent's
      worker_main(k, fd[1], parent, sched, receivers, jobs, work, faces, hook);
    }
    close(fd[1]);
    fcntl(fd[0], F_SETPIPE_SZ, 1 << 20);  // fewer wake-ups; a failure only costs those
    Worker x;
    x.pid = pid;
    x.fd = fd[0];
    crew.w.push_back(std::move(x));
  }

  const long long total = static_cast<long long>(receivers.size());
  const long long step = std::max<long long>(1, total / 100);
  long long done = 0, reported = 0;
  int failed = -1;
  std::vector<pollfd> pfd;
  std::vector<int> who;
  std::vector<char> chunk(1 << 20);
  while (failed < 0) {
    pfd.clear();
    who.clear();
    for (int k = 0; k < jobs; ++k)
      if (!crew.w[k].eof) {
        pfd.push_back({crew.w[k].fd, POLLIN, 0});
        who.push_back(k);
      }
    if (pfd.empty()) break;
    if (poll(pfd.data(), pfd.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("light pass: poll: ") + std::strerror(errno));
    }
    for (std::size_t p = 0; p < pfd.size() && failed < 0; ++p) {
      if (!(pfd[p].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Worker& x = crew.w[who[p]];
      const ssize_t n = read(x.fd, chunk.data(), chunk.size());
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        x.eof = true;
        if (!x.done) failed = who[p];
        continue;
      }
      x.buf.append(chunk.data(), static_cast<std::size_t>(n));
      // Every complete frame.
      const auto td = Clock::now();
      for (;;) {
        std::uint32_t len;
        if (x.buf.size() - x.pos < sizeof len) break;
        std::memcpy(&len, x.buf.data() + x.pos, sizeof len);
        if (x.buf.size() - x.pos - sizeof len < len) break;
        const char* f = x.buf.data() + x.pos + sizeof len;
        x.pos += sizeof len + len;
        if (len == 0) throw std::runtime_error("light pass worker: an empty frame");
        Decoder d(f + 1, f + len);
        if (f[0] == 'R') {
          decode(d, faces, run.counts);
          ++done;
        } else if (f[0] == 'D') {
          run.seconds_encode += d.raw<double>();
          x.done = true;
        } else if (f[0] == 'E') {
          x.error.assign(f + 1, len - 1);
          failed = who[p];
          break;
        } else {
          throw std::runtime_error("light pass worker: an unknown frame");
        }
      }
      if (x.pos > (1u << 20) || x.pos == x.buf.size()) {
        x.buf.erase(0, x.pos);
        x.pos = 0;
      }
      run.seconds_decode += since(td);
      if (progress && done > reported && (done / step > reported / step || done == total)) {
        progress(done, total);
        reported = done;
      }
    }
  }
  if (failed >= 0) {
    for (int k = 0; k < jobs; ++k)
      if (k != failed) kill(crew.w[k].pid, SIGKILL);
    crew.reap();
    throw std::runtime_error(describe(crew.w[failed], failed, jobs));
  }
  crew.reap();
  for (int k = 0; k < jobs; ++k) {
    const Worker& x = crew.w[k];
    if (!WIFEXITED(x.status) || WEXITSTATUS(x.status) != 0) throw std::runtime_error(describe(x, k, jobs));
  }
  if (done != total)
    throw std::runtime_error("light pass: the workers sent " + std::to_string(done) + " of " + std::to_string(total) +
                             " receivers");
  return run;
}

}  // namespace sciagraph::detail
