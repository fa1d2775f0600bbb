// Appends numbers to a CSV row: std::to_chars at 9 significant digits (locale-free), which keeps
// bit-level repeatability of the logged values; whole numbers as integers (the same text).
#pragma once
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace mocaman {

class CsvRow {
 public:
  explicit CsvRow(std::string& s) : s_(s) {}
  void add(double v);
  void add3(const Eigen::Vector3d& v) { add(v.x()), add(v.y()), add(v.z()); }
  void addQuat(const Eigen::Quaterniond& q) { add(q.w()), add(q.x()), add(q.y()), add(q.z()); }
  int count() const { return n_; }

 private:
  std::string& s_;
  int n_ = 0;
};

}  // namespace mocaman
