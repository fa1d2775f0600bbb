// ControllerConfig: every gain of MocaManController, with units, read from YAML
// (scenarios/gains/default.yaml documents each field). Unknown keys, wrong types, non-finite or
// out-of-range values are ConfigError naming file, line and field.
#pragma once
#include <string>

#include "controller/admittance.h"
#include "controller/admittance_stabilizer.h"
#include "controller/base_admittance.h"
#include "controller/button_board.h"
#include "controller/modes.h"
#include "controller/robot_model.h"
#include "controller/whole_body_impedance.h"
#include "controller/wrench_estimator.h"
#include "controller/yaml_reader.h"

namespace mocaman {

struct NullspaceConfig {
  double arm_stiffness_Nm_per_rad = 10.0;
  double arm_damping_Nms_per_rad = 6.3;
  Vec3 base_damping = Vec3(10, 10, 5);  // N s/m, N s/m, N m s/rad (no base stiffness: it would pull the base home)
  double base_yaw_stiffness_Nm_per_rad = 0.0;  // holds the heading taken at the last mode switch
  bool has_posture = false;                    // without one: the posture at start / last mode switch
  Vec7 posture_rad = Vec7::Zero();
};

struct TorqueLimitsConfig {
  Vec7 max_Nm = (Vec7() << 87, 87, 87, 87, 12, 12, 12).finished();
  double rate_limit_Nm_per_s = 1000.0;  // franka's delta_tau_max 1 Nm per 1 ms
};

// Options of the paper's law, each documented in docs/control-law.md.
enum class AdmittanceReference { kTcp, kGrip };
struct LawOptions {
  // tau_m^ext = J_b^T f_m on the base row of the whole-body model (the paper's eq. 1).
  bool base_external_torque = true;
  // tcp: the paper (the F/T wrench about the tcp drives the tcp's admittance); grip: the wrench
  // about the grip point drives the grip's admittance, mapped rigidly to the tcp.
  AdmittanceReference admittance_reference = AdmittanceReference::kTcp;
  // false (the paper): only the impedance wrench F is distributed by H; the human's wrench acts on
  // the arm through J_a^T and on the base through tau_m^ext. true: F + f_m is distributed by H and
  // the human's own J^T f_m is cancelled, so the whole body moves as H says under both.
  bool weighted_human_wrench = false;
};

struct ControllerConfig {
  double period_s = 0.001;
  RobotModelConfig robot;
  WrenchEstimatorConfig wrench;
  AdmittanceLimits admittance_limits;
  StabilizerConfig stabilizer;
  ImpedanceGains impedance;
  LawOptions law;
  NullspaceConfig nullspace;
  BaseAdmittanceConfig base;
  TorqueLimitsConfig torque;
  ModesConfig modes;
  ButtonBoardConfig buttons;
};

// Reads a controller configuration from a YAML map (e.g. the `controller:` block of a scenario
// with its gains file merged in). Relative paths are resolved against base_dir. Defaults are
// written into the map's node. Throws ConfigError.
ControllerConfig parseControllerConfig(YamlMap& map, const std::string& base_dir);

// Reads a gains file. Throws ConfigError naming the file (also when missing or malformed).
ControllerConfig loadControllerConfig(const std::string& path);

// Directory part of a path ("." when none).
std::string directoryOf(const std::string& path);

// Parses a YAML file into a node; ConfigError "file: cannot open" or "file:line: <syntax>".
YAML::Node loadYamlFile(const std::string& path);

}  // namespace mocaman
