#include "eval/trajectory.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "common/parse_number.h"

namespace eslam {

std::vector<StampedPose> read_trajectory(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open trajectory " + path + ": check the path");
  std::vector<StampedPose> poses;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    for (char& c : line)
      if (c == ',' || c == '\t' || c == '\r') c = ' ';
    const size_t first = line.find_first_not_of(' ');
    if (first == std::string::npos || line[first] == '#') continue;
    const std::string where = path + ":" + std::to_string(line_no) + ": ";
    std::istringstream ss(line);
    std::vector<std::string> fields;
    for (std::string f; ss >> f;) fields.push_back(f);
    if (fields.size() != 8)
      throw std::runtime_error(where +
                               "expected 'timestamp tx ty tz qx qy qz qw' (8 numbers), got " +
                               std::to_string(fields.size()) + " fields: '" + line + "'");
    double v[8];
    for (int i = 0; i < 8; ++i)
      if (!parse_finite_double(fields[i], v[i]))
        throw std::runtime_error(where + "field " + std::to_string(i + 1) + " '" + fields[i] +
                                 "' is not a finite number");
    StampedPose p;
    p.timestamp = v[0];
    p.timestamp_text = fields[0];
    p.t = Eigen::Vector3d(v[1], v[2], v[3]);
    p.q = Eigen::Quaterniond(v[7], v[4], v[5], v[6]);  // (w, x, y, z)
    const double norm = p.q.norm();
    if (std::abs(norm - 1) > 0.01)
      throw std::runtime_error(where + "quaternion (qx qy qz qw) has norm " + std::to_string(norm) +
                               ", expected a unit quaternion");
    p.q.normalize();
    poses.push_back(p);
  }
  return poses;
}

void write_trajectory(const std::string& path, const std::vector<StampedPose>& poses) {
  std::ofstream out(path);
  if (!out)
    throw std::runtime_error("cannot write trajectory " + path + ": check the folder exists");
  out << "# timestamp tx ty tz qx qy qz qw (T_w_c)\n";
  for (const StampedPose& p : poses) {
    if (p.timestamp_text.empty())
      out << std::fixed << std::setprecision(6) << p.timestamp;
    else
      out << p.timestamp_text;
    out << std::defaultfloat << std::setprecision(9);
    out << ' ' << p.t.x() << ' ' << p.t.y() << ' ' << p.t.z() << ' ' << p.q.x() << ' ' << p.q.y()
        << ' ' << p.q.z() << ' ' << p.q.w() << '\n';
  }
  out.flush();
  if (!out) throw std::runtime_error("write failed: " + path);
}

Eigen::Isometry3d to_isometry(const StampedPose& pose) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = pose.q.normalized().toRotationMatrix();
  T.translation() = pose.t;
  return T;
}

}  // namespace eslam
