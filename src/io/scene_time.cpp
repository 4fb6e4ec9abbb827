// [time], [output] and [stability]: how long, how the steps go, what is written and what stops a run.
#include <algorithm>

#include "scene_core_sections.hpp"

namespace sphflume {

void read_time(SceneReader& r, Scene& s) {
  const toml::table& t = r.required_table("time", "end");
  s.time.end = r.number(t, "time", "end");
  s.time.integrator = r.choice(t, "time", "integrator", {IntegratorKind::predictor_corrector, IntegratorKind::symplectic});
  s.time.cfl = r.number(t, "time", "cfl");
  s.time.fixed_dt = r.optional_number(t, "time", "dt", {.hi = s.time.end});
  s.time.dt_min = r.number(t, "time", "dt_min");
  if (s.time.fixed_dt && *s.time.fixed_dt < s.time.dt_min)
    r.fail(t.get("dt"), "time.dt", "= " + fmt_num(*s.time.fixed_dt) + ": must be at least time.dt_min = " + fmt_num(s.time.dt_min));

  const toml::table& o = r.table(r.root(), "", "output");
  s.output.interval = r.number(o, "output", "interval", {.def = std::max(s.time.end / 20.0, 1e-6)});
  s.output.particles = r.boolean(o, "output", "particles");
  const toml::table& st = r.table(r.root(), "", "stability");
  s.stability.density_band = r.number(st, "stability", "density_band");
  s.stability.density_warning = r.number(st, "stability", "density_warning", {.hi = s.stability.density_band});
  s.stability.leaked = r.choice(st, "stability", "leaked", {LeakAction::stop, LeakAction::remove});
}

}  // namespace sphflume
