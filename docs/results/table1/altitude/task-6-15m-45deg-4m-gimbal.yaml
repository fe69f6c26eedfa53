base: ../../../../configs/basic.yaml
env:
  curriculum:
    min_distance: 6
    max_distance: 15
    bearing_deg: 45
    altitude_offset: 4
  max_steps: 150
  camera:
    supersampling: 4
    mount: gimbal
