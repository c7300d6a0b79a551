// Runs the foundation issue's validation cases and prints each error against the threshold.
// A report, not a test: these cases do not all meet their thresholds yet (see README, "Validation").
// Usage: validation_report [hydrostatic|martin_moyce|martin_moyce_friction|buchner|alpha_study]...
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "inundate/simulation/gauges.hpp"
#include "inundate/simulation/isph/isph_solver.hpp"
#include "inundate/tools/landing.hpp"
#include "inundate/tools/solver_setup.hpp"
#include "../validation/reference_data.hpp"

using namespace inundate;

namespace {

scenarios::SceneNode tank(double L, double H) {
  scenarios::SceneNode t;
  t.type = scenarios::NodeType::Box;
  t.box.min = {0, 0, 0};
  t.box.max = {L, H, 0};
  t.box.hollow = true;
  t.box.open_faces = {"ymax"};
  return t;
}
scenarios::SceneNode water(double w, double h) {
  scenarios::SceneNode n;
  n.type = scenarios::NodeType::Water;
  n.water.min = {0, 0, 0};
  n.water.max = {w, h, 0};
  return n;
}
scenarios::Scenario base(double dx, double duration) {
  scenarios::Scenario s;
  s.name = "validation";
  s.dimension = 2;
  s.dx = dx;
  s.duration = duration;
  s.gravity = {0, -9.81, 0};
  return s;
}

// The largest, over a run's steps, of the two volume figures of StepReport: the mean |n_i/n0 − 1| of interior
// fluid (`scatter`) and the error of the volume it fills, |Σ n0/n_i − N|/N (`volume`).
struct VolumeFigures {
  double scatter = 0.0, volume = 0.0;
};

// Runs to s.duration, calling `each(t, solver, particles, report)` after every step.
template <class F>
bool run(const scenarios::Scenario& s, F each, VolumeFigures* volume) {
  auto seed = geometry::seed_particles(s);
  sim::IsphSolver solver(tools::make_isph_config(s, seed));
  sim::Particles& p = seed.particles;
  sim::PhaseTimes times;
  double t = 0.0;
  long step = 0;
  *volume = {};
  while (t < s.duration * (1 - 1e-12)) {
    // As `inundate run`: equal steps to land on the duration (landing.hpp).
    const double dt = tools::landing_time_step(s.duration - t, solver.stable_time_step(p)).dt;
    sim::StepReport r;
    try {
      r = solver.step(p, dt, step, times);
    } catch (const std::exception& e) {
      std::printf("  run failed at t=%.4f: %s\n", t, e.what());
      return false;
    }
    t += dt;
    ++step;
    volume->scatter = std::max(volume->scatter, r.volume_error_mean);
    volume->volume = std::max(volume->volume, r.interior_volume_error);
    each(t, solver, p, r);
  }
  return true;
}

void hydrostatic(double dx) {
  const double H = 0.5;
  scenarios::Scenario s = base(dx, 2.0);
  s.scene = {tank(0.5, 0.7), water(0.5, H)};
  double umax = 0, perr = 0, flat = 0;
  VolumeFigures verr;
  sim::Particles last;
  run(s, [&](double, const sim::IsphSolver&, const sim::Particles& p, const sim::StepReport& r) {
    umax = r.max_speed;
    last = p;
  }, &verr);
  double top = -1e9, low = 1e9;
  for (std::size_t i = 0; i < last.size(); ++i)
    if (last.kind[i] == sim::Kind::Fluid) top = std::max(top, last.position[i].y);
  for (std::size_t i = 0; i < last.size(); ++i)
    if (last.kind[i] == sim::Kind::Fluid && last.position[i].y > top - 0.5 * dx) low = std::min(low, last.position[i].y);
  flat = top - low;
  for (std::size_t i = 0; i < last.size(); ++i) {
    if (last.kind[i] != sim::Kind::Fluid) continue;
    const double d = top - last.position[i].y;
    if (d < 2.5 * dx) continue;
    perr = std::max(perr, std::abs(last.pressure[i] - 1000 * 9.81 * d) / (1000 * 9.81 * d));
  }
  std::printf("hydrostatic 2D dx=%.4f, t=2 s: max pressure error below two layers %.4f (threshold 0.03); "
              "max speed %.2e m/s (threshold %.2e); surface spread %.4f m (threshold dx/2 = %.4f)\n",
              dx, perr, umax, 0.005 * std::sqrt(9.81 * H), flat, 0.5 * dx);
}

// a: the column's width (m). With `friction` the bed has the smooth-wall log law (solver.wall_friction), and the
// size then matters: Martin & Moyce's own column was a = 2.25 in = 0.05715 m (block MM_T2).
double martin_moyce(int per_a, double a = 0.1, bool friction = false, double alpha = 0.01) {
  const double scale = std::sqrt(2 * 9.81 / a);
  scenarios::Scenario s = base(a / per_a, 2.6 / scale);
  s.solver.alpha = alpha;
  s.scene = {tank(6 * a, 3 * a), water(a, 2 * a)};
  if (friction) s.solver.wall_friction = scenarios::WallFriction::LogLaw;
  std::vector<double> T, Z;
  std::unique_ptr<sim::GaugeSampler> g;
  VolumeFigures verr;
  run(s, [&](double t, const sim::IsphSolver& solver, const sim::Particles& p, const sim::StepReport&) {
    if (!g) {
      sim::GaugeDefinition d;
      d.name = "front";
      d.kind = sim::GaugeKind::Front;
      g = std::make_unique<sim::GaugeSampler>(std::vector<sim::GaugeDefinition>{d}, solver.kernel(), s.dx);
    }
    T.push_back(t * scale);
    Z.push_back(g->sample(p, solver.neighbours())[0] / a);
  }, &verr);
  // Every point of Martin & Moyce's Table 2 (tests/data, block MM_T2) with T <= 2.5, as the test compares them.
  double worst = 0;
  for (const testing::Point& q : testing::reference_block("martin_moyce_1952_dambreak.csv", "MM_T2"))
    if (q.x <= 2.5) {
      const double z = testing::interpolate(T, Z, q.x);
      worst = std::max(worst, std::abs(z - q.y) / q.y);
      std::printf("  a/dx=%d T=%.2f Z measured %.2f simulated %.3f error %+.3f\n", per_a, q.x, q.y, z, (z - q.y) / q.y);
    }
  std::printf("martin_moyce a/dx=%d: max relative front error for T <= 2.5: %.4f (threshold 0.10); "
              "interior volume error %.4f (threshold 0.01); mean interior |n/n0 - 1| %.4f\n", per_a, worst, verr.volume,
              verr.scatter);
  return worst;
}

void buchner(double dx, double alpha = 0.01) {
  const double H = 0.6, scale = std::sqrt(9.81 / H);
  scenarios::Scenario s = base(dx, 6.0 / scale);
  s.solver.alpha = alpha;
  s.scene = {tank(3.22, 1.8), water(1.2, H)};
  std::unique_ptr<sim::GaugeSampler> g;
  VolumeFigures verr;
  std::vector<testing::Point> simulated;
  run(s, [&](double t, const sim::IsphSolver& solver, const sim::Particles& p, const sim::StepReport&) {
    if (!g) {
      sim::GaugeDefinition d;
      d.name = "P1";
      d.kind = sim::GaugeKind::Pressure;
      d.position = {3.22, 0.16, 0};
      g = std::make_unique<sim::GaugeSampler>(std::vector<sim::GaugeDefinition>{d}, solver.kernel(), s.dx);
    }
    const double pn = g->sample(p, solver.neighbours())[0] / (1000 * 9.81 * H);
    simulated.push_back({t * scale, std::isfinite(pn) ? pn : 0.0});  // no water at the sensor yet: zero
  }, &verr);
  // The measurement, read and reduced as BuchnerDamBreak does (tests/data, block Buchner2002_P1).
  const auto measured = testing::reference_block("buchner2002_dambreak2d_wall_pressure.csv", "Buchner2002_P1");
  const double t_ref = testing::buchner_impact_time(measured), t_sim = testing::buchner_impact_time(simulated);
  const double l_ref = testing::buchner_level(measured), l_sim = testing::buchner_level(simulated);
  std::printf("buchner dx=%.3f: P1 impact time T=%.3f (measured %.3f, error %.3f, threshold 0.10); "
              "mean p/(rho g H) on T in [3,5.5] %.3f (measured %.3f, error %.3f, threshold 0.20); "
              "interior volume error %.4f (threshold 0.01); mean interior |n/n0 - 1| %.4f\n",
              dx, t_sim, t_ref, std::abs(t_sim - t_ref) / t_ref, l_sim, l_ref, std::abs(l_sim - l_ref) / l_ref,
              verr.volume, verr.scatter);
}

}  // namespace

int main(int argc, char** argv) {
  auto want = [&](const char* name) {
    if (argc < 2) return true;
    for (int i = 1; i < argc; ++i)
      if (std::strcmp(argv[i], name) == 0) return true;
    return false;
  };
  if (want("hydrostatic")) hydrostatic(0.025);
  if (want("martin_moyce")) {
    const double e1 = martin_moyce(20), e2 = martin_moyce(40);
    std::printf("martin_moyce convergence: error at dx/2 %s error at dx (%.4f vs %.4f)\n", e2 < e1 ? "<" : ">=", e2, e1);
  }
  if (want("martin_moyce_friction")) {
    const double a = 0.05715;
    const double e1 = martin_moyce(20, a, true), e2 = martin_moyce(40, a, true);
    std::printf("martin_moyce (a = %.5f m, log-law bed) convergence: error at dx/2 %s error at dx (%.4f vs %.4f)\n", a,
                e2 < e1 ? "<" : ">=", e2, e1);
  }
  if (want("buchner")) buchner(0.02);
  if (argc >= 2 && want("alpha_study"))  // the density relaxation α of the PPE source against every dam-break figure
    for (double alpha : {0.01, 0.03, 0.1, 0.3}) {
      std::printf("alpha = %.2f\n", alpha);
      martin_moyce(20, 0.1, false, alpha);
      martin_moyce(40, 0.1, false, alpha);
      buchner(0.02, alpha);
    }
  return 0;
}
