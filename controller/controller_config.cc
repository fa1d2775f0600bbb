#include "controller/controller_config.h"

#include <fstream>

namespace mocaman {
namespace {

Vec6 stack(const Vec3& a, const Vec3& b) {
  Vec6 v;
  v << a, b;
  return v;
}

Vec3 positive3(YamlMap& m, const std::string& key, const Vec3& fallback) {
  const Vec3 v = m.get<Vec3>(key, fallback);
  if (!(v.array() > 0.0).all()) m.fail(key, "every entry must be > 0");
  return v;
}

Vec3 nonNegative3(YamlMap& m, const std::string& key, const Vec3& fallback) {
  const Vec3 v = m.get<Vec3>(key, fallback);
  if (!(v.array() >= 0.0).all()) m.fail(key, "every entry must be >= 0");
  return v;
}

ButtonCommand parseButtonCommand(YamlMap& m, const std::string& key, const std::string& name) {
  if (name == "admittance") return ButtonCommand::kAdmittance;
  if (name == "behaviour") return ButtonCommand::kBehaviour;
  if (name == "gripper") return ButtonCommand::kGripper;
  if (name == "priority") return ButtonCommand::kPriority;
  if (name == "tare") return ButtonCommand::kTare;
  if (name == "none") return ButtonCommand::kNone;
  m.fail(key, "unknown button command '" + name + "' (admittance, behaviour, gripper, priority, tare, none)");
}

int parseBehaviour(YamlMap& m, const std::string& key, const std::string& name) {
  if (name == "low") return 0;
  if (name == "medium") return 1;
  if (name == "high") return 2;
  m.fail(key, "must be low, medium or high (got '" + name + "')");
}

void parseRobot(YamlMap m, const std::string& base_dir, RobotModelConfig& r) {
  std::string urdf = m.get<std::string>("urdf", "../../models/moca/moca.urdf");
  r.urdf_path = (!urdf.empty() && urdf[0] == '/') ? urdf : base_dir + "/" + urdf;
  if (!std::ifstream(r.urdf_path).good()) m.fail("urdf", "cannot open '" + r.urdf_path + "'");
  const Vec7 arm = m.get<Vec7>("arm_armature_kgm2", Vec7::Constant(0.1));
  if (!(arm.array() >= 0.0).all()) m.fail("arm_armature_kgm2", "every entry must be >= 0");
  for (int i = 0; i < kArmDof; ++i) r.arm_armature_kgm2[i] = arm(i);
  r.payload_mass_kg = m.nonNegative("payload_mass_kg", 1.5);
  r.payload_com_tcp_m = m.get<Vec3>("payload_com_tcp_m", Vec3(0.0389, 0.0, 0.0318));
  m.finish();
}

void parseWrench(YamlMap m, WrenchEstimatorConfig& w) {
  w.handle_mass_kg = m.nonNegative("handle_mass_kg", 0.2);
  w.handle_com_m = m.get<Vec3>("handle_com_m", Vec3(0, 0, 0.07));
  w.force_range_N = m.positive("force_range_N", 300.0);
  w.torque_range_Nm = m.positive("torque_range_Nm", 30.0);
  w.stale_timeout_s = m.positive("stale_timeout_s", 0.01);
  w.lowpass_cutoff_hz = m.positive("lowpass_cutoff_hz", 8.0);
  w.deadband_force_N = m.nonNegative("deadband_force_N", 1.5);
  w.deadband_torque_Nm = m.nonNegative("deadband_torque_Nm", 0.15);
  w.tare_ramp_s = m.nonNegative("tare_ramp_s", 0.5);
  m.finish();
}

void parseAdmittance(YamlMap m, ControllerConfig& c) {
  const Vec6 inertia = stack(positive3(m, "inertia_linear_kg", Vec3::Constant(5.0)),
                             positive3(m, "inertia_angular_kgm2", Vec3::Constant(0.5)));
  YamlMap behaviours = m.map("behaviours");
  const char* names[3] = {"low", "medium", "high"};
  const double lin[3] = {120.0, 70.0, 40.0}, ang[3] = {12.0, 7.0, 4.0};
  for (int b = 0; b < 3; ++b) {
    YamlMap bm = behaviours.map(names[b]);
    c.modes.behaviours[b].inertia = inertia;
    c.modes.behaviours[b].damping = stack(nonNegative3(bm, "damping_linear_Ns_per_m", Vec3::Constant(lin[b])),
                                          nonNegative3(bm, "damping_angular_Nms_per_rad", Vec3::Constant(ang[b])));
    bm.finish();
  }
  behaviours.finish();
  c.admittance_limits.max_linear_speed_mps =
      m.positive("max_linear_speed_mps", 0.6);
  c.admittance_limits.max_angular_speed_radps =
      m.positive("max_angular_speed_radps", 1.0);
  const std::string ref = m.get<std::string>("reference_point", "tcp");
  if (ref != "tcp" && ref != "grip") m.fail("reference_point", "must be tcp or grip (got '" + ref + "')");
  c.law.admittance_reference = ref == "grip" ? AdmittanceReference::kGrip : AdmittanceReference::kTcp;
  m.finish();
}

void parseImpedance(YamlMap m, ImpedanceGains& g) {
  g.stiffness = stack(nonNegative3(m, "stiffness_linear_N_per_m", Vec3::Constant(1000.0)),
                      nonNegative3(m, "stiffness_angular_Nm_per_rad", Vec3::Constant(100.0)));
  g.damping = stack(nonNegative3(m, "damping_linear_Ns_per_m", Vec3::Constant(80.0)),
                    nonNegative3(m, "damping_angular_Nms_per_rad", Vec3::Constant(6.0)));
  g.velocity_feedforward = m.get<bool>("velocity_feedforward", false);
  m.finish();
}

void parseNullspace(YamlMap m, NullspaceConfig& n) {
  n.arm_stiffness_Nm_per_rad = m.nonNegative("arm_stiffness_Nm_per_rad", 10.0);
  n.arm_damping_Nms_per_rad = m.nonNegative("arm_damping_Nms_per_rad", 6.3);
  n.base_damping = nonNegative3(m, "base_damping", Vec3(10, 10, 5));
  n.base_yaw_stiffness_Nm_per_rad = m.nonNegative("base_yaw_stiffness_Nm_per_rad", 0.0);
  n.has_posture = m.has("posture_rad");
  if (n.has_posture) n.posture_rad = m.get<Vec7>("posture_rad");
  else m.allow("posture_rad");  // optional: the start posture is held when absent
  m.finish();
}

void parseWholeBody(YamlMap m, ModesConfig& modes, LawOptions& law) {
  law.base_external_torque = m.get<bool>("base_external_torque", true);
  law.weighted_human_wrench = m.get<bool>("weighted_human_wrench", false);
  for (const char* name : {"manipulation", "locomotion"}) {
    YamlMap w = m.map(name);
    PriorityWeights& p = std::string(name) == "manipulation" ? modes.manipulation : modes.locomotion;
    const PriorityWeights def = std::string(name) == "manipulation" ? PriorityWeights{5, 1, 5} : PriorityWeights{1, 3, 1};
    p.eta_base = w.positive("eta_base", def.eta_base);
    p.eta_arm = w.positive("eta_arm", def.eta_arm);
    p.eta_base_yaw = w.positive("eta_base_yaw", p.eta_base);  // default: the paper's H
    p.twist_steers_base = w.get<bool>("twist_steers_base", false);
    w.finish();
  }
  modes.ramp_s = m.nonNegative("ramp_s", 0.5);
  m.finish();
}

void parseBase(YamlMap m, BaseAdmittanceConfig& b) {
  const double ml = m.positive("linear_inertia_kg", 30.0);
  const double my = m.positive("yaw_inertia_kgm2", 60.0);
  const double dl = m.nonNegative("linear_damping_Ns_per_m", 100.0);
  const double dy = m.nonNegative("yaw_damping_Nms_per_rad", 240.0);
  b.inertia = Vec3(ml, ml, my);
  b.damping = Vec3(dl, dl, dy);
  b.max_linear_speed_mps = m.positive("max_linear_speed_mps", 1.5);
  b.max_angular_speed_radps = m.positive("max_angular_speed_radps", 3.0);
  b.max_linear_accel_mps2 = m.positive("max_linear_accel_mps2", 0.6);
  b.max_angular_accel_radps2 = m.positive("max_angular_accel_radps2", 1.5);
  m.finish();
}

void parseTorque(YamlMap m, TorqueLimitsConfig& t) {
  t.max_Nm = m.get<Vec7>("limits_Nm", t.max_Nm);
  if (!(t.max_Nm.array() > 0.0).all()) m.fail("limits_Nm", "every entry must be > 0");
  t.rate_limit_Nm_per_s = m.positive("rate_limit_Nm_per_s", 1000.0);
  m.finish();
}

void parseModesAndButtons(YamlMap modes, YamlMap buttons, ControllerConfig& c) {
  c.modes.initial_admittance = modes.get<bool>("initial_admittance", false);
  c.modes.initial_behaviour = parseBehaviour(modes, "initial_behaviour", modes.get<std::string>("initial_behaviour", "medium"));
  const std::string prio = modes.get<std::string>("initial_priority", "manipulation");
  if (prio != "manipulation" && prio != "locomotion")
    modes.fail("initial_priority", "must be manipulation or locomotion (got '" + prio + "')");
  c.modes.initial_priority = prio == "locomotion" ? Priority::kLocomotion : Priority::kManipulation;
  c.modes.initial_gripper_closed = modes.get<bool>("initial_gripper_closed", false);
  modes.finish();

  const int debounce = buttons.get<int>("debounce_samples", 3);
  if (debounce < 1) buttons.fail("debounce_samples", "must be >= 1");
  c.buttons.debounce_samples = debounce;
  YAML::Node map = buttons.raw("map");
  if (!map.IsDefined() || map.IsNull()) {
    map = YAML::Node(YAML::NodeType::Sequence);
    map.SetStyle(YAML::EmitterStyle::Flow);
    for (const char* n : {"admittance", "behaviour", "gripper", "priority"}) map.push_back(n);
  }
  if (!map.IsSequence() || map.size() != 4) buttons.fail("map", "expected a list of 4 button commands");
  for (int i = 0; i < 4; ++i) {
    if (!map[i].IsScalar()) buttons.fail("map", "entry " + std::to_string(i + 1) + " is not a command name");
    c.modes.map[i] = parseButtonCommand(buttons, "map", map[i].Scalar());
  }
  for (int i = 0; i < 4; ++i) {
    c.buttons.states[i] = buttonStates(c.modes.map[i]);
    switch (c.modes.map[i]) {
      case ButtonCommand::kAdmittance: c.buttons.initial[i] = c.modes.initial_admittance; break;
      case ButtonCommand::kBehaviour: c.buttons.initial[i] = c.modes.initial_behaviour; break;
      case ButtonCommand::kGripper: c.buttons.initial[i] = c.modes.initial_gripper_closed; break;
      case ButtonCommand::kPriority: c.buttons.initial[i] = static_cast<int>(c.modes.initial_priority); break;
      default: c.buttons.initial[i] = 0;
    }
  }
  buttons.finish();
}

}  // namespace

std::string directoryOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
}

YAML::Node loadYamlFile(const std::string& path) {
  if (!std::ifstream(path).good()) throw ConfigError(path + ": cannot open file");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
}

ControllerConfig parseControllerConfig(YamlMap& m, const std::string& base_dir) {
  ControllerConfig c;
  parseRobot(m.map("robot"), base_dir, c.robot);
  parseWrench(m.map("wrench"), c.wrench);
  parseAdmittance(m.map("admittance"), c);
  parseImpedance(m.map("impedance"), c.impedance);
  parseNullspace(m.map("nullspace"), c.nullspace);
  parseWholeBody(m.map("whole_body"), c.modes, c.law);
  parseBase(m.map("base"), c.base);
  parseTorque(m.map("torque"), c.torque);
  parseModesAndButtons(m.map("modes"), m.map("buttons"), c);
  m.finish();
  return c;
}

ControllerConfig loadControllerConfig(const std::string& path) {
  YamlMap m(loadYamlFile(path), path);
  return parseControllerConfig(m, directoryOf(path));
}

}  // namespace mocaman
