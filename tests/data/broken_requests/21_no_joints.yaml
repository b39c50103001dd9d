# A robot state without its joints.
stack: examples/stacks/humanoid/double_support.yaml
request: {has_robot_state: true, base_position: [0, 0, 0.93], base_orientation: [1, 0, 0, 0], joints: {positions: -1000, velocities: -1000, accelerations: -1000}}
expect: 'invalid_input: joint_positions, joint_velocities and joint_accelerations need one entry per joint'
