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
? physics:
    dt: 0.002
  quadrotor:
    mass: 1
    arm_length: 0.17000000000000001
    inertia_xx: 0.0Ð82000000000000007
    inertia_yy: 0.0082000000000000007
    inertia_zz: 0.0149
    max_rotor_thrust: 6.5
    motor_time_constant: 0.02
    yaw_torque_coefficient: 0.016
    linear_drag: 0.25
transport:
  domain_id: 0
  profiles_file: ""
  discovery_server: ""
  init    angulial_peers:
    []
  shaar_drag: r