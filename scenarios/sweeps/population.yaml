# The default configuration on a population of workers (docs/stability.md): 100 biomechanical
# workers drawn by the subject sampler over the literature's ranges (height and mass as the paper's
# cohort; endpoint stiffness 200-2000 N/m log-uniform by co-contraction; reaction time 100-250 ms;
# walking 0.2-0.6 m/s and painting 0.05-0.25 m/s, each worker at its own pace) paint the paper's
# task. A run passes when it meets painting.yaml's expectations.
name: population
scenario: ../painting.yaml
set: {human.subject_speeds: true, duration_s: 200, end_after_script_s: 1.0}
population: {count: 100, seed: 1}
metrics: [paint.path1.coverage, paint.path2.coverage, human.max_force_N, limits.velocity_violations, safety.reflexes,
          stability.late_force_std_N, stability.oscillation_index, stability.band_force_rms_N, duration_s,
          worker.pace_ratio.locomotion, worker.pace_ratio.painting, worker.guidance_force_N.mean, worker.guidance_force_N.max,
          worker.shoulder_flex_pct_mvc.max, worker.elbow_flex_pct_mvc.max, worker.shoulder_abd_pct_mvc.max, worker.shoulder_rot_pct_mvc.max]
