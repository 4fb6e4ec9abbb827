// [fluid]: the water at rest, a still-water level and/or boxes of fluid, and how it meets the far wall.
#include <algorithm>
#include <cmath>

#include "scene_core_sections.hpp"

namespace sphflume {
namespace {

// [[fluid.block]]: boxes inside the tank, by default as wide as the tank and reaching down to the bed.
void read_blocks(SceneReader& r, const toml::table& f, Scene& s) {
  const toml::array* arr = r.tables(f, "fluid", "block");
  if (!arr) return;
  const double L = s.tank.length, H = s.tank.height;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::table& b = *arr->get(i)->as_table();
    const std::string p = "fluid.block[" + std::to_string(i) + "]";
    FluidBlock fb{};
    fb.x_min = r.number(b, p, "x_min", {.hi = L});
    fb.x_max = r.number(b, p, "x_max", {.hi = L, .def = L});
    fb.z_min = r.number(b, p, "z_min", {.lo = -H, .hi = H, .def = -H});
    fb.z_max = r.number(b, p, "z_max", {.lo = -H, .hi = H});
    if (!(fb.x_max > fb.x_min)) r.fail(b.get("x_max") ? b.get("x_max") : &b, p + ".x_max", "= " + fmt_num(fb.x_max) + ": must exceed x_min = " + fmt_num(fb.x_min));
    if (!(fb.z_max > fb.z_min)) r.fail(b.get("z_max"), p + ".z_max", "= " + fmt_num(fb.z_max) + ": must exceed z_min = " + fmt_num(fb.z_min));
    s.fluid.blocks.push_back(fb);
  }
}

}  // namespace

void read_fluid(SceneReader& r, Scene& s) {
  const toml::table& f = r.required_table("fluid", "a level or [[fluid.block]]");
  s.fluid.rho0 = r.number(f, "fluid", "rho0");
  s.fluid.gravity = r.number(f, "fluid", "gravity");
  s.fluid.level = r.optional_number(f, "fluid", "level", {.lo = -s.tank.height, .hi = s.tank.height});
  read_blocks(r, f, s);
  if (!s.fluid.level && s.fluid.blocks.empty())
    r.fail(&f, "fluid.level", "is missing: give fluid.level (a still-water level) or at least one [[fluid.block]]");
  if (s.fluid.level) {
    double lowest = 1e300;
    for (const auto& p : s.tank.bed) lowest = std::min(lowest, p.z);
    if (*s.fluid.level <= lowest)
      r.fail(f.get("level"), "fluid.level", "= " + fmt_num(*s.fluid.level) + ": must be above the lowest bed point z = " + fmt_num(lowest));
  }
}

// A still-water fill against the right wall with a tank length that is not a whole number of spacings: the
// fill's last column stops (L - floor(L/dx) dx) short of where the lattice would put it, and the still tank
// starts with that gap at the wall, which the water falls into (at dx = 0.00503 m in a 3 m tank, 0.9 dx:
// speeds of 0.11 m/s at the wall's surface in the first 0.6 s; docs/validation/transfer.md).
void warn_partial_last_column(const SceneReader& r, const Scene& s, std::vector<std::string>& warnings) {
  if (!s.fluid.level || s.tank.bed_z(s.tank.length) >= *s.fluid.level) return;
  const double dx = s.numerics.dx, columns = s.tank.length / dx;
  const double whole = std::floor(columns + 1e-6);
  if (columns - whole < 1e-6) return;
  const auto* at = node_at(r.root(), "tank.length");
  warnings.push_back((at ? r.where(at) : r.file()) + ": key 'tank.length' = " + fmt_num(s.tank.length) + " is " +
                     fmt_num(columns) + " spacings of particles.dx = " + fmt_num(dx) + ": the still water stops " +
                     fmt_num(columns - whole) + " dx short of the right wall and falls into the gap at the start; " +
                     fmt_num(whole * dx) + " or " + fmt_num((whole + 1.0) * dx) + " m starts at rest");
}

}  // namespace sphflume
