# A second contact entry whose rotation swaps two axes (determinant −1).
stack: examples/stacks/double_support.yaml
request: {force: [0, 0, 588.6], contacts: [{name: left_foot, active: true, position: [0, 0.1, 0], rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1]}, {name: right_foot, active: true, position: [0, -0.1, 0], rotation: [1, 0, 0, 0, 0, 1, 0, 1, 0]}]}
expect: "invalid_input: contact 'right_foot': a pose with NaN or Inf, or a rotation that is not orthonormal"
