# The complex scene (the paper's Fig. 2b): 40 obstacles generated from each
# episode's seed, among which the target is often occluded; the target moves
# between random waypoints, starts close and is placed farther away as the
# success rate rises or the episodes pass 750, 1500 and 2250 (the
# curriculum). Trains the basic preset's network with its settings, so a
# basic checkpoint transfers as it is:
#   trackgym train --config configs/complex.yaml --init-from runs/BASIC
# The exact task: docs/table1.md ("The complex task").
base: basic.yaml
env:
  scene:
    kind: complex
    variant: outdoor
    num_obstacles: 40
  target:
    # Flies between 4 random waypoints 2–15 m from its start, at 0.5 m/s
    # (+0.2 m/s per curriculum level).
    behavior: random_waypoints
    speed: 0.5
  # Level 0 is the basic task (6–15 m, up to 45° off the heading); each level
  # adds 5 m, 30° and 0.2 m/s, up to 21–30 m and 135° at level 3.
  curriculum:
    max_level: 3
    min_distance: 6
    max_distance: 15
    min_distance_step: 5
    distance_step: 5
    bearing_deg: 45
    bearing_step_deg: 30
    speed_step: 0.2
  max_steps: 150
  # 4×4 samples per pixel: with one, the 8 cm tall target shows in the first
  # frame of 11% of episodes 15–20 m away and 4% at 25–30 m; with 4×4, in
  # 100% and 88% (docs/simulator.md). Levels 2–3 start it 16–30 m away.
  camera:
    supersampling: 4
training:
  curriculum:
    enabled: true
    success_threshold: 0.6
    window: 200
    # ...and at the latest at these episodes, so that every method meets the
    # hardest level at the same episode and trains on it for 1,250 episodes
    # before the first Table I mark (3,500). By success alone, the first
    # transferred run stayed at level 0 for ~4,000 of its 4,500 episodes.
    raise_by_episodes: [750, 1500, 2250]
  # Checkpoints are judged on the hardest level, the task the curriculum leads to.
  evaluation:
    level: 3
