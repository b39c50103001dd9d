# A robot state sent to a stack without a robot.
stack: examples/stacks/double_support.yaml
request: {has_robot_state: true, base_orientation: [1, 0, 0, 0]}
expect: 'invalid_input: this stack has no robot'
