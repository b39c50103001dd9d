# A contact position with NaN.
stack: examples/stacks/double_support.yaml
request: {force: [0, 0, 588.6], contacts: [{name: left_foot, active: true, position: [.nan, 0.1, 0], rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1]}]}
expect: "invalid_input: contact 'left_foot': a pose with NaN or Inf"
