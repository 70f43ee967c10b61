// light/workers.cpp — forked worker processes for the light pass's exact per-receiver work
// (workers.h has the contract, docs/pipeline.md "Workers" the reasons and the measurements).
//
// The wire: each worker writes frames [u32 length][u8 type][payload] to its own pipe:
//   'R' one receiver: i32 face, 4 × i64 counts, then the FaceOcclusion (below);
//   'E' the worker failed: its exception's message (then it exits 1);
//   'D' the worker is done: f64 seconds spent encoding.
// A FaceOcclusion: u8 state; area, exposed_area, hidden_area as (planar, scale_sq); the exposed
// then the hidden pieces (u32 count; each: outer ring, u32 hole count, holes; a ring: u32 n, n
// points); u32 n, n × i32 occluders. A number: a tag, then for kValue its rational; kFacePlanar
// and kFaceScale stand for the face's own area fields, which the parent has (the same handle as
// before the work: nothing to evaluate or send). A point: kDoublePoint and two f64 when its
// enclosure is one double each way (that is its exact value: no rationals, and no exact
// evaluation when the approximation says so already), else kExactPoint, its interval box
// (4 × f64, the one Epeck derives from the exact value) and two rationals. A rational: numerator then
// denominator, each an i32 signed limb count (GMP's _mp_size) and its limbs as in memory — the
// same machine and binary on both ends, so no byte order or limb size question, and no
// canonicalization on the way back: GMP keeps every mpq_class in lowest terms, and those are
// the bits that are copied. Measured (400,000 rationals of 2.6 limbs): raw limbs encode 0.07 s,
// decode 0.10 s; mpz_export 0.20 / 0.18 s; base-32 strings 0.19 / 0.30 s.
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
#include <deque>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace sciagraph::detail {

namespace {

using Clock = std::chrono::steady_clock;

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
using ApproxPoint = Kernel::Approximate_kernel::Point_2;
using PointRep = CGAL::Lazy_rep_0<ApproxPoint, ExactPoint, Kernel::E2A>;

enum : std::uint8_t { kValue = 0, kFacePlanar = 1, kFaceScale = 2 };
enum : std::uint8_t { kExactPoint = 0, kDoublePoint = 1 };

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
  // A number: one of the face's own area fields (`face`, as before the work), or its value (the
  // pass's areas are exact leaves: kernel.h area_leaf).
  void number(const FT& x, const ExactArea& face) {
    if (x.identical(face.planar)) return u8(kFacePlanar);
    if (x.identical(face.scale_sq)) return u8(kFaceScale);
    u8(kValue);
    rational(CGAL::exact(x));
  }
  void area(const ExactArea& a, const ExactArea& face) {
    number(a.planar, face);
    number(a.scale_sq, face);
  }
  void ring(const Polygon2& p) {
    u32(p.size());
    auto doubles = [](const ApproxPoint& a) { return a.x().is_point() && a.y().is_point(); };
    for (const Point2& v : p.vertices()) {
      // A point whose enclosure is one double is that double: two doubles. Otherwise the exact
      // point first, whose interval is then the tightest (and may turn out to be one double).
      if (!doubles(CGAL::approx(v))) CGAL::exact(v);
      const ApproxPoint& a = CGAL::approx(v);
      if (doubles(a)) {
        u8(kDoublePoint);
        raw(a.x().inf());
        raw(a.y().inf());
        continue;
      }
      const ExactPoint& e = CGAL::exact(v);
      u8(kExactPoint);
      raw(a.x().inf());
      raw(a.x().sup());
      raw(a.y().inf());
      raw(a.y().sup());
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

// `face`: the receiver's area as it was before the work.
void encode(Encoder& e, int i, const ReceiverCounts& c, const FaceOcclusion& f, const ExactArea& face) {
  const std::size_t at = e.begin('R');
  e.raw(static_cast<std::int32_t>(i));
  e.raw(c.exact_pairs);
  e.raw(c.no_candidates);
  e.raw(c.booleans);
  e.raw(c.hulls);
  e.u8(static_cast<std::uint8_t>(f.state));
  e.area(f.area, face);
  e.area(f.exposed_area, face);
  e.area(f.hidden_area, face);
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
  FT number(const ExactArea& face) {
    switch (u8()) {
      case kFacePlanar: return face.planar;
      case kFaceScale: return face.scale_sq;
      case kValue: return FT(rational());
    }
    throw std::runtime_error("light pass worker: an unknown number tag");
  }
  ExactArea area(const ExactArea& face) {
    ExactArea a;
    a.planar = number(face);
    a.scale_sq = number(face);
    return a;
  }
  Point2 point() {
    const std::uint8_t tag = u8();
    if (tag == kDoublePoint) {
      const double x = raw<double>(), y = raw<double>();
      return Point2(x, y);  // a leaf of two doubles (its rationals made only if ever asked for)
    }
    if (tag != kExactPoint) throw std::runtime_error("light pass worker: an unknown point tag");
    const double xi = raw<double>(), xs = raw<double>(), yi = raw<double>(), ys = raw<double>();
    mpq_class x = rational(), y = rational();
    // A leaf holding the exact point and its interval box: no lazy DAG to evaluate, no interval
    // to recompute.
    using I = CGAL::Interval_nt<false>;
    return Point2(Point2::Rep(new PointRep(ApproxPoint(I(xi, xs), I(yi, ys)), ExactPoint(std::move(x), std::move(y)))));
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
  const ExactArea face = f.area;  // as the worker had it before its work
  f.area = d.area(face);
  f.exposed_area = d.area(face);
  f.hidden_area = d.area(face);
  f.exposed = d.pieces();
  f.hidden = d.pieces();
  f.occluders.resize(d.u32());
  for (int& j : f.occluders) j = d.raw<std::int32_t>();
  if (!d.at_end()) throw std::runtime_error("light pass worker: a longer frame than its contents");
  return i;
}

// ------------------------------------------------------------------------------- the worker

double cpu_seconds() {  // of this process (single-threaded): what the work costs, however loaded the machine
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The receivers still to hand out, shared by every process (an anonymous shared mapping).
struct Schedule {
  std::atomic<long long> next{0};
};
static_assert(std::atomic<long long>::is_always_lock_free, "the schedule's counter is shared across processes");

// Guided chunks in index order (neighbouring faces share their occluders' pages): a share of
// what is left, so that the last chunks are small and no process waits long for another.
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

// Writes what the pipe takes now (the descriptor is non-blocking) and drops it from `out`; the
// worker keeps computing while the parent is busy. False when the parent is gone.
bool write_some(int fd, std::string& out) {
  std::size_t sent = 0;
  while (sent < out.size()) {
    const ssize_t w = write(fd, out.data() + sent, out.size() - sent);
    if (w > 0) {
      sent += static_cast<std::size_t>(w);
      continue;
    }
    if (w < 0 && errno == EINTR) continue;
    if (w < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
    return false;
  }
  out.erase(0, sent);
  return true;
}

// Everything, waiting for the pipe.
bool write_all(int fd, std::string& out) {
  while (!out.empty()) {
    if (!write_some(fd, out)) return false;
    if (out.empty()) break;
    pollfd p{fd, POLLOUT, 0};
    if (poll(&p, 1, -1) < 0 && errno != EINTR) return false;
  }
  return true;
}

struct WorkerArgs {
  Schedule& sched;
  const std::vector<int>& receivers;
  int jobs;
  const std::function<ReceiverCounts(int, FaceOcclusion&)>& work;
  std::vector<FaceOcclusion>& faces;
  const std::function<void(int, int)>& hook;
};

void send_error(int fd, Encoder& e, const char* what) {
  const std::size_t at = e.begin('E');
  e.out.append(what);
  e.end(at);
  write_all(fd, e.out);
}

[[noreturn]] void worker_main(int k, int fd, pid_t parent, const WorkerArgs& a) {
  // A crash must end the worker: drop handlers the parent installed (a test framework's, say).
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGPIPE, SIGINT, SIGTERM}) std::signal(sig, SIG_DFL);
  // Die with the parent (and do not start if it is already gone).
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(1);
  fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK);
  Encoder e;
  double encode_s = 0;
  auto* kept = new std::deque<FaceOcclusion>;  // never destroyed: the worker ends in _exit
  try {
    if (a.hook) a.hook(k, -1);
    const long long total = static_cast<long long>(a.receivers.size());
    long long b = 0, en = 0;
    auto last = Clock::now();
    while (next_chunk(a.sched, total, a.jobs, b, en)) {
      for (long long r = b; r < en; ++r) {
        const int i = a.receivers[static_cast<std::size_t>(r)];
        if (a.hook) a.hook(k, i);
        // The result goes to a FaceOcclusion of this worker's own memory, not into the parent's
        // map (each of whose pages it wrote to was a copy-on-write fault: 2,000 of them on the
        // 4,000-site city); only the face's area is copied in (its handles: kFacePlanar).
        const FaceOcclusion& given = a.faces[static_cast<std::size_t>(i)];
        FaceOcclusion& f = kept->emplace_back();
        f.state = given.state;
        f.area = given.area;
        const ReceiverCounts c = a.work(i, f);
        const auto t0 = Clock::now();  // not the CPU clock: a system call, twice per receiver
        encode(e, i, c, f, given.area);
        // Sent, and left as it is: destroying it (its lazy DAGs, back to the scene's nodes) cost
        // the worker 10 % of its time and wrote to pages of the parent's heap (each a copy).
        encode_s += std::chrono::duration<double>(Clock::now() - t0).count();
        // Send often enough for the parent's progress.
        const auto now = Clock::now();
        if (e.out.size() > (1u << 16) || now - last > std::chrono::milliseconds(20)) {
          if (!write_some(fd, e.out)) _exit(1);  // the parent is gone
          last = now;
        }
      }
    }
    const std::size_t at = e.begin('D');
    e.raw(encode_s);
    e.end(at);
    if (!write_all(fd, e.out)) _exit(1);
  } catch (const std::exception& ex) {
    send_error(fd, e, ex.what());
    _exit(1);
  } catch (...) {
    send_error(fd, e, "unknown exception");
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
  std::vector<Worker> w;  // w[0] is this process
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
  std::string s = "light pass: worker process " + std::to_string(k) + " of " + std::to_string(jobs - 1) + " (pid " +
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

// The parent's side: reads what the workers sent and rebuilds it into `faces`.
class Collector {
 public:
  Collector(Crew& crew, std::vector<FaceOcclusion>& faces, WorkerRun& run) : crew_(crew), faces_(faces), run_(run) {}
  long long received = 0;  // receivers rebuilt
  int failed = -1;         // the first worker that failed

  /// Reads and decodes what is there; waits up to `timeout_ms` (-1: until something comes).
  /// Returns false when every worker has ended (or one failed).
  bool drain(int timeout_ms) {
    pfd_.clear();
    who_.clear();
    for (std::size_t k = 1; k < crew_.w.size(); ++k)
      if (!crew_.w[k].eof) {
        pfd_.push_back({crew_.w[k].fd, POLLIN, 0});
        who_.push_back(static_cast<int>(k));
      }
    if (pfd_.empty() || failed >= 0) return false;
    if (poll(pfd_.data(), pfd_.size(), timeout_ms) < 0) {
      if (errno == EINTR) return true;
      throw std::runtime_error(std::string("light pass: poll: ") + std::strerror(errno));
    }
    for (std::size_t p = 0; p < pfd_.size() && failed < 0; ++p)
      if (pfd_[p].revents & (POLLIN | POLLHUP | POLLERR)) read_from(who_[p]);
    return failed < 0;
  }

 private:
  void read_from(int k) {
    Worker& x = crew_.w[static_cast<std::size_t>(k)];
    const ssize_t n = read(x.fd, chunk_.data(), chunk_.size());
    if (n < 0 && errno == EINTR) return;
    if (n <= 0) {
      x.eof = true;
      if (!x.done) failed = k;
      return;
    }
    x.buf.append(chunk_.data(), static_cast<std::size_t>(n));
    const double c0 = cpu_seconds();
    for (;;) {  // every complete frame
      std::uint32_t len;
      if (x.buf.size() - x.pos < sizeof len) break;
      std::memcpy(&len, x.buf.data() + x.pos, sizeof len);
      if (x.buf.size() - x.pos - sizeof len < len) break;
      const char* f = x.buf.data() + x.pos + sizeof len;
      x.pos += sizeof len + len;
      if (len == 0) throw std::runtime_error("light pass worker: an empty frame");
      Decoder d(f + 1, f + len);
      if (f[0] == 'R') {
        decode(d, faces_, run_.counts);
        ++received;
      } else if (f[0] == 'D') {
        run_.seconds_encode += d.raw<double>();
        x.done = true;
      } else if (f[0] == 'E') {
        x.error.assign(f + 1, len - 1);
        failed = k;
        break;
      } else {
        throw std::runtime_error("light pass worker: an unknown frame");
      }
    }
    if (x.pos > (1u << 20) || x.pos == x.buf.size()) {
      x.buf.erase(0, x.pos);
      x.pos = 0;
    }
    run_.seconds_decode += cpu_seconds() - c0;
  }

  Crew& crew_;
  std::vector<FaceOcclusion>& faces_;
  WorkerRun& run_;
  std::vector<pollfd> pfd_;
  std::vector<int> who_;
  std::vector<char> chunk_ = std::vector<char>(1 << 20);
};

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
                      const std::function<void(int, int)>& hook, const std::vector<int>& here_first) {
  WorkerRun run;
  Crew crew;
  crew.shared = mmap(nullptr, sizeof(Schedule), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (crew.shared == MAP_FAILED) throw std::runtime_error(std::string("light pass: mmap: ") + std::strerror(errno));
  Schedule& sched = *new (crew.shared) Schedule();
  const WorkerArgs args{sched, receivers, jobs, work, faces, hook};
  std::cout.flush();
  std::cerr.flush();
  const pid_t parent = getpid();
  crew.w.emplace_back();  // this process
  for (int k = 1; k < jobs; ++k) {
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
      for (auto& x : crew.w)
        if (x.fd >= 0) close(x.fd);  // the other workers' pipes are the parent's
      worker_main(k, fd[1], parent, args);
    }
    close(fd[1]);
    fcntl(fd[0], F_SETPIPE_SZ, 1 << 20);  // fewer wake-ups; a failure only costs those
    Worker x;
    x.pid = pid;
    x.fd = fd[0];
    crew.w.push_back(std::move(x));
  }

  // This process works too, and collects between its receivers (at most every millisecond).
  Collector col(crew, faces, run);
  const long long total = static_cast<long long>(receivers.size());
  const long long all = total + static_cast<long long>(here_first.size());
  const long long step = std::max<long long>(1, all / 100);
  long long here = 0, reported = 0;
  auto report = [&] {
    const long long done = here + col.received;
    if (progress && done > reported && (done / step > reported / step || done == all)) {
      progress(done, all);
      reported = done;
    }
  };
  long long b = 0, en = 0;
  auto last = Clock::now();
  for (const int i : here_first) {
    if (col.failed >= 0) break;
    run.counts += work(i, faces[static_cast<std::size_t>(i)]);
    ++here;
    col.drain(0);
    last = Clock::now();
    report();
  }
  while (col.failed < 0 && next_chunk(sched, total, jobs, b, en)) {
    for (long long r = b; r < en && col.failed < 0; ++r) {
      const int i = receivers[static_cast<std::size_t>(r)];
      run.counts += work(i, faces[static_cast<std::size_t>(i)]);
      ++here;
      const auto now = Clock::now();
      if (now - last > std::chrono::milliseconds(1)) {
        col.drain(0);
        last = now;
      }
      report();
    }
  }
  while (col.drain(-1)) report();
  if (col.failed >= 0) {
    for (std::size_t k = 1; k < crew.w.size(); ++k)
      if (static_cast<int>(k) != col.failed) kill(crew.w[k].pid, SIGKILL);
    crew.reap();
    throw std::runtime_error(describe(crew.w[static_cast<std::size_t>(col.failed)], col.failed, jobs));
  }
  crew.reap();
  for (std::size_t k = 1; k < crew.w.size(); ++k) {
    const Worker& x = crew.w[k];
    if (!WIFEXITED(x.status) || WEXITSTATUS(x.status) != 0)
      throw std::runtime_error(describe(x, static_cast<int>(k), jobs));
  }
  report();
  if (here + col.received != all)
    throw std::runtime_error("light pass: " + std::to_string(here + col.received) + " of " + std::to_string(all) +
                             " receivers done");
  return run;
}

}  // namespace sciagraph::detail
