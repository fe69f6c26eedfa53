# The paper's Table I (Darwish & Nakhmani 2023), as TrackGym runs it:
#   trackgym experiment experiments/table1.yaml --dir runs/table1
#   trackgym experiment --resume runs/table1          # after an interruption
# Every method is trained on the basic scene, then transferred to the complex
# scene (its final basic weights start the complex run) and evaluated at 3500,
# 4000 and 4500 complex episodes, like the paper's rows.
#
# Updates per episode. The paper trained ~5,500 episodes per scene in ~2
# weeks on a GPU, so its learning was not short of updates; here the learner
# is the bottleneck (~7.5 updates/s) and the replay rate limiter fixes the
# updates per episode. 5,000 basic episodes were ~7,400 updates (17 minutes)
# and scored 22-49% (docs/table1.md), where an hour of the same preset scores
# 81-93% (docs/results.md). So the basic stage runs 15,000 episodes (~45
# minutes), and the complex stage, whose episode counts are the paper's
# columns, samples each sequence 8 times instead of 4: twice the updates per
# complex episode. Every method gets the same. Methods run in this
# order, each with both seeds before the next, so an experiment cut short has
# whole rows; the order is the one docs/table1.md asks for.
#
# What every row shares (configs/basic.yaml): R2D2 sequence learning — 12-step
# sequences overlapping by half, the stored LSTM state and a 4-step burn-in
# (none for DQN_CNN, which has no LSTM), 3-step targets, values learned in
# hundredths of the reward without value rescaling, prioritized replay (eq. 8–9), Ape-X actors with εz-greedy exploration, the
# same network sizes, learning rate schedule and replay, and the same flight
# readings: the paper's ten plus the distance's change over the last step
# (env.observation.range_rate, since v10; DQN_CNN reads depth only). What differs is
# only what the paper varies: the algorithm (double Q, dueling head, or the
# depth-only CNN without LSTM) and the reward (cascade or not).
#
# "Ours" rows use the cascade reward as TrackGym ships it: shaping at 0.1,
# capped at 0, plus 1 point per metre of approach (configs/basic.yaml says
# why). The no-cascade rows keep that scale and the approach term but replace
# the cascade by the reference code's −1 − 0.1·d. Paper_Reward is
# Dueling_Double_Ours with the reward exactly as printed (eqs. 1–3 at full
# scale, no cap, no approach term). In the complex stage every other row also
# pays 0.5 per step (see the stage).
seeds: [1, 2]
# A done run keeps its weights, marks and CSVs; its replay checkpoints and
# experience log (2.5 GB per replay checkpoint, ~3 GB of log an hour) only
# served to resume it.
keep_replay: false
actors: 2
# Two runs (both seeds of a method) train at once, each learner on one
# intra-op thread (the basic preset's learner.threads): on this 2-core machine
# that made 10.5 updates/s in all, against 7.0 for one run with 2 threads
# and 8.7 for one with 1 (bench/learner_threads.sh on the complex stage;
# docs/learner.md, "Runs side by side"). Speed only: the updates per episode
# are the rate limiter's, whatever the pace.
parallel: 2
smoothing: 100
stages:
  - name: basic
    config: ../configs/basic.yaml
    max_episodes: 15000
  # The complex task's geometry in the open basic scene: the target starts
  # 6-15 m away within 45° of the heading and ±1 m of the agent's altitude,
  # as in the basic stage, and each level adds 2.5 m, 15° and 0.5 m, up to
  # complex level 3's 21-30 m, 135° (outside the field of view at the start)
  # and ±4 m at level 6, over the hovering target, without obstacles. The
  # basic stage never shows these targets: its 94% policy scored 6% at
  # complex level 3 even with no obstacles, which the scripted pursuit solves
  # 100% of the time (docs/table1.md, v3). This way the complex stage has
  # only obstacles and a moving target left to learn. Its camera renders 4×4
  # samples per pixel, as configs/complex.yaml's does: with one, the target
  # is invisible in almost every first frame beyond 15 m (docs/simulator.md).
  #
  # The level rises once 40% of the last 200 episodes at it (both actors)
  # intercepted, and at the latest every 1,250 episodes. Raised every 1,000
  # episodes by 5 m and 30° (v3-v7), no level above 0 was learned: the
  # ε = 0.026 actor's success at level 1 stayed at 28-43% per 1,000 updates
  # in v5, and at level 3 at 8-24% in v6 (docs/table1.md). Each level got
  # ~2,200 updates, where a basic run needs ~14,000 from scratch to first
  # score 60% at level 0 (docs/results.md, seed study).
  #
  # Half of a transferred stage's episodes above level 0 rehearse an easier
  # level (actor.lower_level_share): trained on the new level alone, the
  # policy lost the levels it had learned before it learned the new one
  # (95% -> 20% at level 0 over this stage; docs/table1.md, v4).
  #
  # A transferred stage samples only once its table holds 2,000 sequences
  # (~150 basic episodes), not 200: trained on the first 200 sequences of a
  # new table, the 94% basic policy fell to 48% within 1,000 updates on the
  # basic task itself, and to 90% with 2,000 (docs/table1.md, session 28).
  # The complex stage goes on at the learning rate the basic stage ended
  # with (5e-5): with both, the policy kept 94% over those 1,000 updates
  # (session 29). basic_wide learns at 1e-4: at 5e-5 with rehearsal (v5-v6)
  # it kept level 0 but learned no new level, and v4's loss of level 0 came
  # at the basic schedule's 2.5e-4 without rehearsal.
  #
  # Its episodes get the complex preset's 150 steps, not the basic one's
  # 100: at level 3, 94 of 100 episodes of the v5 pilot ended at the limit,
  # and its interceptions took 70 steps (docs/table1.md, v5). Starting the
  # target at ±2.5 m (v7) instead of ±1 m scored 3% at level 3 where v6 had
  # 17% (docs/table1.md, v7).
  - name: basic_wide
    config: ../configs/basic.yaml
    set: [training.curriculum.enabled=true, training.curriculum.success_threshold=0.4, training.curriculum.window=200,
          "training.curriculum.raise_by_episodes=[1250, 2500, 3750, 5000, 6250, 7500]", training.evaluation.level=6,
          env.curriculum.max_level=6, env.curriculum.min_distance_step=2.5, env.curriculum.distance_step=2.5,
          env.curriculum.bearing_step_deg=15, env.curriculum.altitude_step=0.5, env.camera.supersampling=4,
          replay.table.min_size_to_sample=2000, actor.lower_level_share=0.5, learner.learning_rate=1e-4,
          learner.learning_rate_final=1e-4, env.max_steps=150]
    init_from: basic
    max_episodes: 9000
  # Every complex step costs 0.5 (env.reward.step_cost, since v13). Without
  # it the complex stage learned to wait for the moving target to come near:
  # the time limit truncates, so to the learner waiting cost ~−15 against
  # −100 for a crash, and 67–72 of 100 mark episodes ran out the clock. From
  # the same basic_wide weights (seed 1) the marks went from 23 / 21 / 25%
  # to 23 / 28 / 32%, time limits to 54–67, collisions from 6–8 to 10–18
  # (docs/table1.md, session 38). Paper_Reward keeps the paper's reward,
  # whose full-scale shaping (−2 per step far from the target) already pays
  # for time; a method's own set wins over a stage's.
  - name: complex
    config: ../configs/complex.yaml
    set: [replay.table.samples_per_insert=8, replay.table.min_size_to_sample=2000, actor.lower_level_share=0.5,
          learner.learning_rate=5e-5, learner.learning_rate_final=5e-5, env.reward.step_cost=0.5]
    init_from: basic_wide
    max_episodes: 4500
    marks: [3500, 4000, 4500]
evaluation:
  episodes: 100
  seed: 1000000
methods:
  - name: Dueling_Double_Ours
    set: [learner.algorithm=double_dueling, env.reward.kind=cascade]
  - name: DQN_CNN
    set: [learner.algorithm=dqn_cnn, env.reward.kind=no_cascade]
  - name: Double_Dueling
    set: [learner.algorithm=double_dueling, env.reward.kind=no_cascade]
  - name: Paper_Reward
    set: [learner.algorithm=double_dueling, env.reward.kind=cascade, env.reward.shaping_scale=1,
          env.reward.clip_shaping_at_zero=false, env.reward.progress_reward=0, env.reward.step_cost=0]
  - name: Dueling_Ours
    set: [learner.algorithm=dueling, env.reward.kind=cascade]
  - name: Double_Ours
    set: [learner.algorithm=double, env.reward.kind=cascade]
  - name: Double
    set: [learner.algorithm=double, env.reward.kind=no_cascade]
