# The basic scene (the paper's Fig. 2a): ground, one obstacle, the target.
# Learns to recognise and intercept the target. Every key not given here
# keeps its default (see README "Configuration").
env:
  scene:
    kind: basic
  target:
    behavior: hover
  reward:
    kind: cascade
