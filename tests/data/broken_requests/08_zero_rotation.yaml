# A contact rotation of zeros (an unset field).
stack: examples/stacks/double_support.yaml
request: {force: [0, 0, 588.6], contacts: [{name: left_foot, active: true, position: [0, 0.1, 0], rotation: [0, 0, 0, 0, 0, 0, 0, 0, 0]}]}
expect: "invalid_input: contact 'left_foot': a pose with NaN or Inf, or a rotation that is not orthonormal"
