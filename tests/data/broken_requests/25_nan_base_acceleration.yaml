# A base acceleration with NaN.
stack: examples/stacks/humanoid/double_support.yaml
request: {has_robot_state: true, base_position: [0, 0, 0.93], base_orientation: [1, 0, 0, 0], base_linear_acceleration: [0, 0, .nan]}
expect: 'invalid_input: the robot state or accelerations hold NaN or Inf'
