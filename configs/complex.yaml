# The complex scene (the paper's Fig. 2b): many obstacles generated from the
# seed, the target often occluded. Start from weights trained on basic.
env:
  scene:
    kind: complex
    variant: outdoor
    num_obstacles: 40
  target:
    behavior: patrol
    speed: 0.5
  reward:
    kind: cascade
