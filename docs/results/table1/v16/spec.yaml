# The experiment as `trackgym experiment` loaded it; --resume reads this file.
seeds:
  - 1
actors: 2
parallel: 1
smoothing: 100
keep_replay: false
methods:
  - name: Dueling_Double_Ours
    config: ""
    set:
      - learner.algorithm=double_dueling
      - env.reward.kind=cascade
stages:
  - name: basic
    config: /work/exp-src-45/configs/basic.yaml
    set:
      - learner.threads=1
    init_from: ""
    max_episodes: 15000
    marks:
      []
    duration: 24h
  - name: basic_wide
    config: /work/exp-src-45/configs/basic.yaml
    set:
      - learner.threads=1
      - training.curriculum.enabled=true
      - training.curriculum.success_threshold=0.4
      - training.curriculum.window=200
      - training.curriculum.raise_by_episodes=[1250, 2500, 3750, 5000, 6250, 7500]
      - training.evaluation.level=6
      - env.curriculum.max_level=6
      - env.curriculum.min_distance_step=2.5
      - env.curriculum.distance_step=2.5
      - env.curriculum.bearing_step_deg=15
      - env.curriculum.altitude_step=0.5
      - env.camera.supersampling=4
      - replay.table.min_size_to_sample=2000
      - actor.lower_level_share=0.5
      - learner.learning_rate=1e-4
      - learner.learning_rate_final=1e-4
      - env.max_steps=150
    init_from: basic
    max_episodes: 9000
    marks:
      []
    duration: 24h
  - name: complex
    config: /work/exp-src-45/configs/complex.yaml
    set:
      - learner.threads=1
      - replay.table.samples_per_insert=8
      - replay.table.min_size_to_sample=2000
      - learner.learning_rate=5e-5
      - learner.learning_rate_final=5e-5
      - env.reward.step_cost=0.5
      - actor.lower_level_share=0.25
      - training.curriculum.raise_by_episodes=[300, 600, 900]
    init_from: basic_wide
    max_episodes: 4500
    marks:
      - 3500
      - 4000
      - 4500
    duration: 24h
evaluation:
  episodes: 100
  seed: 1000000
  level: -1
