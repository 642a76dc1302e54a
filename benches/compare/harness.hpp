// The shared half of the foreign-library timing programs (pinocchio_timing, kdl_timing,
// mujoco_timing): command line, the samples file and the joint-name map from a library's
// DOF order to the samples', the JSON lines and the timing loop.
// The contract all programs (semdyn's too) follow is in benches/compare/README.md.
//
//   PROG check --model URDF --samples FILE --label LABEL [extra options]
//   PROG time  --model URDF --samples FILE --label LABEL [--quick] [extra options]
//
// Timing method (docs/oracles.md §"Timing method"): per (variant, algorithm) warm up, calibrate the
// number of calls so that one run takes ~20 ms (quick: ~2 ms), then 21 runs (quick: 3)
// and print ns per call for each run. The inputs cycle over the samples, so q, qd and
// qdd change every call. Every result feeds a sink and a compiler barrier follows each
// call, so nothing is optimised away. Nothing is allocated inside the timed loop.
#pragma once

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace compare {

[[noreturn]] inline void die(const std::string &msg) {
  std::fprintf(stderr, "error: %s\n", msg.c_str());
  std::exit(1);
}

struct Args {
  std::string mode;  // "check" or "time"
  std::string model, samples, label;
  bool quick = false;
  std::map<std::string, std::string> extra;  // program-specific "--key value" options
};

// `extra_keys`: the program-specific options that take a value.
inline Args parse_args(int argc, char **argv, const std::vector<std::string> &extra_keys = {}) {
  Args a;
  const char *usage =
      "usage: PROG check|time --model URDF --samples FILE --label LABEL [--quick]";
  if (argc < 2) die(usage);
  a.mode = argv[1];
  if (a.mode != "check" && a.mode != "time") die(usage);
  for (int i = 2; i < argc; ++i) {
    std::string k = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) die("option " + k + " needs a value");
      return argv[++i];
    };
    if (k == "--model") a.model = value();
    else if (k == "--samples") a.samples = value();
    else if (k == "--label") a.label = value();
    else if (k == "--quick") a.quick = true;
    else {
      bool known = false;
      for (const auto &e : extra_keys)
        if (k == "--" + e) {
          a.extra[e] = value();
          known = true;
        }
      if (!known) die("unknown option " + k + "\n" + usage);
    }
  }
  if (a.model.empty() || a.samples.empty() || a.label.empty()) die(usage);
  return a;
}

// Line 1 "n count", line 2 "joints NAME1 ... NAMEn" (the DOF order of the samples), then
// count lines of 4n numbers: q, qd, qdd, tau.
struct Samples {
  int n = 0, count = 0;
  std::vector<std::string> joints;  // joints[i] moves DOF i of every row
  std::vector<std::vector<double>> q, qd, qdd, tau;
};

inline Samples read_samples(const std::string &path) {
  std::ifstream in(path);
  if (!in) die("cannot read samples file " + path);
  Samples s;
  if (!(in >> s.n >> s.count) || s.n <= 0 || s.count <= 0)
    die(path + ": line 1 must be `n count`");
  std::string word;
  if (!(in >> word) || word != "joints")
    die(path + ": line 2 must be `joints NAME1 ... NAMEn` (rerun samples.py)");
  for (int i = 0; i < s.n; ++i) {
    if (!(in >> word)) die(path + ": the joints line has fewer than n names");
    for (const auto &seen : s.joints)
      if (seen == word) die(path + ": joint " + word + " is named twice on the joints line");
    s.joints.push_back(word);
  }
  for (int k = 0; k < s.count; ++k) {
    std::vector<double> row(4 * s.n);
    for (auto &x : row)
      if (!(in >> x)) die(path + ": sample " + std::to_string(k) + " is short of 4n numbers");
    auto part = [&](int p) {
      return std::vector<double>(row.begin() + p * s.n, row.begin() + (p + 1) * s.n);
    };
    s.q.push_back(part(0));
    s.qd.push_back(part(1));
    s.qdd.push_back(part(2));
    s.tau.push_back(part(3));
  }
  double extra;
  if (in >> extra) die(path + ": more numbers than `n count` announces");
  return s;
}

// Where each of the samples' joints sits in a library's own DOF order: at[i] is the
// library's index of samples' DOF i. `own` maps the library's moving joints by name to
// their index (0 .. n-1). Dies naming a samples joint the library lacks, or a moving
// joint of the library's that the samples lack.
inline std::vector<int> dof_order(const Samples &s, const std::map<std::string, int> &own,
                                  const std::string &lib) {
  std::vector<int> at;
  std::vector<bool> taken(s.n, false);
  for (const auto &name : s.joints) {
    const auto it = own.find(name);
    if (it == own.end()) die("joint " + name + " of the samples is not a moving joint in " + lib);
    if (it->second < 0 || it->second >= s.n || taken[it->second])
      die(lib + ": joint " + name + " has DOF index " + std::to_string(it->second) +
          ", not a free index in 0.." + std::to_string(s.n - 1));
    taken[it->second] = true;
    at.push_back(it->second);
  }
  for (const auto &[name, index] : own) {
    bool listed = false;
    for (const auto &j : s.joints) listed = listed || j == name;
    if (!listed) die(lib + " has a moving joint " + name + " that the samples do not list");
  }
  return at;
}

// x in the samples' order, placed in a library's order of `size` entries.
inline std::vector<double> to_own(const std::vector<int> &at, const std::vector<double> &x,
                                  size_t size) {
  std::vector<double> y(size, 0.0);
  for (size_t i = 0; i < at.size(); ++i) y[at[i]] = x[i];
  return y;
}

// A library's result vector back in the samples' order.
inline std::vector<double> to_samples(const std::vector<int> &at, const double *own) {
  std::vector<double> y(at.size());
  for (size_t i = 0; i < at.size(); ++i) y[i] = own[at[i]];
  return y;
}

// A library's n x n matrix, read by entry(row, col) in its order, as the samples'
// order's full matrix, row-major.
template <class E>
inline std::vector<double> matrix_to_samples(const std::vector<int> &at, E entry) {
  const size_t n = at.size();
  std::vector<double> full(n * n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) full[i * n + j] = entry(at[i], at[j]);
  return full;
}

inline std::string read_file(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) die("cannot read " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::string json_escape(const std::string &s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

inline std::string head(const char *lib, const std::string &variant, const Args &a,
                        const char *algo, const std::string &detail) {
  return std::string("{\"lib\":\"") + lib + "\",\"variant\":\"" + json_escape(variant) +
         "\",\"model\":\"" + json_escape(a.label) + "\",\"algo\":\"" + algo +
         "\",\"detail\":\"" + json_escape(detail) + "\"";
}

// One check line: values[sample] is the result for that sample (a matrix row-major).
inline void print_check(const char *lib, const std::string &variant, const Args &a,
                        const char *algo, const std::string &detail,
                        const std::vector<std::vector<double>> &values) {
  std::string line = head(lib, variant, a, algo, detail) + ",\"values\":[";
  char buf[40];
  for (size_t k = 0; k < values.size(); ++k) {
    line += k ? ",[" : "[";
    for (size_t i = 0; i < values[k].size(); ++i) {
      if (!std::isfinite(values[k][i])) die(std::string(algo) + ": non-finite result");
      std::snprintf(buf, sizeof buf, "%s%.17g", i ? "," : "", values[k][i]);
      line += buf;
    }
    line += "]";
  }
  line += "]}";
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
}

// A quantity this library cannot compute on this model, printed in check and time
// alike: `"unsupported":true`, and `detail` says why (the report shows it in that row).
inline void print_unsupported(const char *lib, const std::string &variant, const Args &a,
                              const char *algo, const std::string &why) {
  std::printf("%s,\"unsupported\":true}\n", head(lib, variant, a, algo, why).c_str());
  std::fflush(stdout);
}

// Where every timed result ends up, so that the compiler must compute it.
inline volatile double sink = 0.0;

// Tells the compiler that memory may have been read and written: stores into the
// libraries' data structures cannot be dropped, nor loads hoisted out of the loop.
inline void barrier() { asm volatile("" ::: "memory"); }

// `calls` calls of f(k), k cycling over `count` samples; returns the elapsed ns.
// f performs one call and returns a number taken from its result.
template <class F>
inline double batch(F &f, long calls, int count) {
  using clock = std::chrono::steady_clock;
  double acc = 0.0;
  int k = 0;
  const auto t0 = clock::now();
  for (long i = 0; i < calls; ++i) {
    acc += f(k);
    barrier();
    if (++k == count) k = 0;
  }
  const auto t1 = clock::now();
  sink = sink + acc;
  return std::chrono::duration<double, std::nano>(t1 - t0).count();
}

// Warm-up, calibration and the runs; prints one JSON line and returns nothing.
template <class F>
inline void time_algo(const char *lib, const std::string &variant, const Args &a,
                      const char *algo, const std::string &detail, int count, F f) {
  const double target = a.quick ? 2e6 : 20e6;  // ns per run
  const int runs = a.quick ? 3 : 21;
  // Warm-up (caches, branch predictors, clock frequency) and calibration together:
  // double the call count until a batch takes a fifth of a run, then scale up.
  long calls = 1;
  double t = batch(f, calls, count);
  while (t < target / 5) {
    calls *= 2;
    t = batch(f, calls, count);
  }
  calls = std::max(1L, static_cast<long>(static_cast<double>(calls) * target / t));
  // More warm-up at the calibrated count: at least 40 ms (quick: 10 ms), so that the
  // first timed run does not pay for a cold start.
  const double warm = a.quick ? 10e6 : 40e6;
  for (double spent = 0.0; spent < warm;) spent += batch(f, calls, count);
  std::string line = head(lib, variant, a, algo, detail) +
                     ",\"calls_per_run\":" + std::to_string(calls) + ",\"runs_ns\":[";
  char buf[40];
  for (int r = 0; r < runs; ++r) {
    const double ns = batch(f, calls, count) / static_cast<double>(calls);
    std::snprintf(buf, sizeof buf, "%s%.3f", r ? "," : "", ns);
    line += buf;
  }
  line += "]}";
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
}

// FNV-1a 64-bit hash of a byte string: ties an exported model file to its URDF.
inline unsigned long long fnv1a64(const std::string &bytes) {
  unsigned long long h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace compare
