# The experiment as `trackgym experiment` loaded it; --resume reads this file.
seeds:
  - 1
actors: 2
smoothing: 100
keep_replay: false
methods:
  - name: Dueling_Double_Ours
    config: ""
    set:
      - learner.algorithm=double_dueling
      - env.reward.kind=cascade
  - name: DQN_CNN
    config: ""
    set:
      - learner.algorithm=dqn_cnn
      - env.reward.kind=no_cascade
  - name: Double_Dueling
    config: ""
    set:
      - learner.algorithm=double_dueling
      - env.reward.kind=no_cascade
  - name: Paper_Reward
    config: ""
    set:
      - learner.algorithm=double_dueling
      - env.reward.kind=cascade
      - env.reward.shaping_scale=1
      - env.reward.clip_shaping_at_zero=false
      - env.reward.progress_reward=0
  - name: Dueling_Ours
    config: ""
    set:
      - learner.algorithm=dueling
      - env.reward.kind=cascade
  - name: Double_Ours
    config: ""
    set:
      - learner.algorithm=double
      - env.reward.kind=cascade
  - name: Double
    config: ""
    set:
      - learner.algorithm=double
      - env.reward.kind=no_cascade
stages:
  - name: basic
    config: /work/exp-src-v12/configs/basic.yaml
    set:
      []
    init_from: ""
    max_episodes: 15000
    marks:
      []
    duration: 24h
  - name: basic_wide
    config: /work/exp-src-v12/configs/basic.yaml
    set:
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
    config: /work/exp-src-v12/configs/complex.yaml
    set:
      - replay.table.samples_per_insert=8
      - replay.table.min_size_to_sample=2000
      - actor.lower_level_share=0.5
      - learner.learning_rate=5e-5
      - learner.learning_rate_final=5e-5
      - env.curriculum.obstacles_step=10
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
