// SPDX-License-Identifier: MIT
#include "odomice/pose_csv.hpp"

#include <charconv>
#include <fstream>
#include <string_view>

#include "odomice/atomic_file.hpp"
#include "odomice/estimator.hpp"

namespace odomice {

PoseCsvWriter::PoseCsvWriter(std::FILE* out, std::size_t mouse_count)
    : out_(out), mouse_count_(mouse_count) {}

void PoseCsvWriter::write_header() {
  std::fputs("t_s,x_m,y_m,phi_rad,vx_m,vy_m,omega_rad", out_);
  for (std::size_t i = 0; i < mouse_count_; ++i) std::fprintf(out_, ",residual_m_%zu", i);
  for (std::size_t i = 0; i < mouse_count_; ++i) std::fprintf(out_, ",outlier_%zu", i);
  for (std::size_t i = 0; i < mouse_count_; ++i) std::fprintf(out_, ",health_%zu", i);
  std::fputs(",coasted\n", out_);
}

void PoseCsvWriter::write(const Step& s) {
  // %.9g keeps sub-micrometre detail without 17-digit noise.
  std::fprintf(out_, "%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g", s.t_s, s.pose.x_m, s.pose.y_m,
               s.pose.phi_rad, s.twist.vx_m, s.twist.vy_m, s.twist.omega_rad);
  for (std::size_t i = 0; i < mouse_count_; ++i)
    std::fprintf(out_, ",%.4g", i < s.residual_m.size() ? s.residual_m[i] : 0.0);
  for (std::size_t i = 0; i < mouse_count_; ++i)
    std::fprintf(out_, ",%d", i < s.outlier.size() ? int(s.outlier[i]) : 0);
  for (std::size_t i = 0; i < mouse_count_; ++i) {
    std::fputc(',', out_);
    std::fputs(to_string(i < s.health.size() ? s.health[i] : MouseHealth::ok), out_);
  }
  std::fputs(s.coasted ? ",1\n" : ",0\n", out_);
}

Status write_pose_csv(const std::string& path, const std::vector<TimedPose>& poses) {
  std::string text = "t_s,x_m,y_m,phi_rad\n";
  char line[160];
  for (const auto& p : poses) {
    std::snprintf(line, sizeof line, "%.6f,%.9g,%.9g,%.9g\n", p.t_s, p.pose.x_m, p.pose.y_m,
                  p.pose.phi_rad);
    text += line;
  }
  return write_file_atomically(path, text);
}

namespace {

enum class LineRead { ok, eof, too_long, failed };

// The next line of `in` into `buf` (NUL-free text, no '\n'), at most
// kPoseCsvMaxLineBytes: std::getline would grow a string as long as the
// file when it holds no newline.
LineRead next_line(std::istream& in, std::vector<char>& buf, std::string_view& line) {
  in.getline(buf.data(), static_cast<std::streamsize>(buf.size()));
  const auto n = static_cast<std::size_t>(in.gcount());
  if (in.bad()) return LineRead::failed;
  if (in.fail()) {
    if (in.eof() && n == 0) return LineRead::eof;
    return LineRead::too_long;  // filled buf without meeting a '\n'
  }
  // gcount counts the '\n' it extracted (not stored), except at EOF.
  line = std::string_view(buf.data(), in.eof() ? n : n - 1);
  return LineRead::ok;
}

}  // namespace

Result<std::vector<TimedPose>> read_pose_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{Errc::not_found, path + ": cannot open pose CSV"};
  std::vector<char> buf(kPoseCsvMaxLineBytes + 1);
  std::string_view line;
  std::size_t line_no = 1;
  const auto bad_line = [&](LineRead r) -> Error {
    if (r == LineRead::failed) return Error{Errc::io_error, path + ": read failed"};
    return Error{Errc::parse_error, path + ":" + std::to_string(line_no) + ": line longer than " +
                                        std::to_string(kPoseCsvMaxLineBytes) + " bytes (not a pose CSV?)"};
  };
  if (const LineRead r = next_line(in, buf, line); r == LineRead::too_long || r == LineRead::failed)
    return bad_line(r);
  else if (r == LineRead::eof || !line.starts_with("t_s,x_m,y_m,phi_rad"))
    return Error{Errc::parse_error, path + ":1: header must start with t_s,x_m,y_m,phi_rad"};
  std::vector<TimedPose> poses;
  for (;;) {
    ++line_no;
    const LineRead r = next_line(in, buf, line);
    if (r == LineRead::eof) break;
    if (r != LineRead::ok) return bad_line(r);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;
    if (poses.size() == kPoseCsvMaxRows)
      return Error{Errc::parse_error, path + ":" + std::to_string(line_no) + ": more than " +
                                          std::to_string(kPoseCsvMaxRows) + " rows"};
    double v[4];
    const char* p = line.data();
    const char* end = line.data() + line.size();
    for (int i = 0; i < 4; ++i) {
      auto [next, ec] = std::from_chars(p, end, v[i]);
      if (ec != std::errc{} || (i < 3 && (next == end || *next != ',')))
        return Error{Errc::parse_error,
                     path + ":" + std::to_string(line_no) + ": expected 4 numbers"};
      p = next + 1;
    }
    poses.push_back(TimedPose{v[0], Pose2{v[1], v[2], v[3]}});
  }
  return poses;
}

}  // namespace odomice
