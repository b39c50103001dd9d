# A wrench sent to a stack with a robot.
stack: examples/stacks/humanoid/double_support.yaml
request: {force: [0, 0, 588.6]}
expect: 'invalid_input: this stack has a robot: send its state'
