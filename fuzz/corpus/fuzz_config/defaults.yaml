transport:
  domain_id: 0
  profiles_file: ""
  discovery_server: ""
  initial_peers:
    []
  shared_memory: true
  shm_segment_mb: 32
  udp_buffer_kb: 4096
  write_timeout_s: 10
  run_id: ""
logging:
  level: info
  file: ""
env:
  physics:
    dt: 0.002
  quadrotor:
    mass: 1
    arm_length: 0.17000000000000001
    inertia_xx: 0.0082000000000000007
    inertia_yy: 0.0082000000000000007
    inertia_zz: 0.0149
    max_rotor_thrust: 6.5
    motor_time_constant: 0.02
    yaw_torque_coefficient: 0.016
    linear_drag: 0.25
    angular_drag: 0.002
    collision_radius: 0.29999999999999999
  controller:
    velocity_gain_xy: 2.5
    velocity_gain_z: 4
    max_accel_xy: 5
    max_tilt_deg: 35
    attitude_gain: 8
    yaw_gain: 3
    rate_gain_xy: 18
    rate_gain_z: 8
  actions:
    control_period_s: 0.5
    forward_speed: 2
    backward_speed: 2
    vertical_speed: 1
    yaw_rate_deg: 30
  camera:
    width: 128
    height: 45
    horizontal_fov_deg: 90
    near_clip: 0.10000000000000001
    max_depth: 100
  scene:
    kind: basic
    variant: outdoor
    num_obstacles: 40
    region_half_size: 40
    room_height: 12
  target:
    behavior: hover
    speed: 0
    patrol_half_length: 5
    size: 0.59999999999999998
  curriculum:
    level: 0
    max_level: 6
    min_distance: 6
    max_distance: 12
    distance_step: 8
    min_distance_step: 0
    bearing_deg: 20
    bearing_step_deg: 30
    altitude_offset: 1
    altitude_step: 1
    speed_step: 0.29999999999999999
  reward:
    kind: cascade
    phi: 0.40000000000000002
    stage2_distance: 10
    stage3_distance: 6
    intercept_distance: 2
    success_reward: 100
    failure_reward: -100
    return_cutoff: -300
    shaping_scale: 1
    clip_shaping_at_zero: false
    progress_reward: 0
  geofence:
    xy_limit: 200
    max_altitude: 100
  max_steps: 300
  start_altitude: 5
model:
  height: 45
  width: 128
  frame_stack: 4
  use_rgb: true
  use_vector: true
  vector_dim: 10
  vector_scale:
    - 2
    - 2
    - 2
    - 20
    - 100
    - 100
    - 100
    - 100
    - 10
    - 100
  conv_channels:
    - 32
    - 64
    - 64
  conv_kernels:
    - 8
    - 4
    - 3
  conv_strides:
    - 4
    - 2
    - 1
  fc_size: 256
  lstm_size: 256
  dueling: true
  num_actions: 6
learner:
  algorithm: double_dueling
  double_q: true
  gamma: 0.98999999999999999
  n_step: 3
  burn_in: 4
  value_rescaling: false
  rescaling_epsilon: 0.001
  huber_delta: 1
  learning_rate: 0.0001
  learning_rate_final: 0
  learning_rate_decay_updates: 0
  adam_epsilon: 0.001
  max_grad_norm: 40
  priority_eta: 0.90000000000000002
  target_update_period: 1000
  policy_averaging: 0
  threads: 2
  precision: float32
  seed: 1
replay:
  table:
    max_steps: 100000
    max_megabytes: 4096
    sampler: prioritized
    priority_exponent: 0.59999999999999998
    importance_exponent: 0.40000000000000002
    importance_anneal_samples: 2000000
    samples_per_insert: 4
    min_size_to_sample: 100
    error_buffer: 400
    max_priority: 10000
    seed: 1
  checkpoint_dir: ""
  checkpoint_period_s: 600
  keep_checkpoints: 2
  status_period_s: 1
  max_credits_per_learner: 8
  log_dir: ""
  log_segment_mb: 256
  log_prune: false
actor:
  sequence_length: 12
  sequence_period: 6
  epsilon_schedule: apex
  apex_base: 0.40000000000000002
  apex_alpha: 7
  epsilon_start: 1
  epsilon_end: 0.050000000000000003
  epsilon_decay_steps: 50000
  exploration_max_duration: 1
  exploration_duration_exponent: 2
  wait_for_weights_s: 120
  status_period_s: 1
  seed: 1
  zstd_level: 1
training:
  batch_size: 32
  prefetch_batches: 4
  weights_period: 10
  weights_dtype: float32
  checkpoint_period_s: 300
  keep_checkpoints: 2
  max_updates: 0
  max_episodes: 0
  checkpoint_at_episodes:
    []
  init_from: ""
  status_period_s: 1
  curriculum:
    enabled: true
    success_threshold: 0.69999999999999996
    window: 50
  evaluation:
    episodes: 50
    seed: 3000000
    level: -1
