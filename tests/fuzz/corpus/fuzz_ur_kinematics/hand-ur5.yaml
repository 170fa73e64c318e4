kinematics:
  shoulder:
    x: 0
    y: -0.0
    z: 0.089159
    roll: 0
    pitch: 0
    yaw: 0
  upper_arm:
    x: 0
    y: -0.0
    z: 0.0
    roll: 1.5707963267948966
    pitch: 0
    yaw: 0
  forearm:
    x: -0.425
    y: -0.0
    z: 0.0
    roll: 0
    pitch: 0
    yaw: 0
  wrist_1:
    x: -0.39225
    y: -0.0
    z: 0.10915
    roll: 0
    pitch: 0
    yaw: 0
  wrist_2:
    x: 0
    y: -0.09465
    z: 5.795640976964849e-18
    roll: 1.5707963267948966
    pitch: 0
    yaw: 0
  wrist_3:
    x: 0
    y: 0.0823
    z: 5.039421578491359e-18
    roll: -1.5707963267948966
    pitch: 0
    yaw: 0
  hash: calib_12345
