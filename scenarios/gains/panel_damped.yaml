# Controller panel, damped admittance: the default law with every admittance behaviour's damping
# three times the default's (scenarios/gains/default.yaml: low 120 -> 360, medium 70 -> 210,
# high 40 -> 120 N s/m; angular likewise). Why it is in the panel: the worker model is the
# measuring instrument, and a change to it is judged on several controllers, not on the default
# alone (docs/experiment.md, "The controller panel"). A heavier-feeling robot is the case a worker
# meets by pushing harder and walking slower; it must take more time and force than the default,
# as admittance user studies report for higher virtual damping, and it must still finish.
# Every key not set here keeps its built-in default.
admittance:
  behaviours:
    low:    {damping_linear_Ns_per_m: [360, 360, 360], damping_angular_Nms_per_rad: [36, 36, 36]}
    medium: {damping_linear_Ns_per_m: [210, 210, 210], damping_angular_Nms_per_rad: [21, 21, 21]}
    high:   {damping_linear_Ns_per_m: [120, 120, 120], damping_angular_Nms_per_rad: [12, 12, 12]}
