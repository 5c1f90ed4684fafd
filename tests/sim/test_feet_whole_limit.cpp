// The paper as the limit of a vanishing foot, for the whole jump (issue 23, docs/feet.md "The whole
// jump as the foot vanishes"): configs/feet.yaml's feet scaled by ε (lengths and mass × ε, inertia
// × ε³), the shin re-derived so that the leg keeps the paper's Table 1, the ankle's PD gains scaled
// with the foot, control.ankle.strategy = pivot; the summary's differences from the paper's jump
// (configs/paper.yaml) shrink at first order in ε.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "config.hpp"
#include "feet_jump.hpp"
#include "param_table.hpp"
#include "params_check.hpp"
#include "simulation.hpp"
#include "test_helpers.hpp"

namespace jumpsim {
namespace {

Params paper_params() {
  return load_config_file(jumpsim::testing::source_path("configs/paper.yaml"));
}

// The paper's biped with configs/feet.yaml's feet scaled by eps; the shin runs from the ankle to
// the knee with the leg's knee height, mass and first and second moments about the ground point
// kept the paper's (docs/feet.md "configs/feet.yaml").
Params vanishing_foot(double eps) {
  Params p = paper_params();
  const Foot full = load_config_file(jumpsim::testing::source_path("configs/feet.yaml")).biped.foot;
  Foot& f = p.biped.foot;
  f.mass = full.mass * eps;
  f.inertia = full.inertia * eps * eps * eps;
  f.com = full.com * eps;
  f.heel = full.heel * eps;
  f.toe = full.toe * eps;
  f.height = full.height * eps;
  const Link leg = p.biped.shin;  // Table 1's shin: the leg with its foot
  Link& s = p.biped.shin;
  s.length = leg.length - f.height;
  s.mass = leg.mass - f.mass;
  const double first = leg.mass * leg.com - f.mass * f.height;  // m1 (h + s1)
  s.com = first / s.mass - f.height;
  const double second = leg.inertia + leg.mass * leg.com * leg.com;
  s.inertia = second - f.inertia - f.mass * (f.height * f.height + f.com * f.com) -
              s.mass * (f.height + s.com) * (f.height + s.com);
  // The foot's PD keeps its sag under its own weight (K_f g / kp) and its damping ratio: kp × ε²,
  // kv × ε^2.5 (docs/feet.md).
  AnkleControl& a = p.control.ankle;
  a.flight_kp *= eps * eps;
  a.flight_kv *= eps * eps * std::sqrt(eps);
  a.landing_kp *= eps * eps;
  a.landing_kv *= eps * eps * std::sqrt(eps);
  a.strategy = AnkleStrategy::pivot;
  return p;
}

const Event& last_event(const Result& r) { return r.events.back(); }

// The quantities compared, each as a difference scaled to be dimensionless: relative for the
// summary's times, heights, velocities, works and impulses and y_G at t_end; the angles at t_end
// in rad.
std::vector<double> summary_vector(const Result& r) {
  const Summary& S = r.summary;
  const Sample& end = last_event(r).after;
  return {S.thrust_start,  S.takeoff,       S.apex,
          S.touchdown,     S.max_com_rise,  S.takeoff_com_velocity,
          S.W_by_phase[0], S.W_by_phase[1], S.W_by_phase[2],
          S.W_by_phase[3], S.I_Ry,          S.I_Gamma_c,
          end.G.y,         end.q[0],        end.q[1],
          end.q[2]};
}
constexpr int kAngles = 13;  // the index of the first angle at t_end: absolute differences from it

std::vector<double> differences(const Result& paper, const Result& feet) {
  const std::vector<double> a = summary_vector(paper), b = summary_vector(feet);
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const bool absolute = static_cast<int>(i) >= kAngles;
    d[i] = std::abs(b[i] - a[i]) / (absolute ? 1.0 : std::abs(a[i]));
  }
  return d;
}

double max_of(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

TEST(FeetWholeLimit, TheJumpConvergesToThePapersAtFirstOrder) {
  const Result paper = simulate(paper_params());
  ASSERT_EQ(paper.status, Status::ok) << paper.message;
  // Three sizes, half a decade apart (ε = 1e-3 and 1e-4 are in docs/feet.md: the flat crouch's
  // steps grow as 1/ε, too slow for the sanitizer build).
  const std::vector<double> eps = {1e-1, std::pow(10.0, -1.5), 1e-2};
  std::vector<std::vector<double>> d;
  for (double e : eps) {
    const Result r = simulate_feet(vanishing_foot(e));
    ASSERT_EQ(r.status, Status::ok) << "eps " << e << ": " << r.message;
    ASSERT_TRUE(r.feet.has_value());
    // The pivot's phases: no heel rise, no heel strike; the take-off from flat feet.
    EXPECT_TRUE(std::isnan(r.feet->heel_off));
    EXPECT_TRUE(std::isnan(r.feet->heel_strike));
    EXPECT_LT(r.feet->heel_rise_max, 1e-12);      // the heel stays down (to round-off)
    EXPECT_EQ(r.feet->W_ankle_by_phase[1], 0.0);  // no push: Γa = 0 in the thrust
    EXPECT_EQ(last_event(r).name, "end");
    EXPECT_DOUBLE_EQ(r.summary.end, paper.summary.end);
    d.push_back(differences(paper, r));
  }
  for (std::size_t k = 0; k + 1 < eps.size(); ++k) {
    const double rate =
        std::log10(max_of(d[k]) / max_of(d[k + 1])) / std::log10(eps[k] / eps[k + 1]);
    EXPECT_GE(rate, 0.8) << "from eps " << eps[k];
    EXPECT_LE(rate, 1.2) << "from eps " << eps[k];
  }
  // Every quantity shrinks over the decade (a rate of at least 0.8 for each), and at ε = 0.01 the
  // jump is within 5 % (0.05 rad at t_end) of the paper's.
  for (std::size_t i = 0; i < d[0].size(); ++i) {
    EXPECT_LT(d[2][i], d[0][i] * std::pow(10.0, -0.8)) << "quantity " << i;
    EXPECT_LT(d[2][i], 0.05) << "quantity " << i;
  }
}

TEST(FeetWholeLimit, TheStrategyIsAKeyOfTheParameterTable) {
  const ParamRow& row = param_row(ParamId::ankle_strategy);
  EXPECT_EQ(row.path, "control.ankle.strategy");
  EXPECT_EQ(row.kind, ParamKind::choice);
  EXPECT_TRUE(row.feet_only);
  Params p = load_config_file(jumpsim::testing::source_path("configs/feet.yaml"));
  EXPECT_EQ(row.get_text(p), "feet");  // the default: the jump with feet's own laws
  // Configs and summaries show it only where set (the feet runs' files keep their bytes), beside
  // the other ankle keys, which a run with feet shows.
  EXPECT_FALSE(written_keys(p).shows(row));
  EXPECT_TRUE(written_keys(p).shows(param_row(ParamId::ankle_landing_kv)));
  ASSERT_TRUE(row.set_text(p, "pivot"));
  EXPECT_EQ(p.control.ankle.strategy, AnkleStrategy::pivot);
  EXPECT_TRUE(written_keys(p).shows(row));
  EXPECT_FALSE(row.set_text(p, "hip"));
  EXPECT_EQ(p.control.ankle.strategy, AnkleStrategy::pivot);
}

// The pivot strategy is the paper's laws on the rigid ground: with the compliant or unilateral
// landing, or with the forward push, it is a config error naming the key and its value.
TEST(FeetWholeLimit, ThePivotStrategyIsRefusedWithAnotherLandingOrAForwardPush) {
  Params p = load_config_file(jumpsim::testing::source_path("configs/feet.yaml"));
  p.control.ankle.strategy = AnkleStrategy::pivot;
  EXPECT_NO_THROW(check_params(p));
  for (auto change :
       std::vector<void (*)(Params&)>{[](Params& q) { q.sim.contact = ContactModel::compliant; },
                                      [](Params& q) { q.sim.contact = ContactModel::unilateral; },
                                      [](Params& q) { q.control.forward.acceleration = 1.0; }}) {
    Params q = p;
    change(q);
    try {
      check_params(q);
      ADD_FAILURE() << "accepted";
    } catch (const InvalidParams& e) {
      EXPECT_EQ(e.param(), ParamId::ankle_strategy);
      EXPECT_NE(std::string(e.what()).find("control.ankle.strategy = pivot"), std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace jumpsim
