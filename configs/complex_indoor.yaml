# The complex scene's indoor variant: a 60 m × 60 m room with walls and a
# ceiling, pillars, walls, gates and trees inside; otherwise as complex.yaml.
base: complex.yaml
env:
  scene:
    variant: indoor
    num_obstacles: 25
    region_half_size: 30
    room_height: 12
