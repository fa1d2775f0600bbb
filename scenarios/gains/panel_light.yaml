# Controller panel, light admittance: the default law with the admittance's virtual mass a fifth
# of the default's (scenarios/gains/default.yaml: 5 -> 1 kg, 0.5 -> 0.1 kg m^2). Why it is in the
# panel: the worker model is the measuring instrument, and a change to it is judged on several
# controllers, not on the default alone (docs/experiment.md, "The controller panel"). A light
# admittance answers the hand faster and couples more tightly with a stiff arm: the case where a
# worker term tuned on the default showed it reorders controllers (it lowered this controller's
# pass rate while it raised the default's). Every key not set here keeps its built-in default.
admittance:
  inertia_linear_kg: [1.0, 1.0, 1.0]
  inertia_angular_kgm2: [0.1, 0.1, 0.1]
