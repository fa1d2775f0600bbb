# Loco-motion priority weights on the painting task: eta_B x eta_A of the locomotion mode (used
# while walking the sprayer to the wall), against time to target and paint coverage.
name: priority_weights
scenario: ../painting.yaml
parameters:
  - path: controller.whole_body.locomotion.eta_base
    values: [0.5, 1, 2]
  - path: controller.whole_body.locomotion.eta_arm
    values: [1, 3, 6]
metrics: [base.time_to_target_s, paint.path1.coverage, paint.path2.coverage, human.max_force_N, human.mean_force_N,
          base.travel_m, stability.late_force_std_N]
