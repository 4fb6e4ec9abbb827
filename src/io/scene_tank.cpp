// [tank]: length, height and a piecewise-linear bed, given inline or read from a file.
#include <cmath>
#include <fstream>
#include <sstream>

#include "scene_core_sections.hpp"
#include "sphflume/io/scene_loader.hpp"

namespace sphflume {
namespace {

std::vector<BedPoint> read_bed_file(const std::string& path, const std::string& shown) {
  std::ifstream in(path);
  if (!in) throw SceneError(shown + ": cannot open the bed file");
  std::vector<BedPoint> bed;
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    if (auto c = line.find('#'); c != std::string::npos) line.resize(c);
    for (char& ch : line) if (ch == ',' || ch == ';' || ch == '\t') ch = ' ';
    std::istringstream ls(line);
    double x, zz;
    if (!(ls >> x)) continue;  // blank or header
    if (!(ls >> zz) || !std::isfinite(x) || !std::isfinite(zz))
      throw SceneError(shown + ":" + std::to_string(lineno) + ": expected two numbers 'x, z' per line, got '" + line + "'");
    bed.push_back({x, zz});
  }
  return bed;
}

// tank.bed = [[x, z], ...]
std::vector<BedPoint> read_inline_bed(const SceneReader& r, const toml::node& bed) {
  const auto* arr = bed.as_array();
  if (!arr) r.fail(&bed, "tank.bed", "= " + node_text(bed) + ": expected an array of [x, z] pairs");
  std::vector<BedPoint> points;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const auto* pt = arr->get(i)->as_array();
    if (!pt || pt->size() != 2 || !pt->get(0)->is_number() || !pt->get(1)->is_number())
      r.fail(arr->get(i), "tank.bed[" + std::to_string(i) + "]", "= " + node_text(*arr->get(i)) + ": expected [x, z] (two numbers)");
    const BedPoint b{pt->get(0)->value<double>().value(), pt->get(1)->value<double>().value()};
    if (!std::isfinite(b.x) || !std::isfinite(b.z))
      r.fail(arr->get(i), "tank.bed[" + std::to_string(i) + "]",
             "= [" + fmt_num(b.x) + ", " + fmt_num(b.z) + "]: allowed finite numbers");
    points.push_back(b);
  }
  return points;
}

// The bed covers the tank with x increasing; a beach may rise above the wall tops further along, but at the
// offshore wall the bed must be inside the tank.
void check_bed(const SceneReader& r, const Tank& tank, const toml::node* where, const std::string& key) {
  const auto& bed = tank.bed;
  if (bed.size() < 2) r.fail(where, key, "has " + std::to_string(bed.size()) + " point(s): at least 2 are required");
  for (std::size_t i = 1; i < bed.size(); ++i)
    if (!(bed[i].x > bed[i - 1].x))
      r.fail(where, key, "point " + std::to_string(i) + " has x = " + fmt_num(bed[i].x) +
                             ": x must increase strictly (previous x = " + fmt_num(bed[i - 1].x) + ")");
  if (bed.front().x > 0.0 || bed.back().x < tank.length)
    r.fail(where, key, "spans x in [" + fmt_num(bed.front().x) + ", " + fmt_num(bed.back().x) +
                           "]: it must cover the tank, [0, " + fmt_num(tank.length) + "]");
  for (const auto& p : bed)
    if (p.z <= -tank.height)
      r.fail(where, key, "has z = " + fmt_num(p.z) + " at x = " + fmt_num(p.x) + ": allowed above -tank.height = " + fmt_num(-tank.height));
  if (tank.bed_z(0.0) >= tank.height)
    r.fail(where, key, "is at z = " + fmt_num(tank.bed_z(0.0)) + " at x = 0: allowed below tank.height = " + fmt_num(tank.height));
}

}  // namespace

void read_tank(SceneReader& r, Scene& s, const std::filesystem::path& scene_dir) {
  const toml::table& t = r.required_table("tank", "length, height and bed");
  s.tank.length = r.number(t, "tank", "length");
  s.tank.height = r.number(t, "tank", "height");
  const toml::node* bed = r.node(t, "tank", "bed", KeyType::array);
  const toml::node* bed_file = r.node(t, "tank", "bed_file", KeyType::string);
  if (bed && bed_file) r.fail(bed_file, "tank.bed_file", "conflicts with tank.bed: give one of them");
  if (bed) {
    s.tank.bed = read_inline_bed(r, *bed);
  } else if (bed_file) {
    if (!bed_file->is_string()) r.fail(bed_file, "tank.bed_file", "= " + node_text(*bed_file) + ": expected a file name");
    const std::string name = bed_file->value<std::string>().value();
    const auto full = std::filesystem::path(name).is_absolute() ? std::filesystem::path(name) : scene_dir / name;
    s.tank.bed = read_bed_file(full.string(), full.string());
  } else {
    s.tank.bed = {{0.0, 0.0}, {s.tank.length, 0.0}};  // flat bed at z = 0
  }
  check_bed(r, s.tank, bed ? bed : bed_file, bed ? "tank.bed" : "tank.bed_file");
}

}  // namespace sphflume
