# An unset base orientation (all zeros).
stack: examples/stacks/humanoid/double_support.yaml
request: {has_robot_state: true, base_position: [0, 0, 0.93], base_orientation: [0, 0, 0, 0]}
expect: 'invalid_input: base_orientation is not a unit quaternion'
