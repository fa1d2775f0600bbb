// site_pose_dump MODEL TRAJECTORY OUT: for every row of a trajectory.csv, the MuJoCo 2.2.2 poses
// of the sites tcp and handle_grip (base and arm joints from the row, everything else at qpos0),
// as CSV: t, then per site x y z and its rotation matrix (row-major). The reference of
// web/test/mujoco3_compat.mjs.
#include <mujoco/mujoco.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "sim/io/csv_table.h"

int main(int argc, char** argv) {
  if (argc != 4) return 2;
  char err[1000];
  mjModel* m = mj_loadXML(argv[1], nullptr, err, sizeof err);
  if (!m) {
    std::fprintf(stderr, "site_pose_dump: %s\n", err);
    return 2;
  }
  mjData* d = mj_makeData(m);
  const mocaman::CsvTable t = mocaman::readCsvTable(argv[2]);
  const char* joints[10] = {"base_x",       "base_y",       "base_yaw",     "panda_joint1", "panda_joint2",
                            "panda_joint3", "panda_joint4", "panda_joint5", "panda_joint6", "panda_joint7"};
  const char* cols[10] = {"base_x_m", "base_y_m", "base_yaw_rad", "q1_rad", "q2_rad",
                          "q3_rad",   "q4_rad",   "q5_rad",       "q6_rad", "q7_rad"};
  const int sites[2] = {mj_name2id(m, mjOBJ_SITE, "tcp"), mj_name2id(m, mjOBJ_SITE, "handle_grip")};
  std::ofstream out(argv[3]);
  out << "t";
  for (const char* site : {"tcp", "grip"}) {
    for (const char* a : {"x", "y", "z"}) out << "," << site << "_" << a;
    for (int k = 0; k < 9; ++k) out << "," << site << "_R" << k;
  }
  out << "\n";
  char buf[64];
  for (const auto& row : t.rows) {
    mju_copy(d->qpos, m->qpos0, m->nq);
    for (int j = 0; j < 10; ++j)
      d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, joints[j])]] = row[static_cast<size_t>(t.column(cols[j]))];
    mj_kinematics(m, d);
    std::snprintf(buf, sizeof buf, "%.17g", row[0]);
    out << buf;
    for (int s : sites) {
      for (int k = 0; k < 3; ++k) std::snprintf(buf, sizeof buf, ",%.17g", d->site_xpos[3 * s + k]), out << buf;
      for (int k = 0; k < 9; ++k) std::snprintf(buf, sizeof buf, ",%.17g", d->site_xmat[9 * s + k]), out << buf;
    }
    out << "\n";
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  return 0;
}
