// Run time against error (see accuracy.h).
#include "sciagraph/check/accuracy.h"
#include "sciagraph/io/xml.h"

#include "sciagraph/check/selftest.h"
#include "sciagraph/core/generate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <ostream>
#include <random>
#include <sstream>

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

namespace sciagraph {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

Vec3d lift_double(const Face& f, const Point2& p) {
  const Point3 q = f.lift(p);
  return {to_double(q.x()), to_double(q.y()), to_double(q.z())};
}

std::string light_name(const Scene& scene, int light) {
  const Light& l = scene.lights.at(static_cast<std::size_t>(light));
  return l.name.empty() ? (l.is_sun() ? "sun" : "point") : l.name;
}

}  // namespace

Reference make_reference(const Scene& scene, int light, const AccuracyOptions& opt) {
  Reference ref;
  const auto t0 = Clock::now();
  OcclusionOptions oo;
  oo.jobs = opt.jobs;
  ref.map = compute_shadows(scene, light, oo);
  ref.seconds = since(t0);
  const Light& L = scene.lights.at(static_cast<std::size_t>(light));
  std::mt19937 rng(opt.seed);
  for (std::size_t i = 0; i < scene.faces.size(); ++i) {
    const Face& f = scene.faces[i];
    const FaceOcclusion& fs = ref.map.faces[i];
    ref.hidden_area.push_back(fs.hidden_area.value());
    ref.face_area.push_back(fs.area.value());
    for (const Point2& c : sample_face(f, opt.points_per_face, rng)) {
      SamplePoint sp;
      sp.face = static_cast<int>(i);
      sp.chart = c;
      if (fs.state == FaceState::Facing) {
        const int where = locate(fs.hidden, c);
        if (where == 0) {
          ++ref.on_boundary;
          continue;
        }
        sp.shadow = where > 0;
      } else {
        sp.shadow = true;  // attached or edge-on: wholly in shadow
      }
      sp.p = lift_double(f, c);
      ref.points.push_back(std::move(sp));
    }
  }
  // The exact oracle re-decides an evenly spread subset.
  const std::size_t n = ref.points.size();
  const std::size_t k = std::min<std::size_t>(n, static_cast<std::size_t>(std::max(0, opt.oracle_points)));
  for (std::size_t j = 0; j < k; ++j) {
    const SamplePoint& sp = ref.points[j * n / k];
    ++ref.oracle_checked;
    if (oracle_in_shadow(scene, sp.face, sp.chart, L) != sp.shadow) ++ref.oracle_disagreements;
  }
  return ref;
}

bool AccuracyRow::wrong(double tol) const {
  if (status != "ok") return true;
  return misclassified > 0 || max_face_error > tol;
}

namespace {

AccuracyRow base_row(const Scene& scene, const Reference& ref) {
  AccuracyRow r;
  r.light = light_name(scene, ref.map.light >= 0 ? ref.map.light : 0);
  r.faces = static_cast<int>(scene.faces.size());
  for (double a : ref.hidden_area) r.shadow_exact += a;
  return r;
}

}  // namespace

AccuracyRow exact_row(const Scene& scene, const Reference& ref) {
  AccuracyRow r = base_row(scene, ref);
  r.method = "exact";
  r.engine = "epeck";
  r.parameter = "jobs=" + std::to_string(ref.map.stats.jobs);  // the processes that did the work
  r.seconds = ref.seconds;
  r.shadow_estimated = r.shadow_exact;
  r.points = ref.oracle_checked;
  r.misclassified = ref.oracle_disagreements;
  return r;
}

AccuracyRow measure(const Scene& scene, const baselines::FloatScene& fs, int light, const Reference& ref,
                    baselines::Method& method) {
  AccuracyRow r = base_row(scene, ref);
  r.method = method.name();
  r.parameter = method.parameter();
  r.parameter_value = method.parameter_value();
  const auto t0 = Clock::now();
  method.run(scene, fs, scene.lights.at(static_cast<std::size_t>(light)));
  r.seconds = since(t0);
  r.engine = method.engine();
  r.exceptions = method.exceptions();
  const auto msgs = method.messages();
  if (!msgs.empty()) r.message = msgs.front();
  const std::vector<double>& est = method.shadow_areas();
  double sum_abs = 0, sum_area = 0, sum_err = 0, exact_counted = 0;  // over the answered faces
  int counted = 0;
  for (std::size_t i = 0; i < ref.hidden_area.size(); ++i) {
    const double e = i < est.size() ? est[i] : std::numeric_limits<double>::quiet_NaN();
    if (!std::isfinite(e)) {
      ++r.nan_faces;
      continue;
    }
    const double d = std::abs(e - ref.hidden_area[i]);
    const double fe = ref.face_area[i] > 0 ? d / ref.face_area[i] : 0;
    r.shadow_estimated += e;
    exact_counted += ref.hidden_area[i];
    sum_abs += d;
    sum_area += ref.face_area[i];
    sum_err += fe;
    r.max_face_error = std::max(r.max_face_error, fe);
    ++counted;
  }
  r.mean_face_error = counted ? sum_err / counted : 0;
  r.total_error = exact_counted > 0 ? std::abs(r.shadow_estimated - exact_counted) / exact_counted
                                    : (sum_area > 0 ? sum_abs / sum_area : 0);
  for (const SamplePoint& sp : ref.points) {
    ++r.points;
    if (method.in_shadow(sp.face, sp.p) != sp.shadow) ++r.misclassified;
  }
  if (r.nan_faces > 0) r.status = "partial";
  if (counted == 0 && !ref.hidden_area.empty()) r.status = "exception";
  return r;
}

// ------------------------------------------------------------------------- child processes

namespace {

// One field per line; strings have their newlines replaced.
std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

std::string serialize(const AccuracyRow& r) {
  std::ostringstream o;
  o << std::setprecision(17);
  o << one_line(r.scene) << "\n" << one_line(r.light) << "\n" << one_line(r.method) << "\n"
    << one_line(r.engine) << "\n" << one_line(r.parameter) << "\n" << one_line(r.status) << "\n"
    << one_line(r.message) << "\n";
  o << r.parameter_value << " " << r.faces << " " << r.seconds << " " << r.shadow_exact << " "
    << r.shadow_estimated << " " << r.total_error << " " << r.mean_face_error << " " << r.max_face_error << " "
    << r.points << " " << r.misclassified << " " << r.exceptions << " " << r.nan_faces << "\n";
  return o.str();
}

bool deserialize(const std::string& text, AccuracyRow& r) {
  std::istringstream in(text);
  std::string* s[] = {&r.scene, &r.light, &r.method, &r.engine, &r.parameter, &r.status, &r.message};
  for (std::string* p : s)
    if (!std::getline(in, *p)) return false;
  // Doubles printed as "nan" or "inf" are not read back by operator>>: parse each token.
  std::string tok[12];
  for (auto& t : tok)
    if (!(in >> t)) return false;
  auto num = [](const std::string& t) { return std::strtod(t.c_str(), nullptr); };
  r.parameter_value = num(tok[0]);
  r.faces = static_cast<int>(num(tok[1]));
  r.seconds = num(tok[2]);
  r.shadow_exact = num(tok[3]);
  r.shadow_estimated = num(tok[4]);
  r.total_error = num(tok[5]);
  r.mean_face_error = num(tok[6]);
  r.max_face_error = num(tok[7]);
  r.points = std::stoll(tok[8]);
  r.misclassified = std::stoll(tok[9]);
  r.exceptions = std::stoll(tok[10]);
  r.nan_faces = std::stoll(tok[11]);
  return true;
}

}  // namespace

AccuracyRow run_isolated(const std::function<AccuracyRow()>& fn, const AccuracyRow& fallback, double seconds_limit) {
  auto failed = [&](const std::string& status, const std::string& msg) {
    AccuracyRow r = fallback;
    r.status = status;
    r.message = msg;
    r.seconds = std::numeric_limits<double>::quiet_NaN();
    return r;
  };
  // For a debugger: SCIAGRAPH_BENCH_IN_PROCESS=1 runs every measurement in this process.
  if (const char* e = std::getenv("SCIAGRAPH_BENCH_IN_PROCESS"); e && *e && *e != '0') return fn();
  int fd[2];
  if (pipe(fd) != 0) return fn();
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = fork();
  if (pid < 0) {
    close(fd[0]);
    close(fd[1]);
    return fn();
  }
  if (pid == 0) {
    close(fd[0]);
    // A crash must end the child: drop handlers the parent installed (a test framework's, say).
    for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) std::signal(sig, SIG_DFL);
    std::string out;
    try {
      out = serialize(fn());
    } catch (const std::exception& e) {
      out = serialize(failed("exception", e.what()));
    }
    const char* p = out.data();
    std::size_t left = out.size();
    while (left > 0) {
      const ssize_t w = write(fd[1], p, left);
      if (w <= 0) break;
      p += w;
      left -= static_cast<std::size_t>(w);
    }
    close(fd[1]);
    _exit(0);
  }
  close(fd[1]);
  std::string text;
  const auto t0 = Clock::now();
  bool timed_out = false;
  char buf[4096];
  for (;;) {
    const double left = seconds_limit - since(t0);
    if (left <= 0) {
      timed_out = true;
      break;
    }
    pollfd pf{fd[0], POLLIN, 0};
    const int pr = poll(&pf, 1, static_cast<int>(std::min(left, 1.0) * 1000) + 1);
    if (pr < 0 && errno != EINTR) break;
    if (pr <= 0) continue;
    const ssize_t n = read(fd[0], buf, sizeof buf);
    if (n <= 0) break;  // EOF: the child finished or died
    text.append(buf, static_cast<std::size_t>(n));
  }
  close(fd[0]);
  if (timed_out) kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  if (timed_out) {
    std::ostringstream m;
    m << "no answer within " << seconds_limit << " s";
    return failed("timeout", m.str());
  }
  if (WIFSIGNALED(status)) return failed("crash", std::string("signal ") + strsignal(WTERMSIG(status)));
  AccuracyRow r;
  if (!deserialize(text, r)) return failed("crash", "the child process gave no answer");
  return r;
}

// ------------------------------------------------------------------------------- CSV / SVG

void write_csv(std::ostream& os, const std::vector<AccuracyRow>& rows) {
  auto q = [](const std::string& s) {
    std::string o = "\"";
    for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
    return o + "\"";
  };
  os << "scene,light,method,engine,parameter,faces,seconds,shadow_exact,shadow_estimated,total_error,"
        "mean_face_error,max_face_error,points,misclassified,misclassified_fraction,exceptions,nan_faces,status,"
        "message\n";
  os << std::setprecision(9);
  for (const auto& r : rows)
    os << q(r.scene) << "," << q(r.light) << "," << q(r.method) << "," << q(r.engine) << "," << q(r.parameter) << ","
       << r.faces << "," << r.seconds << "," << r.shadow_exact << "," << r.shadow_estimated << "," << r.total_error
       << "," << r.mean_face_error << "," << r.max_face_error << "," << r.points << "," << r.misclassified << ","
       << r.misclassified_fraction() << "," << r.exceptions << "," << r.nan_faces << "," << q(r.status) << ","
       << q(r.message) << "\n";
}

namespace {

struct Panel {
  double x0, y0, w, h;             // pixel box of the plot area
  double lx0, lx1, ly0, ly1;       // log10 ranges
  double px(double v) const { return x0 + (std::log10(v) - lx0) / (lx1 - lx0) * w; }
  double py(double v) const { return y0 + h - (std::log10(v) - ly0) / (ly1 - ly0) * h; }
};

// Plot labels are method names and parameters (no quotes): the escaper of every SVG writer.
std::string esc(const std::string& s) { return io::xml_escape(s); }

std::string series_key(const AccuracyRow& r) {
  return r.method == "ray-sampled" && !r.engine.empty() ? r.method + " (" + r.engine + ")" : r.method;
}

}  // namespace

using Colour = std::function<const char*(const std::string&)>;
using Value = std::function<double(const AccuracyRow&)>;

// A panel's frame: box, decade grid lines, the band for exact answers (error 0), axis titles.
void plot_axes(std::ostream& os, const Panel& P, int panel, double zero_y) {
  const double lx0 = P.lx0, lx1 = P.lx1, ly0 = P.ly0, ly1 = P.ly1;
    os << "<g>\n<rect x=\"" << P.x0 << "\" y=\"" << P.y0 << "\" width=\"" << P.w << "\" height=\"" << P.h
       << "\" fill=\"none\" stroke=\"#444\"/>\n";
    for (double e = lx0; e <= lx1 + 1e-9; e += 1) {
      const double x = P.x0 + (e - lx0) / (lx1 - lx0) * P.w;
      os << "<line x1=\"" << x << "\" y1=\"" << P.y0 << "\" x2=\"" << x << "\" y2=\"" << P.y0 + P.h
         << "\" stroke=\"#ddd\"/><text x=\"" << x << "\" y=\"" << P.y0 + P.h + 16
         << "\" text-anchor=\"middle\">1e" << e << "</text>\n";
    }
    for (double e = ly0; e <= ly1 + 1e-9; e += 1) {
      const double y = P.y0 + P.h - (e - ly0) / (ly1 - ly0) * P.h;
      os << "<line x1=\"" << P.x0 << "\" y1=\"" << y << "\" x2=\"" << P.x0 + P.w << "\" y2=\"" << y
         << "\" stroke=\"#ddd\"/><text x=\"" << P.x0 - 6 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">1e" << e
         << "</text>\n";
    }
    os << "<text x=\"" << P.x0 - 6 << "\" y=\"" << zero_y + 4 << "\" text-anchor=\"end\">0</text>\n";
    os << "<line x1=\"" << P.x0 << "\" y1=\"" << zero_y << "\" x2=\"" << P.x0 + P.w << "\" y2=\"" << zero_y
       << "\" stroke=\"#bbb\" stroke-dasharray=\"3,3\"/>\n";
    os << "<text x=\"" << P.x0 + P.w / 2 << "\" y=\"" << P.y0 + P.h + 60
       << "\" text-anchor=\"middle\">run time (s), log scale</text>\n";
    os << "<text transform=\"translate(" << P.x0 - 50 << "," << P.y0 + P.h / 2
       << ") rotate(-90)\" text-anchor=\"middle\">"
       << (panel == 0 ? "total shadow-area error |ΣŜ−ΣS|/ΣS"
                      : panel == 1 ? "mean per-face error |Ŝ−S|/A" : "misclassified sample fraction")
       << "</text>\n";
}

// One method's points in a panel (partial answers hollow), joined by a line, labelled at the ends.
void plot_series(std::ostream& os, const Panel& P, const std::vector<AccuracyRow>& rows, const std::string& k,
                 const Colour& colour, const Value& value, double zero_y) {
  std::vector<const AccuracyRow*> pts;
  for (const auto& r : rows)
    if (series_key(r) == k && std::isfinite(r.seconds) && r.seconds > 0 && std::isfinite(value(r)))
      pts.push_back(&r);
  std::sort(pts.begin(), pts.end(), [](auto a, auto b) { return a->parameter_value < b->parameter_value; });
  std::ostringstream path;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double v = value(*pts[i]);
    const double x = P.px(pts[i]->seconds), y = v > 0 ? P.py(v) : zero_y;
    path << (i ? " L" : "M") << x << " " << y;
    // A partial answer (faces without an answer, or exceptions) is drawn hollow.
    const bool partial = pts[i]->status != "ok" || pts[i]->exceptions > 0;
    os << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"3.5\" fill=\"" << (partial ? "white" : colour(k))
       << "\" stroke=\"" << colour(k) << "\" stroke-width=\"1.5\"><title>"
       << esc(k + " " + pts[i]->parameter + (partial ? " (" + pts[i]->status + ", " +
                                                         std::to_string(pts[i]->exceptions) + " exceptions)"
                                                   : std::string()))
       << "</title></circle>\n";
    if (!pts[i]->parameter.empty() && (i == 0 || i + 1 == pts.size()))
      os << "<text x=\"" << x + 5 << "\" y=\"" << y - 5 << "\" font-size=\"10\" fill=\"" << colour(k) << "\">"
         << esc(pts[i]->parameter) << "</text>\n";
  }
  if (pts.size() > 1)
    os << "<path d=\"" << path.str() << "\" fill=\"none\" stroke=\"" << colour(k) << "\" stroke-width=\"1.5\"/>\n";
}

// The key of every series, and a note on hollow points, on the right.
void plot_legend(std::ostream& os, double W, const std::vector<std::string>& keys, const Colour& colour) {
  double ly = 60;
  for (const auto& k : keys) {
    os << "<rect x=\"" << W - 180 << "\" y=\"" << ly - 9 << "\" width=\"10\" height=\"10\" fill=\"" << colour(k)
       << "\"/><text x=\"" << W - 165 << "\" y=\"" << ly << "\" font-size=\"11\">" << esc(k) << "</text>\n";
    ly += 18;
  }
  os << "<text x=\"" << W - 180 << "\" y=\"" << ly + 10 << "\" font-size=\"10\">hollow: partial answer</text>\n";
  os << "<text x=\"" << W - 180 << "\" y=\"" << ly + 24 << "\" font-size=\"10\">(exceptions, faces without</text>\n";
  os << "<text x=\"" << W - 180 << "\" y=\"" << ly + 36 << "\" font-size=\"10\">an answer)</text>\n";
}

void write_plot_svg(std::ostream& os, const std::vector<AccuracyRow>& rows, const std::string& title) {
  const double W = 1340, H = 520;
  static const char* colours[] = {"#000000", "#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2"};
  std::vector<std::string> keys;
  for (const auto& r : rows)
    if (std::find(keys.begin(), keys.end(), series_key(r)) == keys.end()) keys.push_back(series_key(r));
  const Colour colour = [&](const std::string& k) {
    const auto i = std::find(keys.begin(), keys.end(), k) - keys.begin();
    return colours[static_cast<std::size_t>(i) % 8];
  };
  double tmin = 1e300, tmax = 0;
  for (const auto& r : rows)
    if (std::isfinite(r.seconds) && r.seconds > 0) {
      tmin = std::min(tmin, r.seconds);
      tmax = std::max(tmax, r.seconds);
    }
  if (tmax <= 0) tmin = 1e-3, tmax = 1;
  const double lx0 = std::floor(std::log10(tmin)), lx1 = std::max(lx0 + 1, std::ceil(std::log10(tmax)));
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W
     << " " << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  os << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  os << "<text x=\"" << W / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" << esc(title) << "</text>\n";
  for (int panel = 0; panel < 3; ++panel) {
    const Value value = [panel](const AccuracyRow& r) {
      return panel == 0 ? r.total_error : panel == 1 ? r.mean_face_error : r.misclassified_fraction();
    };
    double emin = 1e300, emax = 0;
    for (const auto& r : rows) {
      const double v = value(r);
      if (std::isfinite(v) && v > 0) emin = std::min(emin, v), emax = std::max(emax, v);
    }
    if (emax <= 0) emin = 1e-6, emax = 1;
    const double ly0 = std::floor(std::log10(emin)), ly1 = std::max(ly0 + 1, std::ceil(std::log10(emax)));
    const Panel P{70.0 + panel * 390.0, 50, 310, 360, lx0, lx1, ly0, ly1};
    const double zero_y = P.y0 + P.h + 34;  // exact answers (error 0) drawn on a band below the axis
    plot_axes(os, P, panel, zero_y);
    for (const auto& k : keys) plot_series(os, P, rows, k, colour, value, zero_y);
    os << "</g>\n";
  }
  plot_legend(os, W, keys, colour);
  os << "</svg>\n";
}

}  // namespace sciagraph
