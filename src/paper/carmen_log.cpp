#include "da_bsp_planner/paper/carmen_log.h"

#include <zlib.h>

#include <memory>
#include <sstream>
#include <stdexcept>

namespace da_bsp {

std::vector<CarmenScan> readCarmenLog(const std::string& path, const CarmenOptions& options) {
  std::unique_ptr<gzFile_s, int (*)(gzFile)> file(gzopen(path.c_str(), "rb"), gzclose);  // reads plain files too
  if (!file) throw std::runtime_error(path + ": cannot open");
  std::vector<CarmenScan> out;
  Pose2 odometry;
  bool have_odometry = false;
  std::string line;
  char buffer[65536];
  int number = 0;
  while (gzgets(file.get(), buffer, sizeof(buffer))) {
    line = buffer;
    ++number;
    std::istringstream in(line);
    std::string tag;
    in >> tag;
    if (tag == "ODOM") {
      in >> odometry.x >> odometry.y >> odometry.yaw;
      have_odometry = static_cast<bool>(in);
    } else if (tag == "FLASER") {
      int n = 0;
      in >> n;
      if (!in || n <= 1 || n > 10000) throw std::runtime_error(path + ":" + std::to_string(number) + ": bad FLASER count");
      CarmenScan s;
      s.scan.ranges.resize(n);
      for (float& r : s.scan.ranges) in >> r;
      Pose2 odom_field;
      std::string host;
      in >> s.pose.x >> s.pose.y >> s.pose.yaw >> odom_field.x >> odom_field.y >> odom_field.yaw >> s.timestamp;
      if (!in) throw std::runtime_error(path + ":" + std::to_string(number) + ": malformed FLASER line");
      s.scan.angle_min = -0.5 * options.fov;
      s.scan.angle_increment = options.fov / n;
      s.scan.angle_max = s.scan.angle_min + (n - 1) * s.scan.angle_increment;
      s.scan.range_min = options.range_min;
      s.scan.range_max = options.range_max;
      s.odometry = have_odometry ? odometry : odom_field;
      out.push_back(std::move(s));
      have_odometry = false;
    }
  }
  return out;
}

}  // namespace da_bsp
