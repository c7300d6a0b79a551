#pragma once
// How a run lands on its duration: the step to take when `remaining` seconds are left and the solver allows
// `stable`. The PPE's density term scales with 1/Δt², so a step much shorter than the one before kicks the
// pressure: halving Δt for the last two steps of a still tank took its largest speed from 1.9e-4 to 2.8e-3 m/s
// (measured 2026-12-17). When at most kLandingSteps stable steps remain, the rest is split into equal steps,
// so each is at most one stable step and, while `stable` holds, longer than (n − 1)/n of it.
namespace inundate::tools {

inline constexpr int kLandingSteps = 10;

struct LandingStep {
  double dt = 0.0;
  bool last = false;     // this step ends the run (dt == remaining)
  bool landing = false;  // one of the equal end steps (a longer run would not take it)
};

LandingStep landing_time_step(double remaining, double stable);

}  // namespace inundate::tools
