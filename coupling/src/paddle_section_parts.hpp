#pragma once
// The parts of the paddle section (paddle_section.hpp), one file each.
#include <string>
#include <vector>

#include "sphflume/io/scene.hpp"
#include "sphflume/io/scene_reader.hpp"

namespace sphflume {

// [paddle], [paddle.servo], [paddle.awas], [paddle.wave], key by key (paddle_section.cpp).
void read_paddle(SceneReader& r, Scene& s);
// [paddle.wave] kind = "motion" or "record": the file read and checked, the motion the paddle follows; fills
// ps.from_file (paddle_file_wave.cpp). Needs the depth and gravity in `in`.
wavegen::MeasuredMotion read_file_wave(SceneReader& r, const toml::table& w, bool record, const Scene& s,
                                       const wavegen::WaveInput& in, PaddleScene& ps);
// What depends on several keys: wavegen::validate over [0, time.end], the tank it stands in, the reach of its
// stroke, the particles per wave height; resolves paddle.output_interval (paddle_checks.cpp).
void check_paddle(const SceneReader& r, Scene& s, std::vector<std::string>& warnings);
// The paddle's lines of `sphflume check` (paddle_report.cpp).
std::string paddle_report(const Scene& s);

}  // namespace sphflume
