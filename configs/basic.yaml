# The basic scene (the paper's Fig. 2a): ground, one obstacle, the target.
# Learns to recognise and intercept the target. Every key not given here
# keeps its default (see README "Configuration").
#
# Tuned so that `trackgym train` learns on a 2-core CPU machine within an
# hour (docs/results.md has the runs behind each choice).
env:
  scene:
    kind: basic
  target:
    behavior: hover
  # One fixed task, hard enough that flying straight ahead fails (22%): the
  # target starts 6–15 m away, up to 45° off the heading (the edge of the
  # 90° field of view). Level 0 of the defaults (±20°, 6–12 m) is solved 55%
  # of the time by flying forward.
  curriculum:
    bearing_deg: 45
    max_distance: 15
  reward:
    kind: cascade
    # The paper's shaping at full scale makes crashing (−100) better than
    # flying on at −2 per step, and hovering next to the target better than
    # intercepting it; at 0.1 the terminal rewards decide.
    shaping_scale: 0.1
    # 1 per metre of approach (potential-based: sums to d_start − d_end, so
    # it pays for nothing but approaching); says which way the target is
    # long before the +100 does.
    progress_reward: 1.0
    # Within 6 m the heading and altitude bonuses outweigh the distance term,
    # so circling next to the target pays; capping the shaping at 0 makes it
    # pay nothing (docs/results.md, runs 9 and 11-13).
    clip_shaping_at_zero: true
  # The distance's change over the last step (m), after the paper's ten
  # flight readings: once the target has left the frame, it says whether a
  # climb or a turn brought the target closer, which the distance alone does
  # not. With the target up to 4 m above or below, a policy learned from
  # scratch in an hour scored 40% without it and 80% with it; on this task
  # (seed 1) the first evaluation at or above 60% came after 2,924 updates
  # (6 minutes) instead of 17,824, and 15,000 episodes ended at 97% instead
  # of 94% (docs/table1.md, sessions 35-36).
  observation:
    range_rate: true
  # A successful interception takes ~12 steps here; 100 steps bound a lost one.
  max_steps: 100
model:
  # The ten flight readings and the range rate (scaled so that a 1 m step
  # toward the target reads -2), stated so that a program reading this
  # section alone builds the network the env's observations fit.
  vector_dim: 11
  vector_scale: [2, 2, 2, 20, 100, 100, 100, 100, 10, 100, 0.5]
  conv_channels: [16, 32, 32]
  fc_size: 128
  lstm_size: 128
learner:
  # Values are learned in hundredths of the reward (an interception is worth
  # 1), not in R2D2's rescaled units (9.05): Adam moves each weight by about
  # the learning rate per update, so large values take many more updates,
  # and after an hour the rescaled values were still a half to a quarter of
  # the returns, too far from converged for a steady greedy policy. On seed 1
  # the final checkpoint went from 39% to 66% (docs/results.md, session 24).
  # Adam's ε follows the gradients, which shrink with the values.
  value_rescaling: false
  reward_scale: 0.01
  adam_epsilon: 1.0e-5
  learning_rate: 2.5e-4
  # Falls to a fifth over the first 20,000 updates (~an hour here): late
  # updates then move the greedy policy less (docs/results.md, session 10).
  learning_rate_final: 5.0e-5
  learning_rate_decay_updates: 20000
  target_update_period: 200
  # Checkpoints are evaluated with a moving average of the online weights
  # over ~500 updates (~2 minutes): single snapshots of the online network
  # swung by 20–50 points between checkpoints minutes apart.
  policy_averaging: 0.002
  # bfloat16 network passes where the CPU has them natively (AVX512-BF16,
  # AMX-BF16: 1.6x the updates/s of float32), float32 elsewhere (emulated
  # bfloat16 ran 18x slower than float32 on an AVX2 CPU; docs/learner.md).
  precision: auto
  # One intra-op thread: the actors (one per core) share the 2 cores with
  # the learner, and a second thread's share of every parallel region waits
  # for one. A cluster of this preset made 9.18 updates/s with 1 thread
  # against 7.80 with 2, the complex stage 8.72 against 6.97 (quiet machine,
  # bench/learner_threads.sh; docs/learner.md, "Runs side by side"). A
  # learner with cores of its own (another host) wants more.
  threads: 1
actor:
  # With the launcher's default 2 actors, Ape-X's alpha of 7 gives ε = 0.4
  # and 0.0007; alpha 3 gives 0.4 and 0.026.
  apex_alpha: 3
  # εz-greedy: an exploratory action is held for 1–10 steps (P(n) ∝ n^−2).
  # One-step ε-greedy almost never chains the 2–3 turns (15° each) that bring
  # a target 30–45° off the heading ahead, so the policy stayed at flying
  # forward (docs/results.md).
  exploration_max_duration: 10
replay:
  table:
    # 25,000 sequences of 12 steps (overlapping by half): the last ~7
    # minutes (~3,500 episodes) of play here, where the rate limiter lets the
    # actors insert ~63 sequences/s (4 samples per insert at ~7.4 updates of
    # 32). With 100,000 steps (the last ~2.2 minutes) seed 2 swung between 42
    # and 96% from minute 16 to 36; with 300,000 it held 90-100% from minute
    # 16 on, and seed 1 94-100% from minute 11 (docs/results.md, session
    # 42). The table takes ~1.5 GB in memory and 2.5 GB on disk per replay
    # checkpoint (a run keeps two).
    max_steps: 300000
    min_size_to_sample: 200
    # The IS exponent σ reaches 1 (full correction, eq. 9) after 500,000
    # sampled sequences, within an hour here; the default 2,000,000 left it
    # near 0.5 at the end of a run.
    importance_anneal_samples: 500000
training:
  curriculum:
    enabled: false
