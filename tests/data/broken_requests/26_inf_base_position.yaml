# A base position that is infinite.
stack: examples/stacks/humanoid/double_support.yaml
request: {has_robot_state: true, base_position: [.inf, 0, 0.93], base_orientation: [1, 0, 0, 0]}
expect: 'invalid_input: the robot state or accelerations hold NaN or Inf'
