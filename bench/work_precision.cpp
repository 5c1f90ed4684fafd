// Work–precision table: every integrator over rtol = 1e-4 … 1e-12 (atol = rtol / 100) on the paper
// jump, with the default per-phase tolerance scales (simulation.tol_scale) and, for the two
// Eigen Rosenbrock steppers, also with rtol in every phase ("uniform"). For each run: steps, RHS
// evaluations, median CPU time per jump, and the relative error of the summary numbers against a
// reference run (dopri5, rtol 1e-12, atol 1e-14 in every phase).
//
// usage: work_precision [out.csv] [min_seconds_per_cell] [integrator]
//        (default data/work_precision.csv, 0.2, all integrators; "-" as out.csv writes no file)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "config.hpp"
#include "simulation.hpp"

namespace {

using namespace jumpsim;

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double rel(double a, double ref) { return std::abs(a - ref) / std::max(std::abs(ref), 1e-300); }

// The summary numbers the acceptance is stated on.
struct Key {
  const char* name;
  double Summary::*field;
};
const Key kKeys[] = {{"thrust_start", &Summary::thrust_start},
                     {"takeoff", &Summary::takeoff},
                     {"apex", &Summary::apex},
                     {"touchdown", &Summary::touchdown},
                     {"max_com_rise", &Summary::max_com_rise},
                     {"R_y_peak", &Summary::R_y_peak},
                     {"W_total", &Summary::W_total}};

struct Integ {
  const char* name;
  Integrator value;
  bool uniform;  // tol_scale 1 in every phase
};

}  // namespace

int main(int argc, char** argv) {
  const std::string out =
      argc > 1 ? argv[1] : std::string(JUMPSIM_SOURCE_DIR) + "/data/work_precision.csv";
  const double min_s = argc > 2 ? std::stod(argv[2]) : 0.2;
  const std::string only = argc > 3 ? argv[3] : std::string();
  const Params base = load_config_file(std::string(JUMPSIM_SOURCE_DIR) + "/configs/paper.yaml");

  Params pref = base;
  pref.sim.integrator = Integrator::dopri5;
  pref.sim.rtol = 1e-12;
  pref.sim.atol = 1e-14;
  pref.sim.tol_scale = ToleranceScale::uniform();
  const Result ref = simulate(pref);
  if (ref.status != Status::ok) {
    std::fprintf(stderr, "reference run failed: %s\n", ref.message.c_str());
    return 1;
  }

  const std::vector<Integ> integs = {{"dopri5", Integrator::dopri5, false},
                                     {"bulirsch_stoer", Integrator::bulirsch_stoer, false},
                                     {"rosenbrock4", Integrator::rosenbrock4, false},
                                     {"rosenbrock4_eigen", Integrator::rosenbrock4_eigen, false},
                                     {"rosenbrock4_eigen", Integrator::rosenbrock4_eigen, true},
                                     {"rodas5p", Integrator::rodas5p, false},
                                     {"rodas5p", Integrator::rodas5p, true}};
  std::FILE* f = std::fopen(out == "-" ? "/dev/null" : out.c_str(), "w");
  if (!f) {
    std::perror(out.c_str());
    return 1;
  }
  std::fprintf(f,
               "integrator,rtol,atol,phase_scales,status,steps,rhs_evals,cpu_us_per_jump,"
               "rel_err_max_com_rise,"
               "rel_err_energy_total,rel_err_max_summary,worst_key\n");
  std::printf(
      "| integrator | rtol | steps | RHS evals | CPU µs/jump | rel err max_com_rise | "
      "rel err W_total | max rel err (7 keys) |\n|---|---|---|---|---|---|---|---|\n");
  for (const Integ& in : integs) {
    if (!only.empty() && only != in.name) continue;
    for (int e = 4; e <= 12; ++e) {
      Params p = base;
      p.sim.integrator = in.value;
      p.sim.rtol = std::pow(10.0, -e);
      p.sim.atol = p.sim.rtol / 100.0;
      if (in.uniform) p.sim.tol_scale = ToleranceScale::uniform();
      // Median of repeated runs, at least 3 and at least min_s seconds in all.
      std::vector<double> times;
      Result r;
      const double start = cpu_seconds();
      do {
        const double t0 = cpu_seconds();
        r = simulate(p);
        times.push_back(cpu_seconds() - t0);
      } while (times.size() < 3 || (cpu_seconds() - start < min_s && times.size() < 2000));
      std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
      const double med_us = 1e6 * times[times.size() / 2];
      const Summary& s = r.summary;
      double worst = 0;
      const char* worst_key = "";
      for (const Key& k : kKeys) {
        const double v = rel(s.*k.field, ref.summary.*k.field);
        if (!(v <= worst)) worst = v, worst_key = k.name;
      }
      const double e_rise = rel(s.max_com_rise, ref.summary.max_com_rise);
      const double e_W = rel(s.W_total, ref.summary.W_total);
      std::fprintf(f, "%s,%.0e,%.0e,%s,%s,%lld,%lld,%.1f,%.3e,%.3e,%.3e,%s\n", in.name, p.sim.rtol,
                   p.sim.atol, in.uniform ? "uniform" : "default",
                   std::string(status_name(r.status)).c_str(), static_cast<long long>(s.steps),
                   static_cast<long long>(s.rhs_evals), med_us, e_rise, e_W, worst, worst_key);
      std::printf("| %s%s | 1e-%d | %lld | %lld | %.0f | %.1e | %.1e | %.1e (%s)%s%s |\n", in.name,
                  in.uniform ? " (uniform)" : "", e, static_cast<long long>(s.steps),
                  static_cast<long long>(s.rhs_evals), med_us, e_rise, e_W, worst, worst_key,
                  r.status == Status::ok ? "" : " ",
                  r.status == Status::ok ? "" : status_name(r.status).data());
      std::fflush(stdout);
    }
  }
  std::fclose(f);
  std::printf(
      "\nreference: dopri5 rtol 1e-12 atol 1e-14 in every phase; atol = rtol/100; written %s\n",
      out.c_str());
  return 0;
}
